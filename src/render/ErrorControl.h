#pragma once
// What the user asks of a frame's discretisation error (scene keys render.error_estimate,
// render.target_error, render.error_metric, render.step_choice, render.sample_budget;
// docs/scene-reference.md). The estimate itself is render/ErrorEstimate.h.

namespace voxsurf {

/// Which error render.target_error bounds; both are over premultiplied RGBA.
enum class ErrorMetric {
  Rmse,  ///< root mean square over every pixel and channel
  Max,   ///< largest absolute difference over the estimate's pixels and channels
};

/// When the step for render.target_error is chosen in an animation.
enum class StepChoice {
  Shot,   ///< once, on the first frame rendered, then kept: no flicker between frames
  Frame,  ///< for every frame again
};

struct ErrorControl {
  bool estimate = true;    ///< estimate every view's error (a few % of the frame time)
  double targetError = 0;  ///< > 0: choose the step so that the estimated error is <= this / 2
  ErrorMetric metric = ErrorMetric::Rmse;
  StepChoice choice = StepChoice::Shot;
  /// The finest step target_error may choose is the base step (render.step, or the default
  /// step) divided by this: about this many times the base step's volume samples per ray.
  double sampleBudget = 256;
  /// Stage 2's blocks rendered per call (render/ErrorEstimate.h, kRefineBatch when 0). It changes
  /// the cost, never the estimate; no scene key: the tests compare 1 with the default.
  int refineBatch = 0;
};

}  // namespace voxsurf
