#pragma once
// Legacy VTK RECTILINEAR_GRID files (ASCII and BINARY; binary is big-endian).
#include <filesystem>
#include <string>

#include "field/ScalarField.h"

namespace voxsurf {

enum class VtkEncoding { Ascii, Binary };

/// Reads the first (or the named) POINT_DATA SCALARS array (float or double; stored as float).
/// Throws InputError naming the file and what is wrong: missing file, not a rectilinear grid,
/// coordinates not strictly increasing, dimensions that do not match the data count, truncated
/// data, unsupported types.
ScalarField readVtkRectilinear(const std::filesystem::path& file, const std::string& arrayName = "");

/// Writes `field` as a legacy VTK RECTILINEAR_GRID (coordinates as double, scalars as float).
void writeVtkRectilinear(const std::filesystem::path& file, const ScalarField& field,
                         VtkEncoding encoding = VtkEncoding::Binary);

}  // namespace voxsurf
