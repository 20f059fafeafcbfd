#pragma once
// Renders one view of a RenderScene: tile-parallel (TBB) over independent rays, so the image
// is bit-identical for any thread count and tile size.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "base/Image.h"
#include "render/Camera.h"
#include "render/RenderScene.h"
#include "render/RenderSettings.h"

namespace voxsurf {

struct RenderStats {
  double seconds = 0;
  std::uint64_t rays = 0;
  std::uint64_t samples = 0;  ///< volume samples
  std::uint64_t triangleTests = 0;
  double step = 0;  ///< the sampling step used (world units)
};

/// Called from worker threads with the fraction of tiles done; must be thread-safe.
using ProgressFn = std::function<void(double fraction)>;

/// A pixel of a settings.width x settings.height image, (0,0) the top-left one.
struct PixelXY {
  int x = 0, y = 0;
};

/// Pixels a render also traces at other steps: the error estimate's first stage
/// (render/ErrorEstimate.h). Each is traced right after the tile that holds it, on the same
/// thread, while the bricks that tile's rays crossed are still in the thread's BrickNodeCache;
/// traced on their own afterwards, one ray per block of pixels, they load most bricks again
/// (about 10 % of a shaded sparse-VDB frame). They are traced with the frame's thin-cell set
/// (RenderSettings::thinStep: the frame's, unless set), and bit-identical to renderPixels' with
/// the same settings.
struct SideRender {
  std::vector<PixelXY> pixels;            ///< in: inside the image
  std::vector<double> steps;              ///< in: the steps, world units (settings.stepScale does not apply)
  std::vector<std::vector<Rgba>> values;  ///< out: values[s][i], pixels[i] at steps[s]
  std::uint64_t samples = 0;              ///< out: the volume samples they cost (not in RenderStats)
  /// out: the time spent on them, summed over the threads (RenderStats::seconds includes it).
  double threadSeconds = 0;
  int threads = 1;  ///< out: the threads the render ran on
};

/// Renders the image; with `side`, also side->pixels at side->steps (see SideRender).
Image renderImage(const RenderScene& scene, const CameraDesc& camera, const RenderSettings& settings,
                  RenderStats* stats = nullptr, const ProgressFn& progress = {}, SideRender* side = nullptr);

/// The colours renderImage gives `pixels` (in that order), each bit-identical to it: the same
/// primary ray through the pixel centre and the same integrator. For the error estimate and
/// the step choice (render/ErrorEstimate.h), which re-render a subset of pixels at other steps.
std::vector<Rgba> renderPixels(const RenderScene& scene, const CameraDesc& camera,
                               const RenderSettings& settings, const std::vector<PixelXY>& pixels,
                               RenderStats* stats = nullptr);

/// renderPixels for many calls at one step: the camera, the integrator and the threads'
/// scratch are built once. The error estimate renders a few dozen small sets of pixels per
/// level; building the integrator for each (its per-cell and per-brick tables) cost 0.25 ms a
/// call on a 405^3-cell VDB, 40 % of the estimate's work after a 1920x1080 frame.
/// Not safe for concurrent calls on one object.
class PixelRenderer {
 public:
  PixelRenderer(const RenderScene& scene, const CameraDesc& camera, const RenderSettings& settings);
  ~PixelRenderer();
  PixelRenderer(const PixelRenderer&) = delete;
  PixelRenderer& operator=(const PixelRenderer&) = delete;

  /// As renderPixels(scene, camera, settings, pixels, stats). With `pixelSamples`, also the
  /// volume samples each pixel cost (in the order of `pixels`).
  std::vector<Rgba> render(const std::vector<PixelXY>& pixels, RenderStats* stats = nullptr,
                           std::vector<std::uint64_t>* pixelSamples = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace voxsurf
