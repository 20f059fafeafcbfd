// FrameWriter: the worldToCamera / worldToNDC matrices agree with the renderer's own camera
// rays; multi-view and per-view files read back with the right views and attributes.
#include "pipeline/FrameWriter.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfIntAttribute.h>

#include "base/Error.h"
#include "imageio/ExrReader.h"
#include "render/Camera.h"
#include "support/TestSupport.h"

namespace voxsurf {
namespace {

Vec3 project(const Imath::M44f& m, const Vec3& p, double& w) {
  const Imath::V4f r = Imath::V4f(float(p.x), float(p.y), float(p.z), 1.0f) * m;
  w = r.w;
  return {r.x / r.w, r.y / r.w, r.z / r.w};
}

TEST(FrameWriter, NdcMatrixMatchesTheRenderersRays) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  const int W = 320, H = 200;
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    CameraDesc c;
    c.projection =
        trial % 3 == 0 ? CameraDesc::Projection::Orthographic : CameraDesc::Projection::Perspective;
    c.position = {3 * u(rng), 3 * u(rng) - 6, 3 * u(rng)};
    c.lookAt = {u(rng), u(rng), u(rng)};
    c.fovYDegrees = 30 + 20 * (u(rng) + 1);
    c.orthoHeight = 4 + u(rng);
    c.shiftX = 0.2 * u(rng);
    c.shiftY = 0.1 * u(rng);
    const Camera cam(c, W, H);
    const Imath::M44f ndc = worldToNdcMatrix(c, W, H);
    for (int k = 0; k < 10; ++k) {
      const double px = W * (0.5 + 0.45 * u(rng)), py = H * (0.5 + 0.45 * u(rng));
      Vec3 o, d;
      cam.ray(px, py, o, d);
      const Vec3 p = o + d * (2.0 + 3.0 * (u(rng) + 1));
      double w = 0;
      const Vec3 q = project(ndc, p, w);
      EXPECT_GT(w, 0);
      EXPECT_NEAR(q.x * W, px, 2e-2) << trial;
      EXPECT_NEAR(q.y * H, py, 2e-2) << trial;
      // worldToCamera: z is the distance along the view axis, x right, y up.
      const Imath::V4f cp = Imath::V4f(float(p.x), float(p.y), float(p.z), 1.0f) * worldToCameraMatrix(c);
      EXPECT_NEAR(cp.z, dot(p - c.position, cam.forward()), 1e-3);
      EXPECT_NEAR(cp.x, dot(p - c.position, cam.right()), 1e-3);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2000);
}

Image solid(float r, float g) {
  Image img(8, 6);
  for (auto& p : img.pixels) p = {r, g, 0.0f, 1.0f};
  return img;
}

TEST(FrameWriter, MultiViewAndSeparateFilesReadBackWithViewsAndAttributes) {
  const std::filesystem::path dir = test::testDir();
  FrameJob job;
  job.frame = 17;
  job.time = 0.7;
  job.steps.steps = {{3, 0.25}, {4, 0.75}};
  CameraDesc c;
  job.views = {{"left", c, {}, {}}, {"right", c, {}, {}}};
  job.output = dir / "mv.0017.exr";
  FrameOutputOptions opt;
  opt.fps = 24;
  opt.exr.pixelType = ExrPixelType::Float;
  const std::vector<Image> views = {solid(0.25f, 0.5f), solid(0.75f, 0.125f)};
  writeFrameOutputs(job, views, opt);
  const ExrReadResult left = readExr(job.output, "left"), right = readExr(job.output, "right");
  EXPECT_EQ(left.views, (std::vector<std::string>{"left", "right"}));
  EXPECT_EQ(left.image.at(3, 3).r, 0.25f);
  EXPECT_EQ(right.image.at(3, 3).r, 0.75f);
  EXPECT_EQ(left.stringAttributes.at("voxsurf:timeSteps"), "3:0.25,4:0.75");
  Imf::InputFile in(job.output.c_str());
  ASSERT_TRUE(Imf::hasFramesPerSecond(in.header()));
  EXPECT_EQ(Imf::framesPerSecond(in.header()), Imf::Rational(24, 1));
  EXPECT_TRUE(Imf::hasWorldToCamera(in.header()));
  EXPECT_TRUE(Imf::hasWorldToNDC(in.header()));
  // Separate files.
  FrameJob sep = job;
  sep.output.clear();
  sep.views[0].output = dir / "left.0017.exr";
  sep.views[1].output = dir / "right.0017.exr";
  writeFrameOutputs(sep, views, opt);
  EXPECT_EQ(readExr(sep.views[1].output).image.at(1, 1).g, 0.125f);
  EXPECT_TRUE(readExr(sep.views[0].output).views.empty()) << "a single-view file has no multiView attribute";
}

double doubleAttribute(const Imf::Header& h, const std::string& name) {
  const auto* a = h.findTypedAttribute<Imf::DoubleAttribute>(name);
  if (!a) throw std::runtime_error("no double attribute " + name);
  return a->value();
}

TEST(FrameWriter, ErrorEstimateAttributesPerViewAndForTheDefaultView) {
  const std::filesystem::path dir = test::testDir();
  FrameJob job;
  CameraDesc c;
  job.views = {{"left", c, {}, {}}, {"right", c, {}, {}}};
  job.output = dir / "err.exr";
  std::vector<ErrorEstimate> errors(2);
  errors[0] = {true, 0.01, 3.5e-4, 2e-2, 1.9, 0.8, 1024, 0, 0};
  errors[1] = {true, 0.01, 4.5e-4, 3e-2, 1.7, 0.5, 1024, 0, 0};
  writeFrameOutputs(job, {solid(0.1f, 0.2f), solid(0.3f, 0.4f)}, FrameOutputOptions{}, errors);
  Imf::InputFile in(job.output.c_str());
  const Imf::Header& h = in.header();
  EXPECT_EQ(doubleAttribute(h, "voxsurf:step"), 0.01);
  EXPECT_EQ(doubleAttribute(h, "voxsurf:errorRMSE"), 3.5e-4);  // the default view's
  EXPECT_EQ(doubleAttribute(h, "voxsurf:errorMax"), 2e-2);
  EXPECT_EQ(doubleAttribute(h, "voxsurf:errorOrder"), 1.9);
  EXPECT_EQ(h.typedAttribute<Imf::IntAttribute>("voxsurf:errorPixels").value(), 1024);
  EXPECT_EQ(doubleAttribute(h, "left.voxsurf:errorRMSE"), 3.5e-4);
  EXPECT_EQ(doubleAttribute(h, "right.voxsurf:errorRMSE"), 4.5e-4);
  EXPECT_EQ(doubleAttribute(h, "right.voxsurf:errorMax"), 3e-2);
  // Estimate off: the step only.
  FrameJob mono;
  mono.views = {{"", c, {}, {}}};
  mono.output = dir / "off.exr";
  ErrorEstimate off;
  off.step = 0.02;
  writeFrameOutputs(mono, {solid(0.1f, 0.2f)}, FrameOutputOptions{}, {off});
  Imf::InputFile in2(mono.output.c_str());
  EXPECT_EQ(doubleAttribute(in2.header(), "voxsurf:step"), 0.02);
  EXPECT_EQ(in2.header().findTypedAttribute<Imf::DoubleAttribute>("voxsurf:errorRMSE"), nullptr);
  EXPECT_THROW(writeFrameOutputs(mono, {solid(0.1f, 0.2f)}, FrameOutputOptions{}, errors), RenderError);
}

// Regression: the preview was written first, so an EXR that failed (disk full) left a PNG under
// its final name claiming a frame that does not exist.
TEST(FrameWriter, FailedExrLeavesNoPreview) {
  const std::filesystem::path dir = test::testDir();
  test::writeFile(dir / "blocker", "a file where the EXR's directory should be\n");
  FrameJob job;
  job.frame = 3;
  job.views = {{"", CameraDesc{}, {}, {}}};
  job.output = dir / "blocker/f.0003.exr";
  job.png = dir / "f.0003.png";
  EXPECT_THROW(writeFrameOutputs(job, {solid(0.5f, 0.5f)}, FrameOutputOptions{}), RenderError);
  EXPECT_FALSE(std::filesystem::exists(job.png));
  job.output = dir / "f.0003.exr";
  writeFrameOutputs(job, {solid(0.5f, 0.5f)}, FrameOutputOptions{});
  EXPECT_TRUE(std::filesystem::exists(job.output));
  EXPECT_TRUE(std::filesystem::exists(job.png));
}

}  // namespace
}  // namespace voxsurf
