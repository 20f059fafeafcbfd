#pragma once
// `voxsurf render` (and the planning `voxsurf info` shares, cli/InfoCommand.h). One route for every scene:
// load the scene, apply the command line, plan the frames (a still image is the one-frame plan), run the
// frame graph, report. Throws UsageError, InputError, RenderError or Interrupted (main maps them to exit
// codes).
#include "cli/CommandLine.h"
#include "pipeline/AnimationPlan.h"
#include "scene/Scene.h"

namespace voxsurf::cli {

/// Loads the scene into `scene`, applies the command line and plans the frames (what `render`
/// would render, before --resume).
AnimationPlan planScene(const RenderArgs& args, Scene& scene);

void runRender(const RenderArgs& args);

class StopSignals;
/// Renders `plan` of `scene` through the frame graph with the render options of `args`
/// (--resume, --sequential, progress and summary), as `voxsurf render` does. `stop`: the
/// caller's signal guard, installed before the scene was loaded (null: one of its own).
void renderPlan(const RenderArgs& args, const Scene& scene, AnimationPlan& plan, double sceneLoadSeconds,
                StopSignals* stop = nullptr);

}  // namespace voxsurf::cli
