#include "imageio/PathPlot.h"

#include <algorithm>
#include <cmath>

#include "imageio/CairoCanvas.h"

namespace voxsurf {

namespace {
using Color = std::array<double, 3>;
constexpr Color kInk{0.15, 0.15, 0.18}, kPath{0.1, 0.3, 0.75}, kLook{0.9, 0.45, 0.05};
constexpr Color kVolume{0.25, 0.55, 0.95}, kMesh{0.55, 0.55, 0.55}, kStart{0.1, 0.65, 0.2},
    kEnd{0.85, 0.1, 0.1};

/// World (a, b) -> panel pixels, equal scale on both axes, b up.
struct Projection {
  int a = 0, b = 1;  ///< world axes shown
  double scale = 1, offsetX = 0, offsetY = 0;
  double x(const Vec3& p) const { return offsetX + scale * p[std::size_t(a)]; }
  double y(const Vec3& p) const { return offsetY - scale * p[std::size_t(b)]; }
};

Projection fit(const PathPlotInput& in, int a, int b, double x0, double y0, double w, double h) {
  Box3 all;
  for (const PlotBox& pb : in.boxes) {
    all.extend(pb.box.lo);
    all.extend(pb.box.hi);
  }
  for (const Vec3& p : in.positions) all.extend(p);
  for (const Vec3& p : in.lookAts) all.extend(p);
  const auto ua = std::size_t(a), ub = std::size_t(b);
  const double spanA = std::max(all.hi[ua] - all.lo[ua], 1e-9),
               spanB = std::max(all.hi[ub] - all.lo[ub], 1e-9);
  Projection p;
  p.a = a;
  p.b = b;
  p.scale = std::min(w / spanA, h / spanB);
  p.offsetX = x0 + (w - p.scale * spanA) / 2 - p.scale * all.lo[ua];
  p.offsetY = y0 + h - (h - p.scale * spanB) / 2 + p.scale * all.lo[ub];
  return p;
}

void drawBoxes(cairo_t* cr, const PathPlotInput& in, const Projection& pr) {
  for (const PlotBox& pb : in.boxes) {
    const double x0 = pr.x(pb.box.lo), x1 = pr.x(pb.box.hi), y0 = pr.y(pb.box.lo), y1 = pr.y(pb.box.hi);
    cairo_rectangle(cr, std::min(x0, x1), std::min(y0, y1), std::abs(x1 - x0), std::abs(y1 - y0));
    detail::setColor(cr, pb.volume ? kVolume : kMesh, pb.volume ? 0.08 : 0.25);
    cairo_fill_preserve(cr);
    detail::setColor(cr, pb.volume ? kVolume : kMesh);
    cairo_set_line_width(cr, pb.volume ? 2.0 : 1.0);
    cairo_stroke(cr);
  }
}

void drawPath(cairo_t* cr, const PathPlotInput& in, const Projection& pr) {
  const std::size_t n = in.positions.size();
  const int every = std::max(1, in.labelEvery);
  cairo_set_line_width(cr, 1.0);
  for (std::size_t i = 0; i < n; i += std::size_t(every)) {  // view lines and look-at points
    const Vec3 &p = in.positions[i], &l = in.lookAts[i];
    detail::setColor(cr, kLook, 0.7);
    cairo_move_to(cr, pr.x(p), pr.y(p));
    cairo_line_to(cr, pr.x(l), pr.y(l));
    cairo_stroke(cr);
    const double lx = pr.x(l), ly = pr.y(l);
    detail::setColor(cr, kLook);
    cairo_move_to(cr, lx - 4, ly - 4);
    cairo_line_to(cr, lx + 4, ly + 4);
    cairo_move_to(cr, lx - 4, ly + 4);
    cairo_line_to(cr, lx + 4, ly - 4);
    cairo_stroke(cr);
  }
  detail::setColor(cr, kPath);
  cairo_set_line_width(cr, 2.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0)
      cairo_move_to(cr, pr.x(in.positions[i]), pr.y(in.positions[i]));
    else
      cairo_line_to(cr, pr.x(in.positions[i]), pr.y(in.positions[i]));
  }
  cairo_stroke(cr);
  for (std::size_t i = 0; i < n; ++i) {
    const bool labelled = i % std::size_t(every) == 0 || i + 1 == n;
    const Color c = i == 0 ? kStart : (i + 1 == n ? kEnd : kPath);
    detail::setColor(cr, c);
    cairo_arc(cr, pr.x(in.positions[i]), pr.y(in.positions[i]), labelled ? 3.5 : 1.5, 0, 2 * M_PI);
    cairo_fill(cr);
    if (!labelled) continue;
    detail::setColor(cr, kInk);
    detail::drawText(cr, std::to_string(in.frames[i]), pr.x(in.positions[i]) + 5, pr.y(in.positions[i]) - 5,
                     12);
  }
}

void drawPanel(cairo_t* cr, const PathPlotInput& in, int a, int b, const std::string& name, double x0,
               double y0, double w, double h) {
  cairo_save(cr);
  cairo_rectangle(cr, x0, y0, w, h);
  cairo_clip(cr);
  const double pad = 30;
  const Projection pr = fit(in, a, b, x0 + pad, y0 + pad, w - 2 * pad, h - 2 * pad);
  drawBoxes(cr, in, pr);
  drawPath(cr, in, pr);
  detail::setColor(cr, kInk);
  detail::drawText(cr, name, x0 + 8, y0 + 18, 14);
  const char* axes = "xyz";
  const std::string axisText = std::string(1, axes[a]) + " right, " + std::string(1, axes[b]) + " up";
  detail::drawText(cr, axisText, x0 + w - 8, y0 + h - 8, 11, 1.0);
  cairo_restore(cr);
  detail::setColor(cr, kMesh);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, x0 + 0.5, y0 + 0.5, w - 1, h - 1);
  cairo_stroke(cr);
}
}  // namespace

Rgb8Image drawPathPlot(const PathPlotInput& in, int panelWidth, int panelHeight) {
  const int titleHeight = 54;
  Rgb8Image picture(2 * panelWidth, panelHeight + titleHeight, {255, 255, 255});
  detail::drawWithCairo(picture, [&](cairo_t* cr) {
    detail::setColor(cr, kInk);
    detail::drawText(cr, in.title, 10, 22, 16);
    detail::drawText(
        cr,
        "camera path (numbers: frames; green first, red last), x: look-at points, orange: view lines, "
        "blue box: volume, grey: meshes",
        10, 42, 11);
    drawPanel(cr, in, 0, 1, "top (x, y)", 0, titleHeight, panelWidth, panelHeight);
    drawPanel(cr, in, 0, 2, "side (x, z)", panelWidth, titleHeight, panelWidth, panelHeight);
  });
  return picture;
}

}  // namespace voxsurf
