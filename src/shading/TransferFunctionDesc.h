#pragma once
// Description of a transfer function, as given in the scene file.
#include <optional>
#include <string>
#include <vector>

#include "base/Color.h"

namespace voxsurf {

struct TfControlPoint {
  double value = 0;
  Rgb color{1, 1, 1};
  float opacity = 0;  ///< opacity accumulated over `unitLength` world units, clamped to [0,1]
};

/// Levoy (1988) iso-value contour surface: opacity peaks at `value` and falls off linearly over
/// a world-space thickness `thickness` scaled by the local gradient magnitude.
struct IsoContour {
  double value = 0;
  Rgb color{1, 1, 1};
  float opacity = 1;       ///< alpha_v, per unitLength like the table's opacity
  double thickness = 1.0;  ///< r in Levoy's formula, world units
};

/// A named colour map (shading/ColorMap.h) spread over the values [lo, hi]: with it the table's
/// colour comes from the map (clamped to the end colours outside [lo, hi]) and the control
/// points give opacity only.
struct TfColorMap {
  std::string name;
  double lo = 0, hi = 1;  ///< lo < hi
};

struct TransferFunctionDesc {
  std::vector<TfControlPoint> points;   ///< sorted by value; colour/opacity piecewise linear
  std::optional<TfColorMap> colormap;   ///< replaces the points' colours
  std::vector<IsoContour> isoContours;  ///< combined with the table: 1 - prod(1 - alpha)
  double unitLength = 1.0;              ///< world length over which `opacity` is reached
  int tableSize = 1024;                 ///< look-up table resolution
};

}  // namespace voxsurf
