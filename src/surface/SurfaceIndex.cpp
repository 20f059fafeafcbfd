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
    // Candidate (cell, triangle) pairs, in parallel over blocks of triangles; sorting the pairs
    // (a total order: each pair is unique) makes the index independent of the thread count.
    using Pair = std::pair<std::uint64_t, std::uint32_t>;
    constexpr std::size_t kBlock = 4096;
    const std::size_t blocks = (tris.size() + kBlock - 1) / kBlock;
    std::vector<std::vector<Pair>> blockPairs(blocks);
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
      std::vector<Pair>& out = blockPairs[b];
      out.reserve(kBlock * 4);
      const std::size_t end = std::min(tris.size(), (b + 1) * kBlock);
      for (std::size_t ti = b * kBlock; ti < end; ++ti) {
        const SurfaceTriangle& t = tris[ti];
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
              out.emplace_back(L.cellId({i, j, k}), std::uint32_t(ti));
            }
      }
    });
    std::size_t total = 0;
    for (const auto& v : blockPairs) total += v.size();
    std::vector<Pair> pairs;
    pairs.reserve(total);
    for (auto& v : blockPairs) {
      pairs.insert(pairs.end(), v.begin(), v.end());
      std::vector<Pair>().swap(v);
    }
    tbb::parallel_sort(pairs.begin(), pairs.end());
    index.m_triangles.reserve(pairs.size());
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      if (p == 0 || pairs[p].first != pairs[p - 1].first) {
        index.m_cells.push_back(pairs[p].first);
        index.m_offsets.push_back(std::uint32_t(index.m_triangles.size()));
      }
      index.m_triangles.push_back(pairs[p].second);
    }
    index.m_offsets.push_back(std::uint32_t(index.m_triangles.size()));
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
