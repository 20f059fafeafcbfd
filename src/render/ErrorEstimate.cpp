#include "render/ErrorEstimate.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "base/Error.h"
#include "render/RayIntegrator.h"
#include "render/WorkEstimate.h"

namespace voxsurf {

namespace {
double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// A fixed 32-bit mix (lowbias32): the position of the subset pixel inside its block.
std::uint32_t mix(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

bool volumeVisible(const RenderScene& scene) { return scene.volume && scene.transferFunction.anyOpacity(); }

double baseStep(const RenderScene& scene, const RenderSettings& settings) {
  return (settings.step > 0 ? settings.step : defaultStep(*scene.volume)) * settings.stepScale;
}

std::vector<Rgba> renderAt(const RenderScene& scene, const CameraDesc& camera, RenderSettings settings,
                           double step, const std::vector<PixelXY>& pixels, std::uint64_t& samples) {
  settings.step = step;
  settings.stepScale = 1;  // `step` is the step itself
  RenderStats st;
  std::vector<Rgba> out = renderPixels(scene, camera, settings, pixels, &st);
  samples += st.samples;
  return out;
}

double metricOf(const ErrorEstimate& e, ErrorMetric m) { return m == ErrorMetric::Rmse ? e.rmse : e.maxAbs; }
const char* metricName(ErrorMetric m) { return m == ErrorMetric::Rmse ? "rmse" : "max"; }

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}
}  // namespace

int errorEstimateStride(int width, int height) {
  const double pixels = double(width) * double(height);
  return std::clamp(int(std::sqrt(pixels / 1024.0)), 1, 8);
}

std::vector<PixelXY> errorEstimatePixels(int width, int height) {
  const int s = errorEstimateStride(width, height);
  std::vector<PixelXY> out;
  for (int by = 0; by * s < height; ++by)
    for (int bx = 0; bx * s < width; ++bx) {
      const std::uint32_t h = mix(std::uint32_t(bx) * 0x9e3779b9U ^ mix(std::uint32_t(by) + 0x632be5abU));
      const int w = std::min(s, width - bx * s), hgt = std::min(s, height - by * s);
      out.push_back({bx * s + int(h % std::uint32_t(w)), by * s + int((h >> 16) % std::uint32_t(hgt))});
    }
  return out;
}

ErrorEstimate richardsonEstimate(const std::vector<Rgba>& at2h, const std::vector<Rgba>& atH,
                                 const std::vector<Rgba>& atHalf) {
  ErrorEstimate e;
  e.valid = true;
  e.pixels = int(atH.size());
  // Second moments of the two differences dc = I(2h) - I(h) and df = I(h) - I(h/2) over every
  // subset pixel and channel, and the largest |df|.
  double A = 0, B = 0, C = 0, maxDf = 0;
  auto channels = [](const Rgba& c) { return std::array<double, 4>{c.r, c.g, c.b, c.a}; };
  for (std::size_t i = 0; i < atH.size(); ++i) {
    const auto a = channels(at2h[i]), b = channels(atH[i]), c = channels(atHalf[i]);
    for (int k = 0; k < 4; ++k) {
      const double dc = a[k] - b[k], df = b[k] - c[k];
      A += dc * dc, B += df * df, C += dc * df;
      maxDf = std::max(maxDf, std::abs(df));
    }
  }
  if (!(B > 0)) return e;  // h and h/2 agree to the bit: nothing left to extrapolate
  // Model (docs/algorithm.md): rms errors E(2h) = r E(h), E(h/2) = E(h) / r, correlation g
  // between neighbouring levels (g^2 two levels apart). Then A/B = r^2 whatever g is, C/B gives g
  // (a quadratic), and E(h)^2 = B / (1 - 2 g / r + 1 / r^2). g = 1 is Richardson's
  // extrapolation, E(h) = rms(df) r / (r - 1); g = 0 (errors uncorrelated from one step to the
  // next, pre-asymptotic) gives E(h) = rms(df) / sqrt(1 + 1 / r^2).
  const double measured = A > 0 ? 0.5 * std::log2(A / B) : kMaxOrder;
  e.order = std::clamp(measured, kMinOrder, kMaxOrder);
  const double r = std::exp2(e.order), k = C / B;
  const double bq = r + (1 + 2 * k) / r, cq = 1 + k * (1 + 1 / (r * r));
  const double disc = bq * bq - 4 * cq;
  double g = disc >= 0 ? 0.5 * (bq - std::sqrt(disc)) : 0.5 * bq;  // the smaller root (or the vertex)
  g = std::clamp(g, -1.0, 1.0);
  e.correlation = g;
  const double denominator = 1 - 2 * g / r + 1 / (r * r);
  const double floorDen = (1 - 1 / r) * (1 - 1 / r);  // the g = 1 value: at most Richardson's factor
  const double factor = 1 / std::sqrt(std::max(denominator, floorDen));
  e.rmse = factor * std::sqrt(B / (4.0 * double(atH.size())));
  e.maxAbs = factor * maxDf;
  return e;
}

namespace {
// The estimate at settings' step; the subset's values at h come from `image` when given (the
// frame just rendered), else they are rendered too.
ErrorEstimate estimateAt(const RenderScene& scene, const CameraDesc& camera, const RenderSettings& settings,
                         const Image* image) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!volumeVisible(scene)) {
    ErrorEstimate exact;
    exact.valid = true;
    return exact;
  }
  const double h = baseStep(scene, settings);
  const std::vector<PixelXY> pixels = errorEstimatePixels(settings.width, settings.height);
  std::uint64_t samples = 0;
  std::vector<Rgba> atH;
  if (image) {
    atH.reserve(pixels.size());
    for (const PixelXY& p : pixels) atH.push_back(image->at(p.x, p.y));
  } else {
    atH = renderAt(scene, camera, settings, h, pixels, samples);
  }
  const std::vector<Rgba> atHalf = renderAt(scene, camera, settings, 0.5 * h, pixels, samples);
  const std::vector<Rgba> at2h = renderAt(scene, camera, settings, 2.0 * h, pixels, samples);
  ErrorEstimate e = richardsonEstimate(at2h, atH, atHalf);
  e.step = h;
  e.samples = samples;
  e.seconds = since(t0);
  return e;
}
}  // namespace

ErrorEstimate estimateError(const RenderScene& scene, const CameraDesc& camera,
                            const RenderSettings& settings, const Image& image) {
  if (image.width != settings.width || image.height != settings.height)
    throw RenderError("estimateError: the image is not settings.width x settings.height");
  return estimateAt(scene, camera, settings, &image);
}

ErrorEstimate estimateError(const RenderScene& scene, const CameraDesc& camera,
                            const RenderSettings& settings) {
  return estimateAt(scene, camera, settings, nullptr);
}

StepChoiceResult chooseStep(const RenderScene& scene, const CameraDesc& camera,
                            const RenderSettings& settings, double startStep, int views) {
  const auto t0 = std::chrono::steady_clock::now();
  const ErrorControl& ec = settings.error;
  StepChoiceResult best;
  if (!volumeVisible(scene)) {  // nothing is sampled: every step is exact
    best.estimate.valid = true;
    best.step = settings.step;
    return best;
  }
  const double base = baseStep(scene, settings);
  const double budgetMin = base / ec.sampleBudget, hMax = 16.0 * base;
  const double target = ec.targetError;
  RenderSettings s = settings;
  s.stepScale = 1;  // every step tried is the step itself
  // The work bound (render.max_samples) on every step tried: the finest step it allows, found by
  // bisection (in log) on the work estimate, raises the budget's finest step.
  const auto overBound = [&](double step) {
    RenderSettings w = s;
    w.step = step;
    return !workBoundViolation(estimateWork(*scene.volume, w, views), w).empty();
  };
  double workMin = 0;  // 0: the bound allows every step in [budgetMin, hMax]
  if (settings.maxSamples > 0 && overBound(budgetMin)) {
    if (overBound(hMax)) {
      const WorkEstimate w = [&] {
        RenderSettings t = s;
        t.step = hMax;
        return estimateWork(*scene.volume, t, views);
      }();
      throw InputError("render.target_error " + num(target) + ": even the coarsest step it may choose, " +
                       num(hMax) + " (16 x the base step " + num(base) + "), needs about " +
                       num(w.samplesPerFrame) + " volume samples per frame, above render.max_samples " +
                       num(settings.maxSamples) + "; raise render.max_samples (0: no bound) or render.step");
    }
    double lo = budgetMin, hi = hMax;  // over the bound at lo, within it at hi
    for (int i = 0; i < 60 && hi > lo * (1 + 1e-9); ++i) {
      const double mid = std::sqrt(lo * hi);
      (overBound(mid) ? lo : hi) = mid;
    }
    workMin = hi;
  }
  const double hMin = std::max(budgetMin, workMin);
  double h = std::clamp(startStep > 0 ? startStep : base, hMin, hMax);
  double failedAt = 0;  // the finest step tried that missed the target (0: none)
  ErrorEstimate finest;
  for (int trial = 0; trial < 8; ++trial) {
    s.step = h;
    if (settings.maxSamples > 0 && overBound(h))  // the work estimate is not monotonic in the step
      throw InputError("render.target_error " + num(target) + ": the step " + num(h) +
                       " the search reached needs more volume samples per frame than render.max_samples " +
                       num(settings.maxSamples) +
                       " allows; raise render.max_samples (0: no bound), "
                       "render.target_error or lower render.sample_budget");
    const ErrorEstimate e = estimateError(scene, camera, s);
    ++best.trials;
    best.samples += e.samples;
    const double v = metricOf(e, ec.metric);
    if (v <= target) {
      if (h > best.step) {
        best.step = h;
        best.estimate = e;
      }
      if (v >= 0.25 * target || v == 0 || h >= hMax) break;  // close enough (or exact, or coarsest)
    } else {
      failedAt = failedAt > 0 ? std::min(failedAt, h) : h;
      finest = e;
      if (h <= hMin) break;  // the budget's finest step misses
    }
    // Next: aim at half the target with the measured order, never past a known bound.
    double next =
        h * std::clamp(std::pow(0.5 * target / std::max(v, 1e-300), 1.0 / std::max(e.order, kMinOrder)),
                       1.0 / 16.0, 8.0);
    if (best.step > 0 && failedAt > 0 && (next <= best.step || next >= failedAt))
      next = std::sqrt(best.step * failedAt);  // bisect in log between feasible and failed
    next = std::clamp(next, hMin, hMax);
    if (next == h) break;
    h = next;
  }
  best.seconds = since(t0);
  if (best.step > 0) return best;
  if (workMin > budgetMin)
    throw InputError("render.target_error " + num(target) + " (" + metricName(ec.metric) +
                     ") cannot be met within render.max_samples " + num(settings.maxSamples) +
                     ": the finest step it allows is " + num(workMin) + " (render.sample_budget " +
                     num(ec.sampleBudget) + " would allow " + num(budgetMin) + "), and at step " +
                     num(failedAt) + " the estimated " + metricName(ec.metric) + " is " +
                     num(metricOf(finest, ec.metric)) +
                     "; raise render.max_samples (0: no bound) or render.target_error");
  throw InputError("render.target_error " + num(target) + " (" + metricName(ec.metric) +
                   ") cannot be met within render.sample_budget " + num(ec.sampleBudget) + ": at step " +
                   num(failedAt) + " (the finest allowed is " + num(hMin) + " = " + num(base) + " / " +
                   num(ec.sampleBudget) + ") the estimated " + metricName(ec.metric) + " is " +
                   num(metricOf(finest, ec.metric)) + "; raise render.target_error or render.sample_budget");
}

}  // namespace voxsurf
