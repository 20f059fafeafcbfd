#pragma once
// --chunk and --frames-per-task as a TaskSplit; `--chunk slurm` reads the job array from the
// environment (SLURM_ARRAY_TASK_ID, _MIN, _MAX, _COUNT, _STEP).
#include <optional>

#include "cli/CommandLine.h"
#include "pipeline/TaskSplit.h"

namespace voxsurf::cli {

/// Empty without --chunk. Throws InputError for a malformed --chunk or a missing task id.
std::optional<TaskSplit> taskSplitFromArgs(const RenderArgs& args);

}  // namespace voxsurf::cli
