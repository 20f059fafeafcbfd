#include "cli/SceneSetup.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <system_error>

#include "base/Error.h"
#include "base/OutputError.h"
#include "cli/TaskSplitArgs.h"
#include "pipeline/FrameCheck.h"
#include "pipeline/FrameRange.h"
#include "scene/SceneLoader.h"

namespace voxsurf::cli {

namespace fs = std::filesystem;

Scene loadSceneFor(const RenderArgs& args) {
  SceneLoadOptions options;
  options.qualityPreset = args.preset;
  Scene scene = loadScene(args.scene, options);
  applyOverrides(args, scene);
  return scene;
}

void applyOverrides(const RenderArgs& args, Scene& scene) {
  if (args.out) {
    scene.output.exr = *args.out;
    // The scene's preview moves with the EXR: same directory and stem (placeholders included).
    if (scene.output.png) scene.output.png = fs::path(*args.out).replace_extension(".png");
  }
  if (args.png) scene.output.png = *args.png;
  if (args.noPng) scene.output.png.reset();
  if (args.threads) scene.settings.threads = *args.threads;
  if (args.step) {
    scene.settings.step = *args.step;
    scene.settings.stepScale = 1;  // the command line's step is used as given, preset or not
  }
  if (args.targetError) scene.settings.error.targetError = *args.targetError;
  if (args.width) scene.settings.width = *args.width;
  if (args.height) scene.settings.height = *args.height;
  if (args.index) scene.settings.indexBuilder = *args.index;
  if (scene.output.exr.extension() != ".exr")
    throw UsageError("output path '" + scene.output.exr.string() + "' must end in .exr");
}

PlanOptions planOptions(const RenderArgs& args) {
  PlanOptions o;
  o.frames = args.frames;
  o.outputPattern = args.out;
  o.chunk = taskSplitFromArgs(args);
  return o;
}

void checkWritable(const fs::path& target) {
  const auto fail = [&](const std::string& cause) {
    throw OutputError("cannot write '" + target.string() + "': " + cause);
  };
  std::error_code ec;
  if (fs::is_directory(target, ec)) fail("it is a directory");
  fs::path dir = target.parent_path();
  while (!dir.empty() && !fs::exists(dir, ec) && dir.parent_path() != dir) dir = dir.parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec)) fail("'" + dir.string() + "' is not a directory");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    fail("directory '" + dir.string() + "' is not writable (" + std::strerror(errno) + ")");
}

void checkOutputsWritable(const std::vector<FrameJob>& jobs) {
  std::set<fs::path> checkedDirs;
  for (const FrameJob& j : jobs) {
    std::vector<fs::path> files = j.outputs();
    if (!j.png.empty()) files.push_back(j.png);
    for (const fs::path& f : files) {
      std::error_code ec;
      if (fs::is_directory(f, ec)) checkWritable(f);
      if (checkedDirs.insert(f.parent_path()).second) checkWritable(f);
    }
  }
}

void dropCompleteFrames(AnimationPlan& plan, int width, int height, bool quiet) {
  const std::size_t requested = plan.jobs.size();
  std::size_t removed = 0;
  for (const fs::path& stale : staleTemporaries(plan.jobs)) {
    std::error_code ec;
    if (fs::remove(stale, ec)) ++removed;
  }
  std::vector<FrameJob> todo;
  std::size_t redone = 0;
  for (auto& j : plan.jobs) {
    const FrameCheck check = checkFrame(j, width, height);
    if (check.state == FrameState::Complete) continue;
    if (check.state != FrameState::Missing) {
      ++redone;
      if (!quiet)
        std::fprintf(stderr, "voxsurf: --resume: frame %d is %s, rendering it again: %s\n", j.frame,
                     frameStateName(check.state), check.detail.c_str());
    }
    todo.push_back(std::move(j));
  }
  plan.jobs = std::move(todo);
  if (quiet) return;
  std::fprintf(stderr, "voxsurf: --resume: %zu of %zu frames already complete\n",
               requested - plan.jobs.size(), requested);
  if (removed > 0)
    std::fprintf(stderr, "voxsurf: --resume: removed %zu stale temporary file%s of an earlier run\n", removed,
                 removed == 1 ? "" : "s");
}

}  // namespace voxsurf::cli
