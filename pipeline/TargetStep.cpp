#include "pipeline/TargetStep.h"

namespace voxsurf {

RenderSettings TargetStep::settingsFor(const RenderScene& scene, const FrameJob& job,
                                       const RenderSettings& settings, StepChoiceResult& choice) {
  RenderSettings s = settings;
  const ErrorControl& ec = settings.error;
  if (!(ec.targetError > 0) || job.views.empty()) return s;
  if (!m_step || ec.choice == StepChoice::Frame) {
    choice =
        chooseStep(scene, job.views.front().camera, settings, m_step.value_or(0.0), int(job.views.size()));
    m_step = choice.step;
  }
  s.step = *m_step;
  s.stepScale = 1;  // the chosen step is the step itself
  return s;
}

}  // namespace voxsurf
