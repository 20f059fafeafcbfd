#pragma once
// The chessboard (L-infinity) distance transform behind the empty-space cubes: per cell of a 3-D
// grid, how far the cube of free cells around it reaches. Shared by the brick table (bricks of
// kSize^3 volume cells) and the region table (regions of bricks' size squared, for lattices too
// large for a brick table): the proximity clouds of Cohen and Sheffer (1994).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace voxsurf {

/// For a grid of count[0] x count[1] x count[2] cells, x fastest, `blocking[i]` != 0 where cell i
/// ends a crossing: per cell, the largest r <= maxReach (<= 254) such that every cell within
/// chessboard distance r of it, inside the grid, is free; 0 for a blocking cell (and for a free
/// cell next to a blocking one). Cells outside the grid do not block: a cube is clipped to the
/// grid when a ray crosses it. Separable (rows along x, then the exact min-max passes along y and
/// z), in parallel, O(reach) per cell.
std::vector<std::uint8_t> chessboardReach(const int count[3], const std::vector<std::uint8_t>& blocking,
                                          int maxReach);

}  // namespace voxsurf
