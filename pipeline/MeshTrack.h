#pragma once
// The surfaces of each frame: static meshes as loaded with the scene, meshes moved by rigid
// keyframes (linear in scale, rotation angles and translation, held outside the keyed range),
// and per-frame mesh file sequences. stateKey() is equal for frames with identical surfaces,
// which is what lets the frame graph reuse the index.
#include <filesystem>
#include <string>
#include <vector>

#include "base/Affine.h"
#include "meshio/Transform.h"
#include "scene/Scene.h"
#include "surface/SurfaceSet.h"

namespace voxsurf {

class MeshTrack {
 public:
  explicit MeshTrack(const Scene& scene);

  std::string stateKey(int frame) const;
  std::vector<std::filesystem::path> filesFor(int frame) const;
  /// Adds every surface of `frame`, vertices mapped by `toVolume`. Loads sequence files.
  void build(int frame, const Affine3& toVolume, SurfaceSet& out) const;

  /// The keyframed transform of an animated mesh at `frame`.
  static Transform keyframeAt(const std::vector<MeshKeyframe>& keys, double frame);

 private:
  const Scene& m_scene;
  std::vector<bool> m_animatedObject;  ///< per Scene::objects entry
};

}  // namespace voxsurf
