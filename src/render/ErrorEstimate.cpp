#include "render/ErrorEstimate.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <unordered_map>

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

// The coarsest step chooseStep tries: a quarter of the volume's shortest side, so that the
// estimate's coarsest level (2h) still cuts every ray crossing that side into two pieces or
// more. Coarser, a ray is a sample or two and the differences no longer follow the model.
double coarsestStep(const RenderScene& scene) {
  const Box3 b = scene.volume->lattice().bounds();
  double side = 1e300;
  for (const double d : {b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z})
    if (d > 0) side = std::min(side, d);
  return side < 1e300 ? 0.25 * side : 0.0;
}

double baseStep(const RenderScene& scene, const RenderSettings& settings) {
  return (settings.step > 0 ? settings.step : defaultStep(*scene.volume)) * settings.stepScale;
}

// The estimate's levels: one PixelRenderer per step, built on its first use and kept for every
// later call at that step (the estimate renders a few dozen small sets of pixels).
class Levels {
 public:
  Levels(const RenderScene& scene, const CameraDesc& camera, const RenderSettings& settings)
      : m_scene(scene), m_camera(camera), m_settings(settings) {}

  /// `pixels` at `step` (world units); their volume samples are added to `samples`, and each
  /// pixel's own are put in `pixelSamples` when given.
  std::vector<Rgba> render(double step, const std::vector<PixelXY>& pixels, std::uint64_t& samples,
                           std::vector<std::uint64_t>* pixelSamples = nullptr) {
    RenderStats st;
    std::vector<Rgba> out = at(step).render(pixels, &st, pixelSamples);
    samples += st.samples;
    return out;
  }

 private:
  const PixelRenderer& at(double step) {
    for (const auto& [s, r] : m_renderers)
      if (s == step) return *r;
    RenderSettings settings = m_settings;
    settings.step = step;
    settings.stepScale = 1;  // `step` is the step itself
    m_renderers.emplace_back(step, std::make_unique<PixelRenderer>(m_scene, m_camera, settings));
    return *m_renderers.back().second;
  }

  const RenderScene& m_scene;
  const CameraDesc& m_camera;
  RenderSettings m_settings;
  std::vector<std::pair<double, std::unique_ptr<PixelRenderer>>> m_renderers;
};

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
  return std::clamp(int(std::sqrt(pixels / 1024.0)), 1, kMaxStride);
}

int errorEstimateStride(int width, int height, const Footprint& footprint) {
  const int s = errorEstimateStride(width, height);
  return std::min(s, std::clamp(int(std::sqrt(footprint.area() / double(kFootprintPixels))), 1, kMaxStride));
}

std::vector<PixelXY> errorEstimatePixels(int width, int height) {
  return errorEstimatePixels(width, height, Footprint::whole(width, height));
}

std::vector<PixelXY> errorEstimatePixels(int width, int height, const Footprint& footprint) {
  std::vector<PixelXY> out;
  if (footprint.empty()) return out;
  const int s = errorEstimateStride(width, height, footprint);
  const PixelRect b = footprint.bounds();
  // The blocks that meet the footprint, in row-major order of the whole image's blocks.
  for (int by = b.y0 / s; by * s < std::min(height, b.y1); ++by)
    for (int bx = b.x0 / s; bx * s < std::min(width, b.x1); ++bx) {
      if (!footprint.meets({bx * s, by * s, bx * s + s, by * s + s})) continue;
      const std::uint32_t h = mix(std::uint32_t(bx) * 0x9e3779b9U ^ mix(std::uint32_t(by) + 0x632be5abU));
      const int w = std::min(s, width - bx * s), hgt = std::min(s, height - by * s);
      out.push_back({bx * s + int(h % std::uint32_t(w)), by * s + int((h >> 16) % std::uint32_t(hgt))});
    }
  return out;
}

ErrorEstimate richardsonEstimate(const std::vector<Rgba>& at2h, const std::vector<Rgba>& atH,
                                 const std::vector<Rgba>& atHalf, const std::vector<double>& weights,
                                 double totalWeight) {
  ErrorEstimate e;
  e.valid = true;
  e.pixels = int(atH.size());
  // Weighted second moments of the two differences dc = I(2h) - I(h) and df = I(h) - I(h/2)
  // over every sampled pixel and channel (a pixel's weight is the number of image pixels it
  // stands for), and the largest |df|.
  double A = 0, B = 0, C = 0, W = 0, maxDf = 0;
  auto channels = [](const Rgba& c) { return std::array<double, 4>{c.r, c.g, c.b, c.a}; };
  for (std::size_t i = 0; i < atH.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    const auto a = channels(at2h[i]), b = channels(atH[i]), c = channels(atHalf[i]);
    W += w;
    for (int k = 0; k < 4; ++k) {
      const double dc = a[k] - b[k], df = b[k] - c[k];
      A += w * dc * dc, B += w * df * df, C += w * dc * df;
      maxDf = std::max(maxDf, std::abs(df));
    }
  }
  if (totalWeight > 0) W = totalWeight;  // the pixels not sampled hold no error
  if (!(B > 0)) return e;                // h and h/2 agree to the bit: nothing left to extrapolate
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
  e.rmse = factor * std::sqrt(B / (4.0 * W));
  e.maxAbs = factor * maxDf;
  return e;
}

namespace {
// The estimate at settings' step; the sampled values at h come from `image` when given (the
// frame just rendered), else they are rendered too.
ErrorEstimate estimateAt(const RenderScene& scene, const CameraDesc& camera, const RenderSettings& settings,
                         const Image* image, const SideRender* stage1 = nullptr) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!volumeVisible(scene)) {
    ErrorEstimate exact;
    exact.valid = true;
    return exact;
  }
  const double h = baseStep(scene, settings);
  // The three levels cut the faces of the same cells, those thinner than the frame's step:
  // they then differ in the step alone, as the model assumes, and the 2h level of a grid with
  // cells of about h keeps the brick sampler instead of cutting every face (3x the cost).
  RenderSettings levelSettings = settings;
  if (!(levelSettings.thinStep > 0)) levelSettings.thinStep = h;
  Levels levels(scene, camera, levelSettings);
  const int width = settings.width, height = settings.height;
  const double imagePixels = double(width) * double(height);
  const Footprint footprint = volumeFootprint(scene, Camera(camera, width, height), width, height);
  const int stride = errorEstimateStride(width, height, footprint);
  std::uint64_t samples = 0;
  auto valuesAtH = [&](const std::vector<PixelXY>& px) {
    if (!image) return levels.render(h, px, samples);
    std::vector<Rgba> out;
    out.reserve(px.size());
    for (const PixelXY& p : px) out.push_back(image->at(p.x, p.y));
    return out;
  };
  // Stage 3 (the largest error, docs/algorithm.md): the error of iso-shell rims and grazing rays
  // sits in clusters of a few pixels that a 1/stride^2 subset mostly misses, and it varies
  // smoothly enough across a cluster to be climbed. At each spacing d (stride/2, halved down to
  // 1), the kSearchSeeds largest |df| seen so far, at least d apart and not yet expanded at d,
  // have their 8 neighbours at +-d rendered at h/2 (their h values are the frame's): a beam that
  // gathers where the differences are largest. The max is then the fit's factor times the
  // largest |df| seen; these pixels, chosen by their values, stay out of the RMSE.
  auto maxChannel = [](const Rgba& a, const Rgba& b) {
    return std::max({std::abs(double(a.r) - b.r), std::abs(double(a.g) - b.g), std::abs(double(a.b) - b.b),
                     std::abs(double(a.a) - b.a)});
  };
  auto key = [&](int x, int y) { return std::uint64_t(y) * std::uint64_t(width) + std::uint64_t(x); };
  // |df| of every pixel rendered at h/2, and where: the stages' candidates for the largest error.
  std::vector<std::pair<double, PixelXY>> all;
  auto collectDifferences = [&](const std::vector<PixelXY>& seen, const std::vector<Rgba>& seenH,
                                const std::vector<Rgba>& seenHalf) {
    for (std::size_t i = 0; i < seen.size(); ++i) all.push_back({maxChannel(seenH[i], seenHalf[i]), seen[i]});
  };
  auto searchLargestDifference = [&](ErrorEstimate& est) {
    std::unordered_map<std::uint64_t, int> seenAt;  // pixel -> the finest spacing it was expanded at
    double largest = 0;
    for (const auto& [d, px] : all) {
      seenAt[key(px.x, px.y)] = 1 << 30;
      largest = std::max(largest, d);
    }
    if (!(largest > 0)) return 0;
    const double factor = est.maxAbs / largest;  // the fit's (richardsonEstimate)
    int searched = 0;
    for (int d = stride / 2; d >= 1; d /= 2) {
      // The centres: the largest differences seen so far, at least d apart, not yet expanded at d.
      std::stable_sort(all.begin(), all.end(),
                       [](const auto& p, const auto& q) { return p.first > q.first; });
      std::vector<PixelXY> centre;
      for (const auto& [v, px] : all) {
        if (int(centre.size()) == kSearchSeeds || !(v > 0)) break;
        if (seenAt[key(px.x, px.y)] <= d) continue;
        bool apart = true;
        for (const PixelXY& c : centre)
          apart = apart && std::max(std::abs(c.x - px.x), std::abs(c.y - px.y)) >= d;
        if (apart) centre.push_back(px);
      }
      std::vector<PixelXY> more;
      for (const PixelXY& c : centre) {
        seenAt[key(c.x, c.y)] = d;
        for (int dy = -d; dy <= d; dy += d)
          for (int dx = -d; dx <= d; dx += d) {
            const int x = c.x + dx, y = c.y + dy;
            if (x < 0 || y < 0 || x >= width || y >= height || seenAt.count(key(x, y))) continue;
            seenAt[key(x, y)] = 1 << 30;
            more.push_back({x, y});
          }
      }
      if (more.empty()) continue;
      const std::vector<Rgba> mH = valuesAtH(more);
      const std::vector<Rgba> mHalf = levels.render(0.5 * h, more, samples);
      for (std::size_t i = 0; i < more.size(); ++i) {
        const double v = maxChannel(mH[i], mHalf[i]);
        all.push_back({v, more[i]});
        largest = std::max(largest, v);
      }
      searched += int(more.size());
    }
    est.maxAbs = factor * largest;
    return searched;
  };
  // Stage 4 (docs/algorithm.md): the largest |df| can belong to a pixel whose error is not
  // monotone in the step (its h/2 value worse than its h value: a sample moving across a hit or
  // a thin shell between the levels), which the fit's factor then makes an overestimate (fig6 with
  // its meshes at h/10: 2.5x the true max). So the pixels holding the largest estimates are also
  // rendered at h/4, and each then takes its error from I(h) - I(h/4), two levels apart, with the
  // fit's model there (ratio r^2, correlation g^2), until the largest estimate is a confirmed one.
  auto confirmLargest = [&](ErrorEstimate& est) {
    if (!(est.maxAbs > 0) || all.empty()) return 0;
    double largest = 0;
    for (const auto& p : all) largest = std::max(largest, p.first);
    if (!(largest > 0)) return 0;
    const double factor = est.maxAbs / largest;
    const double r2 = std::exp2(2 * est.order), g2 = est.correlation * est.correlation;
    const double factor4 =
        1 / std::sqrt(std::max(1 - 2 * g2 / r2 + 1 / (r2 * r2), (1 - 1 / r2) * (1 - 1 / r2)));
    std::vector<std::pair<double, PixelXY>> estimate(all.size());  // per candidate, and confirmed or not
    std::vector<char> confirmed(all.size(), 0);
    for (std::size_t i = 0; i < all.size(); ++i) estimate[i] = {factor * all[i].first, all[i].second};
    std::vector<std::size_t> order(all.size());
    int done = 0;
    for (;;) {
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return estimate[a].first > estimate[b].first; });
      std::vector<std::size_t> batch;
      for (const std::size_t i : order) {
        if (confirmed[i] || int(batch.size()) == std::min(kConfirmBatch, kConfirmPixels - done)) break;
        batch.push_back(i);
      }
      if (batch.empty()) break;  // the largest is confirmed, or the budget is spent
      std::vector<PixelXY> px;
      for (const std::size_t i : batch) px.push_back(estimate[i].second);
      const std::vector<Rgba> mH = valuesAtH(px);
      const std::vector<Rgba> mQuarter = levels.render(0.25 * h, px, samples);
      for (std::size_t j = 0; j < batch.size(); ++j) {
        estimate[batch[j]].first = factor4 * maxChannel(mH[j], mQuarter[j]);
        confirmed[batch[j]] = 1;
      }
      done += int(batch.size());
    }
    double m = 0;
    for (const auto& e : estimate) m = std::max(m, e.first);
    est.maxAbs = m;
    return done;
  };
  auto blockArea = [&](const PixelXY& p) {
    return double(std::min(stride, width - p.x / stride * stride)) *
           double(std::min(stride, height - p.y / stride * stride));
  };

  // Stage 1: the stratified subset, one pixel per block, each standing for its block.
  std::vector<PixelXY> pixels = errorEstimatePixels(width, height, footprint);
  if (pixels.empty()) {  // the visible volume is out of view: every step gives this image
    ErrorEstimate exact;
    exact.valid = true;
    exact.step = h;
    exact.seconds = since(t0);
    return exact;
  }
  std::vector<Rgba> atH = valuesAtH(pixels);
  const std::uint64_t beforeStage1 = samples;
  std::vector<Rgba> atHalf, at2h;
  double stage1Seconds = 0;  // when rendered with the frame (its threads' time / their number)
  if (stage1) {
    if (stage1->pixels.size() != pixels.size() || stage1->values.size() != 2 ||
        stage1->steps != std::vector<double>{0.5 * h, 2.0 * h})
      throw RenderError("estimateError: the side render is not this frame's stage 1 (errorEstimateSide)");
    atHalf = stage1->values[0];
    at2h = stage1->values[1];
    samples += stage1->samples;
    stage1Seconds = stage1->threadSeconds / std::max(1, stage1->threads);
  } else {
    atHalf = levels.render(0.5 * h, pixels, samples);
    at2h = levels.render(2.0 * h, pixels, samples);
  }
  const std::uint64_t stage1Samples = samples - beforeStage1;  // at h/2 and 2h
  const std::size_t n1 = pixels.size();
  std::vector<double> weights(n1);
  for (std::size_t i = 0; i < n1; ++i) weights[i] = blockArea(pixels[i]);

  // Stage 2 (docs/algorithm.md): the error is concentrated (a few per cent of the pixels hold
  // most of its square), so the blocks whose stage-1 pixel differs most between the steps are
  // rendered whole, and their pixels then stand for themselves.
  // The pixel cap counts the whole image's blocks, sampled or not (outside the footprint they
  // hold no error): a footprint does not change the cap of a frame at the image's own stride.
  const int blocksX = (width + stride - 1) / stride, blocksY = (height + stride - 1) / stride;
  const double imageBlocks = double(blocksX) * double(blocksY);
  const std::size_t refine =
      stride > 1
          ? std::min(n1, std::size_t(std::ceil(kRefinePixels * imageBlocks / double(stride * stride - 1))))
          : 0;
  int refinedBlocks = 0;
  if (refine > 0) {
    const ErrorEstimate first = richardsonEstimate(at2h, atH, atHalf, weights, imagePixels);
    const double r2 = std::exp2(2 * first.order);
    std::vector<double> own(n1), score(n1);
    for (std::size_t i = 0; i < n1; ++i) {
      const Rgba &a = at2h[i], &b = atH[i], &c = atHalf[i];
      const double dc[4] = {a.r - b.r, a.g - b.g, a.b - b.b, a.a - b.a};
      const double df[4] = {b.r - c.r, b.g - c.g, b.b - c.b, b.a - c.a};
      for (int k = 0; k < 4; ++k) own[i] += df[k] * df[k] + dc[k] * dc[k] / r2;
    }
    // A block is ranked by its neighbours' differences, not its own: its own stage-1 pixel then
    // stays an unbiased sample of it when it is not chosen (ranking by the pixel itself would
    // keep only the low ones, and bias the estimate low). Blocks outside the footprint have no
    // pixel (and no difference).
    // The sampled blocks lie in [fx0, fx1) x [fy0, fy1); `sampled` maps each block there to its
    // stage-1 pixel, or -1 where the block misses the footprint.
    const PixelRect fb = footprint.bounds();
    const int fx0 = fb.x0 / stride, fy0 = fb.y0 / stride;
    const int fx1 = (fb.x1 - 1) / stride + 1, fy1 = (fb.y1 - 1) / stride + 1;
    const std::size_t fw = std::size_t(fx1 - fx0);
    std::vector<std::int32_t> sampled(fw * std::size_t(fy1 - fy0), -1);
    for (std::size_t i = 0; i < n1; ++i)
      sampled[std::size_t(pixels[i].y / stride - fy0) * fw + std::size_t(pixels[i].x / stride - fx0)] =
          std::int32_t(i);
    auto ownAt = [&](int bx, int by) {
      if (bx < fx0 || by < fy0 || bx >= fx1 || by >= fy1) return 0.0;
      const std::int32_t i = sampled[std::size_t(by - fy0) * fw + std::size_t(bx - fx0)];
      return i < 0 ? 0.0 : own[std::size_t(i)];
    };
    for (std::size_t i = 0; i < n1; ++i) {
      const int bx = pixels[i].x / stride, by = pixels[i].y / stride;
      double m = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (dx || dy) m = std::max(m, ownAt(bx + dx, by + dy));
      score[i] = m;
    }
    std::vector<std::size_t> order(n1);
    for (std::size_t i = 0; i < n1; ++i) order[i] = i;
    std::partial_sort(
        order.begin(), order.begin() + std::ptrdiff_t(refine), order.end(),
        [&](std::size_t x, std::size_t y) { return score[x] > score[y] || (score[x] == score[y] && x < y); });
    // In ranked order, until stage 2 has cost kRefineShare of stage 1's samples (or the pixel cap
    // `refine` is reached): the refined blocks are often the costly rays (long paths through
    // dense volume, iso shells), so a pixel count would not bound it. A block is taken while the
    // samples spent before it are under the budget. The blocks are rendered a batch at a time,
    // one call per level, and the batch's blocks taken by that rule in order, so the estimate is
    // the one a block at a time gives; the blocks past the budget are rendered in vain. The
    // first batch is one block: the blocks ranked first are the costly ones (their rays are the
    // hardest), and one often spends the budget (fig6, fig7). Then the batch is what the rest of
    // the budget buys at the mean cost of a block so far, at most kRefineBatch.
    const std::uint64_t budget = std::uint64_t(kRefineShare * double(stage1Samples));
    std::uint64_t spent = 0;
    std::size_t j = 0;
    bool rest = true;  // false once a block's score is 0: the rest agree to the bit at every step
    while (rest && j < refine && spent < budget) {
      const double most = settings.error.refineBatch > 0 ? settings.error.refineBatch : kRefineBatch;
      const double buys =
          refinedBlocks == 0 ? 1.0 : double(budget - spent) / (double(spent) / refinedBlocks + 1e-300);
      const std::size_t want = std::size_t(std::clamp(std::floor(buys), 1.0, most));
      std::vector<std::size_t> batch, firstOf;  // the blocks, and where each one's pixels start
      std::vector<PixelXY> more;
      for (; batch.size() < want && j < refine; ++j) {
        const std::size_t i = order[j];
        if (!(score[i] > 0)) {
          rest = false;
          break;
        }
        batch.push_back(i);
        firstOf.push_back(more.size());
        const int x0 = pixels[i].x / stride * stride, y0 = pixels[i].y / stride * stride;
        for (int y = y0; y < std::min(height, y0 + stride); ++y)
          for (int x = x0; x < std::min(width, x0 + stride); ++x)
            if (x != pixels[i].x || y != pixels[i].y) more.push_back({x, y});
      }
      firstOf.push_back(more.size());
      if (batch.empty()) break;
      std::vector<std::uint64_t> costHalf, cost2h;
      const std::vector<Rgba> mHalf = levels.render(0.5 * h, more, samples, &costHalf);
      const std::vector<Rgba> m2h = levels.render(2.0 * h, more, samples, &cost2h);
      std::size_t taken = 0;
      for (; taken < batch.size() && spent < budget; ++taken) {
        for (std::size_t k = firstOf[taken]; k < firstOf[taken + 1]; ++k) spent += costHalf[k] + cost2h[k];
        weights[batch[taken]] = 1;
        ++refinedBlocks;
      }
      const std::vector<PixelXY> kept(more.begin(), more.begin() + std::ptrdiff_t(firstOf[taken]));
      const std::vector<Rgba> mH = valuesAtH(kept);
      pixels.insert(pixels.end(), kept.begin(), kept.end());
      atH.insert(atH.end(), mH.begin(), mH.end());
      atHalf.insert(atHalf.end(), mHalf.begin(), mHalf.begin() + std::ptrdiff_t(kept.size()));
      at2h.insert(at2h.end(), m2h.begin(), m2h.begin() + std::ptrdiff_t(kept.size()));
      weights.resize(pixels.size(), 1.0);
    }
  }
  ErrorEstimate e = richardsonEstimate(at2h, atH, atHalf, weights, imagePixels);
  e.refinedBlocks = refinedBlocks;
  collectDifferences(pixels, atH, atHalf);
  if (stride > 1 && e.maxAbs > 0) e.searchPixels = searchLargestDifference(e);
  const std::uint64_t beforeStage4 = samples;
  e.confirmPixels = confirmLargest(e);
  e.confirmSamples = samples - beforeStage4;
  e.step = h;
  e.samples = samples;
  e.seconds = since(t0) + stage1Seconds;
  return e;
}
}  // namespace

SideRender errorEstimateSide(const RenderScene& scene, const CameraDesc& camera,
                             const RenderSettings& settings) {
  SideRender side;
  if (!volumeVisible(scene)) return side;
  const double h = baseStep(scene, settings);
  const int width = settings.width, height = settings.height;
  side.pixels = errorEstimatePixels(width, height,
                                    volumeFootprint(scene, Camera(camera, width, height), width, height));
  side.steps = {0.5 * h, 2.0 * h};
  return side;
}

ErrorEstimate estimateError(const RenderScene& scene, const CameraDesc& camera,
                            const RenderSettings& settings, const Image& image, const SideRender& stage1) {
  if (image.width != settings.width || image.height != settings.height)
    throw RenderError("estimateError: the image is not settings.width x settings.height");
  if (stage1.pixels.empty()) return estimateAt(scene, camera, settings, &image);
  return estimateAt(scene, camera, settings, &image, &stage1);
}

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

std::pair<double, double> stepSearchRange(const RenderScene& scene, const RenderSettings& settings) {
  if (!volumeVisible(scene)) return {settings.step, settings.step};
  const double base = baseStep(scene, settings);
  return {base / settings.error.sampleBudget, std::max(base, coarsestStep(scene))};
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
  // Not a structured binding: the lambdas below capture them (clang 14 cannot).
  const std::pair<double, double> range = stepSearchRange(scene, settings);
  const double budgetMin = range.first, hMax = range.second;
  const double target = ec.targetError;
  // A step passes when its estimate is at most target / kTargetMargin: the estimate is within
  // 2x of the true error (tested), so the true error is then at most the target. The search
  // stops at an estimate in [bound / 2, bound], a true error in [target / 8, target].
  const double bound = target / kTargetMargin;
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
                       num(hMax) + " (the coarsest step searched), needs about " + num(w.samplesPerFrame) +
                       " volume samples per frame, above render.max_samples " + num(settings.maxSamples) +
                       "; raise render.max_samples (0: no bound) or render.step");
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
    if (v <= bound) {
      if (h > best.step) {
        best.step = h;
        best.estimate = e;
      }
      if (v >= 0.5 * bound || v == 0 || h >= hMax) break;  // close enough (or exact, or coarsest)
    } else {
      failedAt = failedAt > 0 ? std::min(failedAt, h) : h;
      finest = e;
      if (h <= hMin) break;  // the budget's finest step misses
    }
    // Next: aim at the middle of [bound / 2, bound] (in log) with the measured order, never past
    // a known pass or failure.
    double next = h * std::clamp(std::pow(bound / std::sqrt(2.0) / std::max(v, 1e-300),
                                          1.0 / std::max(e.order, kMinOrder)),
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
                     num(metricOf(finest, ec.metric)) + ", above " + num(bound) +
                     " (half the target: the margin for the estimate's accuracy)" +
                     "; raise render.max_samples (0: no bound) or render.target_error");
  throw InputError("render.target_error " + num(target) + " (" + metricName(ec.metric) +
                   ") cannot be met within render.sample_budget " + num(ec.sampleBudget) + ": at step " +
                   num(failedAt) + " (the finest allowed is " + num(hMin) + " = " + num(base) + " / " +
                   num(ec.sampleBudget) + ") the estimated " + metricName(ec.metric) + " is " +
                   num(metricOf(finest, ec.metric)) + ", above " + num(bound) +
                   " (half the target: the margin for the estimate's accuracy)" +
                   "; raise render.target_error or render.sample_budget");
}

}  // namespace voxsurf
