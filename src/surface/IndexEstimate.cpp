#include "surface/IndexEstimate.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "surface/SurfaceIndex.h"

namespace voxsurf {

namespace {

/// The cells [lo, hi] of one axis that the closed interval [a, b] touches (c[i] <= b and
/// c[i + 1] >= a), clamped to the lattice: the candidate range SurfaceIndex's builders scan.
void touchedCells(const std::vector<double>& c, double a, double b, int& lo, int& hi) {
  const int cells = int(c.size()) - 1;
  lo = int(std::lower_bound(c.begin(), c.end(), a) - c.begin()) - 1;
  hi = int(std::upper_bound(c.begin(), c.end(), b) - c.begin()) - 1;
  lo = std::clamp(lo, 0, cells - 1);
  hi = std::clamp(hi, lo, cells - 1);
}

}  // namespace

SurfaceIndexEstimate estimateSurfaceIndex(const SurfaceSet& surfaces, const IndexGrid& grid,
                                          IndexBuilder builder) {
  SurfaceIndexEstimate e;
  const auto& tris = surfaces.triangles();
  if (tris.empty()) return e;
  if (builder == IndexBuilder::None) {
    e.entries = double(tris.size());
    e.bytes = e.peakBytes = 4.0 * double(tris.size());
    return e;
  }
  const Lattice& L = grid.lattice;
  double entries = 0, crossed = 0, widest = 0;
  for (const SurfaceTriangle& t : tris) {
    const Vec3 lo = cwiseMin(t.v0, cwiseMin(t.v1, t.v2)), hi = cwiseMax(t.v0, cwiseMax(t.v1, t.v2));
    const double m = indexBoxMargin(lo, hi);
    double n[3], h[3];
    double box = 1;
    for (int a = 0; a < 3; ++a) {
      const std::size_t s = std::size_t(a);
      int c0 = 0, c1 = 0;
      touchedCells(L.coords(a), lo[s] - m, hi[s] + m, c0, c1);
      n[a] = double(c1 - c0 + 1);
      h[a] = (L.coord(a, c1 + 1) - L.coord(a, c0)) / n[a];  // the mean width over the range
      box *= n[a];
    }
    const Vec3 e0 = t.v1 - t.v0, e1 = t.v2 - t.v1, e2 = t.v0 - t.v2;
    const Vec3 area = cross(e0, t.v2 - t.v0) * 0.5;  // area times the unit normal
    double areaTerm = 0, edgeTerm = 0, layers = 1;
    for (int a = 0; a < 3; ++a) {
      const std::size_t s = std::size_t(a), b = std::size_t((a + 1) % 3), c = std::size_t((a + 2) % 3);
      areaTerm += std::abs(area[s]) / (h[b] * h[c]);
      edgeTerm += (std::abs(e0[s]) + std::abs(e1[s]) + std::abs(e2[s])) / h[s];
      // Flat along this axis: the triangle is listed in every layer its range touches (two
      // where it lies in a node plane).
      if (hi[s] - lo[s] <= 2 * m) layers = n[a];
    }
    const double cells = std::min(box, layers * (areaTerm + 0.5 * edgeTerm + 1));
    // MinMax lists every cell of the range: exact.
    entries += builder == IndexBuilder::MinMax ? box : cells;
    // The cells its surface crosses: neighbours share the cells along their edges.
    crossed += std::min(cells, layers * areaTerm);
    widest = std::max(widest, box);
  }
  e.entries = entries;
  // MinMax's occupied cells are the union of the triangles' ranges, which overlap by an amount
  // this does not model: at least the cells the surface crosses and the largest range.
  e.occupiedCells =
      std::clamp(builder == IndexBuilder::MinMax ? std::max(crossed, widest) : crossed, 1.0, entries);
  const double cellsTotal = double(L.totalCells());
  const double occupancy = cellsTotal <= double(std::uint64_t(1) << 25) ? std::ceil(cellsTotal / 64) * 8 : 0;
  e.bytes = 8 * e.occupiedCells + 4 * (e.occupiedCells + 1) + 4 * e.entries + occupancy;
  // The build (SurfaceIndex::build): per-block key vectors (8 bytes a pair packed, 16 as pairs,
  // grown by doubling: ~1.5x on average) beside the sorted copy, then the sorted keys beside the
  // index being filled.
  const double pair = indexPairsPack(L.totalCells(), tris.size()) ? 8 : 16;
  e.peakBytes = std::max(pair * 1.5 * e.entries + pair * e.entries, pair * e.entries + e.bytes);
  return e;
}

}  // namespace voxsurf
