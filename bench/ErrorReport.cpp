#include "ErrorReport.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

#include "reference/ReferenceIntegrator.h"
#include "render/ErrorEstimate.h"
#include "render/RayIntegrator.h"
#include "render/Renderer.h"

namespace voxsurf::bench {

namespace {
std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
std::string sci(double v) { return fmt("%.3e", v); }

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Err {
  double rmse = 0, maxAbs = 0;
};
Err compare(const Image& a, const Image& b) {
  Err e;
  double sq = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const Rgba &p = a.pixels[i], &q = b.pixels[i];
    for (const double d : {double(p.r) - q.r, double(p.g) - q.g, double(p.b) - q.b, double(p.a) - q.a}) {
      sq += d * d;
      e.maxAbs = std::max(e.maxAbs, std::abs(d));
    }
  }
  e.rmse = std::sqrt(sq / (4.0 * double(a.pixels.size())));
  return e;
}

struct Point {
  double x, y;
};

// A log-log SVG plot: one polyline + markers per series; `diagonal` draws y = x and y = 2x, x/2.
void writeSvg(const std::string& path, const std::string& title, const std::string& xLabel,
              const std::string& yLabel,
              const std::vector<std::pair<std::string, std::vector<Point>>>& series, bool diagonal) {
  double x0 = 1e300, x1 = 0, y0 = 1e300, y1 = 0;
  for (const auto& [n, pts] : series)
    for (const Point& p : pts)
      if (p.x > 0 && p.y > 0)
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  if (!(x1 > 0)) return;
  if (diagonal) x0 = y0 = std::min(x0, y0), x1 = y1 = std::max(x1, y1);
  const double lx0 = std::floor(std::log10(x0)), lx1 = std::max(std::ceil(std::log10(x1)), lx0 + 1);
  const double ly0 = std::floor(std::log10(y0)), ly1 = std::max(std::ceil(std::log10(y1)), ly0 + 1);
  const double W = 640, H = 440, L = 80, R = 20, T = 40, B = 50;
  auto px = [&](double v) { return L + (std::log10(v) - lx0) / (lx1 - lx0) * (W - L - R); };
  auto py = [&](double v) { return H - B - (std::log10(v) - ly0) / (ly1 - ly0) * (H - T - B); };
  std::ofstream out(path);
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  out << "<text x='" << W / 2 << "' y='20' text-anchor='middle' font-size='14'>" << title << "</text>\n";
  for (double e = lx0; e <= lx1; ++e)
    out << "<line x1='" << px(std::pow(10, e)) << "' y1='" << T << "' x2='" << px(std::pow(10, e)) << "' y2='"
        << H - B << "' stroke='#ddd'/><text x='" << px(std::pow(10, e)) << "' y='" << H - B + 16
        << "' text-anchor='middle'>1e" << int(e) << "</text>\n";
  for (double e = ly0; e <= ly1; ++e)
    out << "<line x1='" << L << "' y1='" << py(std::pow(10, e)) << "' x2='" << W - R << "' y2='"
        << py(std::pow(10, e)) << "' stroke='#ddd'/><text x='" << L - 6 << "' y='" << py(std::pow(10, e)) + 4
        << "' text-anchor='end'>1e" << int(e) << "</text>\n";
  out << "<text x='" << (L + W - R) / 2 << "' y='" << H - 12 << "' text-anchor='middle'>" << xLabel
      << "</text>\n";
  out << "<text x='16' y='" << (T + H - B) / 2 << "' text-anchor='middle' transform='rotate(-90 16 "
      << (T + H - B) / 2 << ")'>" << yLabel << "</text>\n";
  if (diagonal) {
    const double a = std::pow(10, lx0), b = std::pow(10, lx1);
    for (const auto& [f, dash] :
         std::vector<std::pair<double, const char*>>{{1, ""}, {2, "4,4"}, {0.5, "4,4"}})
      out << "<line x1='" << px(a) << "' y1='" << py(a * f) << "' x2='" << px(b) << "' y2='" << py(b * f)
          << "' stroke='#888' stroke-dasharray='" << dash << "'/>\n";
    out << "<text x='" << W - R - 4 << "' y='" << T + 14 << "' text-anchor='end' fill='#888'>solid: equal; "
        << "dashed: 2x and 1/2x</text>\n";
  }
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};
  for (std::size_t c = 0; c < series.size(); ++c) {
    const char* col = colours[c % 5];
    out << "<polyline fill='none' stroke-width='1.5' stroke='" << col << "' points='";
    for (const Point& p : series[c].second)
      if (p.x > 0 && p.y > 0) out << px(p.x) << "," << py(p.y) << " ";
    out << "'/>\n";
    for (const Point& p : series[c].second)
      if (p.x > 0 && p.y > 0)
        out << "<circle r='3' fill='" << col << "' cx='" << px(p.x) << "' cy='" << py(p.y) << "'/>\n";
    out << "<text x='" << L + 10 << "' y='" << T + 16 + 16 * double(c) << "' fill='" << col << "'>"
        << series[c].first << "</text>\n";
  }
  out << "</svg>\n";
}

RenderSettings at(RenderSettings s, double step) {
  s.step = step;
  return s;
}
}  // namespace

void writeErrorReport(const ErrorReportInput& in) {
  const RenderScene& scene = *in.scene;
  const Image& ref = *in.reference;

  // ---- f. estimated against true error ---------------------------------------------------------
  std::cout
      << "## f. Estimated against true error (" << in.settings.width << "x" << in.settings.height
      << ", render.error_estimate; true = against the reference at step " << fmt("%.6g", in.referenceStep)
      << ")\n\n| step | estimated RMSE | true RMSE | est / true | estimated max | true max | est / true "
         "| order | correlation | refined | estimate ms | render ms | overhead "
         "|\n|---|---:|---:|---:|---:|---:|---:|---:|"
         "---:|---:|---:|---:|---:|\n";
  std::vector<Point> rmsePts, maxPts;
  for (const LadderRung& r : in.rungs) {
    const RenderSettings s = at(in.settings, r.step);
    std::vector<double> t;
    ErrorEstimate e;
    for (int k = 0; k < in.repeat; ++k) {
      e = estimateError(scene, in.camera, s, *r.image);
      t.push_back(e.seconds);
    }
    const Err truth = compare(*r.image, ref);
    rmsePts.push_back({truth.rmse, e.rmse});
    maxPts.push_back({truth.maxAbs, e.maxAbs});
    std::cout << "| " << r.label << " = " << fmt("%.6g", r.step) << " | " << sci(e.rmse) << " | "
              << sci(truth.rmse) << " | " << fmt("%.2f", e.rmse / truth.rmse) << " | " << sci(e.maxAbs)
              << " | " << sci(truth.maxAbs) << " | " << fmt("%.2f", e.maxAbs / truth.maxAbs) << " | "
              << fmt("%.2f", e.order) << " | " << fmt("%.2f", e.correlation) << " | " << e.refinedBlocks
              << ", " << e.pixels << ", " << e.searchPixels << ", " << e.confirmPixels << " | "
              << fmt("%.1f", median(t) * 1e3) << " | " << fmt("%.1f", r.seconds * 1e3) << " | "
              << fmt("%.1f %%", 100 * median(t) / r.seconds) << " |\n";
  }
  const int W = in.settings.width, H = in.settings.height;
  const Footprint footprint = volumeFootprint(scene, Camera(in.camera, W, H), W, H);
  const PixelRect fb = footprint.bounds();
  std::cout
      << "\nThe estimate re-renders at h/2 and 2h " << errorEstimatePixels(W, H, footprint).size()
      << " pixels (one per " << errorEstimateStride(W, H, footprint) << "x"
      << errorEstimateStride(W, H, footprint) << " block of the volume's footprint, "
      << fmt("%.0f", footprint.area()) << " pixels within " << fb.x1 - fb.x0 << "x" << fb.y1 - fb.y0
      << " of the " << W << "x" << H
      << "), then the whole of the blocks next to the largest differences, then searches for the "
         "largest error at h/2 and confirms it at h/4 (refined: stage-2 blocks, pixels at h/2 and 2h in all, "
         "stage-3 pixels at h/2, stage-4 pixels at h/4); estimate ms is the median of "
      << in.repeat
      << " (wall time, this machine's load; callgrind counts are in docs/benchmarks.md). True max: over "
         "every pixel of the image.\n\n";

  // ---- g. render.target_error against the best fixed step --------------------------------------
  const double eMax = compare(*in.rungs.front().image, ref).rmse,
               eMin = compare(*in.rungs.back().image, ref).rmse;
  std::cout
      << "## g. render.target_error against the best fixed step (RMSE targets within the ladder's errors)\n\n"
         "| target E | chosen step | trials | search ms | render ms | target_error total ms | true RMSE | "
         "best fixed step (true RMSE <= E) | its render ms | its true RMSE | total / fixed |\n"
         "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::vector<Point> targetPts, fixedPts;
  for (const double E : {3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6}) {
    if (E > eMax || E < eMin) continue;
    // The best fixed step: interpolated in log-log on the ladder's true errors, then shrunk by
    // 5 % until the true error is <= E (an oracle: it needs the reference).
    double hFixed = in.rungs.back().step;
    for (std::size_t i = 0; i + 1 < in.rungs.size(); ++i) {
      const double ea = compare(*in.rungs[i].image, ref).rmse, eb = compare(*in.rungs[i + 1].image, ref).rmse;
      if (ea >= E && eb <= E) {
        const double f = std::log(ea / E) / std::log(ea / eb);
        hFixed = std::exp(std::log(in.rungs[i].step) +
                          f * (std::log(in.rungs[i + 1].step) - std::log(in.rungs[i].step)));
        break;
      }
    }
    Image fixedImg;
    for (int k = 0; k < 40; ++k, hFixed *= 0.95) {
      fixedImg = renderImage(scene, in.camera, at(in.settings, hFixed));
      if (compare(fixedImg, ref).rmse <= E) break;
    }
    RenderSettings ts = in.settings;
    ts.error.targetError = E;
    std::vector<double> search, render, total, fixed;
    StepChoiceResult c;
    Image img;
    for (int k = 0; k < in.repeat; ++k) {  // alternated: target route, fixed step, ...
      const auto t0 = std::chrono::steady_clock::now();
      c = chooseStep(scene, in.camera, ts);
      RenderStats st;
      img = renderImage(scene, in.camera, at(ts, c.step), &st);
      total.push_back(seconds(t0));
      search.push_back(c.seconds);
      render.push_back(st.seconds);
      RenderStats fs;
      renderImage(scene, in.camera, at(in.settings, hFixed), &fs);
      fixed.push_back(fs.seconds);
    }
    const Err truth = compare(img, ref), fixedTruth = compare(fixedImg, ref);
    targetPts.push_back({E, median(total)});
    fixedPts.push_back({E, median(fixed)});
    std::cout << "| " << fmt("%.0e", E) << " | " << fmt("%.4g", c.step) << " | " << c.trials << " | "
              << fmt("%.1f", median(search) * 1e3) << " | " << fmt("%.1f", median(render) * 1e3) << " | "
              << fmt("%.1f", median(total) * 1e3) << " | " << sci(truth.rmse)
              << (truth.rmse <= E ? "" : " (MISSED)") << " | " << fmt("%.4g", hFixed) << " | "
              << fmt("%.1f", median(fixed) * 1e3) << " | " << sci(fixedTruth.rmse) << " | "
              << fmt("%.2f", median(total) / median(fixed)) << " |\n";
  }
  std::cout
      << "\nMedians of " << in.repeat
      << " runs, target route and fixed step alternated. target_error total = chooseStep + the render at "
         "its step (the frame's own estimate after it is not included, nor in the fixed step's time). The "
         "best fixed step is an oracle: it is found with the reference, which a user does not have.\n\n";

  // ---- h. the converged reference against the reference integrator ------------------------------
  if (in.checkWidth > 0 && scene.volume) {
    RenderSettings cs = in.settings;
    cs.width = in.checkWidth;
    cs.height = in.checkHeight;
    // The volume alone (the integrator has no surfaces): the same volume, transfer function,
    // shading, lighting and camera.
    SurfaceSet none;
    RenderScene vol = scene;
    vol.surfaces = &none;
    const SurfaceAccel accel = SurfaceAccel::build(&scene.volume->lattice(), none, cs.indexBuilder);
    vol.accel = &accel;
    vol.bricks = makeBrickTable(vol, cs);
    const auto t0 = std::chrono::steady_clock::now();
    const Image exact = reference::renderReference(vol, in.camera, cs);
    const double refSeconds = seconds(t0);
    // The bench's method on the same image: h/16 halved until converged (here: the levels the
    // ladder used, down to referenceStep).
    const double h = in.rungs[in.rungs.size() / 2].step;
    std::cout << "## h. The converged reference against the independent reference integrator (volume only, "
              << cs.width << "x" << cs.height << "; integrator " << fmt("%.1f", refSeconds) << " s)\n\n"
              << "| step | RMSE vs integrator | max abs vs integrator |\n|---|---:|---:|\n";
    for (double s = h; s >= in.referenceStep * 0.999; s /= 2) {
      const Err d = compare(renderImage(vol, in.camera, at(cs, s)), exact);
      std::cout << "| " << fmt("%.6g", s)
                << (std::abs(s - in.referenceStep) < 1e-12 * s ? " (the bench's reference)" : "") << " | "
                << sci(d.rmse) << " | " << sci(d.maxAbs) << " |\n";
    }
    std::cout
        << "\nThe integrator shares no sampling code with the renderer "
           "(tests/reference/ReferenceIntegrator.h); "
           "the renderer converges to it, and the bench's reference step is converged to the precision shown."
           "\n\n";
  }

  if (!in.svgPrefix.empty()) {
    writeSvg(in.svgPrefix + "-estimate.svg", "Estimated against true error, every ladder rung",
             "true error against the converged reference", "estimated error",
             {{"RMSE", rmsePts}, {"max abs", maxPts}}, true);
    writeSvg(in.svgPrefix + "-target.svg", "Time to meet a requested RMSE", "requested RMSE E",
             "seconds (median)",
             {{"render.target_error (search + render)", targetPts}, {"best fixed step (oracle)", fixedPts}},
             false);
    std::cout << "Plots: " << in.svgPrefix << "-estimate.svg, " << in.svgPrefix << "-target.svg\n\n";
  }
}

}  // namespace voxsurf::bench
