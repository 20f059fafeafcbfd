#pragma once
// What the frame graph needs from a scene, as hooks: load a volume time step, build the
// surfaces of a frame, write a finished frame. SceneFrameSource implements them for scene files;
// tests implement them in memory (and count loads).
#include <memory>

#include "base/Image.h"
#include "field/Volume.h"
#include "pipeline/FrameJob.h"
#include "render/ErrorEstimate.h"
#include "render/RenderScene.h"
#include "render/RenderSettings.h"
#include "surface/SurfaceSet.h"

namespace voxsurf {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// Loads time step `step` (called from the graph's load stage, one call at a time).
  virtual std::shared_ptr<const Volume> loadStep(int step) = 0;
  /// The surfaces of `job` with vertices mapped by `worldToVolume` (SurfaceSet::addObject).
  virtual void buildSurfaces(const FrameJob& job, const Affine3& worldToVolume, SurfaceSet& out) = 0;
  /// Transfer function, shading and lighting (volume, surfaces and index are set by the graph).
  virtual const RenderScene& sceneTemplate() const = 0;
  virtual const RenderSettings& settings() const = 0;
  /// Writes the rendered views (same order as job.views) atomically; `errors` holds each
  /// view's error estimate (ErrorEstimate::valid false when render.error_estimate is off).
  virtual void writeFrame(const FrameJob& job, const std::vector<Image>& views,
                          const std::vector<ErrorEstimate>& errors) = 0;
};

}  // namespace voxsurf
