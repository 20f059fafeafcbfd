#pragma once
#include "cli/CommandLine.h"

namespace voxsurf::cli {

/// Loads, renders and writes one scene. Throws InputError / UsageError / RenderError.
void runRender(const RenderArgs& args);

}  // namespace voxsurf::cli
