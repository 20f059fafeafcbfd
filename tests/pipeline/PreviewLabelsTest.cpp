// What a scene's legend and burn-in become (PreviewLabels.h), and that the frame writer puts them
// on the PNG preview, per view when a view has its own preview, and never in the EXR.
#include "pipeline/PreviewLabels.h"

#include <gtest/gtest.h>

#include "imageio/ExrReader.h"
#include "imageio/PngWriter.h"
#include "pipeline/FrameWriter.h"
#include "shading/ColorMap.h"
#include "support/TestSupport.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;

TEST(PreviewLabels, LegendRangeFollowsTheColourMapThenThePointsThenTheIsoValues) {
  TransferFunctionDesc tf;
  EXPECT_EQ(legendRange(tf), (std::pair<double, double>{0, 1}));
  tf.isoContours = {IsoContour{0.3}};
  EXPECT_EQ(legendRange(tf), (std::pair<double, double>{-0.2, 0.8}));
  tf.isoContours.push_back(IsoContour{0.7});
  EXPECT_EQ(legendRange(tf), (std::pair<double, double>{0.3, 0.7}));
  tf.points = {{2, {}, 0}, {5, {}, 1}};
  EXPECT_EQ(legendRange(tf), (std::pair<double, double>{2, 5}));
  tf.colormap = TfColorMap{"viridis", -1, 9};
  EXPECT_EQ(legendRange(tf), (std::pair<double, double>{-1, 9}));
}

TEST(PreviewLabels, ColourBarSamplesTheTransferFunctionInSrgb) {
  Scene scene;
  scene.transferFunction.colormap = TfColorMap{"rainbow", 0, 4};
  EXPECT_FALSE(sceneColorBar(scene));  // no legend asked for
  scene.output.legend = LegendSettings{"density", "kg/m3", 3};
  const auto bar = sceneColorBar(scene);
  ASSERT_TRUE(bar);
  EXPECT_EQ(bar->lo, 0);
  EXPECT_EQ(bar->hi, 4);
  ASSERT_EQ(bar->colors.size(), 256u);
  EXPECT_EQ(bar->colors.front(), (std::array<std::uint8_t, 3>{0, 0, 255}));  // published blue, back to sRGB
  EXPECT_EQ(bar->colors.back(), (std::array<std::uint8_t, 3>{255, 0, 0}));
  EXPECT_EQ(bar->title, "density");
  EXPECT_EQ(bar->ticks, 3);
}

TEST(PreviewLabels, BurnInLines) {
  Scene scene;
  FrameJob job;
  job.frame = 12;
  job.time = 0.458333;
  EXPECT_TRUE(burnInLines(scene, job).empty());
  scene.output.burnInFrame = true;
  scene.output.burnInTime = true;
  EXPECT_EQ(burnInLines(scene, job), (std::vector<std::string>{"frame 12", "t = 0.4583 s"}));
}

TEST(PreviewLabels, WriterDrawsOnEveryPreviewAndNeverOnTheExr) {
  const fs::path dir = test::testDir();
  Image image(64, 48);
  for (auto& p : image.pixels) p = Rgba{0.1f, 0.2f, 0.3f, 1};
  FrameJob job;
  job.frame = 3;
  job.views = {{"left", CameraDesc{}, {}, dir / "l.png"}, {"right", CameraDesc{}, {}, dir / "r.png"}};
  job.output = dir / "f.exr";
  FrameOutputOptions o;
  o.exr.pixelType = ExrPixelType::Float;  // the EXR must read back bit for bit
  o.burnIn = [](const FrameJob& j) { return std::vector<std::string>{"frame " + std::to_string(j.frame)}; };
  writeFrameOutputs(job, {image, image}, o);
  writePngPreview(dir / "plain.png", image, Rgb{});
  EXPECT_NE(test::readFile(dir / "l.png"), test::readFile(dir / "plain.png"));
  EXPECT_EQ(test::readFile(dir / "l.png"), test::readFile(dir / "r.png"));
  EXPECT_EQ(readExr(dir / "f.exr", "left").image.pixels, image.pixels);
}

}  // namespace
}  // namespace voxsurf
