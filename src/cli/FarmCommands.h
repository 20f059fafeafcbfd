#pragma once
// The farm commands: `voxsurf verify` (is every frame of a job complete on disk?) and
// `voxsurf submit slurm` (the sbatch script of a job array over the frames).
#include "cli/CommandLine.h"

namespace voxsurf::cli {

/// Lists missing, partial and foreign frames and stale temporaries on stdout; returns
/// exitcode::kSuccess if there are none, exitcode::kIncomplete otherwise.
int runVerify(const RenderArgs& args);

/// Prints the sbatch script, or writes it to submit.script (executable).
void runSubmit(const RenderArgs& args, const SubmitArgs& submit);

}  // namespace voxsurf::cli
