// The named colour maps hold the published tables (entries checked against the sources quoted
// in ColorMap.h), and a transfer function with a colour map takes its colours from the map and
// its opacity from the points.
#include <gtest/gtest.h>

#include <cmath>

#include "base/Error.h"
#include "shading/ColorMap.h"
#include "shading/TransferFunction.h"

namespace voxsurf {
namespace {

void expectEntry(const char* name, std::size_t index, float r, float g, float b) {
  const ColorMap* map = findColorMap(name);
  ASSERT_NE(map, nullptr) << name;
  ASSERT_LT(index, map->table().size());
  const auto& e = map->table()[index];
  EXPECT_FLOAT_EQ(e[0], r) << name << "[" << index << "]";
  EXPECT_FLOAT_EQ(e[1], g) << name << "[" << index << "]";
  EXPECT_FLOAT_EQ(e[2], b) << name << "[" << index << "]";
}

TEST(ColorMap, PublishedEntries) {
  // matplotlib _cm_listed.py
  expectEntry("viridis", 0, 0.267004f, 0.004874f, 0.329415f);
  expectEntry("viridis", 128, 0.127568f, 0.566949f, 0.550556f);
  expectEntry("viridis", 255, 0.993248f, 0.906157f, 0.143936f);
  expectEntry("magma", 0, 0.001462f, 0.000466f, 0.013866f);
  expectEntry("magma", 255, 0.987053f, 0.991438f, 0.749504f);
  expectEntry("inferno", 255, 0.988362f, 0.998364f, 0.644924f);
  expectEntry("plasma", 0, 0.050383f, 0.029803f, 0.527975f);
  expectEntry("plasma", 255, 0.940015f, 0.975158f, 0.131326f);
  expectEntry("cividis", 0, 0.0f, 0.135112f, 0.304751f);
  expectEntry("cividis", 255, 0.995737f, 0.909344f, 0.217772f);
  // Google's turbo table
  expectEntry("turbo", 0, 0.18995f, 0.07176f, 0.23217f);
  expectEntry("turbo", 255, 0.4796f, 0.01583f, 0.01055f);
  // Moreland's cool-warm, 33 entries: blue, grey in the middle, red
  expectEntry("cool_warm", 0, 0.2298057f, 0.298717966f, 0.753683153f);
  expectEntry("cool_warm", 16, 0.865395197f, 0.86541021f, 0.865395561f);
  expectEntry("cool_warm", 32, 0.705673158f, 0.01555616f, 0.150232812f);
  // the figure-8 rainbow: blue, cyan, green, yellow, red
  expectEntry("rainbow", 0, 0, 0, 1);
  expectEntry("rainbow", 2, 0, 1, 0);
  expectEntry("rainbow", 4, 1, 0, 0);
}

TEST(ColorMap, EveryMapHasItsPublishedSizeAndComponentsInRange) {
  for (const std::string& name : colorMapNames()) {
    const ColorMap* map = findColorMap(name);
    ASSERT_NE(map, nullptr) << name;
    const std::size_t expected = name == "cool_warm" ? 33 : name == "rainbow" ? 5 : 256;
    EXPECT_EQ(map->table().size(), expected) << name;
    for (const auto& e : map->table())
      for (float c : e) EXPECT_TRUE(c >= 0 && c <= 1) << name;
  }
  EXPECT_EQ(colorMapNames().size(), 8u);
  EXPECT_EQ(findColorMap("jet"), nullptr);
}

TEST(ColorMap, AtInterpolatesInTheEncodingAndReturnsLinear) {
  const ColorMap& m = *findColorMap("rainbow");
  // Halfway between blue (0,0,1) and cyan (0,1,1): encoded green 0.5.
  const auto s = m.srgbAt(0.125);
  EXPECT_FLOAT_EQ(s[1], 0.5f);
  EXPECT_FLOAT_EQ(m.at(0.125).g, srgbToLinear(0.5f));
  EXPECT_NEAR(srgbToLinear(0.5f), 0.21404114f, 1e-6);  // IEC 61966-2-1
  EXPECT_EQ(m.at(-3).b, 1.0f);                         // clamped to the first entry
  EXPECT_EQ(m.at(7).r, 1.0f);                          // and to the last
  EXPECT_EQ(m.at(std::nan("")).b, 1.0f);
}

TEST(ColorMap, TransferFunctionTakesColourFromTheMapAndOpacityFromThePoints) {
  TransferFunctionDesc d;
  d.colormap = TfColorMap{"viridis", 10, 20};
  d.points = {{10, {5, 5, 5}, 0.0f}, {20, {5, 5, 5}, 0.5f}};
  const TransferFunction tf(d);
  const Rgb lo = tf.lookup(10).color, hi = tf.lookup(20).color;
  EXPECT_NEAR(lo.r, srgbToLinear(0.267004f), 1e-6);
  EXPECT_NEAR(lo.b, srgbToLinear(0.329415f), 1e-6);
  EXPECT_NEAR(hi.r, srgbToLinear(0.993248f), 1e-6);
  EXPECT_NEAR(hi.g, srgbToLinear(0.906157f), 1e-6);
  EXPECT_EQ(tf.lookup(10).sigma, 0.0);
  EXPECT_NEAR(tf.lookup(20).sigma, TransferFunction::sigmaFromOpacity(0.5, 1.0), 1e-12);
  EXPECT_NEAR(tf.lookup(15).sigma, TransferFunction::sigmaFromOpacity(0.25, 1.0), 1e-3);
}

TEST(ColorMap, MapRangeWiderThanThePointsKeepsTheMapColoursAndHoldsTheOpacity) {
  TransferFunctionDesc d;
  d.colormap = TfColorMap{"rainbow", 0, 4};
  d.points = {{1, {}, 0.2f}, {3, {}, 0.6f}};
  d.tableSize = 1025;
  const TransferFunction tf(d);
  EXPECT_NEAR(tf.lookup(0).color.b, 1.0f, 1e-6);  // blue at the map's low end
  EXPECT_NEAR(tf.lookup(2).color.g, 1.0f, 1e-6);  // green in the middle
  EXPECT_NEAR(tf.lookup(4).color.r, 1.0f, 1e-6);  // red at the high end
  EXPECT_NEAR(tf.lookup(0).sigma, TransferFunction::sigmaFromOpacity(double(0.2f), 1.0), 1e-12);
  EXPECT_NEAR(tf.lookup(4).sigma, TransferFunction::sigmaFromOpacity(double(0.6f), 1.0), 1e-12);
}

TEST(ColorMap, NoPointsMeansTransparentButColoured) {
  TransferFunctionDesc d;
  d.colormap = TfColorMap{"magma", 0, 1};
  const TransferFunction tf(d);
  EXPECT_FALSE(tf.anyOpacity());
  EXPECT_NEAR(tf.lookup(1).color.r, srgbToLinear(0.987053f), 1e-6);  // colour-mapped surfaces
}

TEST(ColorMap, BadMapOrRangeIsAnInputError) {
  TransferFunctionDesc d;
  d.colormap = TfColorMap{"jet", 0, 1};
  EXPECT_THROW(TransferFunction{d}, InputError);
  d.colormap = TfColorMap{"viridis", 1, 1};
  EXPECT_THROW(TransferFunction{d}, InputError);
}

}  // namespace
}  // namespace voxsurf
