#include "cli/SceneSetup.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <system_error>

#include "base/Error.h"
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
  if (args.chunk) {
    std::string spec = *args.chunk;
    if (spec.rfind("slurm/", 0) == 0) {
      const int index = chunkIndexFromEnv("SLURM_ARRAY_TASK_ID");
      const ChunkSpec count = parseChunk("1" + spec.substr(5), "--chunk");
      if (index < 1 || index > count.count)
        throw InputError("--chunk " + spec + ": SLURM_ARRAY_TASK_ID is " + std::to_string(index) +
                         ", but chunk indices are 1-based: submit with --array=1-" +
                         std::to_string(count.count));
      spec = std::to_string(index) + spec.substr(5);
    }
    o.chunk = parseChunk(spec, "--chunk");
  }
  return o;
}

void checkWritable(const fs::path& target) {
  const auto fail = [&](const std::string& cause) {
    throw RenderError("cannot write '" + target.string() + "': " + cause);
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

void dropCompleteFrames(AnimationPlan& plan) {
  std::vector<FrameJob> todo;
  for (auto& j : plan.jobs) {
    bool done = true;
    for (const auto& o : j.outputs()) done = done && fs::is_regular_file(o);
    if (!j.png.empty()) done = done && fs::is_regular_file(j.png);
    if (!done) todo.push_back(std::move(j));
  }
  plan.jobs = std::move(todo);
}
}  // namespace voxsurf::cli
