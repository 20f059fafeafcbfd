#include "surface/SurfaceIndex.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <utility>
#include <span>

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include "base/HugePages.h"
#include "surface/TriangleBoxOverlap.h"

namespace voxsurf {

namespace {
/// First index in [0, n] whose coordinate satisfies `after` (monotone: false then true), as
/// std::partition_point, starting from `guess` in [0, n): a few steps from a good guess, else a
/// binary search of the rest. The same index as std::lower_bound / upper_bound.
template <typename After>
int firstAfter(const double* c, int n, int guess, After after) {
  int i = guess;
  const auto before = [&](double x) { return !after(x); };
  if (after(c[i])) {
    for (int s = 0; s < 4; ++s, --i)
      if (i == 0 || !after(c[i - 1])) return i;
    return int(std::partition_point(c, c + i, before) - c);
  }
  for (int s = 0; s < 4; ++s) {
    ++i;
    if (i == n || after(c[i])) return i;
  }
  return int(std::partition_point(c + i, c + n, before) - c);
}

/// One axis of the lattice, searched from a guess by the average spacing.
struct AxisSearch {
  const double* c = nullptr;
  int nodes = 0;
  double c0 = 0, inverseSpacing = 0;
  AxisSearch(const Lattice& L, int axis)
      : c(L.coords(axis).data()),
        nodes(L.nodeCount(axis)),
        c0(c[0]),
        inverseSpacing(double(nodes - 1) / (c[nodes - 1] - c[0])) {}
  int guess(double x) const {
    const double g = (x - c0) * inverseSpacing;
    if (!(g > 0)) return 0;
    if (g >= double(nodes - 1)) return nodes - 1;
    return int(g);
  }
  /// Cell range [lo, hi] overlapped by the closed interval [a, b] (clamped): cells i with
  /// c[i] <= b and c[i+1] >= a (closed, so touching counts).
  std::pair<int, int> cellRange(double a, double b) const {
    const int lo = firstAfter(c, nodes, guess(a), [a](double x) { return !(x < a); }) - 1;
    const int hi = firstAfter(c, nodes, guess(b), [b](double x) { return b < x; }) - 1;
    return {std::clamp(lo, 0, nodes - 2), std::clamp(hi, 0, nodes - 2)};
  }
};

/// The bits of a number below n: of a cell id, of a triangle number.
int bitsFor(std::uint64_t n) {
  int b = 0;
  while (b < 64 && (std::uint64_t(1) << b) < n) ++b;
  return b;
}

constexpr std::size_t kBlock = 4096;  ///< triangles per parallel task

/// Per axis, what indexBoxMargin needs of each cell: its extent and its largest absolute
/// coordinate (max is exact, so the margins are the same doubles as indexBoxMargin's).
struct CellMargins {
  std::vector<double> extent[3], absMax[3];
  AxisSearch axis[3];
  explicit CellMargins(const Lattice& L) : axis{AxisSearch(L, 0), AxisSearch(L, 1), AxisSearch(L, 2)} {
    for (int a = 0; a < 3; ++a) {
      const auto& c = L.coords(a);
      for (std::size_t i = 0; i + 1 < c.size(); ++i) {
        extent[a].push_back(c[i + 1] - c[i]);
        absMax[a].push_back(std::max(std::abs(c[i]), std::abs(c[i + 1])));
      }
    }
  }
};

/// The x range of the part of triangle `t` inside the slab y in [ylo, yhi], z in [zlo, zhi]
/// (Sutherland-Hodgman against the four planes); false when that part is empty.
bool slabXRange(const SurfaceTriangle& t, double ylo, double yhi, double zlo, double zhi, double& xa,
                double& xb) {
  Vec3 poly[8] = {t.v0, t.v1, t.v2}, next[8];
  int n = 3;
  const auto clip = [&](std::size_t axis, double bound, bool keepAbove) {
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const Vec3& a = poly[i];
      const Vec3& b = poly[(i + 1) % n];
      const double da = keepAbove ? a[axis] - bound : bound - a[axis];
      const double db = keepAbove ? b[axis] - bound : bound - b[axis];
      if (da >= 0) next[m++] = a;
      if ((da >= 0) != (db >= 0)) next[m++] = a + (b - a) * (da / (da - db));
    }
    n = m;
    for (int i = 0; i < n; ++i) poly[i] = next[i];
  };
  clip(1, ylo, true);
  if (n > 0) clip(1, yhi, false);
  if (n > 0) clip(2, zlo, true);
  if (n > 0) clip(2, zhi, false);
  if (n == 0) return false;
  xa = xb = poly[0].x;
  for (int i = 1; i < n; ++i) xa = std::min(xa, poly[i].x), xb = std::max(xb, poly[i].x);
  return true;
}

/// The cells of triangle `t`'s bounding box (grown by indexBoxMargin), per axis [r[a][0], r[a][1]].
struct CandidateBox {
  Vec3 lo, hi;
  int r[3][2];
  CandidateBox(const CellMargins& cm, const SurfaceTriangle& t)
      : lo(cwiseMin(t.v0, cwiseMin(t.v1, t.v2))), hi(cwiseMax(t.v0, cwiseMax(t.v1, t.v2))) {
    const double m = indexBoxMargin(lo, hi);
    for (int a = 0; a < 3; ++a) {
      const auto [l, h] = cm.axis[a].cellRange(lo[std::size_t(a)] - m, hi[std::size_t(a)] + m);
      r[a][0] = l;
      r[a][1] = h;
    }
  }
};

/// Calls emit(cellId) for every cell of the z layers [k0, k1] of `box` (within box.r[2]) the
/// builder lists triangle `t` in, by ascending cell id.
/// Exact: each candidate cell is tested with triangleOverlapsBox. A triangle wider than a few
/// cells along x takes, per row of cells (j, k), only the x range of its part in the row's slab
/// grown by the largest margin of the row's cells and a rounding allowance: a superset of the
/// cells the test passes, so the same cells as the whole bounding box, in O(rows + cells met)
/// rather than O(bounding box) (a tilted sheet across a 3078^3 lattice: 43 s before).
template <typename Emit>
void forEachCandidateCellIn(const Lattice& L, const CellMargins& cm, const SurfaceTriangle& t,
                            IndexBuilder builder, const CandidateBox& box, int k0, int k1, Emit&& emit) {
  const Vec3& lo = box.lo;
  const Vec3& hi = box.hi;
  const auto& r = box.r;
  const double* cx = L.coords(0).data();
  const double* cy = L.coords(1).data();
  const double* cz = L.coords(2).data();
  const std::size_t nx = std::size_t(L.cellCount(0)), ny = std::size_t(L.cellCount(1));
  // Rows clipped to the triangle's part in them: for triangles wider than kWide cells along x.
  constexpr int kWide = 8;
  const bool clipRows = builder == IndexBuilder::Exact && r[0][1] - r[0][0] >= kWide;
  double extX = 0, absX = 0, allowance = 0;
  if (clipRows) {
    for (int i = r[0][0]; i <= r[0][1]; ++i) {
      extX = std::max(extX, cm.extent[0][std::size_t(i)]);
      absX = std::max(absX, cm.absMax[0][std::size_t(i)]);
    }
    // Rounding in the clip: a few ulps of the coordinates and of the triangle's extent, far
    // above them (the margins of indexBoxMargin are 1e-9 relative).
    const Vec3 e = hi - lo;
    allowance = 1e-12 * std::max({e.x, e.y, e.z}) +
                1e-14 * std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z), std::abs(hi.x),
                                  std::abs(hi.y), std::abs(hi.z)});
  }
  for (int k = k0; k <= k1; ++k)
    for (int j = r[1][0]; j <= r[1][1]; ++j) {
      const std::size_t row = nx * (std::size_t(j) + ny * std::size_t(k));
      if (builder != IndexBuilder::Exact) {
        for (int i = r[0][0]; i <= r[0][1]; ++i) emit(std::uint64_t(row + std::size_t(i)));
        continue;
      }
      const double extJK = std::max(cm.extent[1][std::size_t(j)], cm.extent[2][std::size_t(k)]);
      const double absJK = std::max(cm.absMax[1][std::size_t(j)], cm.absMax[2][std::size_t(k)]);
      int i0 = r[0][0], i1 = r[0][1];
      if (clipRows) {
        // The largest box margin of the row's cells (each cell's bm below is at most this).
        const double g = 1e-9 * std::max(extX, extJK) + 4e-16 * std::max(absX, absJK) + allowance;
        double xa = 0, xb = 0;
        if (!slabXRange(t, cy[j] - g, cy[j + 1] + g, cz[k] - g, cz[k + 1] + g, xa, xb)) continue;
        const auto [l, h] = cm.axis[0].cellRange(xa - g, xb + g);
        i0 = std::max(i0, l);
        i1 = std::min(i1, h);
      }
      for (int i = i0; i <= i1; ++i) {
        // indexBoxMargin(cell lo, cell hi), from the tables.
        const double bm = 1e-9 * std::max(cm.extent[0][std::size_t(i)], extJK) +
                          4e-16 * std::max(cm.absMax[0][std::size_t(i)], absJK);
        const Vec3 blo{cx[i] - bm, cy[j] - bm, cz[k] - bm};
        const Vec3 bhi{cx[i + 1] + bm, cy[j + 1] + bm, cz[k + 1] + bm};
        if (triangleOverlapsBox(t.v0, t.v1, t.v2, blo, bhi)) emit(std::uint64_t(row + std::size_t(i)));
      }
    }
}

/// Rows of cells (j, k) of one triangle above which its z layers are listed by parallel tasks:
/// a block of triangles is one task, so a scene of a few triangles across a huge lattice (a
/// sheet over 2600^2 cells: 1.7 s) was built on one thread.
constexpr std::int64_t kParallelRows = 4096;

/// Calls emit(cellId) for every cell the builder lists triangle `t` in, by ascending cell id
/// (forEachCandidateCellIn over the whole box). A triangle of more than kParallelRows rows has
/// its z layers split among tasks, each listing its layers' cells, emitted after in layer
/// order: the same cells in the same order.
template <typename Emit>
void forEachCandidateCell(const Lattice& L, const CellMargins& cm, const SurfaceTriangle& t,
                          IndexBuilder builder, Emit&& emit) {
  const CandidateBox box(cm, t);
  const int k0 = box.r[2][0], k1 = box.r[2][1];
  const std::int64_t rowsPerLayer = std::int64_t(box.r[1][1] - box.r[1][0] + 1);
  const std::int64_t layers = std::int64_t(k1 - k0 + 1);
  if (rowsPerLayer * layers <= kParallelRows || layers < 2) {
    forEachCandidateCellIn(L, cm, t, builder, box, k0, k1, emit);
    return;
  }
  // Slices of about kParallelRows / 4 rows (at least one layer each).
  const std::int64_t perSlice = std::max<std::int64_t>(1, kParallelRows / 4 / rowsPerLayer);
  const std::size_t slices = std::size_t((layers + perSlice - 1) / perSlice);
  std::vector<std::vector<std::uint64_t>> cells(slices);
  tbb::parallel_for(std::size_t(0), slices, [&](std::size_t sl) {
    const int a = k0 + int(std::int64_t(sl) * perSlice);
    const int b = int(std::min<std::int64_t>(k1, a + perSlice - 1));
    forEachCandidateCellIn(L, cm, t, builder, box, a, b, [&](std::uint64_t c) { cells[sl].push_back(c); });
  });
  for (const auto& slice : cells)
    for (const std::uint64_t c : slice) emit(c);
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

constexpr std::size_t kChunk = std::size_t(1) << 18;  ///< keys per parallel radix task

/// One stable counting pass over `parts` (in order) by bits [shift, shift + passBits), into
/// `out`. The parts are grouped into runs of about kChunk keys, counted and scattered in
/// parallel; a run's share of each bucket follows the runs before it, so the result is the one
/// stable order whatever the grouping or the number of threads.
void radixPass(const std::vector<std::span<const std::uint64_t>>& parts, std::uint64_t* out, int shift,
               int passBits) {
  const std::size_t buckets = std::size_t(1) << passBits;
  const std::uint64_t mask = buckets - 1;
  std::vector<std::size_t> runStart{0};
  std::size_t inRun = 0;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    inRun += parts[p].size();
    if (inRun >= kChunk) {
      runStart.push_back(p + 1);
      inRun = 0;
    }
  }
  if (runStart.back() != parts.size()) runStart.push_back(parts.size());
  const std::size_t runs = runStart.size() - 1;
  std::vector<std::uint32_t> counts(runs * buckets, 0);
  tbb::parallel_for(std::size_t(0), runs, [&](std::size_t r) {
    std::uint32_t* count = counts.data() + r * buckets;
    for (std::size_t p = runStart[r]; p < runStart[r + 1]; ++p)
      for (const std::uint64_t k : parts[p]) ++count[(k >> shift) & mask];
  });
  std::uint32_t sum = 0;  // exclusive prefix over (bucket, run), bucket-major
  for (std::size_t b = 0; b < buckets; ++b)
    for (std::size_t r = 0; r < runs; ++r) {
      const std::uint32_t k = counts[r * buckets + b];
      counts[r * buckets + b] = sum;
      sum += k;
    }
  tbb::parallel_for(std::size_t(0), runs, [&](std::size_t r) {
    std::uint32_t* next = counts.data() + r * buckets;
    for (std::size_t p = runStart[r]; p < runStart[r + 1]; ++p)
      for (const std::uint64_t k : parts[p]) out[next[(k >> shift) & mask]++] = k;
  });
}

/// The blocks' packed keys (cell << low | triangle, blocks in triangle order) stably sorted by
/// the cell's `bits` bits: LSD radix in passes of up to 12 bits, the first straight from the
/// blocks (freed after it).
struct SortedKeys {
  std::unique_ptr<std::uint64_t[]> keys;  ///< default-initialised: every entry is written once
  std::size_t size = 0;
};

SortedKeys sortByCell(std::vector<std::vector<std::uint64_t>>& blocks, int low, int bits) {
  std::size_t n = 0;
  for (const auto& b : blocks) n += b.size();
  bits = std::max(bits, 1);
  const int passes = (bits + 11) / 12, passBits = (bits + passes - 1) / passes;
  SortedKeys a{std::unique_ptr<std::uint64_t[]>(new std::uint64_t[n]), n};
  adviseHugePages(a.keys.get(), n * sizeof(std::uint64_t));
  std::unique_ptr<std::uint64_t[]> b;
  std::vector<std::span<const std::uint64_t>> parts;
  for (const auto& block : blocks) parts.emplace_back(block);
  radixPass(parts, a.keys.get(), low, std::min(passBits, bits));
  std::vector<std::vector<std::uint64_t>>().swap(blocks);
  for (int pass = 1; pass < passes; ++pass) {
    if (!b) {
      b.reset(new std::uint64_t[n]);
      adviseHugePages(b.get(), n * sizeof(std::uint64_t));
    }
    parts.clear();
    for (std::size_t p = 0; p < n; p += kChunk) parts.emplace_back(a.keys.get() + p, std::min(kChunk, n - p));
    radixPass(parts, b.get(), low + pass * passBits, std::min(passBits, bits - pass * passBits));
    a.keys.swap(b);
  }
  return a;
}

/// Builds the CSR arrays from `n` pairs sorted by (cell, triangle).
template <typename CellOf, typename TriangleOf>
void fillCsr(std::size_t n, CellOf&& cellOf, TriangleOf&& triangleOf, std::vector<std::uint64_t>& cells,
             std::vector<std::uint32_t>& offsets, std::vector<std::uint32_t>& triangles) {
  std::size_t occupied = 0;
  for (std::size_t p = 0; p < n; ++p) occupied += p == 0 || cellOf(p) != cellOf(p - 1);
  reserveHuge(cells, occupied);
  reserveHuge(offsets, occupied + 1);
  resizeHuge(triangles, n);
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

double indexBoxMargin(const Vec3& lo, const Vec3& hi) {
  const double scale = std::max(
      {std::abs(lo.x), std::abs(lo.y), std::abs(lo.z), std::abs(hi.x), std::abs(hi.y), std::abs(hi.z)});
  const Vec3 e = hi - lo;
  return 1e-9 * std::max({e.x, e.y, e.z}) + 4e-16 * scale;
}

bool indexPairsPack(std::uint64_t cells, std::uint64_t triangles) {
  return bitsFor(cells) + bitsFor(triangles) <= 64;
}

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
    const CellMargins margins(L);
    const int cellBits = bitsFor(L.totalCells()), triBits = bitsFor(tris.size());
    if (indexPairsPack(L.totalCells(), tris.size())) {
      // Packed keys (cell << triBits | triangle), radix-sorted on the cell bits only: 8 bytes
      // a pair, where the pairs below take 16 and a comparison sort (a sheet of 2 triangles
      // over the 3078^3 cells of a huge box has 35-bit cell ids: its sort was 20 % of the
      // build).
      const std::uint64_t triMask = (std::uint64_t(1) << triBits) - 1;
      std::vector<std::vector<std::uint64_t>> blockKeys(blocks);
      tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        std::vector<std::uint64_t>& out = blockKeys[b];
        out.reserve(kBlock * 4);
        const std::size_t end = std::min(tris.size(), (b + 1) * kBlock);
        for (std::size_t ti = b * kBlock; ti < end; ++ti)
          forEachCandidateCell(L, margins, tris[ti], builder, [&](std::uint64_t cell) {
            out.push_back(cell << triBits | std::uint64_t(ti));
          });
      });
      const SortedKeys sorted = sortByCell(blockKeys, triBits, cellBits);
      const std::uint64_t* keys = sorted.keys.get();
      fillCsr(
          sorted.size, [&](std::size_t p) { return keys[p] >> triBits; },
          [&](std::size_t p) { return std::uint32_t(keys[p] & triMask); }, index.m_cells, index.m_offsets,
          index.m_triangles);
    } else {
      using Pair = std::pair<std::uint64_t, std::uint32_t>;
      std::vector<std::vector<Pair>> blockPairs(blocks);
      tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        std::vector<Pair>& out = blockPairs[b];
        out.reserve(kBlock * 4);
        const std::size_t end = std::min(tris.size(), (b + 1) * kBlock);
        for (std::size_t ti = b * kBlock; ti < end; ++ti)
          forEachCandidateCell(L, margins, tris[ti], builder,
                               [&](std::uint64_t cell) { out.emplace_back(cell, std::uint32_t(ti)); });
      });
      std::vector<Pair> pairs = concatenate(blockPairs);
      tbb::parallel_sort(pairs.begin(), pairs.end());
      fillCsr(
          pairs.size(), [&](std::size_t p) { return pairs[p].first; },
          [&](std::size_t p) { return pairs[p].second; }, index.m_cells, index.m_offsets, index.m_triangles);
    }
    if (!index.m_cells.empty() && L.totalCells() <= kOccupancyBitsCells) {
      index.m_occupiedBits.assign(std::size_t((L.totalCells() + 63) / 64), 0);
      for (const std::uint64_t c : index.m_cells)
        index.m_occupiedBits[std::size_t(c >> 6)] |= std::uint64_t(1) << (c & 63);
    }
    index.m_stats.occupiedCells = index.m_cells.size();
    index.m_stats.entries = index.m_triangles.size();
    for (std::size_t c = 0; c + 1 < index.m_offsets.size(); ++c)
      index.m_stats.maxListSize =
          std::max(index.m_stats.maxListSize, std::size_t(index.m_offsets[c + 1] - index.m_offsets[c]));
  }
  index.m_stats.occupancyBytes = index.m_occupiedBits.size() * sizeof(std::uint64_t);
  index.m_stats.bytes = index.m_cells.size() * sizeof(std::uint64_t) +
                        index.m_offsets.size() * sizeof(std::uint32_t) +
                        index.m_triangles.size() * sizeof(std::uint32_t);
  index.m_stats.buildSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return index;
}

std::span<const std::uint32_t> SurfaceIndex::trianglesIn(std::size_t cellId) const {
  if (m_builder == IndexBuilder::None) return m_triangles;
  if (!m_occupiedBits.empty() &&
      (cellId >= m_occupiedBits.size() * 64 || !((m_occupiedBits[cellId >> 6] >> (cellId & 63)) & 1)))
    return {};
  const auto it = std::lower_bound(m_cells.begin(), m_cells.end(), std::uint64_t(cellId));
  if (it == m_cells.end() || *it != cellId) return {};
  const std::size_t c = std::size_t(it - m_cells.begin());
  return std::span<const std::uint32_t>(m_triangles.data() + m_offsets[c], m_offsets[c + 1] - m_offsets[c]);
}

}  // namespace voxsurf
