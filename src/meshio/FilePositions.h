#pragma once
// Internal to meshio: the vertex positions of a mesh file in double precision, in the order
// OpenMesh's reader creates the vertices. OpenMesh's OBJ, OFF, STL and PLY readers parse
// coordinates as float, so a mesh in site or UTM coordinates (1e5..1e7) loses its geometry to
// rounding (a 1e7 coordinate is kept to 1 unit); these are read again here and replace
// OpenMesh's points, while OpenMesh still builds the topology. Run after the pre-check
// (MeshFileChecks.h), which has refused the files these parsers would misread.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "base/Vec3.h"

namespace voxsurf::detail {

/// The positions of `file` (format "OBJ", "OFF", "PLY", "STL"), one per vertex OpenMesh will
/// create, in its order; nullopt where the file's own precision is float or less (binary STL,
/// binary OFF, float PLY properties), where the layout is not handled here (PLY with the vertex
/// element not first, or with list properties on vertices) or for OM (double already).
std::optional<std::vector<Vec3>> readFilePositions(const std::filesystem::path& file,
                                                   const std::string& format);

}  // namespace voxsurf::detail
