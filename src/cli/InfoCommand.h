#pragma once
// `voxsurf info`: the plan `render` would run (files, grids, time steps, index builds, memory),
// then the work bound of the first step the frames need and the index of the first frame,
// estimated from that step's lattice and the frame's meshes (the only data it reads).
#include "cli/CommandLine.h"

namespace voxsurf::cli {

void runInfo(const RenderArgs& args);

}  // namespace voxsurf::cli
