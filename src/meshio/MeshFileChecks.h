#pragma once
// Internal to meshio: pre-reads of a mesh file before OpenMesh sees it. Each walks the file the
// way OpenMesh's reader for that format will and throws InputError (file, line or record, and
// what to fix) where that reader would crash, hang, allocate from an unchecked header count, or
// silently build a different mesh than the file describes (a dropped vertex line shifting every
// later index, a truncated file, an index past the vertices). See docs/formats/meshes.md.
// No OpenMesh types here.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace voxsurf::detail {

/// "mesh file '<path>'", the prefix of every mesh message.
inline std::string quotedMeshFile(const std::filesystem::path& file) {
  return "mesh file '" + file.string() + "'";
}

/// Each returns the face records the file holds (OBJ `f` lines, the OFF/PLY face count, STL
/// facets), or nullopt where the format is not recognised (OpenMesh then decides and fails).
std::optional<std::size_t> checkObjFile(const std::filesystem::path& file);
std::optional<std::size_t> checkOffFile(const std::filesystem::path& file);
std::optional<std::size_t> checkPlyFile(const std::filesystem::path& file);
std::optional<std::size_t> checkStlFile(const std::filesystem::path& file);
/// OM: the header counts against the file size and every chunk as OpenMesh's reader will
/// consume it (OmCheck.cpp); the connectivity it stores is checked after the read.
void checkOmFile(const std::filesystem::path& file);

}  // namespace voxsurf::detail
