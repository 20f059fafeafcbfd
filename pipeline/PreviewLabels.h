#pragma once
// What a scene asks to be drawn over its PNG previews (output.legend, output.burn_in), turned
// into imageio's PreviewOverlay: the transfer function's colours over its value range, and per
// frame the frame number and scene time.
#include <optional>

#include "imageio/PreviewOverlay.h"
#include "pipeline/FrameJob.h"
#include "scene/Scene.h"

namespace voxsurf {

/// The value range a legend shows: the colour map's range, else the control points' (first to
/// last), else the iso values' (widened by 1 when there is only one), else [0, 1].
std::pair<double, double> legendRange(const TransferFunctionDesc& tf);

/// The colour bar of output.legend (nullopt without one): 256 sRGB colours of the transfer
/// function's table over legendRange.
std::optional<ColorBar> sceneColorBar(const Scene& scene);

/// The burn-in lines of one frame: "frame 12", "t = 0.4583 s", as the scene asks.
std::vector<std::string> burnInLines(const Scene& scene, const FrameJob& job);

}  // namespace voxsurf
