#pragma once
// A rendered frame: premultiplied scene-linear RGBA plus depth, row-major, row 0 at the top.
#include <cstddef>
#include <limits>
#include <vector>

#include "base/Color.h"

namespace voxsurf {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<Rgba> pixels;  ///< width*height, premultiplied, scene-linear
  /// Depth per pixel: world distance along the ray to the first surface hit or to the point
  /// where accumulated opacity first passes 0.5 (volume); +infinity where nothing was hit.
  std::vector<float> depth;

  Image() = default;
  Image(int w, int h)
      : width(w),
        height(h),
        pixels(std::size_t(w) * std::size_t(h)),
        depth(std::size_t(w) * std::size_t(h), std::numeric_limits<float>::infinity()) {}

  Rgba& at(int x, int y) { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  const Rgba& at(int x, int y) const { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  float& depthAt(int x, int y) { return depth[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  float depthAt(int x, int y) const { return depth[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

}  // namespace voxsurf
