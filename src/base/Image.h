#pragma once
// A rendered frame: premultiplied scene-linear RGBA plus depth, row-major, row 0 at the top.
#include <cstddef>
#include <limits>
#include <vector>

#include "base/Color.h"
#include "base/HugePages.h"

namespace voxsurf {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<Rgba> pixels;  ///< width*height, premultiplied, scene-linear
  /// Depth per pixel: world distance along the ray to the first surface hit or to the point
  /// where accumulated opacity first passes 0.5 (volume); +infinity where nothing was hit.
  std::vector<float> depth;

  Image() = default;
  /// Transparent black, depth +infinity. The arrays are in 2 MiB pages where the kernel gives
  /// them (HugePages.h): a 1920x1080 image is 41 MB of fresh memory, whose 4 KiB page faults
  /// took 0.1 s on a virtual machine, 6 % of a frame of the peer bench's shell.
  Image(int w, int h) : width(w), height(h) {
    const std::size_t n = std::size_t(w) * std::size_t(h);
    resizeHuge(pixels, n);
    reserveHuge(depth, n);
    depth.assign(n, std::numeric_limits<float>::infinity());
  }

  Rgba& at(int x, int y) { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  const Rgba& at(int x, int y) const { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  float& depthAt(int x, int y) { return depth[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  float depthAt(int x, int y) const { return depth[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

}  // namespace voxsurf
