#pragma once
// Internal to volumeio: cell-centred values (legacy VTK CELL_DATA, .vtr CellData: what
// finite-volume codes write) as node values, so they become the trilinear field every volume
// is. Each node takes the mean of the cells that share it (8 inside, 4 on a face, 2 on an edge,
// 1 at a corner); NaN cells ("no data") are left out of the mean, and a node whose cells are
// all NaN is NaN. A constant field stays exact; a linear one is exact at the interior nodes of
// a uniform grid, and first order in the cell width at boundary nodes and on non-uniform spacing.
#include <array>
#include <vector>

namespace voxsurf::detail {

/// `cells` holds (nx-1)(ny-1)(nz-1) values, x fastest, for a lattice of `nodes` = {nx, ny, nz}.
std::vector<float> cellValuesToNodes(const std::array<int, 3>& nodes, const std::vector<float>& cells);

}  // namespace voxsurf::detail
