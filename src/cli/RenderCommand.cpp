#include "cli/RenderCommand.h"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "base/Error.h"
#include "cli/RenderLog.h"
#include "cli/SceneSetup.h"
#include "cli/StopSignals.h"
#include "pipeline/AnimationPlan.h"
#include "pipeline/FrameGraph.h"
#include "pipeline/FrameRange.h"
#include "pipeline/SceneFrameSource.h"
#include "scene/SceneLoader.h"
#include "surface/IndexBuilder.h"

namespace voxsurf::cli {

namespace {
namespace fs = std::filesystem;

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

void runRender(const RenderArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  Scene scene = loadSceneFor(args);
  AnimationPlan plan = makePlan(scene, planOptions(args));
  renderPlan(args, scene, plan, seconds(t0));
}

void renderPlan(const RenderArgs& args, const Scene& scene, AnimationPlan& plan, double sceneLoadSeconds) {
  if (!args.quiet)
    for (const SceneObject& o : scene.objects)
      for (const std::string& w : o.warnings) std::fprintf(stderr, "voxsurf: warning: %s\n", w.c_str());
  if (!args.noWrite) checkOutputsWritable(plan.jobs);

  const std::size_t requested = plan.jobs.size();
  if (args.resume) {
    dropCompleteFrames(plan);
    if (!args.quiet)
      std::fprintf(stderr, "voxsurf: --resume: %zu of %zu frames already complete\n",
                   requested - plan.jobs.size(), requested);
  }
  if (plan.jobs.empty()) return;

  const int total = int(plan.jobs.size());
  SceneFrameSource source(scene, plan, args.noWrite ? FrameSink::Discard : FrameSink::Write);
  StopSignals stop;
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
  Scene scene = loadSceneFor(args);
  const AnimationPlan plan = makePlan(scene, planOptions(args));
  std::fputs(describePlan(scene, plan).c_str(), stdout);
}

}  // namespace voxsurf::cli
