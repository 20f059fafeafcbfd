#pragma once
// How the voxel-polygon index is built (see SurfaceIndex.h), and the one table of the builders'
// names: the scene key render.index, the CLI's --index, the benchmarks and the documentation
// check all spell them from here, so a new builder is named in one place.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace voxsurf {

/// None = brute force reference (every polygon tested in every cell).
enum class IndexBuilder { Exact, MinMax, None };

/// Every builder, in the order their names are listed.
inline constexpr std::array<IndexBuilder, 3> kIndexBuilders{IndexBuilder::Exact, IndexBuilder::MinMax,
                                                            IndexBuilder::None};

/// The builder's name: "exact", "minmax" or "none".
const char* toString(IndexBuilder builder);
/// The builder named `name` (exactly as toString spells it); nullopt for anything else.
std::optional<IndexBuilder> parseIndexBuilder(std::string_view name);
/// The names in the order of kIndexBuilders.
std::vector<std::string> indexBuilderNames();
/// The names for a message: "exact, minmax or none".
std::string indexBuilderChoices();

}  // namespace voxsurf
