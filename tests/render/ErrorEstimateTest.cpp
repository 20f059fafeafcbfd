// The per-frame error estimate and render-to-error (render/ErrorEstimate.h) against true
// errors: a closed-form scene (linear field, sigma linear in the value, colour = value) and a
// random trilinear field with shading and an iso contour, whose truth is the independent
// reference integrator (tests/reference). Also: the reference itself against the closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "TestScene.h"
#include "base/Error.h"
#include "reference/ReferenceIntegrator.h"
#include "render/ErrorEstimate.h"
#include "render/WorkEstimate.h"

namespace voxsurf::test {
namespace {

double rmse(const Image& a, const Image& b) {
  double sq = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const Rgba &p = a.pixels[i], &q = b.pixels[i];
    sq += (p.r - q.r) * (p.r - q.r) + (p.g - q.g) * (p.g - q.g) + (p.b - q.b) * (p.b - q.b) +
          (p.a - q.a) * (p.a - q.a);
  }
  return std::sqrt(sq / (4.0 * double(a.pixels.size())));
}

// v = x / 4 on [0,4] x [-2,2]^2 (stretched), sigma(v) = s0 + (s1 - s0) v, colour v (grey), no
// shading, no early termination; a perspective camera at x = -1 looking along +x, so every ray
// enters at x = 0 and leaves at x = 4 with its own direction cosine dx.
struct LinearField {
  double s0 = -std::log(1 - 0.05), s1 = -std::log(1 - 0.9);
  SceneFixture f;
  CameraDesc camera;
  LinearField() {
    f.setField(Lattice(stretched(0, 4, 11, 20.0), stretched(-2, 2, 6, 3.0), stretched(-2, 2, 5, 0.2)),
               [](const Vec3& p) { return p.x / 4; });
    f.setTransfer(0.0, 1.0, {0, 0, 0}, {1, 1, 1}, 0.05f, 0.9f);
    f.finish();
    camera.position = {-1, 0, 0};
    camera.lookAt = {0, 0, 0};
    camera.up = {0, 0, 1};
    camera.fovYDegrees = 30;
  }
  // The pixel's converged colour: I = int_0^4 (u/4) sigma(u/4) exp(-tau(u)) du / dx with
  // tau(u) = (s0 u + (s1 - s0) u^2 / 8) / dx; 5-point Gauss-Legendre on 400 panels (the
  // integrand is analytic: converged to ~1e-15).
  Rgba exact(double dx) const {
    static const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                 0.9061798459386640};
    static const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                 0.4786286704993665, 0.2369268850561891};
    auto tau = [&](double u) { return (s0 * u + (s1 - s0) * u * u / 8) / dx; };
    double I = 0;
    const int n = 400;
    for (int p = 0; p < n; ++p) {
      const double a = 4.0 * p / n, b = 4.0 * (p + 1) / n;
      for (int g = 0; g < 5; ++g) {
        const double u = 0.5 * (a + b) + 0.5 * (b - a) * xg[g];
        I += 0.5 * (b - a) * wg[g] * (u / 4) * (s0 + (s1 - s0) * u / 4) * std::exp(-tau(u)) / dx;
      }
    }
    const float c = float(I);
    return {c, c, c, float(1 - std::exp(-tau(4)))};
  }
  Image exactImage() const {
    const Camera cam(camera, f.settings.width, f.settings.height);
    Image img(f.settings.width, f.settings.height);
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        Vec3 o, d;
        cam.ray(x + 0.5, y + 0.5, o, d);
        img.at(x, y) = exact(d.x);
      }
    return img;
  }
};

// The random field's look: a table with four points (transparent at 0, and up to
// `transparentUpTo` when > 0) and an iso contour, gradient shading, one light.
void shadedIsoLook(SceneFixture& f, double transparentUpTo = 0) {
  TransferFunctionDesc d;
  d.points = {{0.0, {0.1f, 0.2f, 0.9f}, 0.0f},
              {0.4, {0.2f, 0.9f, 0.3f}, 0.3f},
              {0.7, {1.0f, 0.5f, 0.1f}, 0.1f},
              {1.0, {1.0f, 0.1f, 0.1f}, 0.8f}};
  if (transparentUpTo > 0) d.points.insert(d.points.begin() + 1, {transparentUpTo, {0.1f, 0.2f, 0.9f}, 0.0f});
  d.unitLength = 0.5;
  d.isoContours = {{0.55, {1.0f, 1.0f, 0.8f}, 0.6f, 0.05}};
  f.scene.transferFunction = TransferFunction(d);
  f.scene.volumeShading.enabled = true;
  f.scene.lighting.lights = {{normalize(Vec3{0.3, 0.5, -1}), {1, 1, 1}}};
  f.settings.terminationOpacity = 0.999f;
}

// A random trilinear field on a stretched grid, shading on, a table with four points and an iso
// contour: the truth is the reference integrator.
struct RandomField {
  SceneFixture f;
  CameraDesc camera;
  RandomField() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    f.setField(Lattice(stretched(0, 2, 9, 4.0), stretched(0, 2, 7, 0.3), stretched(0, 1.5, 6, 2.0)),
               [&](const Vec3&) { return u(rng); });
    shadedIsoLook(f);
    f.finish();
    camera.position = {-1.5, -2.0, 2.5};
    camera.lookAt = {1, 1, 0.75};
    camera.up = {0, 0, 1};
    camera.fovYDegrees = 45;
  }
};

TEST(RenderPixels, AreBitIdenticalToTheImage) {
  RandomField r;
  r.f.settings.width = 37;
  r.f.settings.height = 23;
  r.f.settings.step = 0.05;
  const Image img = renderImage(r.f.scene, r.camera, r.f.settings);
  const std::vector<PixelXY> px = {{0, 0}, {36, 22}, {17, 9}, {5, 20}, {17, 9}};
  const std::vector<Rgba> c = renderPixels(r.f.scene, r.camera, r.f.settings, px);
  ASSERT_EQ(c.size(), px.size());
  for (std::size_t i = 0; i < px.size(); ++i) EXPECT_EQ(c[i], img.at(px[i].x, px[i].y)) << i;
  EXPECT_THROW(renderPixels(r.f.scene, r.camera, r.f.settings, {{37, 0}}), RenderError);
}

TEST(ErrorEstimatePixels, OnePerBlockDeterministicAndInside) {
  EXPECT_EQ(errorEstimateStride(1280, 720), 10);
  EXPECT_EQ(errorEstimateStride(20, 20), 1);
  const auto a = errorEstimatePixels(1280, 720), b = errorEstimatePixels(1280, 720);
  ASSERT_EQ(a.size(), std::size_t(128 * 72));
  std::vector<int> perBlock(128 * 72, 0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    ASSERT_TRUE(a[i].x >= 0 && a[i].x < 1280 && a[i].y >= 0 && a[i].y < 720);
    ++perBlock[std::size_t(a[i].y / 10 * 128 + a[i].x / 10)];
  }
  for (int n : perBlock) EXPECT_EQ(n, 1);
  // Not the same place in every block (a fixed offset would alias with regular structure).
  int distinct = 0;
  for (std::size_t i = 1; i < a.size(); ++i)
    distinct += (a[i].x % 10 != a[0].x % 10) || (a[i].y % 10 != a[0].y % 10);
  EXPECT_GT(distinct, int(a.size()) / 2);
  // Edge blocks of an image that is not a multiple of the stride stay inside.
  for (const PixelXY& p : errorEstimatePixels(301, 299)) EXPECT_TRUE(p.x < 301 && p.y < 299);
}

TEST(ReferenceIntegrator, MatchesTheClosedForm) {
  LinearField s;
  s.f.settings.width = 16;
  s.f.settings.height = 16;
  const Image ref = reference::renderReference(s.f.scene, s.camera, s.f.settings);
  const Image exact = s.exactImage();
  for (std::size_t i = 0; i < ref.pixels.size(); ++i) {
    EXPECT_NEAR(ref.pixels[i].r, exact.pixels[i].r, 2e-7) << i;
    EXPECT_NEAR(ref.pixels[i].a, exact.pixels[i].a, 2e-7) << i;
  }
}

TEST(ReferenceIntegrator, StopsWhereTheRendererTerminates) {
  // Constant sigma and colour: I = c (1 - T_stop) exactly once the ray is stopped early.
  SceneFixture f;
  f.setField(Lattice(stretched(0, 4, 5, 3.0), {-1, 1}, {-1, 1}), [](const Vec3&) { return 0.5; });
  f.setTransfer(0.0, 1.0, {0.8f, 0.8f, 0.8f}, {0.8f, 0.8f, 0.8f}, 0.9f, 0.9f);
  f.settings.terminationOpacity = 0.99f;
  f.finish();
  const Rgba c = reference::traceReference(f.scene, f.settings, {-1, 0, 0}, {1, 0, 0}, 0);
  EXPECT_NEAR(c.a, 0.99, 1e-6);
  EXPECT_NEAR(c.r, 0.8 * 0.99, 1e-6);
}

// An iso shell that enters the ray's only cell by a sliver at its end: v = x on [0, 1], the
// contour at 1.015 with r = 0.02, so the shell |v - 1.015| <= 0.02 |grad v| covers x in
// [0.995, 1], the last 0.5 % of the segment, beyond the last Gauss-Legendre node of the panel
// and of both its halves. The integrator cuts its panels at the shell's edge and gets the
// optical depth of a brute-force midpoint sum; it returned 0 before (fig6's 3.1e-6 floor).
TEST(ReferenceIntegrator, SeesAShellThatEntersACellByASliver) {
  SceneFixture f;
  f.setField(Lattice({0, 1}, {-1, 1}, {-1, 1}), [](const Vec3& p) { return p.x; });
  TransferFunctionDesc d;
  d.points = {{0.0, {0, 0, 0}, 0.0f}, {2.0, {0, 0, 0}, 0.0f}};
  d.unitLength = 0.01;
  const IsoContour iso{1.015, {1, 1, 1}, 0.9f, 0.02};
  d.isoContours = {iso};
  f.scene.transferFunction = TransferFunction(d);
  f.settings.terminationOpacity = 1.0f;
  f.finish();
  const Rgba c = reference::traceReference(f.scene, f.settings, {-1, 0, 0}, {1, 0, 0}, 0);
  double tau = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = 0.99 + 0.01 * (i + 0.5) / n;
    const double a = TransferFunction::isoAlpha(iso, float(x), 1.0f);
    if (a > 0) tau += -std::log(1 - a) / d.unitLength * (0.01 / n);
  }
  ASSERT_GT(tau, 0.01);
  EXPECT_NEAR(-std::log(1 - double(c.a)), tau, 1e-5 * tau);
}

struct Rung {
  double step, estimated, truth;
  double estimatedMax, trueMax;  ///< the whole image's largest |error| (every pixel and channel)
};

std::vector<Rung> ladder(const SceneFixture& f, const CameraDesc& camera, const Image& truth,
                         const std::vector<double>& steps) {
  std::vector<Rung> out;
  for (double h : steps) {
    RenderSettings s = f.settings;
    s.step = h;
    const Image img = renderImage(f.scene, camera, s);
    const ErrorEstimate e = estimateError(f.scene, camera, s, img);
    double m = 0;
    for (std::size_t i = 0; i < img.pixels.size(); ++i) {
      const Rgba &p = img.pixels[i], &q = truth.pixels[i];
      m = std::max({m, std::abs(double(p.r) - q.r), std::abs(double(p.g) - q.g), std::abs(double(p.b) - q.b),
                    std::abs(double(p.a) - q.a)});
    }
    out.push_back({h, e.rmse, rmse(img, truth), e.maxAbs, m});
    std::printf(
        "step %-8g estimated RMSE %.3e  true %.3e  ratio %.3f | max %.3e true %.3e ratio %.3f  order %.2f  "
        "correlation %.2f\n",
        h, e.rmse, out.back().truth, e.rmse / out.back().truth, e.maxAbs, m, e.maxAbs / m, e.order,
        e.correlation);
  }
  return out;
}

// Every rung's estimated RMSE and max within a factor of 2 of the truth.
void expectWithinTwice(const std::vector<Rung>& rungs) {
  for (const Rung& g : rungs) {
    EXPECT_GT(g.estimated, 0.5 * g.truth) << "step " << g.step;
    EXPECT_LT(g.estimated, 2.0 * g.truth) << "step " << g.step;
    EXPECT_GT(g.estimatedMax, 0.5 * g.trueMax) << "step " << g.step;
    EXPECT_LT(g.estimatedMax, 2.0 * g.trueMax) << "step " << g.step;
  }
}

TEST(ErrorEstimate, WithinTwiceTheTrueErrorOverTwoDecadesOfStepClosedForm) {
  LinearField s;
  s.f.settings.width = 96;
  s.f.settings.height = 96;
  const Image truth = s.exactImage();
  expectWithinTwice(ladder(s.f, s.camera, truth, {0.8, 0.4, 0.2, 0.1, 0.05, 0.025, 0.0125, 0.008}));
}

TEST(ErrorEstimate, WithinTwiceTheTrueErrorOverTwoDecadesOfStepAgainstTheReference) {
  RandomField r;
  r.f.settings.width = 96;
  r.f.settings.height = 72;
  const Image truth = reference::renderReference(r.f.scene, r.camera, r.f.settings);
  expectWithinTwice(ladder(r.f, r.camera, truth, {0.4, 0.2, 0.1, 0.05, 0.025, 0.0125, 0.004}));
}

// At a production stride (8 at 320x240) the largest errors, in clusters of a few pixels on the
// iso contour's rims, fall between the subset's pixels; stage 3's search finds them, and the
// whole image's max is within 2x over the same two decades. Stage 2 alone refines a few blocks.
TEST(ErrorEstimate, TheLargestErrorIsFoundAtAProductionStride) {
  RandomField r;
  r.f.settings.width = 320;
  r.f.settings.height = 240;
  ASSERT_EQ(errorEstimateStride(320, 240), 8);
  reference::ReferenceOptions coarser;  // 1e-7 per panel: far below the finest rung's 1e-3 max
  coarser.tolerance = 1e-7;
  const Image truth = reference::renderReference(r.f.scene, r.camera, r.f.settings, coarser);
  expectWithinTwice(ladder(r.f, r.camera, truth, {0.4, 0.2, 0.1, 0.05, 0.025, 0.0125, 0.004}));
}

// The first stage traced with the frame (SideRender, tile by tile) changes neither the image nor
// the estimate: the same values, bit for bit, at any tile size and thread count.
// A volume that shows in a small part of a production-size image: the random field seen from
// `distance` times as far. With the image's stride (8) its footprint would hold a dozen subset
// pixels; the footprint's own stride puts about kFootprintPixels there, and the estimate stays
// within 2x of the reference's truth over two decades of step. The subset lies in the footprint,
// and the pixels outside it are not rendered.
void smallVolumeLadder(double distance, int expectedStride) {
  RandomField r;
  r.f.settings.width = 320;
  r.f.settings.height = 240;
  r.camera.position = r.camera.lookAt + (r.camera.position - r.camera.lookAt) * distance;
  r.f.scene.bricks = makeBrickTable(r.f.scene, r.f.settings);
  const Footprint fp = volumeFootprint(r.f.scene, Camera(r.camera, 320, 240), 320, 240);
  ASSERT_LT(fp.area(), 0.1 * 320 * 240);
  ASSERT_EQ(errorEstimateStride(320, 240), 8);
  const int s = errorEstimateStride(320, 240, fp);
  EXPECT_EQ(s, expectedStride);
  const std::vector<PixelXY> px = errorEstimatePixels(320, 240, fp);
  EXPECT_GE(px.size(), std::size_t(std::min(fp.area(), double(kFootprintPixels))));
  for (const PixelXY& p : px) {
    EXPECT_TRUE(fp.meets({p.x / s * s, p.y / s * s, p.x / s * s + s, p.y / s * s + s}))  // its block
        << p.x << "," << p.y;
  }
  reference::ReferenceOptions coarser;
  coarser.tolerance = 1e-7;
  const Image truth = reference::renderReference(r.f.scene, r.camera, r.f.settings, coarser);
  expectWithinTwice(ladder(r.f, r.camera, truth, {0.4, 0.2, 0.1, 0.05, 0.025, 0.0125, 0.004}));
}

TEST(ErrorEstimate, WithinTwiceTheTrueErrorOfAVolumeAFewDozenPixelsWide) { smallVolumeLadder(7.0, 1); }
TEST(ErrorEstimate, WithinTwiceTheTrueErrorOfAVolumeAHundredPixelsWide) { smallVolumeLadder(2.5, 4); }

// Two small shaded blobs with an iso contour in opposite corners of a 20^3 box, a dozen pixels
// each at 320x240. The rectangle around the visible bricks' box is 112x112 pixels, whose stride
// (7) put two or three subset pixels on each blob: the estimate was 0.20-0.34 of the truth from
// step 0.2 down. The footprint as the union of the coarse blocks' visible boxes is the blobs'
// patches, its stride 2, and the estimate is within 2x of the reference's truth.
TEST(ErrorEstimate, WithinTwiceTheTrueErrorOfTwoSmallBlobsFarApart) {
  SceneFixture f;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  double ph[3];
  for (double& p : ph) p = 3 * u(rng);
  const Vec3 c1{2.5, 2.5, 2.5}, c2{17.0, 16.5, 17.5};
  f.setField(Lattice(stretched(0, 20, 80, 1.0), stretched(0, 20, 80, 1.0), stretched(0, 20, 80, 1.0)),
             [&](const Vec3& p) {
               const double ripple = 0.75 + 0.25 * std::sin(3 * p.x + ph[0]) * std::cos(2.5 * p.y + ph[1]) *
                                                std::sin(2 * p.z + ph[2]);
               const Vec3 d1 = p - c1, d2 = p - c2;
               return 1.4 * (std::exp(-dot(d1, d1) / 0.6) + std::exp(-dot(d2, d2) / 0.6)) * ripple;
             });
  shadedIsoLook(f, 0.05);  // transparent below 0.05: the blobs' tails are empty space
  f.finish();
  f.scene.bricks = makeBrickTable(f.scene, f.settings);
  CameraDesc camera;
  camera.position = {10, -60, 10};
  camera.lookAt = {10, 10, 10};
  camera.up = {0, 0, 1};
  camera.fovYDegrees = 40;
  f.settings.width = 320;
  f.settings.height = 240;
  const Footprint fp = volumeFootprint(f.scene, Camera(camera, 320, 240), 320, 240);
  ASSERT_LT(fp.area(), 0.2 * fp.bounds().area()) << "two patches";
  EXPECT_LE(errorEstimateStride(320, 240, fp), 2);
  reference::ReferenceOptions coarser;
  coarser.tolerance = 1e-7;
  const Image truth = reference::renderReference(f.scene, camera, f.settings, coarser);
  expectWithinTwice(ladder(f, camera, truth, {0.4, 0.2, 0.1, 0.05, 0.025, 0.0125}));
}

TEST(ErrorEstimate, ExactAndFreeWhenTheVolumeIsOutOfView) {
  RandomField r;
  r.f.settings.width = 64;
  r.f.settings.height = 48;
  r.f.settings.step = 0.05;
  r.f.scene.bricks = makeBrickTable(r.f.scene, r.f.settings);
  r.camera.lookAt = r.camera.position * 2.0 - r.camera.lookAt;  // turned around
  EXPECT_TRUE(errorEstimateSide(r.f.scene, r.camera, r.f.settings).pixels.empty());
  const Image img = renderImage(r.f.scene, r.camera, r.f.settings);
  const ErrorEstimate e = estimateError(r.f.scene, r.camera, r.f.settings, img);
  EXPECT_TRUE(e.valid);
  EXPECT_EQ(e.rmse, 0.0);
  EXPECT_EQ(e.samples, 0u);
  EXPECT_EQ(e.pixels, 0);
}

TEST(ErrorEstimate, StageOneTracedWithTheFrameChangesNothing) {
  RandomField r;
  r.f.settings.width = 96;
  r.f.settings.height = 72;
  r.f.settings.step = 0.05;
  const Image plain = renderImage(r.f.scene, r.camera, r.f.settings);
  const ErrorEstimate alone = estimateError(r.f.scene, r.camera, r.f.settings, plain);
  ASSERT_GT(alone.rmse, 0.0);
  for (const int threads : {1, 2})
    for (const int tile : {16, 5}) {
      RenderSettings s = r.f.settings;
      s.threads = threads;
      s.tileSize = tile;
      SideRender side = errorEstimateSide(r.f.scene, r.camera, s);
      ASSERT_EQ(side.steps.size(), 2u);
      ASSERT_FALSE(side.pixels.empty());
      RenderStats withSide, without;
      const Image img = renderImage(r.f.scene, r.camera, s, &withSide, {}, &side);
      renderImage(r.f.scene, r.camera, s, &without);
      EXPECT_EQ(withSide.samples, without.samples) << "the side render's samples are its own";
      EXPECT_GT(side.samples, 0u);
      for (std::size_t i = 0; i < img.pixels.size(); ++i)
        ASSERT_EQ(img.pixels[i], plain.pixels[i]) << "pixel " << i;
      for (std::size_t k = 0; k < side.steps.size(); ++k) {
        RenderSettings at = s;
        at.step = side.steps[k];
        at.thinStep = s.step;  // the side render cuts the frame's thin cells
        const std::vector<Rgba> direct = renderPixels(r.f.scene, r.camera, at, side.pixels);
        for (std::size_t i = 0; i < direct.size(); ++i)
          ASSERT_EQ(side.values[k][i], direct[i]) << "step " << side.steps[k] << " pixel " << i;
      }
      const ErrorEstimate fused = estimateError(r.f.scene, r.camera, s, img, side);
      EXPECT_EQ(fused.rmse, alone.rmse) << threads << " threads, tile " << tile;
      EXPECT_EQ(fused.maxAbs, alone.maxAbs);
      EXPECT_EQ(fused.order, alone.order);
      EXPECT_EQ(fused.correlation, alone.correlation);
      EXPECT_EQ(fused.pixels, alone.pixels);
      EXPECT_EQ(fused.refinedBlocks, alone.refinedBlocks);
      EXPECT_EQ(fused.samples, alone.samples);
    }
}

// Stage 2 renders its blocks a batch at a time and takes them by the budget as one at a time
// would: the estimate is the same to the bit; only the samples spent in vain past the budget
// differ. The sizes and steps make the sample budget, not the pixel cap, end stage 2 after
// several blocks (checked), so a batch taken whole would refine more blocks.
TEST(ErrorEstimate, StageTwoInBatchesTakesTheBlocksOneAtATimeWould) {
  RandomField r;
  int budgetBound = 0;
  for (const auto& [w, hgt] : {std::pair{160, 120}, std::pair{320, 240}})
    for (const double step : {0.1, 0.04, 0.015}) {
      RenderSettings s = r.f.settings;
      s.width = w;
      s.height = hgt;
      s.step = step;
      const Image img = renderImage(r.f.scene, r.camera, s);
      s.error.refineBatch = 1;
      const ErrorEstimate one = estimateError(r.f.scene, r.camera, s, img);
      ASSERT_GT(one.rmse, 0.0);
      for (const int batch : {0, 3, 64}) {
        s.error.refineBatch = batch;
        const ErrorEstimate e = estimateError(r.f.scene, r.camera, s, img);
        const std::string at = std::to_string(w) + "x" + std::to_string(hgt) + " step " +
                               std::to_string(step) + " batch " + std::to_string(batch);
        EXPECT_EQ(e.refinedBlocks, one.refinedBlocks) << at;
        EXPECT_EQ(e.pixels, one.pixels) << at;
        EXPECT_EQ(e.rmse, one.rmse) << at;
        EXPECT_EQ(e.maxAbs, one.maxAbs) << at;
        EXPECT_EQ(e.order, one.order) << at;
        EXPECT_EQ(e.correlation, one.correlation) << at;
        EXPECT_EQ(e.searchPixels, one.searchPixels) << at;
        EXPECT_EQ(e.confirmPixels, one.confirmPixels) << at;
        EXPECT_GE(e.samples, one.samples) << at << ": the blocks past the budget cost samples too";
      }
      // The pixel cap (kRefinePixels of the image's blocks) was not what ended stage 2.
      const int stride = errorEstimateStride(w, hgt);
      const double blocks = std::ceil(double(w) / stride) * std::ceil(double(hgt) / stride);
      if (one.refinedBlocks >= 2 &&
          one.refinedBlocks < int(std::ceil(kRefinePixels * blocks / double(stride * stride - 1))))
        ++budgetBound;
    }
  EXPECT_GE(budgetBound, 3) << "too few cases where the sample budget ends stage 2";
}

// A 16x16 camera looking along +x from `position` (towards x = `toX` on the same y, z), and the
// volume samples of every one of its pixels at `step` (thinStep 0: the step's own thin cells).
CameraDesc alongX(const Vec3& position, double toX, double fovYDegrees) {
  CameraDesc cam;
  cam.position = position;
  cam.lookAt = {toX, position.y, position.z};
  cam.up = {0, 0, 1};
  cam.fovYDegrees = fovYDegrees;
  return cam;
}
double samplesOfEveryPixel(const SceneFixture& f, const CameraDesc& cam, double step, double thinStep = 0) {
  RenderSettings s = f.settings;
  s.width = s.height = 16;
  s.step = step;
  s.thinStep = thinStep;
  RenderStats st;
  renderPixels(f.scene, cam, s, errorEstimatePixels(16, 16), &st);  // every pixel at this size
  return double(st.samples);
}

// RenderSettings::thinStep: the estimate's 2h level cuts the faces of the frame's thin cells,
// not of those thinner than 2h. Along x, 24 cells 1.5 wide, then 25 cells 4 wide (the median:
// the default step is 2). At the frame's step 1 no cell is thin; at step 2 the 1.5-wide ones
// are (narrower than the step and than the default step), and each adds samples of its own.
TEST(ErrorEstimate, TheLevelsCutTheFacesOfTheFramesThinCells) {
  std::vector<double> x = {0};
  for (int i = 0; i < 24; ++i) x.push_back(x.back() + 1.5);
  for (int i = 0; i < 25; ++i) x.push_back(x.back() + 4.0);
  SceneFixture f;
  f.setField(Lattice(x, {0, 4, 8}, {0, 4, 8}),
             [](const Vec3& p) { return 0.5 + 0.4 * std::sin(0.3 * p.x) * std::cos(0.3 * (p.y + p.z)); });
  f.setTransfer(0.0, 1.0, {0.2f, 0.4f, 0.9f}, {1, 0.6f, 0.1f}, 0.001f, 0.005f);
  f.finish();
  ASSERT_DOUBLE_EQ(defaultStep(*f.scene.volume), 2.0);
  f.settings.width = 16;
  f.settings.height = 16;
  f.settings.step = 1.0;
  const CameraDesc cam = alongX({-3, 4, 4}, 80, 2);
  ASSERT_EQ(errorEstimatePixels(16, 16).size(), 256u);
  const double atH = samplesOfEveryPixel(f, cam, 1.0), at2h = samplesOfEveryPixel(f, cam, 2.0),
               at2hThinH = samplesOfEveryPixel(f, cam, 2.0, 1.0);
  // A ray crosses 36 units of 1.5-wide cells and 100 of 4-wide ones: 136 samples at step 1, 68
  // at step 2 on the step lattice alone, and ~1.75 per thin cell (42) + 50 with their faces cut.
  EXPECT_GT(at2h, 0.62 * atH) << "the faces of the 1.5-wide cells are cut at step 2";
  EXPECT_LT(at2hThinH, 0.55 * atH) << "only the step lattice at step 2 with the faces of cells < 1";
  EXPECT_GT(at2hThinH, 0.45 * atH);
  const Image img = renderImage(f.scene, cam, f.settings);
  const ErrorEstimate e = estimateError(f.scene, cam, f.settings, img);
  // Stage 1 is every pixel here (16x16: stride 1, no stage 2 or 3); stage 4's pixels at h/4 are
  // counted apart.
  EXPECT_NEAR(double(e.samples - e.confirmSamples), samplesOfEveryPixel(f, cam, 0.5, 1.0) + at2hThinH, 1.0)
      << "the estimate's levels use the frame's thin cells";
  EXPECT_GT(e.confirmPixels, 0);
  EXPECT_GT(e.confirmSamples, 0u);
}

// Cells at least as wide as the default step (half the median cell) are never thin: a step
// coarser than the default samples a uniform grid on the step lattice alone, half the samples
// at twice the step, instead of one per cell face.
TEST(ErrorEstimate, OrdinaryCellsAreNotCutAtStepsAboveTheDefault) {
  SceneFixture f;
  f.setField(Lattice(stretched(0, 32, 32, 1.0), stretched(0, 4, 4, 1.0), stretched(0, 4, 4, 1.0)),
             [](const Vec3& p) { return 0.5 + 0.4 * std::sin(p.x) * std::cos(p.y + p.z); });
  f.setTransfer(0.0, 1.0, {0.2f, 0.4f, 0.9f}, {1, 0.6f, 0.1f}, 0.001f, 0.005f);
  f.finish();
  ASSERT_DOUBLE_EQ(defaultStep(*f.scene.volume), 0.5);
  const CameraDesc cam = alongX({-3, 2, 2}, 16, 4);
  const double at1 = samplesOfEveryPixel(f, cam, 1.0), at2 = samplesOfEveryPixel(f, cam, 2.0),
               at4 = samplesOfEveryPixel(f, cam, 4.0);
  // A ray crosses 32 cells in 4 bricks: ~32 pieces at step 1, ~16 at step 2, ~8 at step 4 (the
  // step lattice alone: seamless bricks are not cut at their faces); cut at every cell face, 32
  // or more at each step.
  EXPECT_LT(at2, 0.6 * at1);
  EXPECT_LT(at4, 0.36 * at1);
  EXPECT_GT(at4, 0.25 * at1);
}

TEST(ErrorEstimate, AStageOneOfAnotherStepIsRefused) {
  RandomField r;
  r.f.settings.width = 32;
  r.f.settings.height = 24;
  r.f.settings.step = 0.05;
  SideRender side = errorEstimateSide(r.f.scene, r.camera, r.f.settings);
  const Image img = renderImage(r.f.scene, r.camera, r.f.settings, nullptr, {}, &side);
  RenderSettings other = r.f.settings;
  other.step = 0.1;
  EXPECT_THROW(estimateError(r.f.scene, r.camera, other, img, side), RenderError);
}

TEST(ErrorEstimate, ExactWithoutAVisibleVolume) {
  SceneFixture f;
  f.surfaces.addObject(sheetX(1.0, -3, 3, -3, 3), flatMaterial({0.5f, 0.5f, 0.5f}), false, "sheet");
  f.finish();
  f.settings.width = 8;
  f.settings.height = 8;
  CameraDesc cam;
  cam.position = {-2, 0, 0};
  const Image img = renderImage(f.scene, cam, f.settings);
  const ErrorEstimate e = estimateError(f.scene, cam, f.settings, img);
  EXPECT_TRUE(e.valid);
  EXPECT_EQ(e.rmse, 0.0);
  EXPECT_EQ(e.pixels, 0);
}

void expectTargetMet(const SceneFixture& f, const CameraDesc& camera, const Image& truth,
                     ErrorMetric metric) {
  for (double E : {1e-2, 1e-3, 1e-4}) {
    RenderSettings s = f.settings;
    s.error.targetError = E;
    s.error.metric = metric;
    const StepChoiceResult c = chooseStep(f.scene, camera, s);
    s.step = c.step;
    const Image img = renderImage(f.scene, camera, s);
    double trueError = rmse(img, truth);
    if (metric == ErrorMetric::Max) {
      trueError = 0;
      for (std::size_t i = 0; i < img.pixels.size(); ++i) {
        const Rgba &p = img.pixels[i], &q = truth.pixels[i];
        trueError = std::max({trueError, double(std::abs(p.r - q.r)), double(std::abs(p.g - q.g)),
                              double(std::abs(p.b - q.b)), double(std::abs(p.a - q.a))});
      }
    }
    std::printf("target %.0e: step %.4g in %d trials, estimate %.3e, true %.3e\n", E, c.step, c.trials,
                metric == ErrorMetric::Rmse ? c.estimate.rmse : c.estimate.maxAbs, trueError);
    EXPECT_LE(trueError, E) << "target " << E;
    EXPECT_GE(trueError, E / 8) << "target " << E << ": wastefully fine";
    // The chosen step's estimate is within the margin: at most E/2 (the true error is then at
    // most E wherever the estimate is within 2x of it).
    EXPECT_LE(metric == ErrorMetric::Rmse ? c.estimate.rmse : c.estimate.maxAbs, E / kTargetMargin)
        << "target " << E;
  }
}

TEST(TargetError, MeetsRmseTargetsClosedForm) {
  LinearField s;
  s.f.settings.width = 64;
  s.f.settings.height = 64;
  s.f.settings.step = 0.1;
  expectTargetMet(s.f, s.camera, s.exactImage(), ErrorMetric::Rmse);
}

TEST(TargetError, MeetsMaxTargetsWhereTheSubsetIsEveryPixel) {
  // 32x32: the estimate's subset is every pixel, so its max is the image's max.
  RandomField r;
  r.f.settings.width = 32;
  r.f.settings.height = 32;
  r.f.settings.step = 0.05;
  ASSERT_EQ(errorEstimatePixels(32, 32).size(), 1024u);
  expectTargetMet(r.f, r.camera, reference::renderReference(r.f.scene, r.camera, r.f.settings),
                  ErrorMetric::Max);
}

TEST(TargetError, MeetsRmseTargetsAgainstTheReference) {
  RandomField r;
  r.f.settings.width = 64;
  r.f.settings.height = 48;
  r.f.settings.step = 0.05;
  expectTargetMet(r.f, r.camera, reference::renderReference(r.f.scene, r.camera, r.f.settings),
                  ErrorMetric::Rmse);
}

TEST(TargetError, UnmeetableTargetIsAMessageNotAHang) {
  RandomField r;
  r.f.settings.width = 32;
  r.f.settings.height = 24;
  r.f.settings.step = 0.05;
  r.f.settings.error.targetError = 1e-12;
  r.f.settings.error.sampleBudget = 8;
  try {
    chooseStep(r.f.scene, r.camera, r.f.settings);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("render.target_error 1e-12 (rmse) cannot be met within render.sample_budget 8"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("finest allowed is 0.00625"), std::string::npos) << what;
  }
}

// render.max_samples bounds every step the search tries, not only the start: with a bound that
// allows the base step but not the step the target needs, the search stays at or above the
// finest step the bound allows, and says so naming render.max_samples.
TEST(TargetError, MaxSamplesBoundsEveryStepTried) {
  RandomField r;
  r.f.settings.width = 32;
  r.f.settings.height = 24;
  r.f.settings.step = 0.05;
  r.f.settings.error.targetError = 1e-4;
  // Unbounded, the target needs a step finer than the base.
  const StepChoiceResult free = chooseStep(r.f.scene, r.camera, r.f.settings);
  ASSERT_LT(free.step, 0.05);
  RenderSettings bounded = r.f.settings;
  bounded.step = 0.05;
  bounded.maxSamples = estimateWork(*r.f.scene.volume, bounded, 1).samplesPerFrame * 1.01;
  try {
    const StepChoiceResult c = chooseStep(r.f.scene, r.camera, bounded);
    FAIL() << "chose step " << c.step << ", finer than the bound allows (" << free.step << " unbounded)";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot be met within render.max_samples"), std::string::npos) << what;
    EXPECT_NE(what.find("render.sample_budget"), std::string::npos) << what;
  }
  // A looser target the bound allows is met at a step the bound accepts, for two views too.
  for (const int views : {1, 2}) {
    RenderSettings loose = bounded;
    loose.maxSamples = estimateWork(*r.f.scene.volume, bounded, views).samplesPerFrame * 1.01;
    loose.error.targetError = 1e-2;
    const StepChoiceResult c = chooseStep(r.f.scene, r.camera, loose, 0, views);
    RenderSettings at = loose;
    at.step = c.step;
    at.stepScale = 1;
    EXPECT_LE(estimateWork(*r.f.scene.volume, at, views).samplesPerFrame, loose.maxSamples) << c.step;
  }
  // Even the coarsest step the search may take over the bound: refused at once.
  RenderSettings tiny = bounded;
  tiny.maxSamples = 10;
  try {
    chooseStep(r.f.scene, r.camera, tiny);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("above render.max_samples 10"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace voxsurf::test
