#pragma once
// An 8-bit sRGB picture for previews, plots and contact sheets: what PNG files hold. Row 0 at
// the top, 3 bytes a pixel. Rendered frames (scene-linear Image) become one with toPreviewPixels.
#include <array>
#include <cstdint>
#include <vector>

#include "base/Color.h"
#include "base/Image.h"

namespace voxsurf {

struct Rgb8Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width*height*3

  Rgb8Image() = default;
  Rgb8Image(int w, int h, std::array<std::uint8_t, 3> fill = {0, 0, 0});
  std::array<std::uint8_t, 3> at(int x, int y) const;
};

/// `image` composited over the opaque scene-linear `background` (premultiplied "over"), sRGB
/// encoded (linearToSrgb8, PngWriter.h).
Rgb8Image toPreviewPixels(const Image& image, Rgb background);

}  // namespace voxsurf
