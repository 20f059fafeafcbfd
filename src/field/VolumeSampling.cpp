#include "field/VolumeSampling.h"

#include <algorithm>

namespace voxsurf {

bool sampleVolumeAt(const Volume& volume, const Vec3& p, bool withGradient, float& value, Vec3f& gradient,
                    VolumeAccessor* accessor) {
  const Lattice& L = volume.lattice();
  CellIndex c;
  double u[3];
  for (int a = 0; a < 3; ++a) {
    const int i = L.locate(a, p[std::size_t(a)]);
    if (i < 0 || i >= L.cellCount(a)) return false;
    c[std::size_t(a)] = i;
    const double lo = L.coord(a, i), hi = L.coord(a, i + 1);
    u[a] = std::clamp((p[std::size_t(a)] - lo) / (hi - lo), 0.0, 1.0);
  }
  CellData d;
  if (!(withGradient ? volume.loadCell(c, d, accessor) : volume.loadCellValues(c, d.value, accessor)))
    return false;
  double v = 0;
  Vec3f g{};
  for (int n = 0; n < 8; ++n) {
    const double w = (n & 1 ? u[0] : 1 - u[0]) * (n & 2 ? u[1] : 1 - u[1]) * (n & 4 ? u[2] : 1 - u[2]);
    v += w * double(d.value[n]);
    if (withGradient) g += d.gradient[n] * float(w);
  }
  value = float(v);
  gradient = g;
  return true;
}

}  // namespace voxsurf
