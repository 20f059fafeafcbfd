#pragma once
#include "cli/CommandLine.h"
#include "pipeline/AnimationPlan.h"

namespace voxsurf::cli {

/// The plan options from the command line (frames, chunk, output pattern).
PlanOptions planOptions(const RenderArgs& args);
/// Renders an animation plan through the frame graph (or sequentially). Throws Interrupted on
/// SIGINT after the frames in flight are written.
void runAnimation(const RenderArgs& args, const Scene& scene, AnimationPlan plan);
/// `voxsurf info`.
void runInfo(const RenderArgs& args);

}  // namespace voxsurf::cli
