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
#include "cli/SceneSetup.h"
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
  scene = loadSceneFor(args);
  return makePlan(scene, planOptions(args));
}

void runRender(const RenderArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  // From the start: a SIGTERM while the scene loads must stop the run with its message and
  // code, not kill it silently. The frame graph then starts no frame.
  StopSignals stop;
  Scene scene;
  AnimationPlan plan = planScene(args, scene);
  renderPlan(args, scene, plan, seconds(t0), &stop);
}

void renderPlan(const RenderArgs& args, const Scene& scene, AnimationPlan& plan, double sceneLoadSeconds,
                StopSignals* stopSignals) {
  std::optional<StopSignals> ownStop;
  if (!stopSignals) stopSignals = &ownStop.emplace();
  StopSignals& stop = *stopSignals;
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
