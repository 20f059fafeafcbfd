#pragma once
// The step each frame renders with under render.target_error (render/ErrorControl.h): chosen
// by chooseStep on the first view of the first frame and kept for the shot (step_choice: shot,
// the default: no flicker from frame to frame), or chosen again on every frame (frame; each
// search starts from the previous frame's step). Without a target every frame renders with
// render.step. Used from one thread at a time (the frame graph's render stage is serial).
#include <optional>

#include "pipeline/FrameJob.h"
#include "render/ErrorEstimate.h"

namespace voxsurf {

class TargetStep {
 public:
  /// The settings `job` renders with; `choice` gets the search when one ran on this frame
  /// (its trials stay 0 when the shot's step was reused or there is no target).
  RenderSettings settingsFor(const RenderScene& scene, const FrameJob& job, const RenderSettings& settings,
                             StepChoiceResult& choice);

 private:
  std::optional<double> m_step;  ///< the last step chosen
};

}  // namespace voxsurf
