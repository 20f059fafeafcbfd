#include "cli/AnimationCommand.h"

#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "base/Error.h"
#include "pipeline/FrameGraph.h"
#include "pipeline/SceneFrameSource.h"
#include "scene/SceneLoader.h"

namespace voxsurf::cli {

namespace {
std::atomic<bool> g_interrupted{false};
extern "C" void onSigint(int) { g_interrupted = true; }

std::string clock(double s) {
  char buf[32];
  const int t = int(s + 0.5);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%d:%02d:%02d", t / 3600, (t / 60) % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%d:%02d", t / 60, t % 60);
  return buf;
}
}  // namespace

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

void runAnimation(const RenderArgs& args, const Scene& scene, AnimationPlan plan) {
  const bool tty = !args.quiet && isatty(STDERR_FILENO);
  const std::size_t requested = plan.jobs.size();
  if (args.resume) {
    std::vector<FrameJob> todo;
    for (auto& j : plan.jobs) {
      bool done = true;
      for (const auto& o : j.outputs()) done = done && std::filesystem::is_regular_file(o);
      if (!j.png.empty()) done = done && std::filesystem::is_regular_file(j.png);
      if (!done) todo.push_back(std::move(j));
    }
    plan.jobs = std::move(todo);
  }
  if (!args.quiet && args.resume)
    std::fprintf(stderr, "voxsurf: --resume: %zu of %zu frames already complete\n",
                 requested - plan.jobs.size(), requested);
  if (plan.jobs.empty()) return;

  SceneFrameSource source(scene, plan);
  g_interrupted = false;
  struct sigaction sa {
  }, old{};
  sa.sa_handler = onSigint;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old);

  const auto start = std::chrono::steady_clock::now();
  int done = 0;
  const int total = int(plan.jobs.size());
  FrameGraphOptions opt;
  opt.residentFrames = args.resident ? *args.resident : plan.residentSteps;
  opt.cancel = &g_interrupted;
  opt.onFrameWritten = [&](const FrameJob& job, double renderSeconds) {
    ++done;
    if (args.quiet) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double eta = elapsed / done * (total - done);
    if (tty) {
      const int width = 30, fill = done * width / total;
      std::fprintf(stderr, "\r[%.*s%*s] %d/%d frames  %.2f s/frame  ETA %s ", fill,
                   "##############################", width - fill, "", done, total, renderSeconds,
                   clock(eta).c_str());
    } else {
      std::fprintf(stderr, "voxsurf: frame %d (%d/%d) rendered in %.3f s, ETA %s\n", job.frame, done, total,
                   renderSeconds, clock(eta).c_str());
    }
    std::fflush(stderr);
  };
  FrameGraphStats stats;
  try {
    stats = args.sequential ? runFramesSequentially(plan.jobs, source, opt)
                            : runFrameGraph(plan.jobs, source, opt);
  } catch (...) {
    sigaction(SIGINT, &old, nullptr);
    if (tty) std::fprintf(stderr, "\n");
    throw;
  }
  sigaction(SIGINT, &old, nullptr);
  if (tty) std::fprintf(stderr, "\n");
  if (!args.quiet) {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::fprintf(stderr,
                 "voxsurf: %d frames in %.2f s (%.2f frames/s, %s); %d volume loads, %d index builds, peak "
                 "%d resident "
                 "step(s) (%.1f MiB of volume data), max RSS %.1f MiB\n",
                 stats.framesWritten, stats.seconds, stats.framesWritten / std::max(stats.seconds, 1e-9),
                 args.sequential ? "sequential" : "task graph", stats.stepLoads, stats.indexBuilds,
                 stats.peakResidentSteps, double(stats.peakResidentBytes) / (1024.0 * 1024.0),
                 double(usage.ru_maxrss) / 1024.0);
  }
  if (stats.cancelled || g_interrupted)
    throw Interrupted("interrupted: " + std::to_string(stats.framesWritten) + " of " + std::to_string(total) +
                      " frames written; rerun with --resume to finish");
}

void runInfo(const RenderArgs& args) {
  Scene scene = loadScene(args.scene);
  if (args.out) scene.output.exr = *args.out;
  const AnimationPlan plan = makePlan(scene, planOptions(args));
  std::fputs(describePlan(scene, plan).c_str(), stdout);
}

}  // namespace voxsurf::cli
