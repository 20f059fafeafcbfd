#pragma once
// ParaView collection files (.pvd): a time series (and/or parts) of VTK XML data set files.
// See docs/formats/vtk-xml.md.
#include <filesystem>
#include <vector>

namespace voxsurf {

struct PvdEntry {
  double time = 0;             ///< the DataSet's timestep attribute
  std::filesystem::path file;  ///< as read: relative paths are resolved against the .pvd's directory
  int part = 0;                ///< the DataSet's part attribute (0 when absent)
};

/// Reads <VTKFile type="Collection"><Collection><DataSet timestep=".." part=".." file=".."/>.
/// `timestep` and `file` are required, `part` is optional (default 0), `group` is ignored.
/// The result is sorted by time, then part. The listed files are not opened (or checked to
/// exist). Throws InputError "<file>: line N: ..." when an attribute is missing or malformed,
/// a time is not finite, the same part appears twice at one time, or the file is not a
/// collection.
std::vector<PvdEntry> readPvd(const std::filesystem::path& file);

}  // namespace voxsurf
