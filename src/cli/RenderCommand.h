#pragma once
// `voxsurf render` and `voxsurf info`. One route for every scene: load the scene, apply the
// command line, plan the frames (a still image is the one-frame plan), run the frame graph,
// report. Throws UsageError, InputError, RenderError or Interrupted (main maps them to exit codes).
#include "cli/CommandLine.h"
#include "pipeline/AnimationPlan.h"

namespace voxsurf::cli {

/// Loads the scene into `scene`, applies the command line and plans the frames (what `render`
/// would render, before --resume).
AnimationPlan planScene(const RenderArgs& args, Scene& scene);

void runRender(const RenderArgs& args);
void runInfo(const RenderArgs& args);

}  // namespace voxsurf::cli
