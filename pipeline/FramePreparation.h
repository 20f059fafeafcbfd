#pragma once
// The stages of one frame that do not depend on the camera, shared by the frame graph and by
// anything that renders a frame outside it (the benchmark, tests): the surfaces and index of a
// (lattice, surfaces) state, and the RenderScene every view of the frame renders.
#include <memory>
#include <string>

#include "pipeline/FrameSource.h"

namespace voxsurf {

/// Surfaces and index of one (lattice, surfaces) state; shared by the frames that have it.
struct PreparedSurfaces {
  bool hasVolume = false;  ///< the lattice and map the index was built on (copies: no step kept alive)
  Lattice lattice;
  Affine3 map;
  std::string meshKey;
  SurfaceSet surfaces;
  SurfaceAccel accel;

  /// True if a frame with `meshKey` over `volume` can reuse this state.
  bool fits(const std::string& frameMeshKey, const Volume* volume) const;
};

/// Builds the surfaces of `job` mapped into `volume`'s space (identity without a volume) and
/// the index over its lattice with the source's index builder.
std::shared_ptr<PreparedSurfaces> prepareSurfaces(FrameSource& source, const FrameJob& job,
                                                  const Volume* volume);

/// The source's template with the frame's volume, surfaces and index filled in.
RenderScene frameRenderScene(const FrameSource& source, const Volume* volume, const PreparedSurfaces& p);

/// One frame loaded and prepared outside the graph: its volume (steps blended as the graph
/// does), surfaces, index and render scene. Not copyable: `scene` points into it.
struct PreparedFrame {
  std::shared_ptr<const Volume> volume;
  std::shared_ptr<PreparedSurfaces> surfaces;
  RenderScene scene;
};
std::unique_ptr<PreparedFrame> prepareFrame(FrameSource& source, const FrameJob& job);

}  // namespace voxsurf
