#pragma once
// voxsurf_bench --error: how well each frame's own error estimate (render/ErrorEstimate.h)
// matches its true error, what render.target_error costs against the best fixed step, and a
// check of the bench's converged reference against the independent reference integrator
// (tests/reference). Sections f, g and h of the bench's report (docs/benchmarks.md).
#include <string>
#include <vector>

#include "base/Image.h"
#include "render/Camera.h"
#include "render/RenderScene.h"
#include "render/RenderSettings.h"

namespace voxsurf::bench {

struct LadderRung {
  std::string label;  ///< "4 h", "h/2", ...
  double step = 0;
  double seconds = 0;  ///< median render time
  const Image* image = nullptr;
};

struct ErrorReportInput {
  const RenderScene* scene = nullptr;
  CameraDesc camera;
  RenderSettings settings;  ///< the ladder's (size, threads); step set per rung
  std::vector<LadderRung> rungs;
  const Image* reference = nullptr;  ///< the bench's converged reference at referenceStep
  double referenceStep = 0;
  int repeat = 3;
  std::string svgPrefix;  ///< non-empty: write <prefix>-estimate.svg and <prefix>-target.svg
  /// Image size of the reference-integrator check (h); 0: no check.
  int checkWidth = 160, checkHeight = 90;
};

/// Prints sections f (estimated against true error per rung), g (target_error against the best
/// fixed step) and h (converged reference against the reference integrator, volume only).
void writeErrorReport(const ErrorReportInput& in);

}  // namespace voxsurf::bench
