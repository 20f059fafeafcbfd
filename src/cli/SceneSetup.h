#pragma once
// The steps every command shares between the scene file and the frame graph: load the scene
// (with --preset), put the command line over it, turn the frame flags into plan options, and
// check or skip outputs.
#include <vector>

#include "cli/CommandLine.h"
#include "pipeline/AnimationPlan.h"
#include "scene/Scene.h"

namespace voxsurf::cli {

/// The command line over the scene, the same for every kind of scene and frame count.
void applyOverrides(const RenderArgs& args, Scene& scene);
/// loadScene with the --preset of `args`, then applyOverrides.
Scene loadSceneFor(const RenderArgs& args);
PlanOptions planOptions(const RenderArgs& args);

/// Throws OutputError before anything is rendered when `target` obviously cannot be written: it
/// is a directory, or the nearest existing ancestor of its directory is not a writable
/// directory. Without this check a late failure would cost the render, and a PNG failing after
/// its EXR was written would leave half a frame behind.
void checkWritable(const std::filesystem::path& target);
void checkOutputsWritable(const std::vector<FrameJob>& jobs);
/// Drops the frames whose files are complete (checkFrame: readable, right size, views and frame
/// number) and removes the temporaries a killed run left beside this task's outputs.
void dropCompleteFrames(AnimationPlan& plan, int width, int height, bool quiet);

}  // namespace voxsurf::cli
