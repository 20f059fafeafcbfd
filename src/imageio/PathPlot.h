#pragma once
// The camera-path plot of `voxsurf preview`: the path drawn over the scene's bounds from the top
// (x right, y up) and from the side (x right, z up), both at one scale per view (equal axes),
// with frame numbers along the path, the look-at points and view lines at the labelled frames.
#include <string>
#include <vector>

#include "base/Vec3.h"
#include "imageio/Rgb8Image.h"

namespace voxsurf {

struct PlotBox {
  Box3 box;
  bool volume = false;  ///< the volume's box (drawn blue), else a mesh's (grey)
};

struct PathPlotInput {
  std::string title;
  std::vector<PlotBox> boxes;
  std::vector<int> frames;      ///< one per camera sample
  std::vector<Vec3> positions;  ///< eye, parallel to frames
  std::vector<Vec3> lookAts;    ///< parallel to frames
  int labelEvery = 12;          ///< a frame number, view line and look-at every this many samples
};

/// Two panels side by side, each `panelWidth` x `panelHeight` pixels, under a title row.
Rgb8Image drawPathPlot(const PathPlotInput& input, int panelWidth = 560, int panelHeight = 420);

}  // namespace voxsurf
