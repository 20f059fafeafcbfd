// The index builders' one name table: every builder has a distinct name that parses back to it,
// and nothing else parses.
#include "surface/IndexBuilder.h"

#include <gtest/gtest.h>

#include <set>

namespace voxsurf {
namespace {

TEST(IndexBuilder, NamesRoundTrip) {
  std::set<std::string> seen;
  for (const IndexBuilder b : kIndexBuilders) {
    EXPECT_EQ(parseIndexBuilder(toString(b)), b) << toString(b);
    EXPECT_TRUE(seen.insert(toString(b)).second) << "named twice: " << toString(b);
  }
  EXPECT_EQ(indexBuilderNames(), (std::vector<std::string>{"exact", "minmax", "none"}));
  EXPECT_EQ(indexBuilderChoices(), "exact, minmax or none");
}

TEST(IndexBuilder, OnlyExactNamesParse) {
  for (const char* bad : {"", "Exact", "MINMAX", "min-max", "none ", "brute"})
    EXPECT_EQ(parseIndexBuilder(bad), std::nullopt) << bad;
}

}  // namespace
}  // namespace voxsurf
