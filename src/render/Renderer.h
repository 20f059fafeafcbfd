#pragma once
// Renders one view of a RenderScene: tile-parallel (TBB) over independent rays, so the image
// is bit-identical for any thread count and tile size.
#include <cstdint>
#include <functional>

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

}  // namespace voxsurf
