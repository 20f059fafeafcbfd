#pragma once
// The sbatch script `voxsurf submit slurm` writes: one job array over the frames, each task a
// chunk (`--chunk slurm --frames-per-task K --resume`). Per-task logs (%A_%a, appended across
// requeues), SIGTERM to voxsurf itself before the time limit (`--signal=B:TERM@60` with `exec`,
// so the batch shell is voxsurf), `--requeue`, and `--resume` on every task so that a requeued
// or resubmitted task renders only what is not complete yet.
#include <filesystem>
#include <string>
#include <vector>

namespace voxsurf::cli {

struct SlurmJob {
  std::filesystem::path voxsurf;           ///< absolute path of the binary the tasks run
  std::filesystem::path scene;             ///< absolute
  std::filesystem::path workDir;           ///< the tasks' working directory (#SBATCH --chdir)
  std::string frames;                      ///< --frames as given; empty: the scene's animation.frames
  std::size_t frameCount = 0;              ///< frames of the whole job
  int framesPerTask = 1;                   ///< K
  std::vector<std::string> renderOptions;  ///< passed to every task as given
  std::vector<std::string> sbatchOptions;  ///< after "--": extra #SBATCH lines
  int signalLeadSeconds = 60;              ///< SIGTERM this long before the time limit
};

/// Tasks for `frames` frames at K frames a task when K is not given: at most 1000 tasks (Slurm's
/// default MaxArraySize is 1001).
int defaultFramesPerTask(std::size_t frames);

/// The script. Throws UsageError when an sbatch option would break the split (--array).
std::string slurmScript(const SlurmJob& job);

/// `s` as one single-quoted POSIX shell word when it needs quoting, else as it is.
std::string shellWord(const std::string& s);

}  // namespace voxsurf::cli
