#pragma once
// The discretisation error of a rendered view, estimated by the renderer itself, and the step
// that meets a requested error (docs/algorithm.md, "Error estimate and render-to-error").
//
// Method: a fixed, stratified subset of the pixels (one per stride x stride block, at a
// position hashed from the block, over the blocks that meet the volume's footprint: outside it
// no pixel depends on the step) is rendered again through renderPixels at step h/2 and 2h.
// From the differences dc = I(2h) - I(h) and df = I(h) - I(h/2) over the subset: the measured
// order p = log2(rms(dc) / rms(df)), and the correlation g of the errors at neighbouring steps
// from mean(dc df). The RMSE at step h is rms(df) / sqrt(1 - 2 g 2^-p + 2^-2p): Richardson's
// extrapolation rms(df) 2^p / (2^p - 1) when g = 1 (the asymptotic range), less where the
// errors are not yet smooth in the step (richardsonEstimate; derivation in docs/algorithm.md).
// The largest error is max |df| times the same factor. Deterministic: the subset and every
// pixel are the same on every run and thread count.
#include <cstdint>
#include <utility>
#include <vector>

#include "render/Renderer.h"
#include "render/VolumeFootprint.h"

namespace voxsurf {

struct ErrorEstimate {
  bool valid = false;  ///< false: not estimated (render.error_estimate: false)
  double step = 0;     ///< the step of the estimated image, world units (0: no visible volume)
  /// Estimated RMSE against the converged image over every pixel and channel of premultiplied
  /// RGBA, and the largest estimated |error| over the subset's pixels and channels.
  double rmse = 0, maxAbs = 0;
  double order = 0;  ///< measured convergence order used (clamped, see kMinOrder); 0 when exact
  /// Measured correlation of the errors at neighbouring steps, in [-1, 1]: 1 in the asymptotic
  /// range (Richardson), about 0 where the errors change from step to step (pre-asymptotic).
  double correlation = 0;
  int pixels = 0;                    ///< pixels sampled (each rendered at h/2 and 2h), both stages
  int refinedBlocks = 0;             ///< stage-2 blocks rendered whole
  int searchPixels = 0;              ///< stage-3 pixels (the largest error's search), rendered at h/2 only
  int confirmPixels = 0;             ///< stage-4 pixels (the largest error's confirmation), rendered at h/4
  std::uint64_t samples = 0;         ///< volume samples the estimate cost
  std::uint64_t confirmSamples = 0;  ///< of which stage 4's (at h/4)
  double seconds = 0;                ///< wall time the estimate cost
};

/// The measured order is clamped to [kMinOrder, kMaxOrder] before extrapolating: below it the
/// pair of differences is pre-asymptotic or noise, and 2^p/(2^p-1) would blow up.
constexpr double kMinOrder = 0.75, kMaxOrder = 3.0;
/// Stage 2 renders whole blocks, ranked by their neighbours' stage-1 differences, until it has
/// cost kRefineShare of stage 1's volume samples (at most one block more) or rendered
/// kRefinePixels of stage 1's pixel count: samples bound the cost where the refined rays sample
/// a lot (fig6), pixels where per-ray costs dominate (fig8). They are rendered up to
/// kRefineBatch at a time, and taken as one at a time would take them.
constexpr double kRefineShare = 1.0 / 3.0, kRefinePixels = 0.2;
constexpr int kRefineBatch = 16;
/// Stage 3 climbs from this many of the largest differences (at most 8 pixels per seed and level,
/// log2(stride) levels: 192 pixels at stride 10) to find the image's largest error.
constexpr int kSearchSeeds = 8;
/// Stage 4 renders the pixels holding the largest estimated errors at h/4 too, kConfirmBatch at
/// a time, at most kConfirmPixels, until the largest estimate is one confirmed two levels apart.
constexpr int kConfirmBatch = 4, kConfirmPixels = 16;

/// The subset for a width x height image: one pixel per block of errorEstimateStride() pixels
/// square, at a fixed pseudo-random position inside the block (clipped at the image edge), for
/// the blocks that meet `footprint` (the volume's, render/VolumeFootprint.h; default: the whole
/// image). The other pixels' values do not depend on the step: they hold no error.
std::vector<PixelXY> errorEstimatePixels(int width, int height);
std::vector<PixelXY> errorEstimatePixels(int width, int height, const Footprint& footprint);
/// kMaxStride (1/100 of the pixels) for images of 320 x 320 pixels or more; smaller images get
/// a finer stride so that the subset keeps about 1024 pixels (every pixel under 32 x 32). With
/// stage 2 the estimate costs at most about (2 + 1/2) / 100 x (1 + kRefineShare) = 3.3 % of the
/// frame's samples.
constexpr int kMaxStride = 10;
/// A volume that shows in a small part of the image gets a finer stride still, so that its
/// footprint holds about kFootprintPixels subset pixels (every pixel of a footprint under
/// 16 x 16): with the error in a few dozen pixels, a 1/100 subset would hold two or three of them
/// and the estimate would be their noise. The cost is then about 2.5 x kFootprintPixels pixels'
/// rays through the volume, against the frame's footprint-area many.
constexpr int kFootprintPixels = 256;
int errorEstimateStride(int width, int height);
int errorEstimateStride(int width, int height, const Footprint& footprint);

/// The estimate from the subset rendered at 2h, h and h/2 (same order, same size).
/// `weights` (empty: all 1) is the number of image pixels each sampled pixel stands for;
/// `totalWeight` the image's pixel count (0: the sum of the weights), larger when pixels without
/// error (outside the volume's footprint) were not sampled.
ErrorEstimate richardsonEstimate(const std::vector<Rgba>& at2h, const std::vector<Rgba>& atH,
                                 const std::vector<Rgba>& atHalf, const std::vector<double>& weights = {},
                                 double totalWeight = 0);

/// Estimates the error of `image`, which renderImage(scene, camera, settings) made; re-renders
/// the subset at h/2 and 2h. Exact (0) without a visible volume: nothing is sampled then.
ErrorEstimate estimateError(const RenderScene& scene, const CameraDesc& camera,
                            const RenderSettings& settings, const Image& image);
/// The first stage's side render (render/Renderer.h) for a frame rendered with `settings` from
/// `camera`: the subset at h/2 and 2h, traced by renderImage tile by tile while the tile's
/// bricks are loaded. No pixels when nothing is sampled (no visible volume, or none in view).
SideRender errorEstimateSide(const RenderScene& scene, const CameraDesc& camera,
                             const RenderSettings& settings);
/// estimateError(scene, camera, settings, image), bit-identical, with the first stage's values
/// taken from `stage1` (errorEstimateSide's, filled by the renderImage that made `image`); only
/// the second stage is rendered here. The estimate's seconds count stage 1 as its threads'
/// time divided by their number.
ErrorEstimate estimateError(const RenderScene& scene, const CameraDesc& camera,
                            const RenderSettings& settings, const Image& image, const SideRender& stage1);
/// The same without the image: the subset is also rendered at h (used by chooseStep).
ErrorEstimate estimateError(const RenderScene& scene, const CameraDesc& camera,
                            const RenderSettings& settings);

struct StepChoiceResult {
  double step = 0;         ///< the chosen step, world units
  ErrorEstimate estimate;  ///< the subset estimate at that step
  int trials = 0;          ///< steps tried
  std::uint64_t samples = 0;
  double seconds = 0;
};

/// A step meets render.target_error E when its estimate is at most E / kTargetMargin: the
/// estimate is within 2x of the true error (tested), so the true error is then at most E.
constexpr double kTargetMargin = 2.0;

/// The step for settings.error.targetError under settings.error.metric: the coarsest step
/// tried whose estimate is <= target / kTargetMargin, aiming at the middle of [target / 4,
/// target / 2] (a true error in [target / 8, target]), within [base / sampleBudget,
/// max(base, a quarter of the volume's shortest side)] (base = settings.step, or defaultStep).
/// At most 8 steps are tried. Throws
/// InputError naming render.target_error and render.sample_budget when even the finest allowed
/// step misses the target, so an unmeetable target is a message, not a hang. The work bound
/// (settings.maxSamples, render/WorkEstimate.h, for a frame of `views` views) applies to every
/// step tried: the finest step it allows raises the budget's, and a target that needs a finer one
/// is an InputError naming render.max_samples.

/// The [finest, coarsest] steps chooseStep may return before the work bound (see there).
std::pair<double, double> stepSearchRange(const RenderScene& scene, const RenderSettings& settings);
StepChoiceResult chooseStep(const RenderScene& scene, const CameraDesc& camera,
                            const RenderSettings& settings, double startStep = 0, int views = 1);

}  // namespace voxsurf
