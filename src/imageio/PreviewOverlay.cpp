#include "imageio/PreviewOverlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "imageio/CairoCanvas.h"

namespace voxsurf {

namespace {
double fontSize(int height) { return std::clamp(double(height) / 24.0, 8.0, 20.0); }
double margin(int height) { return std::max(4.0, fontSize(height) * 0.6); }

std::array<std::uint8_t, 3> barColor(const ColorBar& bar, double u) {
  const double x = std::clamp(u, 0.0, 1.0) * double(bar.colors.size() - 1);
  const std::size_t i = std::min(std::size_t(x), bar.colors.size() - 2);
  const double f = x - double(i);
  std::array<std::uint8_t, 3> c{};
  for (std::size_t k = 0; k < 3; ++k)
    c[k] = std::uint8_t(std::lround(bar.colors[i][k] * (1 - f) + bar.colors[i + 1][k] * f));
  return c;
}

void drawBar(Rgb8Image& picture, const ColorBar& bar) {
  const BarRect r = barRect(picture.width, picture.height);
  const double h = double(r.y1 - r.y0);
  const std::array<double, 3> white{1, 1, 1};
  detail::drawWithCairo(picture, [&](cairo_t* cr) {
    const double f = fontSize(picture.height), m = margin(picture.height);
    std::vector<std::string> labels;
    double labelWidth = 0;
    for (int t = 0; t < bar.ticks; ++t) {
      labels.push_back(tickLabel(bar.lo + (bar.hi - bar.lo) * double(t) / double(bar.ticks - 1)));
      labelWidth = std::max(labelWidth, detail::textWidth(cr, labels.back(), f));
    }
    const std::string title = bar.units.empty() ? bar.title : bar.title + " [" + bar.units + "]";
    const double titleWidth = detail::textWidth(cr, title, f);
    const double left = std::min(r.x0 - labelWidth - 1.5 * m, double(r.x1) - titleWidth - m * 0.5);
    detail::drawBackdrop(cr, left - m * 0.5, r.y0 - 1.8 * f - m * 0.5,
                         picture.width - left + m * 0.5 - m * 0.5, (r.y1 - r.y0) + 1.8 * f + f + m);
    detail::setColor(cr, white);
    detail::drawText(cr, title, r.x1, r.y0 - 0.8 * f, f, 1.0);
    cairo_set_line_width(cr, 1.0);
    for (int t = 0; t < bar.ticks; ++t) {
      const double y = r.y1 - h * double(t) / double(bar.ticks - 1);
      cairo_move_to(cr, r.x0 - m * 0.6, std::round(y) + 0.5);
      cairo_line_to(cr, r.x0, std::round(y) + 0.5);
      cairo_stroke(cr);
      detail::drawText(cr, labels[std::size_t(t)], r.x0 - m * 0.8, y + f * 0.35, f, 1.0);
    }
  });
  // The gradient is written pixel by pixel, so it holds exactly the bar's colours.
  for (int y = r.y0; y < r.y1; ++y) {
    const std::array<std::uint8_t, 3> c = barColor(bar, 1.0 - (double(y - r.y0) + 0.5) / h);
    for (int x = r.x0; x < r.x1; ++x)
      std::copy(c.begin(), c.end(),
                picture.rgb.begin() +
                    std::ptrdiff_t((std::size_t(y) * std::size_t(picture.width) + std::size_t(x)) * 3));
  }
}

void drawLines(Rgb8Image& picture, const std::vector<std::string>& lines) {
  detail::drawWithCairo(picture, [&](cairo_t* cr) {
    const double f = fontSize(picture.height), m = margin(picture.height);
    double w = 0;
    for (const std::string& l : lines) w = std::max(w, detail::textWidth(cr, l, f));
    detail::drawBackdrop(cr, m * 0.5, m * 0.5, w + m, double(lines.size()) * f * 1.3 + m * 0.5);
    detail::setColor(cr, {1, 1, 1});
    for (std::size_t i = 0; i < lines.size(); ++i)
      detail::drawText(cr, lines[i], m, m * 0.5 + f * (1.05 + 1.3 * double(i)), f);
  });
}
}  // namespace

std::string tickLabel(double v) {
  if (std::abs(v) < 1e-12) v = 0;  // no "-0" or "1e-17" at a range end computed in floating point
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

BarRect barRect(int width, int height) {
  const double f = fontSize(height), m = margin(height);
  const int barWidth = std::max(6, int(std::lround(width * 0.022)));
  const int barHeight = std::max(8, int(std::lround(height * 0.5)));
  BarRect r{};
  r.x1 = width - int(std::lround(m));
  r.x0 = r.x1 - barWidth;
  r.y0 = std::max(int(std::lround(2 * f + m)), (height - barHeight) / 2);
  r.y1 = std::min(height - int(std::lround(m + f * 0.5)), r.y0 + barHeight);
  return r;
}

void drawPreviewOverlay(Rgb8Image& picture, const PreviewOverlay& overlay) {
  if (overlay.colorBar && overlay.colorBar->colors.size() >= 2 && overlay.colorBar->ticks >= 2)
    drawBar(picture, *overlay.colorBar);
  if (!overlay.lines.empty()) drawLines(picture, overlay.lines);
}

}  // namespace voxsurf
