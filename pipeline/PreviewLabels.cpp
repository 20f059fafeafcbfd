#include "pipeline/PreviewLabels.h"

#include <algorithm>
#include <cstdio>

#include "imageio/PngWriter.h"
#include "shading/TransferFunction.h"

namespace voxsurf {

std::pair<double, double> legendRange(const TransferFunctionDesc& tf) {
  if (tf.colormap) return {tf.colormap->lo, tf.colormap->hi};
  if (tf.points.size() >= 2) return {tf.points.front().value, tf.points.back().value};
  if (!tf.isoContours.empty()) {
    double lo = tf.isoContours.front().value, hi = lo;
    for (const IsoContour& c : tf.isoContours) {
      lo = std::min(lo, c.value);
      hi = std::max(hi, c.value);
    }
    if (lo == hi) return {lo - 0.5, hi + 0.5};
    return {lo, hi};
  }
  return {0, 1};
}

std::optional<ColorBar> sceneColorBar(const Scene& scene) {
  if (!scene.output.legend) return std::nullopt;
  const TransferFunction tf(scene.transferFunction);
  ColorBar bar;
  std::tie(bar.lo, bar.hi) = legendRange(scene.transferFunction);
  bar.title = scene.output.legend->title;
  bar.units = scene.output.legend->units;
  bar.ticks = scene.output.legend->ticks;
  const int n = 256;
  for (int i = 0; i < n; ++i) {
    const double v = bar.lo + (bar.hi - bar.lo) * double(i) / double(n - 1);
    const Rgb c = tf.lookup(float(v)).color;
    bar.colors.push_back({linearToSrgb8(c.r), linearToSrgb8(c.g), linearToSrgb8(c.b)});
  }
  return bar;
}

std::vector<std::string> burnInLines(const Scene& scene, const FrameJob& job) {
  std::vector<std::string> lines;
  if (scene.output.burnInFrame) lines.push_back("frame " + std::to_string(job.frame));
  if (scene.output.burnInTime) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "t = %.4g s", job.time);
    lines.emplace_back(buf);
  }
  return lines;
}

}  // namespace voxsurf
