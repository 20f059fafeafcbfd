#include "surface/IndexBuilder.h"

namespace voxsurf {

const char* toString(IndexBuilder builder) {
  switch (builder) {
    case IndexBuilder::Exact:
      return "exact";
    case IndexBuilder::MinMax:
      return "minmax";
    case IndexBuilder::None:
      return "none";
  }
  return "?";
}

std::optional<IndexBuilder> parseIndexBuilder(std::string_view name) {
  for (const IndexBuilder b : kIndexBuilders)
    if (name == toString(b)) return b;
  return std::nullopt;
}

std::vector<std::string> indexBuilderNames() {
  std::vector<std::string> names;
  for (const IndexBuilder b : kIndexBuilders) names.emplace_back(toString(b));
  return names;
}

std::string indexBuilderChoices() {
  std::string out;
  for (std::size_t i = 0; i < kIndexBuilders.size(); ++i) {
    if (i > 0) out += i + 1 == kIndexBuilders.size() ? " or " : ", ";
    out += toString(kIndexBuilders[i]);
  }
  return out;
}

}  // namespace voxsurf
