#pragma once
// `voxsurf preview`: look before you render. The camera path over the scene's bounds (top and
// side), and a contact sheet of draft thumbnails rendered through the frame graph.
#include "cli/CommandLine.h"

namespace voxsurf::cli {

void runPreview(const RenderArgs& args);

}  // namespace voxsurf::cli
