#include "scene/VolumeFile.h"

#include <algorithm>
#include <cctype>
#include <system_error>

#include <openvdb/io/File.h>

#include "base/Error.h"
#include "vdb/VdbFileCheck.h"
#include "vdb/VdbIo.h"
#include "volumeio/RectilinearVolume.h"

namespace voxsurf {

namespace {
std::string lowerExtension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

std::size_t vdbGridBytes(const std::filesystem::path& file, const std::string& gridName) {
  try {
    checkVdbFileFraming(file);  // before OpenVDB reads a length it may not have (VdbFileCheck.h)
    initializeOpenVdb();
    openvdb::io::File f(file.string());
    f.open(/*delayLoad=*/false);
    const std::string name = gridName.empty() ? listFloatGrids(file).at(0) : gridName;
    const openvdb::GridBase::Ptr meta = f.readGridMetadata(name);
    f.close();
    if (const auto bytes = meta->getMetadata<openvdb::Int64Metadata>(openvdb::GridBase::META_FILE_MEM_BYTES))
      return std::size_t(std::max<openvdb::Int64>(bytes->value(), 0));
  } catch (...) {
    // Unreadable or no such grid: the load itself reports it with a proper message.
  }
  return 0;
}
}  // namespace

std::shared_ptr<const Volume> loadVolumeFile(const std::filesystem::path& file, const std::string& grid,
                                             const std::string& array, CellDataChoice cellData) {
  AnimatedVolumeDesc desc;
  desc.grid = grid;
  desc.arrayName = array;
  desc.cellData = cellData.mode;
  desc.cellDataGiven = cellData.given;
  return loadVolumeFile(file, desc);
}

std::shared_ptr<const Volume> loadVolumeFile(const std::filesystem::path& file,
                                             const AnimatedVolumeDesc& desc) {
  const std::string ext = lowerExtension(file);
  if (ext == ".vdb") {
    if (desc.cellDataGiven)
      throw CellDataMismatch(file.string() +
                             ": is an OpenVDB file, whose grids have values on their voxels' nodes, and "
                             "volume.cell_data applies only to the cell data of VTK files (.vtk, .vtr); "
                             "remove volume.cell_data");
    // One file: an empty grid is an error (nothing to render). A step of a time series may be
    // empty (the frames before the smoke appears): an empty volume, which renders nothing.
    return loadVdbVolume(
        file, desc.grid,
        desc.source == AnimatedVolumeDesc::Source::File ? EmptyGridPolicy::Error
                                                        : EmptyGridPolicy::EmptyVolume,
        desc.inactive == AnimatedVolumeDesc::Inactive::NoData ? VdbInactive::NoData : VdbInactive::Value);
  }
  if (ext == ".pvd")
    throw InputError(file.string() +
                     ": is a ParaView collection (.pvd) of time steps, not one volume; give it as "
                     "volume.pvd, or give one of its data files here");
  return readRectilinearVolume(file, ext == ".vtr" ? RectilinearFormat::Vtr : RectilinearFormat::LegacyVtk,
                               desc.arrayName, desc.cellData, desc.cellDataGiven);
}

std::size_t estimateVolumeBytes(const std::filesystem::path& file, const std::string& grid) {
  if (lowerExtension(file) == ".vdb") return vdbGridBytes(file, grid);
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  return ec ? 0 : std::size_t(size) * 4;
}

}  // namespace voxsurf
