// VdbVolume::blockRanges: the value range of every brick of leaf size, in one pass over the
// grid's leaves and, where it has tiles, over its leaf-sized regions (see VdbVolume.h).
//
// Node i of an axis is voxel origin + i, and brick b holds the nodes [8 b, min(8 b + 8, cells)]:
// 9 nodes, the last shared with the next brick. A leaf's 8 voxels along an axis therefore fall
// into two bricks, split at the local voxel s = (origin - leafOrigin) mod 8: voxels [0, s] are
// the top of brick B - 1 and [s, 7] the bottom of brick B (voxel s in both), with 8 B the node
// index of voxel s. So a leaf-sized region gives at most 2 x 2 x 2 parts, each its share of one
// brick, and every brick meets at most 2 regions per axis: it takes the range of every part that
// reaches it. A region without a leaf is one value (a tile's, or the background): probed once
// where the grid has tiles; in a grid of leaves and the background, a brick that meets fewer
// leaves than regions takes the background. A part with a non-finite value sends its brick to
// blockRange, which decides what has data.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "vdb/VdbVolume.h"

namespace voxsurf {

namespace {

// A float as an int that orders like it (finite values and infinities): atomic min and max by
// integer compare-and-swap.
std::int32_t orderKey(float v) {
  std::int32_t k;
  std::memcpy(&k, &v, sizeof k);
  return k >= 0 ? k : k ^ 0x7FFFFFFF;
}
float fromOrderKey(std::int32_t k) {
  const std::int32_t bits = k >= 0 ? k : k ^ 0x7FFFFFFF;
  float v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}
void atomicMin(std::atomic<std::int32_t>& a, std::int32_t k) {
  std::int32_t cur = a.load(std::memory_order_relaxed);
  while (k < cur && !a.compare_exchange_weak(cur, k, std::memory_order_relaxed)) {
  }
}
void atomicMax(std::atomic<std::int32_t>& a, std::int32_t k) {
  std::int32_t cur = a.load(std::memory_order_relaxed);
  while (k > cur && !a.compare_exchange_weak(cur, k, std::memory_order_relaxed)) {
  }
}
int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// A leaf-sized region's voxels [v0, v1] (local) along one axis that are nodes of brick `brick`.
struct Part {
  int brick, v0, v1;
};

// One brick's parts gathered from the leaves and the regions without one (12 bytes).
struct BrickParts {
  std::atomic<std::int32_t> lo, hi;
  std::atomic<std::uint8_t> parts;  // parts taken (at most 8: 2 regions per axis)
  std::atomic<bool> nonFinite;      // a part held a non-finite value: blockRange decides
};

}  // namespace

void VdbVolume::forEachBlockRange(int size, bool withGradient,
                                  const std::function<void(std::size_t, const BlockRange&)>& take) const {
  using Leaf = openvdb::FloatTree::LeafNodeType;
  constexpr int L = int(Leaf::DIM);
  int cells[3], count[3];
  for (int a = 0; a < 3; ++a) {
    cells[a] = m_lattice.cellCount(a);
    count[a] = (cells[a] + size - 1) / size;
  }
  const std::size_t n = std::size_t(count[0]) * std::size_t(count[1]) * std::size_t(count[2]);
  // One pass needs every voxel to hold its value (no inactive "no data", no gradient bound),
  // and keeps a BrickParts per brick while it runs.
  if (size != L || withGradient || m_inactive != VdbInactive::Value || empty() || n > kOnePassBricks) {
    Volume::forEachBlockRange(size, withGradient, take);
    return;
  }
  std::unique_ptr<BrickParts[]> bricks(new BrickParts[n]);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& r) {
    for (std::size_t b = r.begin(); b != r.end(); ++b) {
      bricks[b].lo.store(orderKey(std::numeric_limits<float>::infinity()), std::memory_order_relaxed);
      bricks[b].hi.store(orderKey(-std::numeric_limits<float>::infinity()), std::memory_order_relaxed);
      bricks[b].parts.store(0, std::memory_order_relaxed);
      bricks[b].nonFinite.store(false, std::memory_order_relaxed);
    }
  });

  // The parts of the leaf-sized region at `lo` (a leaf origin): per axis, its voxels in each
  // brick they are nodes of (0 <= node <= cells). False when it holds no node.
  const auto partsOf = [&](const openvdb::Coord& lo, Part parts[3][2], int np[3]) {
    for (int a = 0; a < 3; ++a) {
      np[a] = 0;
      const int first = std::max(0, m_origin[a] - lo[a]),
                last = std::min(L - 1, m_origin[a] + cells[a] - lo[a]);
      const int s = ((m_origin[a] - lo[a]) % L + L) % L;
      const int B = floorDiv(lo[a] + s - m_origin[a], L);
      const auto add = [&](int brick, int v0, int v1) {
        v0 = std::max(v0, first), v1 = std::min(v1, last);
        if (v0 <= v1 && brick >= 0 && brick < count[a]) parts[a][np[a]++] = Part{brick, v0, v1};
      };
      add(B - 1, 0, s);
      add(B, s, L - 1);
      if (np[a] == 0) return false;
    }
    return true;
  };
  const auto merge = [&](const Part& px, const Part& py, const Part& pz, float vlo, float vhi, bool finite) {
    BrickParts& b = bricks[std::size_t(px.brick) +
                           std::size_t(count[0]) *
                               (std::size_t(py.brick) + std::size_t(count[1]) * std::size_t(pz.brick))];
    atomicMin(b.lo, orderKey(vlo));
    atomicMax(b.hi, orderKey(vhi));
    b.parts.fetch_add(1, std::memory_order_relaxed);
    if (!finite) b.nonFinite.store(true, std::memory_order_relaxed);
  };

  // The leaves: each part's range from the leaf's buffer.
  std::vector<const Leaf*> leaves;
  leaves.reserve(m_grid->tree().leafCount());
  for (auto it = m_grid->tree().cbeginLeaf(); it; ++it) leaves.push_back(&*it);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, leaves.size(), 16), [&](const auto& r) {
    for (std::size_t l = r.begin(); l != r.end(); ++l) {
      const Leaf& leaf = *leaves[l];
      Part parts[3][2];
      int np[3];
      if (!partsOf(leaf.origin(), parts, np)) continue;
      const float* buffer = leaf.buffer().data();
      for (int i = 0; i < np[0]; ++i)
        for (int j = 0; j < np[1]; ++j)
          for (int k = 0; k < np[2]; ++k) {
            const Part &px = parts[0][i], &py = parts[1][j], &pz = parts[2][k];
            float vlo = std::numeric_limits<float>::infinity(), vhi = -vlo;
            bool finite = true;
#if defined(__SSE2__)
            // A row's 8 voxels as two lanes of 4, those outside [pz.v0, pz.v1] masked to +-inf
            // (the exponent test masked to 0): no loop over z, no test per voxel.
            const __m128i lane = _mm_setr_epi32(0, 1, 2, 3), four = _mm_set1_epi32(4);
            const __m128i z0 = _mm_set1_epi32(pz.v0 - 1), z1 = _mm_set1_epi32(pz.v1 + 1);
            const __m128 mA =
                _mm_castsi128_ps(_mm_and_si128(_mm_cmpgt_epi32(lane, z0), _mm_cmplt_epi32(lane, z1)));
            const __m128i laneB = _mm_add_epi32(lane, four);
            const __m128 mB =
                _mm_castsi128_ps(_mm_and_si128(_mm_cmpgt_epi32(laneB, z0), _mm_cmplt_epi32(laneB, z1)));
            const __m128 inf = _mm_set1_ps(vlo), ninf = _mm_set1_ps(vhi);
            const __m128i expo = _mm_set1_epi32(0x7F800000), carryIn = _mm_set1_epi32(0x00800000);
            const auto pick = [](__m128 mask, __m128 v, __m128 other) {
              return _mm_or_ps(_mm_and_ps(mask, v), _mm_andnot_ps(mask, other));
            };
            const auto carry = [&](__m128 mask, __m128 v) {  // sign bit set: not finite (VdbVolume.cpp)
              return _mm_and_si128(_mm_castps_si128(mask),
                                   _mm_add_epi32(_mm_and_si128(_mm_castps_si128(v), expo), carryIn));
            };
            __m128 lo4 = inf, hi4 = ninf;
            __m128i carry4 = _mm_setzero_si128();
            for (int x = px.v0; x <= px.v1; ++x)
              for (int y = py.v0; y <= py.v1; ++y) {
                const float* row = buffer + (x * L + y) * L;
                const __m128 a = _mm_loadu_ps(row), b4 = _mm_loadu_ps(row + 4);
                lo4 = _mm_min_ps(lo4, _mm_min_ps(pick(mA, a, inf), pick(mB, b4, inf)));
                hi4 = _mm_max_ps(hi4, _mm_max_ps(pick(mA, a, ninf), pick(mB, b4, ninf)));
                carry4 = _mm_or_si128(carry4, _mm_or_si128(carry(mA, a), carry(mB, b4)));
              }
            alignas(16) float lanes[4];
            _mm_store_ps(lanes, lo4);
            for (const float v : lanes) vlo = std::min(vlo, v);
            _mm_store_ps(lanes, hi4);
            for (const float v : lanes) vhi = std::max(vhi, v);
            finite = _mm_movemask_ps(_mm_castsi128_ps(carry4)) == 0;
#else
            for (int x = px.v0; x <= px.v1; ++x)
              for (int y = py.v0; y <= py.v1; ++y) {
                const float* row = buffer + (x * L + y) * L;
                for (int z = pz.v0; z <= pz.v1; ++z) {
                  const float v = row[z];
                  vlo = std::min(vlo, v);
                  vhi = std::max(vhi, v);
                  finite &= std::isfinite(v);
                }
              }
#endif
            merge(px, py, pz, vlo, vhi, finite);
          }
    }
  });

  // The regions without a leaf, where the grid has tiles: each region's value (its tile's, or
  // the background) probed once, not once per brick it meets. With nothing but the background
  // outside the leaves, the bricks that miss a region take the background below instead.
  int regionLo[3], regionCount[3];
  for (int a = 0; a < 3; ++a) {
    regionLo[a] = floorDiv(m_origin[a], L) * L;
    regionCount[a] = (floorDiv(m_origin[a] + cells[a], L) * L - regionLo[a]) / L + 1;
  }
  if (!m_backgroundOnly)
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, std::size_t(regionCount[1]) * std::size_t(regionCount[2]), 4),
        [&](const auto& r) {
          openvdb::tree::ValueAccessor<const openvdb::FloatTree, false> acc(m_grid->constTree());
          for (std::size_t row = r.begin(); row != r.end(); ++row)
            for (int rx = 0; rx < regionCount[0]; ++rx) {
              const openvdb::Coord lo(regionLo[0] + L * rx,
                                      regionLo[1] + L * int(row % std::size_t(regionCount[1])),
                                      regionLo[2] + L * int(row / std::size_t(regionCount[1])));
              if (acc.probeConstLeaf(lo)) continue;  // the leaf pass took it
              Part parts[3][2];
              int np[3];
              if (!partsOf(lo, parts, np)) continue;
              float v = 0;
              acc.probeValue(lo, v);
              for (int i = 0; i < np[0]; ++i)
                for (int j = 0; j < np[1]; ++j)
                  for (int k = 0; k < np[2]; ++k)
                    merge(parts[0][i], parts[1][j], parts[2][k], v, v, std::isfinite(v));
            }
        });

  tbb::enumerable_thread_specific<std::unique_ptr<VolumeAccessor>> accessors([&] { return makeAccessor(); });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const auto& r) {
    for (std::size_t b = r.begin(); b != r.end(); ++b) {
      const int at[3] = {int(b % std::size_t(count[0])),
                         int((b / std::size_t(count[0])) % std::size_t(count[1])),
                         int(b / (std::size_t(count[0]) * std::size_t(count[1])))};
      const BrickParts& p = bricks[b];
      CellIndex first{}, end{};
      int regions = 1;  // the leaf-sized regions the brick's nodes meet
      for (int a = 0; a < 3; ++a) {
        first[std::size_t(a)] = at[a] * size;
        end[std::size_t(a)] = std::min(first[std::size_t(a)] + size, cells[a]);
        regions *= floorDiv(m_origin[a] + end[std::size_t(a)], L) -
                   floorDiv(m_origin[a] + first[std::size_t(a)], L) + 1;
      }
      const bool missing = int(p.parts.load(std::memory_order_relaxed)) < regions;  // no leaf there
      // (A region missed with tiles in the grid cannot happen: the region pass took it.)
      if (p.nonFinite.load(std::memory_order_relaxed) ||
          (missing && (!m_backgroundOnly || !std::isfinite(m_background)))) {
        take(b, blockRange(first, end, false, accessors.local().get()));
        continue;
      }
      BlockRange range;
      range.lo = fromOrderKey(p.lo.load(std::memory_order_relaxed));
      range.hi = fromOrderKey(p.hi.load(std::memory_order_relaxed));
      if (missing) {  // a region without a leaf, in a grid of leaves and the background
        range.lo = std::min(range.lo, m_background);
        range.hi = std::max(range.hi, m_background);
      }
      range.anyData = true;
      range.allData = true;
      take(b, range);
    }
  });
}

}  // namespace voxsurf
