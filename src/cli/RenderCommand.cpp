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

/// Throws RenderError before anything is rendered when `target` obviously cannot be written: it
/// is a directory, or the nearest existing ancestor of its directory is not a writable
/// directory. Without this check a late failure would cost the render, and a PNG failing after
/// its EXR was written would leave half a frame behind.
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

/// Drops the frames whose files all exist (each was renamed into place whole).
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
}  // namespace

void runRender(const RenderArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  Scene scene = loadScene(args.scene);
  applyOverrides(args, scene);
  AnimationPlan plan = makePlan(scene, planOptions(args));
  const double sceneLoadSeconds = seconds(t0);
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
  Scene scene = loadScene(args.scene);
  applyOverrides(args, scene);
  const AnimationPlan plan = makePlan(scene, planOptions(args));
  std::fputs(describePlan(scene, plan).c_str(), stdout);
}

}  // namespace voxsurf::cli
