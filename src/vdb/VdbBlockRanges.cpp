// VdbVolume::blockRanges: the value range of every brick of leaf size, in one pass over the
// grid's leaves (see VdbVolume.h).
//
// Node i of an axis is voxel origin + i, and brick b holds the nodes [8 b, min(8 b + 8, cells)]:
// 9 nodes, the last shared with the next brick. A leaf's 8 voxels along an axis therefore fall
// into two bricks, split at the local voxel s = (origin - leafOrigin) mod 8: voxels [0, s] are
// the top of brick B - 1 and [s, 7] the bottom of brick B (voxel s in both), with 8 B the node
// index of voxel s. So a leaf gives at most 2 x 2 x 2 parts, each the leaf's share of one brick,
// and every brick meets at most 2 leaf-sized regions per axis: it takes the range of every part
// that reaches it, and the background where one of its regions holds no leaf.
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

// One brick's parts gathered from the leaves.
struct BrickParts {
  std::atomic<std::int32_t> lo, hi;
  std::atomic<std::uint8_t> parts;  // leaf parts taken (at most 8)
  std::atomic<bool> nonFinite;      // a part held a non-finite value: blockRange decides
};

}  // namespace

void VdbVolume::blockRanges(int size, bool withGradient, std::vector<BlockRange>& out) const {
  using Leaf = openvdb::FloatTree::LeafNodeType;
  constexpr int L = int(Leaf::DIM);
  // One pass needs every voxel to hold its value (no inactive "no data", no gradient bound)
  // and every voxel outside the leaves to be the (finite) background.
  if (size != L || withGradient || m_inactive != VdbInactive::Value || !m_backgroundOnly ||
      !std::isfinite(m_background) || empty()) {
    Volume::blockRanges(size, withGradient, out);
    return;
  }
  int cells[3], count[3];
  for (int a = 0; a < 3; ++a) {
    cells[a] = m_lattice.cellCount(a);
    count[a] = (cells[a] + size - 1) / size;
  }
  const std::size_t n = std::size_t(count[0]) * std::size_t(count[1]) * std::size_t(count[2]);
  std::unique_ptr<BrickParts[]> bricks(new BrickParts[n]);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& r) {
    for (std::size_t b = r.begin(); b != r.end(); ++b) {
      bricks[b].lo.store(orderKey(std::numeric_limits<float>::infinity()), std::memory_order_relaxed);
      bricks[b].hi.store(orderKey(-std::numeric_limits<float>::infinity()), std::memory_order_relaxed);
      bricks[b].parts.store(0, std::memory_order_relaxed);
      bricks[b].nonFinite.store(false, std::memory_order_relaxed);
    }
  });

  std::vector<const Leaf*> leaves;
  leaves.reserve(m_grid->tree().leafCount());
  for (auto it = m_grid->tree().cbeginLeaf(); it; ++it) leaves.push_back(&*it);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, leaves.size(), 16), [&](const auto& r) {
    for (std::size_t l = r.begin(); l != r.end(); ++l) {
      const Leaf& leaf = *leaves[l];
      const openvdb::Coord lo = leaf.origin();
      struct Part {
        int brick, v0, v1;  // brick coordinate; local voxels [v0, v1]
      } parts[3][2];
      int np[3] = {0, 0, 0};
      for (int a = 0; a < 3; ++a) {
        // The leaf's voxels that are nodes of the lattice (0 <= node <= cells).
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
      }
      if (np[0] == 0 || np[1] == 0 || np[2] == 0) continue;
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
            BrickParts& b = bricks[std::size_t(px.brick) +
                                   std::size_t(count[0]) * (std::size_t(py.brick) +
                                                            std::size_t(count[1]) * std::size_t(pz.brick))];
            atomicMin(b.lo, orderKey(vlo));
            atomicMax(b.hi, orderKey(vhi));
            b.parts.fetch_add(1, std::memory_order_relaxed);
            if (!finite) b.nonFinite.store(true, std::memory_order_relaxed);
          }
    }
  });

  out.assign(n, BlockRange{});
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
      if (p.nonFinite.load(std::memory_order_relaxed)) {
        out[b] = blockRange(first, end, false, accessors.local().get());
        continue;
      }
      BlockRange range;
      range.lo = fromOrderKey(p.lo.load(std::memory_order_relaxed));
      range.hi = fromOrderKey(p.hi.load(std::memory_order_relaxed));
      if (int(p.parts.load(std::memory_order_relaxed)) < regions) {  // a region without a leaf
        range.lo = std::min(range.lo, m_background);
        range.hi = std::max(range.hi, m_background);
      }
      range.anyData = true;
      range.allData = true;
      out[b] = range;
    }
  });
}

}  // namespace voxsurf
