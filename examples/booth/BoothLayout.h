#pragma once
// Dimensions of the clean booth of the paper's example (section 5), in metres, z up. The booth
// interior is the box [0, width] x [0, depth] x [0, height]; the grid, the meshes and the dust
// model all read these numbers so they stay consistent.
#include "base/Vec3.h"

namespace voxsurf::booth {

struct BoothLayout {
  // Booth interior; the lattice covers exactly this box.
  double width = 3.0;   ///< x
  double depth = 2.4;   ///< y
  double height = 2.6;  ///< z, the ceiling (filter plane)

  // Work table: centred in x and y, a 1.6 x 0.8 x 0.05 top on four square legs.
  Vec3 tableCentre{1.5, 1.2, 0.75};  ///< z is the height of the table top surface
  double tableHalfX = 0.8;
  double tableHalfY = 0.4;
  double topThickness = 0.05;
  double legSide = 0.05;
  double legInset = 0.05;  ///< from the top's corners to the legs' outer faces

  /// Where the balancer's tool reaches the table: the dust source, on the table top.
  Vec3 workPoint{1.4, 1.2, 0.75};

  // Ceiling grid (a T-bar sheet) and the lights hung just under it.
  double gridHeight = 2.55;
  double gridBarWidth = 0.05;
  int gridBarsAlongX = 4;  ///< bars running in y, at x = i * width / (n - 1)
  int gridBarsAlongY = 4;  ///< bars running in x, at y = j * depth / (n - 1)
};

inline const BoothLayout& defaultLayout() {
  static const BoothLayout layout{};
  return layout;
}

}  // namespace voxsurf::booth
