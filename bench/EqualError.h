#pragma once
// Speed against error for the benchmarks: the time a scheme needs to reach an error target
// (log-log interpolation between measured rungs) and a log-log SVG plot of time against error,
// one curve per scheme. Header-only, no dependencies beyond the standard library.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace voxsurf::bench {

struct ErrorPoint {
  double error = 0;    ///< RMSE against the reference
  double seconds = 0;  ///< median render time
};

struct SchemeCurve {
  std::string name;
  std::vector<ErrorPoint> points;  ///< any order
};

/// The least time at which the measured rungs reach `target`: over every rung at or below it,
/// and every point where the curve crosses it between two rungs adjacent in error (log-log
/// interpolation). A coarser rung can be slower than a finer one (below the cell width, every
/// cell face is a cut), so the coarsest rung that meets the target is not necessarily the
/// quickest. nullopt when no rung reaches it (extrapolation is not trusted).
inline std::optional<double> timeToError(std::vector<ErrorPoint> pts, double target) {
  std::sort(pts.begin(), pts.end(),
            [](const ErrorPoint& a, const ErrorPoint& b) { return a.error > b.error; });
  std::optional<double> best;
  const auto take = [&](double seconds) {
    if (!best || seconds < *best) best = seconds;
  };
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (pts[i].error > target) continue;
    take(pts[i].seconds);
    if (i == 0 || pts[i - 1].error <= target || pts[i].error <= 0) continue;
    const ErrorPoint& a = pts[i - 1];  // above the target
    const ErrorPoint& b = pts[i];
    const double f = std::log(a.error / target) / std::log(a.error / b.error);
    take(std::exp(std::log(a.seconds) + f * (std::log(b.seconds) - std::log(a.seconds))));
  }
  return best;
}

/// Writes a log-log plot (x: RMSE, y: seconds) of the curves to `path`.
inline void writeErrorPlotSvg(const std::string& path, const std::string& title,
                              const std::vector<SchemeCurve>& curves) {
  double x0 = 1e300, x1 = 0, y0 = 1e300, y1 = 0;
  for (const auto& c : curves)
    for (const auto& p : c.points)
      if (p.error > 0 && p.seconds > 0) {
        x0 = std::min(x0, p.error), x1 = std::max(x1, p.error);
        y0 = std::min(y0, p.seconds), y1 = std::max(y1, p.seconds);
      }
  if (!(x1 > 0)) return;
  const double lx0 = std::floor(std::log10(x0)), lx1 = std::ceil(std::log10(x1));
  const double ly0 = std::floor(std::log10(y0)), ly1 = std::ceil(std::log10(y1));
  const double W = 640, H = 420, L = 70, R = 20, T = 40, B = 50;
  auto px = [&](double e) { return L + (std::log10(e) - lx0) / std::max(lx1 - lx0, 1.0) * (W - L - R); };
  auto py = [&](double s) { return H - B - (std::log10(s) - ly0) / std::max(ly1 - ly0, 1.0) * (H - T - B); };
  std::ofstream out(path);
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  out << "<text x='" << W / 2 << "' y='20' text-anchor='middle' font-size='14'>" << title << "</text>\n";
  for (double e = lx0; e <= lx1; ++e) {
    const double x = px(std::pow(10, e));
    out << "<line x1='" << x << "' y1='" << T << "' x2='" << x << "' y2='" << H - B << "' stroke='#ddd'/>"
        << "<text x='" << x << "' y='" << H - B + 16 << "' text-anchor='middle'>1e" << int(e) << "</text>\n";
  }
  for (double s = ly0; s <= ly1; ++s) {
    const double y = py(std::pow(10, s));
    out << "<line x1='" << L << "' y1='" << y << "' x2='" << W - R << "' y2='" << y << "' stroke='#ddd'/>"
        << "<text x='" << L - 6 << "' y='" << y + 4 << "' text-anchor='end'>1e" << int(s) << " s</text>\n";
  }
  out << "<text x='" << (L + W - R) / 2 << "' y='" << H - 12 << "' text-anchor='middle'>RMSE against the "
      << "converged reference (premultiplied RGBA)</text>\n";
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
  for (std::size_t c = 0; c < curves.size(); ++c) {
    std::vector<ErrorPoint> pts = curves[c].points;
    std::sort(pts.begin(), pts.end(),
              [](const ErrorPoint& a, const ErrorPoint& b) { return a.error > b.error; });
    out << "<polyline fill='none' stroke-width='2' stroke='" << colours[c % 4] << "' points='";
    for (const auto& p : pts)
      if (p.error > 0) out << px(p.error) << "," << py(p.seconds) << " ";
    out << "'/>\n";
    for (const auto& p : pts)
      if (p.error > 0)
        out << "<circle r='3' fill='" << colours[c % 4] << "' cx='" << px(p.error) << "' cy='"
            << py(p.seconds) << "'/>\n";
    out << "<text x='" << W - R - 150 << "' y='" << T + 16 + 16 * double(c) << "' fill='" << colours[c % 4]
        << "'>" << curves[c].name << "</text>\n";
  }
  out << "</svg>\n";
}

}  // namespace voxsurf::bench
