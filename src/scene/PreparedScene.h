#pragma once
// A loaded Scene turned into what the ray caster consumes: the merged SurfaceSet, the
// voxel-polygon index over the walk lattice and the runtime transfer function.
// Camera-independent, so one PreparedScene serves every view of a frame.
#include <memory>

#include "render/RenderScene.h"
#include "scene/Scene.h"

namespace voxsurf {

struct PreparedScene {
  SurfaceSet surfaces;
  SurfaceAccel accel;
  RenderScene renderScene;

  PreparedScene() = default;
  PreparedScene(const PreparedScene&) = delete;  // renderScene points into this object
  PreparedScene& operator=(const PreparedScene&) = delete;
};

/// `scene` must outlive the result (its volume is referenced, not copied).
std::unique_ptr<PreparedScene> prepareScene(const Scene& scene);

}  // namespace voxsurf
