#pragma once
#include <string>
#include <vector>

#include "shading/Material.h"
#include "surface/TriangleMesh.h"

namespace voxsurf {

/// A mesh placed in the scene with its material. `solid` is mesh.closed unless the scene
/// asked for the mesh to be treated as a sheet.
struct SceneObject {
  std::string name;
  TriangleMesh mesh;
  Material material;
  bool solid = false;
  std::vector<std::string> warnings;  ///< loader notes (faces dropped, mesh reoriented, ...)
};

}  // namespace voxsurf
