#include "cli/TaskSplitArgs.h"

#include <cstdlib>
#include <string>
#include <string_view>

#include "base/Error.h"
#include "pipeline/FrameRange.h"

namespace voxsurf::cli {
namespace {

std::optional<int> optionalEnv(const char* var) {
  const char* value = std::getenv(var);
  if (value == nullptr || *value == '\0') return std::nullopt;
  return chunkIndexFromEnv(var);
}

ArrayTask slurmArrayFromEnv() {
  ArrayTask a;
  a.id = chunkIndexFromEnv("SLURM_ARRAY_TASK_ID");
  a.min = optionalEnv("SLURM_ARRAY_TASK_MIN");
  a.max = optionalEnv("SLURM_ARRAY_TASK_MAX");
  a.count = optionalEnv("SLURM_ARRAY_TASK_COUNT");
  a.step = optionalEnv("SLURM_ARRAY_TASK_STEP");
  return a;
}

/// N of "slurm/N".
int chunkCount(const std::string& spec) {
  std::string_view n = spec;
  n.remove_prefix(6);
  return parseChunk("1/" + std::string(n), "--chunk " + spec).count;
}

}  // namespace

std::optional<TaskSplit> taskSplitFromArgs(const RenderArgs& args) {
  if (!args.chunk) return std::nullopt;
  const std::string& spec = *args.chunk;
  TaskSplit split;
  split.what = "--chunk " + spec;
  split.framesPerTask = args.framesPerTask.value_or(0);
  if (spec == "slurm" || spec.rfind("slurm/", 0) == 0) {
    if (spec != "slurm") split.count = chunkCount(spec);
    split.array = slurmArrayFromEnv();
  } else if (spec.find('/') != std::string::npos) {
    const ChunkSpec c = parseChunk(spec, "--chunk");
    split.index = c.index;
    split.count = c.count;
  } else {
    if (split.framesPerTask == 0)
      throw InputError("--chunk: '" + spec +
                       "' is not a chunk; use I/N (e.g. 3/8), slurm, slurm/N, or I with --frames-per-task K");
    split.index = parseChunk(spec + "/" + spec, "--chunk").index;
  }
  return split;
}

}  // namespace voxsurf::cli
