#pragma once
// One animation frame as the pipeline executes it: what to load, which cameras, where to write.
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/TimeMapping.h"
#include "render/Camera.h"

namespace voxsurf {

struct ViewJob {
  std::string name;  ///< "" for mono, "left" / "right" for stereo
  CameraDesc camera;
  std::filesystem::path output;  ///< per-view file (stereo 'separate'); empty: the frame's file
  std::filesystem::path png;     ///< per-view preview (`voxsurf movie`); empty: none
};

struct FrameJob {
  int frame = 0;
  double time = 0;           ///< scene time, seconds
  StepSample steps;          ///< volume steps and weights; empty = no volume this frame
  std::string meshStateKey;  ///< frames with equal keys have identical surfaces
  std::vector<ViewJob> views;
  std::filesystem::path output;  ///< mono or multi-view file; empty when every view has its own
  std::filesystem::path png;     ///< optional preview (first view), may be empty

  /// Every file this frame writes (for --resume and plans).
  std::vector<std::filesystem::path> outputs() const {
    std::vector<std::filesystem::path> out;
    if (!output.empty()) out.push_back(output);
    for (const auto& v : views)
      if (!v.output.empty()) out.push_back(v.output);
    for (const auto& v : views)
      if (!v.png.empty()) out.push_back(v.png);
    return out;
  }
};

}  // namespace voxsurf
