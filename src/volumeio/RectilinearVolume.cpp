#include "volumeio/RectilinearVolume.h"

#include "base/Error.h"
#include "field/CellConstantField.h"
#include "volumeio/CellToNodes.h"

namespace voxsurf {
std::shared_ptr<const Volume> readRectilinearVolume(const std::filesystem::path& file,
                                                    RectilinearFormat format, const std::string& arrayName,
                                                    CellDataMode mode, bool requireCellData) {
  detail::RectilinearArray array = format == RectilinearFormat::Vtr
                                       ? detail::readVtrArray(file, arrayName)
                                       : detail::readVtkRectilinearArray(file, arrayName);
  if (requireCellData && !array.cells) {
    const char* section = format == RectilinearFormat::Vtr ? "PointData" : "POINT_DATA";
    throw CellDataMismatch(file.string() + ": the array '" + array.name + "' is point data (" + section +
                           "), one value per node, and volume.cell_data applies only to cell data (" +
                           (format == RectilinearFormat::Vtr ? "CellData" : "CELL_DATA") +
                           "); remove volume.cell_data");
  }
  if (array.cells && mode == CellDataMode::Constant)
    return std::make_shared<CellConstantField>(std::move(array.lattice), std::move(array.values),
                                               std::move(array.name));
  return std::make_shared<ScalarField>(detail::nodeField(std::move(array)));
}

}  // namespace voxsurf
