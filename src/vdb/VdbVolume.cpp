#include "vdb/VdbVolume.h"

#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "base/Error.h"

namespace voxsurf {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

class VdbAccessor : public VolumeAccessor {
 public:
  explicit VdbAccessor(const openvdb::FloatGrid& grid) : acc(grid.getConstAccessor()) {}
  openvdb::FloatGrid::ConstAccessor acc;
};

// Registration-free accessor for calls without a per-thread one (the tree is not modified).
using TemporaryAccessor = openvdb::tree::ValueAccessor<const openvdb::FloatTree, false>;

std::string describe(const openvdb::FloatGrid& grid, const std::string& source) {
  std::string s = "grid '" + grid.getName() + "'";
  if (!source.empty()) s += " in " + source;
  return s;
}

// Index -> world from OpenVDB's row-vector convention: world = [i j k 1] * M, so the column
// vector form is A[r][c] = M[c][r] with the translation in M's last row.
Affine3 indexToWorldMap(const openvdb::FloatGrid& grid, const std::string& source) {
  const openvdb::math::Transform& xf = grid.transform();
  if (!xf.isLinear()) {
    throw InputError(
        describe(grid, source) + " has a non-linear transform (" + xf.mapType() +
        "); only affine index-to-world maps are supported: resample the grid to a linear transform");
  }
  const openvdb::Mat4d m = xf.baseMap()->getAffineMap()->getMat4();
  Affine3 a;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a.a[r][c] = m[c][r];
    a.b[std::size_t(r)] = m[3][r];
  }
  const double det = a.determinant();
  if (!std::isfinite(det) || det == 0.0 || !isFinite(a.b)) {
    std::ostringstream os;
    os << describe(grid, source) << " has a singular or non-finite transform (determinant " << det
       << "); the index-to-world map must be invertible";
    throw InputError(os.str());
  }
  return a;
}

std::vector<double> axisNodes(int lo, int hi) {
  if (hi <= lo) hi = lo + 1;  // a one-voxel-thick axis still needs a cell
  std::vector<double> c(std::size_t(hi - lo) + 1);
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = double(lo) + double(i);
  return c;
}

// Active and finite: the only voxels that carry data.
template <typename Acc>
inline bool probe(Acc& acc, const openvdb::Coord& ijk, float& v) {
  return acc.probeValue(ijk, v) && std::isfinite(v);
}

}  // namespace

VdbVolume::VdbVolume(openvdb::FloatGrid::ConstPtr grid, const std::string& source) : m_grid(std::move(grid)) {
  if (!m_grid)
    throw InputError("VdbVolume: null grid" + (source.empty() ? std::string() : " from " + source));
  m_name = m_grid->getName();
  m_indexToWorld = indexToWorldMap(*m_grid, source);
  m_worldToIndex = m_indexToWorld.inverse();
  m_stats.activeVoxels = m_grid->activeVoxelCount();
  openvdb::CoordBBox box(openvdb::Coord(0, 0, 0), openvdb::Coord(0, 0, 0));
  if (m_stats.activeVoxels > 0) box = m_grid->evalActiveVoxelBoundingBox();
  m_origin = box.min();
  m_lattice = Lattice(axisNodes(box.min().x(), box.max().x()), axisNodes(box.min().y(), box.max().y()),
                      axisNodes(box.min().z(), box.max().z()));
  m_stats.gridBytes = std::size_t(m_grid->memUsage());
  for (int a = 0; a < 3; ++a) m_stats.latticeBytes += m_lattice.coords(a).capacity() * sizeof(double);
}

std::unique_ptr<VolumeAccessor> VdbVolume::makeAccessor() const {
  return std::make_unique<VdbAccessor>(*m_grid);
}

template <typename Acc>
bool VdbVolume::loadCellWith(const CellIndex& c, CellData& out, Acc& acc) const {
  const openvdb::Coord base = m_origin + openvdb::Coord(c[0], c[1], c[2]);
  for (int n = 0; n < 8; ++n) {
    if (!probe(acc, base.offsetBy(n & 1, (n >> 1) & 1, (n >> 2) & 1), out.value[n])) return false;
  }
  // Gradients: the inward neighbour of a corner along an axis is another corner; only the
  // outward one is fetched (24 probes).
  for (int n = 0; n < 8; ++n) {
    const openvdb::Coord ijk = base.offsetBy(n & 1, (n >> 1) & 1, (n >> 2) & 1);
    const double f = out.value[n];
    Vec3 g;
    for (int a = 0; a < 3; ++a) {
      const int bit = 1 << a;
      const bool upper = (n & bit) != 0;
      float lo = 0, hi = 0;
      bool hasLo = true, hasHi = true;
      openvdb::Coord q = ijk;
      if (upper) {
        lo = out.value[n - bit];
        q[a] += 1;
        hasHi = probe(acc, q, hi);
      } else {
        hi = out.value[n + bit];
        q[a] -= 1;
        hasLo = probe(acc, q, lo);
      }
      double d = 0;
      if (hasLo && hasHi)
        d = 0.5 * (double(hi) - double(lo));
      else if (hasHi)
        d = double(hi) - f;
      else if (hasLo)
        d = f - double(lo);
      g[std::size_t(a)] = d;
    }
    out.gradient[n] = Vec3f(m_worldToIndex.linearTransposed(g));
  }
  return true;
}

bool VdbVolume::loadCell(const CellIndex& c, CellData& out, VolumeAccessor* accessor) const {
  if (accessor) {
    auto* a = static_cast<VdbAccessor*>(accessor);
    assert(&a->acc.tree() == &m_grid->tree() && "accessor from another volume");
    return loadCellWith(c, out, a->acc);
  }
  TemporaryAccessor acc(m_grid->constTree());
  return loadCellWith(c, out, acc);
}

template <typename Acc>
float VdbVolume::valueAtWith(const Vec3& p, Acc& acc) const {
  if (!isFinite(p)) return kNaN;
  int base[3];
  double w[3];
  for (int a = 0; a < 3; ++a) {
    const double x = p[std::size_t(a)];
    const double lo = m_lattice.coord(a, 0), hi = m_lattice.coord(a, m_lattice.nodeCount(a) - 1);
    if (x < lo || x > hi) return kNaN;  // outside the active bbox: no active voxels around
    double i = std::floor(x);
    if (i >= hi) i = hi - 1;  // the upper face belongs to the last cell (Lattice::locate)
    base[a] = int(i);
    w[a] = x - i;
  }
  double v = 0;
  for (int n = 0; n < 8; ++n) {
    const int d[3] = {n & 1, (n >> 1) & 1, (n >> 2) & 1};
    float f;
    if (!probe(acc, openvdb::Coord(base[0] + d[0], base[1] + d[1], base[2] + d[2]), f)) return kNaN;
    v += (d[0] ? w[0] : 1 - w[0]) * (d[1] ? w[1] : 1 - w[1]) * (d[2] ? w[2] : 1 - w[2]) * double(f);
  }
  return float(v);
}

float VdbVolume::valueAt(const Vec3& p, VolumeAccessor* accessor) const {
  if (accessor) return valueAtWith(p, static_cast<VdbAccessor*>(accessor)->acc);
  TemporaryAccessor acc(m_grid->constTree());
  return valueAtWith(p, acc);
}

}  // namespace voxsurf
