#include "peer/ImageCompare.h"

#include <algorithm>
#include <cmath>

#include "base/Error.h"

namespace voxsurf::peer {

ImageDiff compareImages(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) throw RenderError("compareImages: sizes differ");
  ImageDiff d;
  double sum = 0, sumA = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const Rgba& p = a.at(x, y);
      const Rgba& q = b.at(x, y);
      const double e[4] = {double(p.r) - q.r, double(p.g) - q.g, double(p.b) - q.b, double(p.a) - q.a};
      for (double v : e) {
        sum += v * v;
        if (std::abs(v) > d.maxAbs) {
          d.maxAbs = std::abs(v);
          d.maxX = x;
          d.maxY = y;
        }
      }
      sumA += e[3] * e[3];
      d.alphaMaxAbs = std::max(d.alphaMaxAbs, std::abs(e[3]));
    }
  const double n = double(a.width) * double(a.height);
  d.rmse = std::sqrt(sum / (4 * n));
  d.alphaRmse = std::sqrt(sumA / n);
  return d;
}

Image flipped(const Image& img, Flip flip) {
  Image out(img.width, img.height);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const int sx = flip == Flip::Horizontal ? img.width - 1 - x : x;
      const int sy = flip == Flip::Vertical ? img.height - 1 - y : y;
      out.at(x, y) = img.at(sx, sy);
      out.depthAt(x, y) = img.depthAt(sx, sy);
    }
  return out;
}

Silhouette silhouette(const Image& img, float threshold) {
  Silhouette s;
  double w = 0, wx = 0, wy = 0, covered = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const double a = img.at(x, y).a;
      w += a;
      wx += a * (x + 0.5);
      wy += a * (y + 0.5);
      covered += a > threshold;
    }
  s.coverage = covered / (double(img.width) * double(img.height));
  if (w > 0) {
    s.centroidX = wx / w;
    s.centroidY = wy / w;
  }
  return s;
}

double silhouetteIoU(const Image& a, const Image& b, float threshold) {
  if (a.width != b.width || a.height != b.height) throw RenderError("silhouetteIoU: sizes differ");
  double both = 0, either = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const bool p = a.pixels[i].a > threshold, q = b.pixels[i].a > threshold;
    both += p && q;
    either += p || q;
  }
  return either > 0 ? both / either : 1.0;
}

}  // namespace voxsurf::peer
