#pragma once
// What is drawn over a PNG preview, and only there (the EXR stays clean data): a colour bar
// with the value range, the array name and its units, and burnt-in lines such as the frame
// number and scene time of a time-step sequence.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "imageio/Rgb8Image.h"

namespace voxsurf {

struct ColorBar {
  /// sRGB colours from the low end to the high end of the range (at least 2).
  std::vector<std::array<std::uint8_t, 3>> colors;
  double lo = 0, hi = 1;
  std::string title;  ///< e.g. the array name
  std::string units;  ///< shown as "title [units]" when not empty
  int ticks = 5;      ///< labelled values, both ends included
};

struct PreviewOverlay {
  std::optional<ColorBar> colorBar;  ///< on the right edge
  std::vector<std::string> lines;    ///< burn-in, top left, one line each

  bool empty() const { return !colorBar && lines.empty(); }
};

/// The bar's label for value v: up to 4 significant digits ("0", "0.25", "1.2e+03").
std::string tickLabel(double v);

/// Draws the overlay onto `picture`; text height follows the picture height (8 to 20 px).
/// Geometry, for tests: the bar spans barRect(), its colours bottom (lo) to top (hi).
void drawPreviewOverlay(Rgb8Image& picture, const PreviewOverlay& overlay);

struct BarRect {
  int x0, y0, x1, y1;  ///< pixel box [x0, x1) x [y0, y1) of the colour gradient
};
BarRect barRect(int width, int height);

}  // namespace voxsurf
