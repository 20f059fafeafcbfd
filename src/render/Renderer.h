#pragma once
// Renders one view of a RenderScene: tile-parallel (TBB) over independent rays, so the image
// is bit-identical for any thread count and tile size.
#include <cstdint>
#include <functional>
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

Image renderImage(const RenderScene& scene, const CameraDesc& camera, const RenderSettings& settings,
                  RenderStats* stats = nullptr, const ProgressFn& progress = {});

/// A pixel of a settings.width x settings.height image, (0,0) the top-left one.
struct PixelXY {
  int x = 0, y = 0;
};

/// The colours renderImage gives `pixels` (in that order), each bit-identical to it: the same
/// primary ray through the pixel centre and the same integrator. For the error estimate and
/// the step choice (render/ErrorEstimate.h), which re-render a subset of pixels at other steps.
std::vector<Rgba> renderPixels(const RenderScene& scene, const CameraDesc& camera,
                               const RenderSettings& settings, const std::vector<PixelXY>& pixels,
                               RenderStats* stats = nullptr);

}  // namespace voxsurf
