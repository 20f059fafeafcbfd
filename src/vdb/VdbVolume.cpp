#include "vdb/VdbVolume.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "base/Error.h"
#include "vdb/VdbAccessor.h"

namespace voxsurf {

using vdb_detail::NodeEntry;
using vdb_detail::TemporaryAccessor;
using vdb_detail::VdbAccessor;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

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

// The index-space difference along one axis at a node of value f: central where both
// neighbours have data, one-sided where one has, 0 where neither (the one rule loadCell,
// nodeGradient and loadNodes share, so their gradients agree bit for bit).
inline double nodeDifference(bool hasLo, float lo, bool hasHi, float hi, double f) {
  if (hasLo && hasHi) return 0.5 * (double(hi) - double(lo));
  if (hasHi) return double(hi) - f;
  if (hasLo) return f - double(lo);
  return 0;
}

// The bits a copied value ORs into a carry word: an exponent of all ones (inf, NaN: no data)
// carries into the sign bit when 2^23 is added to it, any other leaves the sign bit clear. No
// test per value; a carry with the sign bit set sends its block to the exact pass.
inline std::uint32_t nonFiniteCarry(float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return (bits & 0x7F800000u) + 0x00800000u;
}
constexpr std::uint32_t kNonFinite = 0x80000000u;

#if defined(__SSE2__)
// nonFiniteCarry of four values (their bits) at once, ORed into `carry4`; foldCarry4 gives the
// scalar carry's kNonFinite bit when any lane's sign bit is set.
inline __m128i nonFiniteCarry4(__m128i carry4, __m128i bits) {
  return _mm_or_si128(
      carry4, _mm_add_epi32(_mm_and_si128(bits, _mm_set1_epi32(0x7F800000)), _mm_set1_epi32(0x00800000)));
}
inline std::uint32_t foldCarry4(__m128i carry4) {
  return _mm_movemask_ps(_mm_castsi128_ps(carry4)) != 0 ? kNonFinite : 0u;
}
#endif

}  // namespace

VdbVolume::VdbVolume(openvdb::FloatGrid::ConstPtr grid, const std::string& source, VdbInactive inactive)
    : m_grid(std::move(grid)), m_inactive(inactive) {
  if (!m_grid)
    throw InputError("VdbVolume: null grid" + (source.empty() ? std::string() : " from " + source));
  m_name = m_grid->getName();
  m_indexToWorld = indexToWorldMap(*m_grid, source);
  m_worldToIndex = m_indexToWorld.inverse();
  m_stats.activeVoxels = m_grid->activeVoxelCount();
  if (m_stats.activeVoxels == 0) m_inactive = VdbInactive::NoData;  // the one-cell lattice is arbitrary
  openvdb::CoordBBox box(openvdb::Coord(0, 0, 0), openvdb::Coord(0, 0, 0));
  if (m_stats.activeVoxels > 0) box = m_grid->evalActiveVoxelBoundingBox();
  // Where inactive voxels hold values, the field goes on past the last active voxels: it falls
  // to the background (or an inactive tile's value) over one voxel, as BoxSampler and
  // vdb_render read it. The lattice takes one more node on each side of every axis, so the
  // fade at the faces of the active bounding box is sampled too (a fog's silhouette there had
  // half its opacity, a one-voxel-thick slab half its depth, a single voxel an octant).
  if (m_inactive == VdbInactive::Value) box.expand(1);
  m_origin = box.min();
  m_lattice = Lattice(axisNodes(box.min().x(), box.max().x()), axisNodes(box.min().y(), box.max().y()),
                      axisNodes(box.min().z(), box.max().z()));
  const auto& A = m_worldToIndex.a;
  m_diagonalMap =
      A[0][1] == 0 && A[0][2] == 0 && A[1][0] == 0 && A[1][2] == 0 && A[2][0] == 0 && A[2][1] == 0;
  m_stats.gridBytes = std::size_t(m_grid->memUsage());
  for (int a = 0; a < 3; ++a) m_stats.latticeBytes += m_lattice.coords(a).capacity() * sizeof(double);
  indexLeaves();
}

void VdbVolume::indexLeaves() {
  const openvdb::FloatTree& tree = m_grid->tree();
  m_background = tree.background();
  // Tiles (the values above the leaf level): all the background, inactive?
  m_backgroundOnly = true;
  auto it = tree.cbeginValueAll();
  it.setMaxDepth(it.getLeafDepth() - 1);  // tiles only, not the leaves' voxels
  for (; it && m_backgroundOnly; ++it)
    m_backgroundOnly = !it.isValueOn() && std::memcmp(&*it, &m_background, sizeof(float)) == 0;
  openvdb::Coord lo(std::numeric_limits<int>::max()), hi(std::numeric_limits<int>::min());
  for (auto leaf = tree.cbeginLeaf(); leaf; ++leaf) {
    lo.minComponent(leaf->origin());
    hi.maxComponent(leaf->origin());
  }
  if (lo.x() > hi.x()) {  // no leaf
    m_leafLo = openvdb::Coord(0);
    m_leafCount[0] = m_leafCount[1] = m_leafCount[2] = 1;
    m_leafBits.assign(1, 0);
    return;
  }
  std::size_t cells = 1;
  for (int a = 0; a < 3; ++a) {
    m_leafCount[a] = (hi[a] - lo[a]) / 8 + 1;
    cells *= std::size_t(m_leafCount[a]);
  }
  if (cells > (std::size_t(1) << 27)) {  // 16 MB of bits: a huge sparse box goes without the index
    m_leafCount[0] = m_leafCount[1] = m_leafCount[2] = 0;
    return;
  }
  m_leafLo = lo;
  m_leafBits.assign((cells + 63) / 64, 0);
  for (auto leaf = tree.cbeginLeaf(); leaf; ++leaf) {
    const openvdb::Coord at = (leaf->origin() - lo) >> 3;
    const std::size_t i =
        std::size_t(at.x()) + std::size_t(m_leafCount[0]) *
                                  (std::size_t(at.y()) + std::size_t(m_leafCount[1]) * std::size_t(at.z()));
    m_leafBits[i >> 6] |= std::uint64_t(1) << (i & 63);
  }
}

std::unique_ptr<VolumeAccessor> VdbVolume::makeAccessor() const {
  return std::make_unique<VdbAccessor>(*m_grid);
}

template <typename Acc>
Vec3f VdbVolume::nodeGradient(Acc& acc, const openvdb::Coord& ijk, float f) const {
  Vec3 g;
  for (int a = 0; a < 3; ++a) {
    openvdb::Coord lo = ijk, hi = ijk;
    lo[a] -= 1;
    hi[a] += 1;
    float vlo = 0, vhi = 0;
    const bool hasLo = probe(acc, lo, vlo), hasHi = probe(acc, hi, vhi);
    g[std::size_t(a)] = nodeDifference(hasLo, vlo, hasHi, vhi, double(f));
  }
  return worldGradient(g);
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
      g[std::size_t(a)] = nodeDifference(hasLo, lo, hasHi, hi, f);
    }
    out.gradient[n] = worldGradient(g);
  }
  return true;
}

bool VdbVolume::loadCell(const CellIndex& c, CellData& out, VolumeAccessor* accessor) const {
  if (accessor) {
    auto* a = static_cast<VdbAccessor*>(accessor);
    assert(&a->acc.tree() == &m_grid->tree() && "accessor from another volume");
    // The same values and gradients as loadCellWith, node by node through the cache.
    const openvdb::Coord base = m_origin + openvdb::Coord(c[0], c[1], c[2]);
    for (int n = 0; n < 8; ++n) {
      const openvdb::Coord ijk = base.offsetBy(n & 1, (n >> 1) & 1, (n >> 2) & 1);
      NodeEntry& e = a->slot(ijk);
      if (e.ijk != ijk) {
        e.ijk = ijk;
        e.data = probe(a->acc, ijk, e.value);
        if (e.data) e.gradient = nodeGradient(a->acc, ijk, e.value);
      }
      if (!e.data) return false;
      out.value[n] = e.value;
      out.gradient[n] = e.gradient;
    }
    return true;
  }
  TemporaryAccessor acc(m_grid->constTree());
  return loadCellWith(c, out, acc);
}

bool VdbVolume::loadCellValues(const CellIndex& c, float value[8], VolumeAccessor* accessor) const {
  const openvdb::Coord base = m_origin + openvdb::Coord(c[0], c[1], c[2]);
  const auto load = [&](auto& acc) {
    for (int n = 0; n < 8; ++n)
      if (!probe(acc, base.offsetBy(n & 1, (n >> 1) & 1, (n >> 2) & 1), value[n])) return false;
    return true;
  };
  if (accessor) return load(static_cast<VdbAccessor*>(accessor)->acc);
  TemporaryAccessor acc(m_grid->constTree());
  return load(acc);
}

template <typename Acc>
BlockRange VdbVolume::blockRangeWith(const CellIndex& first, const CellIndex& end, bool withGradient,
                                     Acc& acc) const {
  // Without gradients and with inactive voxels holding values, the voxels visited are the
  // block's and each has data unless it is not finite: one tight pass, done again voxel by
  // voxel in the rare block that holds a non-finite value.
  const bool tight = !withGradient && m_inactive == VdbInactive::Value;
  std::uint32_t carry = 0;  // sign bit: a non-finite voxel in a leaf (the tight pass)
  const BlockRange fast = blockRangeWith(first, end, withGradient, acc, tight, carry);
  if (!tight || !(carry & kNonFinite)) return fast;
  return blockRangeWith(first, end, withGradient, acc, false, carry);
}

template <typename Acc>
BlockRange VdbVolume::blockRangeWith(const CellIndex& first, const CellIndex& end, bool withGradient,
                                     Acc& acc, bool tight, std::uint32_t& carry) const {
  BlockRange r;
  // The block's nodes (voxels), grown by one voxel when the gradient bound needs neighbours.
  const int grow = withGradient ? 1 : 0;
  const openvdb::Coord lo = m_origin + openvdb::Coord(first[0], first[1], first[2]);
  const openvdb::Coord hi = m_origin + openvdb::Coord(end[0], end[1], end[2]);  // inclusive
  float gLo = std::numeric_limits<float>::infinity(), gHi = -gLo;
  bool allActive = true;
  const auto visit = [&](const openvdb::Coord& ijk, float v, bool on) {
    const bool inner = ijk.x() >= lo.x() && ijk.x() <= hi.x() && ijk.y() >= lo.y() && ijk.y() <= hi.y() &&
                       ijk.z() >= lo.z() && ijk.z() <= hi.z();
    const bool data = hasData(on, v);
    if (inner) {
      if (!data) {
        allActive = false;
        return;
      }
      r.anyData = true;
      r.lo = std::min(r.lo, v);
      r.hi = std::max(r.hi, v);
    }
    if (data) {
      gLo = std::min(gLo, v);
      gHi = std::max(gHi, v);
    }
  };
  constexpr int L = openvdb::FloatTree::LeafNodeType::DIM;
  const openvdb::Coord glo = lo.offsetBy(-grow), ghi = hi.offsetBy(grow);
  for (int bx = glo.x() & ~(L - 1); bx <= ghi.x(); bx += L)
    for (int by = glo.y() & ~(L - 1); by <= ghi.y(); by += L)
      for (int bz = glo.z() & ~(L - 1); bz <= ghi.z(); bz += L) {
        const openvdb::Coord origin(bx, by, bz);
        const auto* leaf = mayHoldLeaf(origin) ? acc.probeConstLeaf(origin) : nullptr;
        float tileValue = 0;
        const bool tileOn = leaf ? false : tileProbe(acc, origin, tileValue);
        const openvdb::Coord plo(std::max(bx, glo.x()), std::max(by, glo.y()), std::max(bz, glo.z()));
        const openvdb::Coord phi(std::min(bx + L - 1, ghi.x()), std::min(by + L - 1, ghi.y()),
                                 std::min(bz + L - 1, ghi.z()));
        if (!leaf) {
          // One value for the whole part of the block (a tile or the background): what visiting
          // each voxel would give, once, at a voxel of the inner box if the part reaches it.
          openvdb::Coord at = plo;
          for (int a = 0; a < 3; ++a)
            at[a] = std::clamp(at[a], lo[a], std::max(lo[a], std::min(phi[a], hi[a])));
          const bool reachesInner = plo.x() <= hi.x() && phi.x() >= lo.x() && plo.y() <= hi.y() &&
                                    phi.y() >= lo.y() && plo.z() <= hi.z() && phi.z() >= lo.z();
          visit(reachesInner ? at : plo, tileValue, tileOn);
          continue;
        }
        // visit() for each voxel of the part, on the leaf's buffer and mask rows directly: the
        // grid's voxels, visited per brick, were 13 % of a small shaded fog frame's instructions.
        const float* buffer = leaf->buffer().data();
        const bool inactiveHolds = m_inactive == VdbInactive::Value;
        if (tight) {
          // Every voxel holds its value and lies in the block: its range, a non-finite one
          // flagged by nonFiniteCarry, no test per voxel.
          const int nz = phi.z() - plo.z() + 1;
#if defined(__SSE2__)
          // Four voxels of a row at a time (min and max are exact, so the range is the scalar
          // loop's; a non-finite voxel sends the block to the exact pass either way).
          __m128 lo4 = _mm_set1_ps(r.lo), hi4 = _mm_set1_ps(r.hi);
          __m128i carry4 = _mm_setzero_si128();
#endif
          for (int x = plo.x(); x <= phi.x(); ++x)
            for (int y = plo.y(); y <= phi.y(); ++y) {
              const float* values =
                  buffer + ((((x & (L - 1)) << 3) | (y & (L - 1))) << 3) + (plo.z() & (L - 1));
              int z = 0;
#if defined(__SSE2__)
              for (; z + 4 <= nz; z += 4) {
                const __m128 v = _mm_loadu_ps(values + z);
                lo4 = _mm_min_ps(v, lo4);
                hi4 = _mm_max_ps(v, hi4);
                carry4 = nonFiniteCarry4(carry4, _mm_castps_si128(v));
              }
#endif
              for (; z < nz; ++z) {
                const float v = values[z];
                carry |= nonFiniteCarry(v);
                r.lo = std::min(r.lo, v);
                r.hi = std::max(r.hi, v);
              }
            }
#if defined(__SSE2__)
          alignas(16) float lanes[4];
          _mm_store_ps(lanes, lo4);
          for (const float v : lanes) r.lo = std::min(r.lo, v);
          _mm_store_ps(lanes, hi4);
          for (const float v : lanes) r.hi = std::max(r.hi, v);
          carry |= foldCarry4(carry4);
#endif
          r.anyData = true;
          continue;
        }
        const auto& mask = leaf->getValueMask();
        const int zIn0 = std::max(plo.z(), lo.z()), zIn1 = std::min(phi.z(), hi.z());
        for (int x = plo.x(); x <= phi.x(); ++x) {
          const bool xIn = x >= lo.x() && x <= hi.x();
          for (int y = plo.y(); y <= phi.y(); ++y) {
            const bool rowIn = xIn && y >= lo.y() && y <= hi.y();
            const int row = ((x & (L - 1)) << 3) | (y & (L - 1));  // the mask byte of the z row
            const unsigned on =
                inactiveHolds ? 0xFFu : unsigned(mask.template getWord<std::uint8_t>(openvdb::Index(row)));
            const float* values = buffer + (row << 3);
            for (int z = plo.z(); z <= phi.z(); ++z) {
              const int bit = z & (L - 1);
              const float v = values[bit];
              const bool inner = rowIn && z >= zIn0 && z <= zIn1;
              if (((on >> bit) & 1u) && std::isfinite(v)) {
                gLo = std::min(gLo, v);
                gHi = std::max(gHi, v);
                if (inner) {
                  r.anyData = true;
                  r.lo = std::min(r.lo, v);
                  r.hi = std::max(r.hi, v);
                }
              } else if (inner) {
                allActive = false;
              }
            }
          }
        }
      }
  // A cell has data only if all 8 corners do; "some data" is conservative (any active node).
  r.allData = allActive;
  if (withGradient && gHi >= gLo) {
    double norm = 0;  // Frobenius norm of the index-from-world linear part
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) norm += m_worldToIndex.a[i][j] * m_worldToIndex.a[i][j];
    r.maxGradient = float(std::sqrt(norm) * std::sqrt(3.0) * (double(gHi) - double(gLo)) * 1.0001);
  }
  return r;
}

BlockRange VdbVolume::blockRange(const CellIndex& first, const CellIndex& end, bool withGradient,
                                 VolumeAccessor* accessor) const {
  if (accessor) return blockRangeWith(first, end, withGradient, static_cast<VdbAccessor*>(accessor)->acc);
  TemporaryAccessor acc(m_grid->constTree());
  return blockRangeWith(first, end, withGradient, acc);
}

template <typename Acc>
bool VdbVolume::loadNodesWith(const CellIndex& first, const CellIndex& count, float* values, Vec3f* gradients,
                              ShadedNode* shaded, Acc& acc) const {
  // The block's voxels, grown by one voxel for the gradients' neighbours, read leaf by leaf
  // (straight from each leaf's buffer and value mask) into a local box, z fastest as in a leaf
  // (NaN: no data), then the same differences as nodeGradient. Every voxel of the box is
  // written once: a leaf's z rows are copied whole, a tile's value or NaN fills its part.
  const bool withGradient = gradients || shaded;
  const int grow = withGradient ? 1 : 0;
  const openvdb::Coord lo = m_origin + openvdb::Coord(first[0], first[1], first[2]);
  const openvdb::Coord glo = lo.offsetBy(-grow);
  const int n[3] = {count[0] + 2 * grow, count[1] + 2 * grow, count[2] + 2 * grow};
  const openvdb::Coord ghi = glo + openvdb::Coord(n[0] - 1, n[1] - 1, n[2] - 1);
  const std::ptrdiff_t sy = n[2], sx = std::ptrdiff_t(n[2]) * n[1];  // box strides; z is 1
  thread_local std::vector<float> box;
  box.resize(std::size_t(sx) * std::size_t(n[0]));
  const auto index = [&](int x, int y, int z) {
    return std::ptrdiff_t(z - glo.z()) + sy * std::ptrdiff_t(y - glo.y()) + sx * std::ptrdiff_t(x - glo.x());
  };
  const bool inactiveHolds = m_inactive == VdbInactive::Value;
  bool complete = true;     // every voxel of the box has data
  std::uint32_t carry = 0;  // sign bit: a copied voxel is not finite (inactive voxels holding values)
#if defined(__SSE2__)
  __m128i carry4 = _mm_setzero_si128();  // the same, four lanes
#endif
  constexpr int L = openvdb::FloatTree::LeafNodeType::DIM;
  static_assert(L == 8, "leaf offsets below assume 8^3 leaves");
  for (int bx = glo.x() & ~(L - 1); bx <= ghi.x(); bx += L)
    for (int by = glo.y() & ~(L - 1); by <= ghi.y(); by += L)
      for (int bz = glo.z() & ~(L - 1); bz <= ghi.z(); bz += L) {
        const openvdb::Coord origin(bx, by, bz);
        const int x0 = std::max(bx, glo.x()), x1 = std::min(bx + L - 1, ghi.x());
        const int y0 = std::max(by, glo.y()), y1 = std::min(by + L - 1, ghi.y());
        const int z0 = std::max(bz, glo.z()), z1 = std::min(bz + L - 1, ghi.z());
        const int nz = z1 - z0 + 1;
        const auto* leaf = mayHoldLeaf(origin) ? acc.probeConstLeaf(origin) : nullptr;
        if (!leaf) {
          float tileValue = 0;
          const bool tileOn = tileProbe(acc, origin, tileValue);
          if (!hasData(tileOn, tileValue)) {
            complete = false;
            tileValue = kNaN;
          }
          for (int x = x0; x <= x1; ++x)
            for (int y = y0; y <= y1; ++y) std::fill_n(&box[std::size_t(index(x, y, z0))], nz, tileValue);
          continue;
        }
        const float* buffer = leaf->buffer().data();
        if (inactiveHolds) {
          // Every voxel holds its value: copied as it is, a non-finite one (no data) flagged by
          // nonFiniteCarry; the rare box with one is mended after the copy.
          for (int x = x0; x <= x1; ++x)
            for (int y = y0; y <= y1; ++y) {
              const float* in = buffer + ((((x & (L - 1)) << 3) | (y & (L - 1))) << 3) + (z0 & (L - 1));
              float* out = &box[std::size_t(index(x, y, z0))];
              int z = 0;
#if defined(__SSE2__)
              for (; z + 4 <= nz; z += 4) {  // nonFiniteCarry four at a time
                const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + z));
                carry4 = nonFiniteCarry4(carry4, v);
                _mm_storeu_si128(reinterpret_cast<__m128i*>(out + z), v);
              }
#endif
              for (; z < nz; ++z) {
                carry |= nonFiniteCarry(in[z]);
                out[z] = in[z];
              }
            }
          continue;
        }
        const auto& mask = leaf->getValueMask();
        for (int x = x0; x <= x1; ++x)
          for (int y = y0; y <= y1; ++y) {
            const int row = ((x & (L - 1)) << 3) | (y & (L - 1));  // the mask byte of the z row
            const unsigned on = unsigned(mask.template getWord<std::uint8_t>(openvdb::Index(row)));
            const float* in = buffer + (row << 3);
            float* out = &box[std::size_t(index(x, y, z0))];
            for (int z = z0; z <= z1; ++z, ++out) {
              const float v = in[z & (L - 1)];
              if (((on >> (z & (L - 1))) & 1u) && std::isfinite(v)) {
                *out = v;
              } else {
                *out = kNaN;
                complete = false;
              }
            }
          }
      }
#if defined(__SSE2__)
  carry |= foldCarry4(carry4);
#endif
  if (carry & kNonFinite) {
    // A leaf's non-finite values are no data: NaN in the box, as the tiles' and the missing
    // leaves' are.
    complete = false;
    for (float& v : box)
      if (!std::isfinite(v)) v = kNaN;
  }
  // Node (i, j, k) of the block goes to i + cx (j + cy k) of the outputs, x fastest.
  const std::ptrdiff_t cx = count[0], cxy = std::ptrdiff_t(count[0]) * count[1];
  const auto store = [&](std::ptrdiff_t out, float value, const Vec3f& g) __attribute__((always_inline)) {
    values[out] = value;
    if (shaded)
      shaded[out] = ShadedNode{g.x, g.y, g.z, value};
    else if (gradients)
      gradients[out] = g;
  };
  if (complete && withGradient) {
    // Every voxel of the box has data (the usual case: inactive voxels hold values by default),
    // so every difference is central: the same arithmetic as nodeDifference's first case, without
    // its tests, down each z row of the box.
    for (int i = 0; i < count[0]; ++i)
      for (int j = 0; j < count[1]; ++j) {
        const float* b = &box[std::size_t(index(lo.x() + i, lo.y() + j, lo.z()))];
        std::ptrdiff_t out = i + cx * j;
        int k = 0;
#if defined(__SSE2__)
        if (m_diagonalMap) {
          // Two nodes down the row at a time, in double lanes: the scalar path's conversions,
          // differences and products (worldGradient's diagonal case), so the same bits.
          const __m128d half = _mm_set1_pd(0.5);
          const __m128d ax = _mm_set1_pd(m_worldToIndex.a[0][0]), ay = _mm_set1_pd(m_worldToIndex.a[1][1]),
                        az = _mm_set1_pd(m_worldToIndex.a[2][2]);
          const auto pair = [](const float* p) __attribute__((always_inline)) {
            return _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p))));
          };
          const auto diff = [&](const float* p, std::ptrdiff_t stride, __m128d a)
              __attribute__((always_inline)) {
            return _mm_cvtpd_ps(
                _mm_mul_pd(a, _mm_mul_pd(half, _mm_sub_pd(pair(p + stride), pair(p - stride)))));
          };
          for (; k + 1 < count[2]; k += 2, out += 2 * cxy) {
            const float* p = b + k;
            const __m128 gx = diff(p, sx, ax), gy = diff(p, sy, ay), gz = diff(p, 1, az);
            const __m128 v = _mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)));
            values[out] = p[0];
            values[out + cxy] = p[1];
            if (shaded) {
              const __m128 xy = _mm_unpacklo_ps(gx, gy);  // gx0 gy0 gx1 gy1
              const __m128 zv = _mm_unpacklo_ps(gz, v);   // gz0 v0 gz1 v1
              _mm_store_ps(&shaded[out].gx, _mm_movelh_ps(xy, zv));
              _mm_store_ps(&shaded[out + cxy].gx, _mm_movehl_ps(zv, xy));
            } else {
              alignas(16) float x[4], y[4], z[4];
              _mm_store_ps(x, gx), _mm_store_ps(y, gy), _mm_store_ps(z, gz);
              gradients[out] = Vec3f{x[0], y[0], z[0]};
              gradients[out + cxy] = Vec3f{x[1], y[1], z[1]};
            }
          }
        }
#endif
        for (; k < count[2]; ++k, out += cxy) {
          const float* p = b + k;
          const Vec3 g{0.5 * (double(p[sx]) - double(p[-sx])), 0.5 * (double(p[sy]) - double(p[-sy])),
                       0.5 * (double(p[1]) - double(p[-1]))};
          store(out, *p, worldGradient(g));
        }
      }
    return true;
  }
  if (complete) {  // values only, every one with data
    for (int i = 0; i < count[0]; ++i)
      for (int j = 0; j < count[1]; ++j) {
        const float* b = &box[std::size_t(index(lo.x() + i, lo.y() + j, lo.z()))];
        float* out = values + i + cx * j;
        for (int k = 0; k < count[2]; ++k, out += cxy) *out = b[k];
      }
    return true;
  }
  for (int i = 0; i < count[0]; ++i)
    for (int j = 0; j < count[1]; ++j) {
      const float* b = &box[std::size_t(index(lo.x() + i, lo.y() + j, lo.z()))];
      std::ptrdiff_t out = i + cx * j;
      for (int k = 0; k < count[2]; ++k, out += cxy) {
        const float* p = b + k;
        const float f = *p;
        if (std::isnan(f)) return false;
        if (!withGradient) {
          values[out] = f;
          continue;
        }
        // The three differences straight into one Vec3 (a loop through operator[] stored them
        // one by one and loaded them back as pairs: a store-forwarding stall per node, a quarter
        // of a shell's fill time).
        const auto difference = [&](std::ptrdiff_t stride) __attribute__((always_inline)) {
          const float vlo = p[-stride], vhi = p[stride];
          return nodeDifference(!std::isnan(vlo), vlo, !std::isnan(vhi), vhi, double(f));
        };
        const Vec3 g{difference(sx), difference(sy), difference(1)};
        store(out, f, worldGradient(g));
      }
    }
  return true;
}

bool VdbVolume::loadNodes(const CellIndex& first, const CellIndex& count, float* values, Vec3f* gradients,
                          VolumeAccessor* accessor) const {
  if (accessor)
    return loadNodesWith(first, count, values, gradients, nullptr, static_cast<VdbAccessor*>(accessor)->acc);
  TemporaryAccessor acc(m_grid->constTree());
  return loadNodesWith(first, count, values, gradients, nullptr, acc);
}

bool VdbVolume::loadShadedNodes(const CellIndex& first, const CellIndex& count, float* values,
                                ShadedNode* nodes, VolumeAccessor* accessor) const {
  if (accessor)
    return loadNodesWith(first, count, values, nullptr, nodes, static_cast<VdbAccessor*>(accessor)->acc);
  TemporaryAccessor acc(m_grid->constTree());
  return loadNodesWith(first, count, values, nullptr, nodes, acc);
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
