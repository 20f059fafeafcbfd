#pragma once
// What the voxel-polygon index of a set of surfaces will hold and cost, estimated without
// building it (`voxsurf info`): a triangle of area A and unit normal n crosses about
// A (|nx| / (hy hz) + |ny| / (hx hz) + |nz| / (hx hy)) cells of widths (hx, hy, hz), plus the
// cells along half its edges (the other half belongs to its neighbours) and the one it starts in.
// A mesh whose triangles span many cells (a large cube in a fine lattice) lists millions of
// cells; a fine mesh lists about one cell per triangle. On the shapes tested
// (IndexEstimateTest.cpp) `exact`'s entries are 0.80-1.02 of the built index's, its occupied
// cells 0.99-1.02; `minmax`'s entries are exact and its occupied cells (the union of the
// triangles' overlapping boxes) estimated from below. O(triangles), no allocation per cell.
#include <cstddef>

#include "surface/IndexBuilder.h"
#include "surface/IndexGrid.h"
#include "surface/SurfaceSet.h"

namespace voxsurf {

struct SurfaceIndexEstimate {
  double entries = 0;        ///< (cell, triangle) pairs: SurfaceIndexStats::entries
  double occupiedCells = 0;  ///< cells with a list: SurfaceIndexStats::occupiedCells
  double bytes = 0;          ///< the built index: SurfaceIndexStats::bytes + occupancyBytes
  double peakBytes = 0;      ///< the build's peak (its sort keys and the index being filled)
};

/// The index `builder` would build over `grid` for `surfaces`. None lists every triangle once
/// (its one shared list) and is exact.
SurfaceIndexEstimate estimateSurfaceIndex(const SurfaceSet& surfaces, const IndexGrid& grid,
                                          IndexBuilder builder);

}  // namespace voxsurf
