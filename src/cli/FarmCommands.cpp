#include "cli/FarmCommands.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "base/OutputError.h"
#include "cli/ExitCodes.h"
#include "cli/RenderCommand.h"
#include "cli/SlurmScript.h"
#include "pipeline/FrameCheck.h"
#include "pipeline/StepFileCheck.h"
#include "scene/Scene.h"

namespace voxsurf::cli {
namespace fs = std::filesystem;

int runVerify(const RenderArgs& args) {
  Scene scene;
  const AnimationPlan plan = planScene(args, scene);
  int counts[4] = {0, 0, 0, 0};
  for (const FrameJob& job : plan.jobs) {
    const FrameCheck check = checkFrame(job, scene.settings.width, scene.settings.height);
    ++counts[int(check.state)];
    if (check.state != FrameState::Complete)
      std::printf("%-8s frame %d: %s\n", frameStateName(check.state), job.frame, check.detail.c_str());
  }
  const auto stale = staleTemporaries(plan.jobs);
  for (const fs::path& t : stale) std::printf("stale    %s (temporary of an interrupted write)\n", t.c_str());
  const int complete = counts[int(FrameState::Complete)];
  std::printf("verify: %d of %zu frames complete: %d missing, %d partial, %d foreign; %zu stale temporar%s\n",
              complete, plan.jobs.size(), counts[int(FrameState::Missing)], counts[int(FrameState::Partial)],
              counts[int(FrameState::Foreign)], stale.size(), stale.size() == 1 ? "y" : "ies");
  const bool ok = complete == int(plan.jobs.size()) && stale.empty();
  return ok ? exitcode::kSuccess : exitcode::kIncomplete;
}

void runSubmit(const RenderArgs& args, const SubmitArgs& submit) {
  RenderArgs whole = args;  // the whole job: no chunk
  whole.chunk.reset();
  whole.framesPerTask.reset();
  Scene scene;
  const AnimationPlan plan = planScene(whole, scene);
  checkStepFiles(scene, plan);  // fail here, not in every task

  SlurmJob job;
  std::error_code ec;
  job.voxsurf = fs::read_symlink("/proc/self/exe", ec);
  if (ec) job.voxsurf = "voxsurf";
  job.scene = fs::absolute(args.scene);
  job.workDir = fs::current_path();
  job.frames = args.frames.value_or("");
  job.frameCount = plan.jobs.size();
  job.framesPerTask = args.framesPerTask.value_or(defaultFramesPerTask(job.frameCount));
  job.renderOptions = submit.renderOptions;
  job.sbatchOptions = submit.sbatchOptions;
  const std::string script = slurmScript(job);
  if (!submit.script) {
    std::fputs(script.c_str(), stdout);
    return;
  }
  {
    std::ofstream out(*submit.script, std::ios::trunc);
    out << script;
    out.close();
    if (!out) throw OutputError("cannot write '" + submit.script->string() + "'");
  }
  fs::permissions(*submit.script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
  const int tasks =
      int((job.frameCount + std::size_t(job.framesPerTask) - 1) / std::size_t(job.framesPerTask));
  std::fprintf(stderr, "voxsurf: wrote %s: %zu frames in %d tasks; submit with: sbatch %s\n",
               submit.script->c_str(), job.frameCount, tasks, submit.script->c_str());
}

}  // namespace voxsurf::cli
