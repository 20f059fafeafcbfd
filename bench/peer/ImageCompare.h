#pragma once
// Image differences for the bench's checks (premultiplied RGBA, as both renderers write it).
#include <string>

#include "base/Image.h"

namespace voxsurf::peer {

struct ImageDiff {
  double rmse = 0;    ///< over the 4 channels of every pixel
  double maxAbs = 0;  ///< largest channel difference
  double alphaRmse = 0, alphaMaxAbs = 0;
  int maxX = -1, maxY = -1;
};
/// Throws RenderError when the sizes differ.
ImageDiff compareImages(const Image& a, const Image& b);

enum class Flip { None, Vertical, Horizontal };
Image flipped(const Image& img, Flip flip);

struct Silhouette {
  double coverage = 0;                  ///< fraction of pixels with alpha > threshold
  double centroidX = 0, centroidY = 0;  ///< alpha-weighted, in pixels (0,0 top-left corner)
};
Silhouette silhouette(const Image& img, float threshold = 0.05f);
/// Intersection over union of the two alpha > threshold masks (1 when both are empty).
double silhouetteIoU(const Image& a, const Image& b, float threshold = 0.05f);

}  // namespace voxsurf::peer
