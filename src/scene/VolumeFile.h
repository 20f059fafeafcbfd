#pragma once
// Volume files by kind: the one place that maps a file to its reader (.vdb -> OpenVDB grid,
// .vtr -> VTK XML rectilinear grid, anything else -> legacy VTK rectilinear grid). The scene
// describes its volume (Scene::animation.volume); the frame pipeline loads it through this, for still
// images and animations alike.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

#include "field/Volume.h"
#include "scene/AnimationDesc.h"
#include "volumeio/RectilinearVolume.h"

namespace voxsurf {

/// The scene's volume.cell_data for loadVolumeFile: what a VTK file's cell-centred array becomes,
/// and whether the scene gave the key (then a file without cell data is refused).
struct CellDataChoice {
  CellDataMode mode = CellDataMode::Nodes;
  bool given = false;
};

/// Loads one volume file by its extension (case-insensitive). `grid` names the VDB grid (empty:
/// the first float grid), `array` the VTK array (empty: the first scalar array), `cellData` what
/// a VTK file's cell data becomes. Throws InputError naming the file; CellDataMismatch when
/// cellData is given for a .vdb or a VTK file whose array is point data.
std::shared_ptr<const Volume> loadVolumeFile(const std::filesystem::path& file, const std::string& grid,
                                             const std::string& array, CellDataChoice cellData = {});
/// The same with every reading option of the scene's volume: grid, array, cell data, and what a
/// VDB grid's inactive voxels hold (volume.inactive).
std::shared_ptr<const Volume> loadVolumeFile(const std::filesystem::path& file,
                                             const AnimatedVolumeDesc& desc);

/// Resident bytes a loaded volume will take, estimated without reading its data: for .vdb the
/// grid's own `file_mem_bytes` metadata (what OpenVDB recorded when it wrote the grid), for VTK
/// files the value bytes (file size) plus three gradient components per node (x 4). 0 when the
/// file cannot be read (the load reports that).
std::size_t estimateVolumeBytes(const std::filesystem::path& file, const std::string& grid);

}  // namespace voxsurf
