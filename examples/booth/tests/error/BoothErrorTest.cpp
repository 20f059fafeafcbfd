// The per-frame error estimate and render.target_error on the paper's booth figures 6-8, small:
// against the independent reference integrator (tests/reference) on each figure's volume (its
// transfer function, iso contours, shading, lighting and camera; the integrator has no surfaces),
// and against the bench's converged reference (the same figure at step h/64) with the meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/AnimationPlan.h"
#include "pipeline/FramePreparation.h"
#include "pipeline/SceneFrameSource.h"
#include "reference/ReferenceIntegrator.h"
#include "render/ErrorEstimate.h"
#include "render/RayIntegrator.h"
#include "scene/SceneLoader.h"

namespace voxsurf {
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

// One booth figure, loaded through the route every render takes, at a small size; `withMeshes`
// false keeps only its volume (what the reference integrator can integrate).
struct Figure {
  Scene scene;
  AnimationPlan plan;
  std::unique_ptr<SceneFrameSource> source;
  std::unique_ptr<PreparedFrame> frame;
  SurfaceSet none;
  SurfaceAccel noAccel;
  RenderScene rs;
  RenderSettings settings;
  CameraDesc camera;
  double h = 0;  ///< the figure's step

  Figure(const std::string& name, bool withMeshes, int width = 96, int height = 54) {
    const std::filesystem::path file = std::filesystem::path(VOXSURF_BOOTH_DIR) / (name + ".yaml");
    scene = loadScene(file);
    plan = makePlan(scene, {});
    source = std::make_unique<SceneFrameSource>(scene, plan, FrameSink::Discard);
    frame = prepareFrame(*source, plan.jobs.front());
    rs = frame->scene;
    settings = scene.settings;
    settings.width = width;
    settings.height = height;
    if (!withMeshes) {
      noAccel = SurfaceAccel::build(&frame->volume->lattice(), none, settings.indexBuilder);
      rs.surfaces = &none;
      rs.accel = &noAccel;
      rs.bricks = makeBrickTable(rs, settings);
    }
    camera = plan.jobs.front().views.front().camera;
    h = settings.step > 0 ? settings.step : defaultStep(*frame->volume);
  }
  Image render(double step) const {
    RenderSettings s = settings;
    s.step = step;
    return renderImage(rs, camera, s);
  }
};

double maxAbs(const Image& a, const Image& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const Rgba &p = a.pixels[i], &q = b.pixels[i];
    m = std::max({m, std::abs(double(p.r) - q.r), std::abs(double(p.g) - q.g), std::abs(double(p.b) - q.b),
                  std::abs(double(p.a) - q.a)});
  }
  return m;
}

const std::vector<double> kFourHToHOver25 = {4.0, 2.0, 1.0, 0.5, 0.25, 0.1, 0.04};  // two decades

// Both the RMSE and the whole image's largest |error| (every pixel, not only the sampled ones)
// are estimated within a factor of 2 at every rung. `floor` is the part of the "true" error that
// no step removes (the reference integrator's limit against the renderer's, measured by the
// caller; 0 against the renderer's own converged image): it must stay below half the true error,
// so the rung measures the step's error, not the floor.
void expectEstimateWithinTwice(const Figure& f, const Image& truth, const std::vector<double>& factors,
                               double floor = 0) {
  for (const double k : factors) {
    RenderSettings s = f.settings;
    s.step = k * f.h;
    const Image img = renderImage(f.rs, f.camera, s);
    const ErrorEstimate e = estimateError(f.rs, f.camera, s, img);
    const double t = rmse(img, truth), m = maxAbs(img, truth);
    std::printf(
        "step %-10.4g RMSE estimated %.3e true %.3e ratio %.2f | max estimated %.3e true %.3e ratio %.2f "
        "(order %.2f, correlation %.2f, %d blocks refined)\n",
        s.step, e.rmse, t, e.rmse / t, e.maxAbs, m, e.maxAbs / m, e.order, e.correlation, e.refinedBlocks);
    EXPECT_LT(floor, 0.5 * t) << "step " << s.step;
    EXPECT_GT(e.rmse, 0.5 * t) << "step " << s.step;
    EXPECT_LT(e.rmse, 2.0 * t) << "step " << s.step;
    EXPECT_GT(e.maxAbs, 0.5 * m) << "step " << s.step;
    // Without stage 4 (the max confirmed at h/4) fig6 with its meshes at h/10 overestimated its
    // max 2.5x: a pixel whose h/2 value is worse than its h value.
    EXPECT_LT(e.maxAbs, 2.0 * m) << "step " << s.step;
  }
}

class BoothVolume : public ::testing::TestWithParam<const char*> {};

TEST_P(BoothVolume, EstimateIsWithinTwiceTheReferenceIntegratorsError) {
  const Figure f(GetParam(), false);
  const Image exact = reference::renderReference(f.rs, f.camera, f.settings);
  // The renderer's limit is the integrator's: at h/200 the two differ by the step's own error
  // (fig6 1.8e-8 RMSE, against 8e-8 between h/100 and h/200). Before the integrator cut its
  // panels at the iso shells' edges it missed shells entering a panel by a sliver, a floor of
  // 3.1e-6 on fig6 that confined its ladder to 16 h .. h/6.25; the floor check stays.
  const double floor = rmse(f.render(f.h / 200), exact);
  std::printf("%s: the renderer at h/200 against the integrator: RMSE %.3e\n", GetParam(), floor);
  expectEstimateWithinTwice(f, exact, kFourHToHOver25, floor);
}

// fig7's volume is fig6's (only its meshes differ).
INSTANTIATE_TEST_SUITE_P(Figures, BoothVolume, ::testing::Values("fig6", "fig8"));

class BoothFigure : public ::testing::TestWithParam<const char*> {};

TEST_P(BoothFigure, EstimateIsWithinTwiceTheConvergedReferencesError) {
  const Figure f(GetParam(), true);
  expectEstimateWithinTwice(f, f.render(f.h / 64), kFourHToHOver25);
}

INSTANTIATE_TEST_SUITE_P(Figures, BoothFigure, ::testing::Values("fig6", "fig7", "fig8"));

// render.target_error reaches a true error in [E/8, E] for E = 1e-2, 1e-3, 1e-4. Where even the
// coarsest step chooseStep may take (stepSearchRange) has a true error below E/8, no step can
// reach [E/8, E]: `unreachableAllowed` scenes must then return that coarsest step, and the test
// checks the property itself (the true error there is below E/8) instead of skipping.
void expectTargets(const Figure& f, const Image& truth, std::initializer_list<double> targets,
                   ErrorMetric metric = ErrorMetric::Rmse, bool unreachableAllowed = false) {
  auto trueError = [&](const Image& img) {
    return metric == ErrorMetric::Rmse ? rmse(img, truth) : maxAbs(img, truth);
  };
  for (const double E : targets) {
    RenderSettings s = f.settings;
    s.error.targetError = E;
    s.error.metric = metric;
    const StepChoiceResult c = chooseStep(f.rs, f.camera, s);
    const double t = trueError(f.render(c.step));
    std::printf("target %.0e (%s): step %.4g (%d trials), estimate %.3e, true %.3e\n", E,
                metric == ErrorMetric::Rmse ? "rmse" : "max", c.step, c.trials,
                metric == ErrorMetric::Rmse ? c.estimate.rmse : c.estimate.maxAbs, t);
    EXPECT_LE(t, E) << "target " << E;
    EXPECT_LE(metric == ErrorMetric::Rmse ? c.estimate.rmse : c.estimate.maxAbs, E / kTargetMargin)
        << "target " << E << ": the chosen step's estimate is within the margin";
    if (unreachableAllowed && t < E / 8) {
      const double coarsest = stepSearchRange(f.rs, s).second;
      const double tc = trueError(f.render(coarsest));
      std::printf("  unreachable from below: at the coarsest step %.4g the true error is %.3e < E/8\n",
                  coarsest, tc);
      EXPECT_EQ(c.step, coarsest) << "target " << E;
      EXPECT_LT(tc, E / 8) << "target " << E;
    } else {
      EXPECT_GE(t, E / 8) << "target " << E << ": wastefully fine";
    }
  }
}

TEST(BoothTargetError, MeetsEachTargetAgainstTheReferenceIntegrator) {
  const Figure f6("fig6", false);
  expectTargets(f6, reference::renderReference(f6.rs, f6.camera, f6.settings), {1e-2, 1e-3, 1e-4});
}

TEST(BoothTargetError, MeetsEachTargetWithTheMeshes) {
  for (const char* name : {"fig6", "fig7"}) {
    const Figure f(name, true);
    expectTargets(f, f.render(f.h / 64), {1e-2, 1e-3, 1e-4});
  }
}

TEST(BoothTargetError, MeetsEachMaxTargetWithTheMeshes) {
  for (const char* name : {"fig6", "fig7"}) {
    const Figure f(name, true);
    expectTargets(f, f.render(f.h / 64), {1e-2, 1e-3, 1e-4}, ErrorMetric::Max);
  }
}

// fig8's volume is a faint haze: its RMSE stays below 1e-3 / 8 at every step up to the coarsest
// allowed (1.2e-4 at 0.6, 96x54), so the RMSE targets 1e-2 and 1e-3 are met there and are
// unreachable from below (checked); 1e-4 and the max targets are reached in [E/8, E].
TEST(BoothTargetError, Fig8MeetsEachTarget) {
  const Figure f("fig8", true);
  const Image truth = f.render(f.h / 64);
  expectTargets(f, truth, {1e-2, 1e-3, 1e-4}, ErrorMetric::Rmse, true);
  expectTargets(f, truth, {1e-2, 1e-3, 1e-4}, ErrorMetric::Max, true);
}

}  // namespace
}  // namespace voxsurf
