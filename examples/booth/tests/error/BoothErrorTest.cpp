// The per-frame error estimate and render.target_error on the paper's booth figures 6-8, small:
// against the independent reference integrator (tests/reference) on each figure's volume (its
// transfer function, iso contours, shading, lighting and camera; the integrator has no surfaces),
// and against the bench's converged reference (the same figure at step h/32) with the meshes.
#include <gtest/gtest.h>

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

const std::vector<double> kFourHToHOver25 = {4.0, 2.0, 1.0, 0.5, 0.25, 0.1, 0.04};  // two decades
const std::vector<double> kTwoHToHOver50 = {2.0, 1.0, 0.5, 0.25, 0.1, 0.04, 0.02};

void expectEstimateWithinTwice(const Figure& f, const Image& truth, const std::vector<double>& factors) {
  for (const double k : factors) {
    RenderSettings s = f.settings;
    s.step = k * f.h;
    const Image img = renderImage(f.rs, f.camera, s);
    const ErrorEstimate e = estimateError(f.rs, f.camera, s, img);
    const double t = rmse(img, truth);
    std::printf("step %-10.4g estimated %.3e  true %.3e  ratio %.2f  (order %.2f, correlation %.2f)\n",
                s.step, e.rmse, t, e.rmse / t, e.order, e.correlation);
    EXPECT_GT(e.rmse, 0.5 * t) << "step " << s.step;
    EXPECT_LT(e.rmse, 2.0 * t) << "step " << s.step;
  }
}

class BoothVolume : public ::testing::TestWithParam<const char*> {};

TEST_P(BoothVolume, EstimateIsWithinTwiceTheReferenceIntegratorsError) {
  const Figure f(GetParam(), false);
  expectEstimateWithinTwice(f, reference::renderReference(f.rs, f.camera, f.settings), kFourHToHOver25);
}

// fig7's volume is fig6's (only its meshes differ).
INSTANTIATE_TEST_SUITE_P(Figures, BoothVolume, ::testing::Values("fig6", "fig8"));

class BoothFigure : public ::testing::TestWithParam<const char*> {};

TEST_P(BoothFigure, EstimateIsWithinTwiceTheConvergedReferencesError) {
  const Figure f(GetParam(), true);
  // fig8 at 4 h (0.116, two median cells per step) is pre-asymptotic with its colour-mapped
  // table: the estimate is 0.48 of the true error there (docs/benchmarks.md); its two decades
  // start at 2 h.
  expectEstimateWithinTwice(f, f.render(f.h / 64),
                            GetParam() == std::string("fig8") ? kTwoHToHOver50 : kFourHToHOver25);
}

INSTANTIATE_TEST_SUITE_P(Figures, BoothFigure, ::testing::Values("fig6", "fig7", "fig8"));

// render.target_error reaches a true error in [E/8, E] for E = 1e-2, 1e-3, 1e-4 (fig8 is left
// out: its error is below 3e-5 even at 16 h, so 1e-2 and 1e-3 are met by the coarsest step
// allowed and cannot be >= E/8).
void expectTargets(const Figure& f, const Image& truth, std::initializer_list<double> targets) {
  for (const double E : targets) {
    RenderSettings s = f.settings;
    s.error.targetError = E;
    const StepChoiceResult c = chooseStep(f.rs, f.camera, s);
    const double t = rmse(f.render(c.step), truth);
    std::printf("target %.0e: step %.4g (%d trials), estimate %.3e, true %.3e\n", E, c.step, c.trials,
                c.estimate.rmse, t);
    EXPECT_LE(t, E) << "target " << E;
    EXPECT_GE(t, E / 8) << "target " << E << ": wastefully fine";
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

}  // namespace
}  // namespace voxsurf
