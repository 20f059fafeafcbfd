#include "cli/RenderCommand.h"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "base/Error.h"
#include "base/OutputError.h"
#include "cli/RenderLog.h"
#include "cli/StopSignals.h"
#include "cli/TaskSplitArgs.h"
#include "pipeline/AnimationPlan.h"
#include "pipeline/FrameCheck.h"
#include "pipeline/FrameGraph.h"
#include "pipeline/FrameRange.h"
#include "pipeline/SceneFrameSource.h"
#include "pipeline/StepFileCheck.h"
#include "scene/SceneLoader.h"
#include "surface/IndexBuilder.h"

namespace voxsurf::cli {

namespace {
namespace fs = std::filesystem;

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// The command line over the scene, the same for every kind of scene and frame count.
void applyOverrides(const RenderArgs& args, Scene& scene) {
  if (args.out) {
    scene.output.exr = *args.out;
    // The scene's preview moves with the EXR: same directory and stem (placeholders included).
    if (scene.output.png) scene.output.png = fs::path(*args.out).replace_extension(".png");
  }
  if (args.png) scene.output.png = *args.png;
  if (args.noPng) scene.output.png.reset();
  if (args.threads) scene.settings.threads = *args.threads;
  if (args.step) scene.settings.step = *args.step;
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

/// Throws OutputError before anything is rendered when `target` obviously cannot be written: it
/// is a directory, or the nearest existing ancestor of its directory is not a writable
/// directory. Without this check a late failure would cost the render, and a PNG failing after
/// its EXR was written would leave half a frame behind.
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

/// Drops the frames whose files are complete (checkFrame: readable, right size, views and frame
/// number) and removes the temporaries a killed run left beside this task's outputs.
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

/// "chunk 2 of 4: 24 of 96 frames (25..48)" for a farm task.
void printTaskLine(const AnimationPlan& plan, const RenderArgs& args) {
  if (!args.chunk || args.quiet || plan.jobs.empty()) return;
  const std::optional<TaskSplit> split = taskSplitFromArgs(args);
  const int tasks = taskCount(plan.allFrames, *split);
  const int index = split->array ? split->array->id : split->index.value_or(0);
  std::fprintf(stderr, "voxsurf: chunk %d of %d: %zu of %zu frames (%d..%d)\n", index, tasks,
               plan.jobs.size(), plan.allFrames, plan.jobs.front().frame, plan.jobs.back().frame);
}
}  // namespace

AnimationPlan planScene(const RenderArgs& args, Scene& scene) {
  scene = loadScene(args.scene);
  applyOverrides(args, scene);
  return makePlan(scene, planOptions(args));
}

void runRender(const RenderArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  // From the start: a SIGTERM while the scene loads must stop the run with its message and
  // code, not kill it silently. The frame graph then starts no frame.
  StopSignals stop;
  Scene scene;
  AnimationPlan plan = planScene(args, scene);
  const double sceneLoadSeconds = seconds(t0);
  if (!args.quiet)
    for (const SceneObject& o : scene.objects)
      for (const std::string& w : o.warnings) std::fprintf(stderr, "voxsurf: warning: %s\n", w.c_str());
  if (!args.noWrite) checkOutputsWritable(plan.jobs);

  checkStepFiles(scene, plan);
  printTaskLine(plan, args);
  if (args.resume) dropCompleteFrames(plan, scene.settings.width, scene.settings.height, args.quiet);
  if (plan.jobs.empty()) return;

  const int total = int(plan.jobs.size());
  SceneFrameSource source(scene, plan, args.noWrite ? FrameSink::Discard : FrameSink::Write);
  RenderLog log(args.scene.string(), total, args.quiet, isatty(STDERR_FILENO) != 0);
  FrameReport single;
  FrameGraphOptions opt;
  opt.residentFrames = args.resident ? *args.resident : plan.residentSteps;
  opt.cancel = &stop.requested();
  opt.repeat = args.repeat;
  opt.renderProgress = log.tileProgress();
  opt.onFrameWritten = [&](const FrameJob& job, const FrameReport& report) {
    log.frameWritten(job, report);
    if (total == 1) single = report;
  };
  FrameGraphStats stats;
  try {
    stats = args.sequential ? runFramesSequentially(plan.jobs, source, opt)
                            : runFrameGraph(plan.jobs, source, opt);
  } catch (...) {
    log.finishProgress();
    throw;
  }
  log.finishProgress();
  if (total == 1 && stats.framesWritten == 1)
    log.stillSummary(plan.jobs.front(), single, sceneLoadSeconds, scene.settings.width, scene.settings.height,
                     args.repeat, !args.noWrite);
  else
    log.animationSummary(stats, args.sequential);
  if (stats.cancelled || stop.exitCode() != 0) {
    const int code = stop.exitCode() != 0 ? stop.exitCode() : 130;
    throw Interrupted(std::string(code == 143 ? "terminated" : "interrupted") + ": " +
                          std::to_string(stats.framesWritten) + " of " + std::to_string(total) +
                          " frames written; rerun with --resume to finish",
                      code);
  }
}

void runInfo(const RenderArgs& args) {
  Scene scene;
  const AnimationPlan plan = planScene(args, scene);
  const std::size_t checked = checkStepFiles(scene, plan);
  std::fputs(describePlan(scene, plan).c_str(), stdout);
  std::printf("files checked: %zu step and mesh file%s exist with readable headers\n", checked,
              checked == 1 ? "" : "s");
}

}  // namespace voxsurf::cli
