#pragma once
// Internal to volumeio: cell-centred values (legacy VTK CELL_DATA, .vtr CellData: what
// finite-volume codes write) as node values, so they become the trilinear field every volume
// is. Each node takes the mean of the cells that share it (8 inside, 4 on a face, 2 on an edge,
// 1 at a corner); NaN cells ("no data") are left out of the mean, and a node whose cells are
// all NaN is NaN. A constant field stays exact; a linear one is exact at the interior nodes of
// a uniform grid, and first order in the cell width at boundary nodes and on non-uniform spacing.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "field/ScalarField.h"

namespace voxsurf::detail {

/// `cells` holds (nx-1)(ny-1)(nz-1) values, x fastest, for a lattice of `nodes` = {nx, ny, nz}.
std::vector<float> cellValuesToNodes(const std::array<int, 3>& nodes, const std::vector<float>& cells);

/// The array a rectilinear-grid reader selected, before it becomes a volume: point values
/// (lattice.totalNodes()) or cell values (lattice.totalCells(), `cells`).
struct RectilinearArray {
  Lattice lattice;
  std::vector<float> values;
  bool cells = false;
  std::string name;
};

/// As a node field: cell values averaged to the nodes (cellValuesToNodes).
ScalarField nodeField(RectilinearArray&& array);

/// The readers' array before it becomes a volume (VtkRectilinear.cpp, VtrReader.cpp).
RectilinearArray readVtkRectilinearArray(const std::filesystem::path& file, const std::string& arrayName);
RectilinearArray readVtrArray(const std::filesystem::path& file, const std::string& arrayName);

}  // namespace voxsurf::detail
