#include "surface/SurfaceIndex.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include "surface/TriangleBoxOverlap.h"

namespace voxsurf {

namespace {
// Cell range [lo, hi] along `axis` overlapped by the closed interval [a, b] (clamped).
std::pair<int, int> cellRange(const Lattice& L, int axis, double a, double b) {
  const auto& c = L.coords(axis);
  // Cells i with c[i] <= b and c[i+1] >= a (closed, so touching counts).
  const int lo = int(std::lower_bound(c.begin(), c.end(), a) - c.begin()) - 1;
  const int hi = int(std::upper_bound(c.begin(), c.end(), b) - c.begin()) - 1;
  return {std::clamp(lo, 0, L.cellCount(axis) - 1), std::clamp(hi, 0, L.cellCount(axis) - 1)};
}

double relativeMargin(const Vec3& lo, const Vec3& hi) {
  const double scale = std::max(
      {std::abs(lo.x), std::abs(lo.y), std::abs(lo.z), std::abs(hi.x), std::abs(hi.y), std::abs(hi.z)});
  const Vec3 e = hi - lo;
  return 1e-9 * std::max({e.x, e.y, e.z}) + 4e-16 * scale;
}

constexpr std::size_t kBlock = 4096;  ///< triangles per parallel task

/// Calls emit(cellId) for every cell the builder lists triangle `t` in, by ascending cell id.
template <typename Emit>
void forEachCandidateCell(const Lattice& L, const SurfaceTriangle& t, IndexBuilder builder, Emit&& emit) {
  const Vec3 lo = cwiseMin(t.v0, cwiseMin(t.v1, t.v2));
  const Vec3 hi = cwiseMax(t.v0, cwiseMax(t.v1, t.v2));
  const double m = relativeMargin(lo, hi);
  int r[3][2];
  for (int a = 0; a < 3; ++a) {
    const auto [l, h] = cellRange(L, a, lo[std::size_t(a)] - m, hi[std::size_t(a)] + m);
    r[a][0] = l;
    r[a][1] = h;
  }
  for (int k = r[2][0]; k <= r[2][1]; ++k)
    for (int j = r[1][0]; j <= r[1][1]; ++j)
      for (int i = r[0][0]; i <= r[0][1]; ++i) {
        if (builder == IndexBuilder::Exact) {
          Vec3 blo{L.coord(0, i), L.coord(1, j), L.coord(2, k)};
          Vec3 bhi{L.coord(0, i + 1), L.coord(1, j + 1), L.coord(2, k + 1)};
          const double bm = relativeMargin(blo, bhi);
          blo -= Vec3{bm, bm, bm};
          bhi += Vec3{bm, bm, bm};
          if (!triangleOverlapsBox(t.v0, t.v1, t.v2, blo, bhi)) continue;
        }
        emit(std::uint64_t(L.cellId({i, j, k})));
      }
}

/// The blocks' vectors one after the other (each freed once copied).
template <typename T>
std::vector<T> concatenate(std::vector<std::vector<T>>& parts) {
  std::size_t total = 0;
  for (const auto& v : parts) total += v.size();
  std::vector<T> all;
  all.reserve(total);
  for (auto& v : parts) {
    all.insert(all.end(), v.begin(), v.end());
    std::vector<T>().swap(v);
  }
  return all;
}

/// Stable LSD radix sort of `keys` by bits [32, 32 + bits) (the cell of a packed key), in passes
/// of up to 12 bits. Each pass splits the keys into chunks counted and scattered in parallel;
/// a chunk's share of each bucket follows the chunks before it, so the result is the one
/// stable order whatever the number of chunks.
void stableRadixSortByHighBits(std::vector<std::uint64_t>& keys, int bits) {
  if (keys.size() < 2 || bits == 0) return;
  constexpr int kPassBits = 12;
  constexpr std::size_t kChunk = std::size_t(1) << 18;
  const std::size_t n = keys.size();
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<std::uint64_t> buffer(n);
  std::vector<std::uint32_t> counts;
  for (int shift = 0; shift < bits; shift += kPassBits) {
    const int passBits = std::min(kPassBits, bits - shift);
    const std::size_t buckets = std::size_t(1) << passBits;
    const int s = 32 + shift;
    const std::uint64_t mask = buckets - 1;
    counts.assign(chunks * buckets, 0);
    tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
      std::uint32_t* count = counts.data() + c * buckets;
      const std::size_t end = std::min(n, (c + 1) * kChunk);
      for (std::size_t p = c * kChunk; p < end; ++p) ++count[(keys[p] >> s) & mask];
    });
    // Exclusive prefix over (bucket, chunk), bucket-major.
    std::uint32_t sum = 0;
    for (std::size_t b = 0; b < buckets; ++b)
      for (std::size_t c = 0; c < chunks; ++c) {
        const std::uint32_t k = counts[c * buckets + b];
        counts[c * buckets + b] = sum;
        sum += k;
      }
    tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
      std::uint32_t* next = counts.data() + c * buckets;
      const std::size_t end = std::min(n, (c + 1) * kChunk);
      for (std::size_t p = c * kChunk; p < end; ++p) buffer[next[(keys[p] >> s) & mask]++] = keys[p];
    });
    keys.swap(buffer);
  }
}

/// Builds the CSR arrays from `n` pairs sorted by (cell, triangle).
template <typename CellOf, typename TriangleOf>
void fillCsr(std::size_t n, CellOf&& cellOf, TriangleOf&& triangleOf, std::vector<std::uint64_t>& cells,
             std::vector<std::uint32_t>& offsets, std::vector<std::uint32_t>& triangles) {
  triangles.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint64_t cell = cellOf(p);
    if (p == 0 || cell != cellOf(p - 1)) {
      cells.push_back(cell);
      offsets.push_back(std::uint32_t(p));
    }
    triangles[p] = triangleOf(p);
  }
  offsets.push_back(std::uint32_t(n));
}
}  // namespace

SurfaceIndex SurfaceIndex::build(const SurfaceSet& surfaces, const IndexGrid& grid, IndexBuilder builder) {
  const auto start = std::chrono::steady_clock::now();
  SurfaceIndex index;
  index.m_builder = builder;
  const Lattice& L = grid.lattice;
  const auto& tris = surfaces.triangles();

  if (builder == IndexBuilder::None) {
    index.m_triangles.resize(tris.size());
    for (std::size_t i = 0; i < tris.size(); ++i) index.m_triangles[i] = std::uint32_t(i);
    index.m_stats.entries = tris.size();
    index.m_stats.maxListSize = tris.size();
  } else {
    // Candidate (cell, triangle) pairs, in parallel over fixed blocks of triangles. Each block
    // lists its pairs by ascending triangle, so the blocks in order list them by triangle; a
    // stable sort by cell then orders them by (cell, triangle), which is the one total order
    // of the pairs: the index does not depend on the thread count.
    const std::size_t blocks = (tris.size() + kBlock - 1) / kBlock;
    if (L.totalCells() <= (std::uint64_t(1) << 32)) {
      // Packed keys (cell << 32 | triangle), radix-sorted on the cell bits only.
      std::vector<std::vector<std::uint64_t>> blockKeys(blocks);
      tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        std::vector<std::uint64_t>& out = blockKeys[b];
        out.reserve(kBlock * 4);
        const std::size_t end = std::min(tris.size(), (b + 1) * kBlock);
        for (std::size_t ti = b * kBlock; ti < end; ++ti)
          forEachCandidateCell(L, tris[ti], builder,
                               [&](std::uint64_t cell) { out.push_back(cell << 32 | std::uint64_t(ti)); });
      });
      std::vector<std::uint64_t> keys = concatenate(blockKeys);
      int bits = 0;
      while (bits < 32 && (std::uint64_t(1) << bits) < L.totalCells()) ++bits;
      stableRadixSortByHighBits(keys, bits);
      fillCsr(
          keys.size(), [&](std::size_t p) { return keys[p] >> 32; },
          [&](std::size_t p) { return std::uint32_t(keys[p]); }, index.m_cells, index.m_offsets,
          index.m_triangles);
    } else {
      using Pair = std::pair<std::uint64_t, std::uint32_t>;
      std::vector<std::vector<Pair>> blockPairs(blocks);
      tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        std::vector<Pair>& out = blockPairs[b];
        out.reserve(kBlock * 4);
        const std::size_t end = std::min(tris.size(), (b + 1) * kBlock);
        for (std::size_t ti = b * kBlock; ti < end; ++ti)
          forEachCandidateCell(L, tris[ti], builder,
                               [&](std::uint64_t cell) { out.emplace_back(cell, std::uint32_t(ti)); });
      });
      std::vector<Pair> pairs = concatenate(blockPairs);
      tbb::parallel_sort(pairs.begin(), pairs.end());
      fillCsr(
          pairs.size(), [&](std::size_t p) { return pairs[p].first; },
          [&](std::size_t p) { return pairs[p].second; }, index.m_cells, index.m_offsets, index.m_triangles);
    }
    index.m_stats.occupiedCells = index.m_cells.size();
    index.m_stats.entries = index.m_triangles.size();
    for (std::size_t c = 0; c + 1 < index.m_offsets.size(); ++c)
      index.m_stats.maxListSize =
          std::max(index.m_stats.maxListSize, std::size_t(index.m_offsets[c + 1] - index.m_offsets[c]));
  }
  index.m_stats.bytes = index.m_cells.size() * sizeof(std::uint64_t) +
                        index.m_offsets.size() * sizeof(std::uint32_t) +
                        index.m_triangles.size() * sizeof(std::uint32_t);
  index.m_stats.buildSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return index;
}

std::span<const std::uint32_t> SurfaceIndex::trianglesIn(std::size_t cellId) const {
  if (m_builder == IndexBuilder::None) return m_triangles;
  const auto it = std::lower_bound(m_cells.begin(), m_cells.end(), std::uint64_t(cellId));
  if (it == m_cells.end() || *it != cellId) return {};
  const std::size_t c = std::size_t(it - m_cells.begin());
  return std::span<const std::uint32_t>(m_triangles.data() + m_offsets[c], m_offsets[c + 1] - m_offsets[c]);
}

}  // namespace voxsurf
