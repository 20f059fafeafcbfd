#pragma once
// A rectilinear-grid file (legacy VTK .vtk or VTK XML .vtr) as a Volume, with the choice of what
// its cell-centred data becomes (the scene's `volume.cell_data`, docs/scene-reference.md).
#include <filesystem>
#include <memory>
#include <string>

#include "base/Error.h"
#include "field/Volume.h"

namespace voxsurf {

enum class CellDataMode {
  Nodes,     ///< averaged to the nodes, then trilinear (what readVtkRectilinear / readVtr give)
  Constant,  ///< constant per cell (field/CellConstantField.h)
};

enum class RectilinearFormat { LegacyVtk, Vtr };

/// A cell-data choice given for a file whose array is point data: the caller points at the key.
class CellDataMismatch : public InputError {
 public:
  using InputError::InputError;
};

/// Reads the array readVtkRectilinear / readVtr would read. Point data gives a ScalarField;
/// cell data a ScalarField of the averaged values (Nodes) or a CellConstantField (Constant).
/// With `requireCellData` (the scene gives volume.cell_data) a file whose array is point data is
/// refused: CellDataMismatch "<file>: the array 'x' is point data ...". Other errors as the readers'.
std::shared_ptr<const Volume> readRectilinearVolume(const std::filesystem::path& file,
                                                    RectilinearFormat format, const std::string& arrayName,
                                                    CellDataMode mode, bool requireCellData);

}  // namespace voxsurf
