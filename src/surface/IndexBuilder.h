#pragma once
#include <optional>
#include <string_view>

namespace voxsurf {
/// How the voxel-polygon index is built (see SurfaceIndex.h). None = brute force reference.
enum class IndexBuilder { Exact, MinMax, None };

/// The names scene files and the command line use, in one place.
inline constexpr const char* kIndexBuilderNames = "exact, minmax or none";

constexpr std::string_view indexBuilderName(IndexBuilder b) {
  switch (b) {
    case IndexBuilder::Exact:
      return "exact";
    case IndexBuilder::MinMax:
      return "minmax";
    case IndexBuilder::None:
      return "none";
  }
  return "?";
}

/// nullopt for anything but the names above.
constexpr std::optional<IndexBuilder> parseIndexBuilderName(std::string_view name) {
  for (IndexBuilder b : {IndexBuilder::Exact, IndexBuilder::MinMax, IndexBuilder::None})
    if (name == indexBuilderName(b)) return b;
  return std::nullopt;
}
}  // namespace voxsurf
