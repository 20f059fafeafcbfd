#include "cli/RenderCommand.h"

#include <unistd.h>

#include <atomic>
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

/// How long a stop signal waits for the frames in flight before abandoning them. The frame
/// graph stops a frame at its next tile; this is the backstop for a tile that never ends.
constexpr double kStopGraceSeconds = 1.0;

const char* stopWord(int exitCode) { return exitCode == 143 ? "terminated" : "interrupted"; }

/// The watchdog's last words (StopSignals): this process's temporaries go, the report stays the
/// same as for a graceful stop. Runs on the watchdog thread; throws nothing.
void abandonFramesInFlight(const std::vector<FrameJob>& jobs, int written, int total, int exitCode) noexcept {
  try {
    std::set<fs::path> dirs;
    for (const FrameJob& j : jobs) {
      for (const fs::path& f : j.outputs()) dirs.insert(f.parent_path());
      if (!j.png.empty()) dirs.insert(j.png.parent_path());
    }
    const std::string mine = ".tmp-" + std::to_string(::getpid()) + "-";
    for (const fs::path& d : dirs) {
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(d.empty() ? fs::path(".") : d, ec))
        if (e.path().filename().string().find(mine) != std::string::npos) fs::remove(e.path(), ec);
    }
  } catch (...) {
    // Removing temporaries is a courtesy; they never carry a final name.
  }
  std::fprintf(stderr,
               "%svoxsurf: the frames in flight did not finish within %g s of the signal; abandoned them\n"
               "voxsurf: %s: %d of %d frames written; rerun with --resume to finish\n",
               isatty(STDERR_FILENO) ? "\n" : "", kStopGraceSeconds, stopWord(exitCode), written, total);
}

/// The watchdog's last words while the scene is still being loaded and planned.
void abandonBeforeTheFrames(int exitCode) noexcept {
  std::fprintf(
      stderr,
      "voxsurf: %s: the scene was still being loaded and checked %g s after the signal; no frame rendered\n",
      stopWord(exitCode), kStopGraceSeconds);
}

/// Puts the previous give-up callback back when renderPlan returns or throws (the one it sets
/// refers to its locals).
class GiveUpScope {
 public:
  GiveUpScope(StopSignals& stop, StopSignals::GiveUp giveUp)
      : m_stop(stop), m_previous(stop.setOnGiveUp(std::move(giveUp))) {}
  ~GiveUpScope() { m_stop.setOnGiveUp(std::move(m_previous)); }
  GiveUpScope(const GiveUpScope&) = delete;
  GiveUpScope& operator=(const GiveUpScope&) = delete;

 private:
  StopSignals& m_stop;
  StopSignals::GiveUp m_previous;
};

}  // namespace

AnimationPlan planScene(const RenderArgs& args, Scene& scene) {
  scene = loadSceneFor(args);
  return makePlan(scene, planOptions(args));
}

void runRender(const RenderArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  // From the start: a SIGTERM while the scene loads must stop the run with its message and
  // code, not kill it silently. The frame graph then starts no frame.
  StopSignals stop(kStopGraceSeconds, abandonBeforeTheFrames);
  Scene scene;
  AnimationPlan plan = planScene(args, scene);
  renderPlan(args, scene, plan, seconds(t0), &stop);
}

void renderPlan(const RenderArgs& args, const Scene& scene, AnimationPlan& plan, double sceneLoadSeconds,
                StopSignals* stopSignals) {
  std::optional<StopSignals> ownStop;
  if (!stopSignals) stopSignals = &ownStop.emplace(kStopGraceSeconds, abandonBeforeTheFrames);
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
  std::atomic<int> framesWritten{0};
  const GiveUpScope giveUp(
      stop, [&](int exitCode) { abandonFramesInFlight(plan.jobs, framesWritten.load(), total, exitCode); });
  RenderLog log(args.scene.string(), total, args.quiet, isatty(STDERR_FILENO) != 0);
  FrameReport single;
  FrameGraphOptions opt;
  opt.residentFrames = args.resident ? *args.resident : plan.residentSteps;
  opt.cancel = &stop.requested();
  opt.repeat = args.repeat;
  opt.renderProgress = log.tileProgress();
  opt.onFrameWritten = [&](const FrameJob& job, const FrameReport& report) {
    ++framesWritten;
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

}  // namespace voxsurf::cli
