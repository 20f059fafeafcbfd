#include "surface/IndexGrid.h"

#include <algorithm>
#include <cmath>

#include "base/Error.h"

namespace voxsurf {

namespace {
// Geometry bounds grown by a relative margin so that faces lying exactly on the bounds are
// strictly inside the index lattice, and flat geometry still has a positive extent.
Box3 inflate(const Box3& b) {
  Box3 r = b;
  const double scale = std::max({std::abs(b.lo.x), std::abs(b.lo.y), std::abs(b.lo.z), std::abs(b.hi.x),
                                 std::abs(b.hi.y), std::abs(b.hi.z), 1e-30});
  const Vec3 ext = b.hi - b.lo;
  const double maxExt = std::max({ext.x, ext.y, ext.z});
  const double margin = std::max(1e-6 * maxExt, 1e-9 * scale) + 1e-300;
  for (std::size_t a = 0; a < 3; ++a) {
    r.lo[a] -= margin;
    r.hi[a] += margin;
  }
  return r;
}

std::vector<double> uniform(double lo, double hi, int cells) {
  std::vector<double> c(std::size_t(cells) + 1);
  for (int i = 0; i <= cells; ++i) c[std::size_t(i)] = lo + (hi - lo) * double(i) / double(cells);
  c.front() = lo;
  c.back() = hi;
  return c;
}
}  // namespace

IndexGrid makeIndexGrid(const Lattice* volume, const Box3& geometry, std::size_t triangleCount) {
  IndexGrid g;
  if (!volume && geometry.empty())
    throw InputError("nothing to render: the scene has no volume and no meshes");
  if (!volume) {
    // Uniform grid over the geometry with about 2 cells per triangle, shaped like the box.
    const Box3 b = inflate(geometry);
    const Vec3 ext = b.hi - b.lo;
    const double vol = std::max(ext.x * ext.y * ext.z, 1e-300);
    const double cellSide = std::cbrt(vol / std::max(2.0 * double(triangleCount), 1.0));
    std::vector<double> axes[3];
    for (std::size_t a = 0; a < 3; ++a) {
      const int n = std::clamp(int(std::ceil(ext[a] / cellSide)), 1, 128);
      axes[a] = uniform(b.lo[a], b.hi[a], n);
    }
    g.lattice = Lattice(std::move(axes[0]), std::move(axes[1]), std::move(axes[2]));
    return g;
  }
  g.hasVolume = true;
  const Box3 vb = volume->bounds();
  const Box3 gb = geometry.empty() ? vb : inflate(geometry);
  std::vector<double> axes[3];
  for (int a = 0; a < 3; ++a) {
    const std::size_t s = std::size_t(a);
    const auto& vc = volume->coords(a);
    const double avgCell = (vb.hi[s] - vb.lo[s]) / double(volume->cellCount(a));
    std::vector<double> c;
    // Pad only where the geometry really leaves the volume's box; geometry exactly on the box
    // is listed in the boundary cells already.
    if (!geometry.empty() && geometry.lo[s] < vb.lo[s]) {
      const int n = std::clamp(int(std::round((vb.lo[s] - gb.lo[s]) / avgCell)), 1, 16);
      c = uniform(gb.lo[s], vb.lo[s], n);
      c.pop_back();
    }
    g.volumeOffset[s] = int(c.size());
    c.insert(c.end(), vc.begin(), vc.end());
    if (!geometry.empty() && geometry.hi[s] > vb.hi[s]) {
      const int n = std::clamp(int(std::round((gb.hi[s] - vb.hi[s]) / avgCell)), 1, 16);
      auto up = uniform(vb.hi[s], gb.hi[s], n);
      c.insert(c.end(), up.begin() + 1, up.end());
    }
    g.volumeCells[s] = volume->cellCount(a);
    axes[a] = std::move(c);
  }
  g.lattice = Lattice(std::move(axes[0]), std::move(axes[1]), std::move(axes[2]));
  return g;
}

}  // namespace voxsurf
