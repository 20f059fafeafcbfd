#pragma once
// Reading float grids from .vdb files (and writing grids, for tests and example data).
// OpenVDB is initialised once, on first use. Every failure on user input is an InputError
// naming the file and what would fix it.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <openvdb/openvdb.h>

#include "vdb/VdbVolume.h"

namespace voxsurf {

/// What loadVdbVolume does with a grid that has no active voxels.
enum class EmptyGridPolicy {
  Error,        ///< InputError "grid 'density' in x.vdb has no active voxels ..." (default)
  EmptyVolume,  ///< an empty VdbVolume that renders nothing (e.g. the first frames of a series)
};

/// Calls openvdb::initialize() exactly once (thread-safe).
void initializeOpenVdb();

/// Names of the float grids in `file`, sorted by name (OpenVDB's io::File indexes its grids by
/// name and does not expose the order they were written in). Reads metadata only.
std::vector<std::string> listFloatGrids(const std::filesystem::path& file);

/// Reads one float grid, `gridName` or, when empty, the first float grid by name (as listed by
/// listFloatGrids). Only that grid is read from the file (io::File::readGrid), fully into
/// memory before this returns, so the file may change afterwards: its leaves are read in
/// parallel (delayed loading, then every leaf loaded at once).
std::shared_ptr<VdbVolume> loadVdbVolume(const std::filesystem::path& file, const std::string& gridName = "",
                                         EmptyGridPolicy emptyGrid = EmptyGridPolicy::Error,
                                         VdbInactive inactive = VdbInactive::Value);

/// Writes `grids` to `file` (replacing it). Throws RenderError on I/O failure.
void writeVdb(const std::filesystem::path& file, const std::vector<openvdb::GridBase::Ptr>& grids);

}  // namespace voxsurf
