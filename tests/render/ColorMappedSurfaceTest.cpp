// A colour-mapped surface (paper figure 8) takes its colour from a named colour map when the
// transfer function has one: the published entry at the volume value of the hit, linearised.
#include <gtest/gtest.h>

#include "render/TestScene.h"
#include "shading/ColorMap.h"

namespace voxsurf {
namespace {

using namespace test;

TEST(ColorMappedSurface, TakesThePublishedColourMapEntryAtTheHitValue) {
  SceneFixture f;
  // value = x on [0, 4]: a linear field, so the trilinear value at the hit is x.
  f.setField(Lattice(stretched(0, 4, 8, 3.0), stretched(0, 3, 3, 1.0), stretched(0, 2, 2, 1.0)),
             [](const Vec3& p) { return p.x; });
  TransferFunctionDesc d;
  d.colormap = TfColorMap{"viridis", 0, 4};
  d.tableSize = 256;  // table entry i at value 4 i / 255: exactly viridis[i]
  f.scene.transferFunction = TransferFunction(d);
  Material mapped = flatMaterial({0.5f, 0.5f, 0.5f});
  mapped.colorMapped = true;
  for (int entry : {0, 64, 200, 255}) {
    SceneFixture g;
    g.field = f.field;
    g.scene.transferFunction = f.scene.transferFunction;
    const double x = 4.0 * entry / 255.0;
    g.surfaces.addObject(sheetX(x, 0.5, 2.5, 0.5, 1.5), mapped, false, "sheet");
    g.finish();
    const RayResult r = g.trace({-1, 1.5, 1.0}, {1, 0, 0});
    const auto& e = findColorMap("viridis")->table()[std::size_t(entry)];
    EXPECT_NEAR(r.color.a, 1.0, 0);
    EXPECT_NEAR(r.color.r, srgbToLinear(e[0]), 2e-5) << entry;
    EXPECT_NEAR(r.color.g, srgbToLinear(e[1]), 2e-5) << entry;
    EXPECT_NEAR(r.color.b, srgbToLinear(e[2]), 2e-5) << entry;
  }
}

}  // namespace
}  // namespace voxsurf
