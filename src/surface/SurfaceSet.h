#pragma once
// All scene triangles merged into flat arrays for the ray caster (paper figure 1: polygons,
// vertices, normals, face attributes), with the object each triangle belongs to.
#include <cstdint>
#include <string>
#include <vector>

#include "base/Affine.h"
#include "base/Color.h"
#include "base/Vec3.h"
#include "shading/Material.h"
#include "surface/TriangleMesh.h"

namespace voxsurf {

struct SurfaceObject {
  std::string name;
  Material material;
  bool solid = false;  ///< closed mesh: crossings change the inside state
  /// Solid whose triangles wind inwards (negative signed volume): its front faces are exits.
  bool inverted = false;
  Box3 bounds;
};

struct SurfaceTriangle {
  Vec3 v0, v1, v2;               ///< in the set's space (see addObject)
  std::array<Vec3f, 3> normals;  ///< unit corner normals, world space
  std::uint32_t object = 0;
  std::uint32_t primitive = 0;  ///< index within its object, for deterministic tie order
  Rgb color;                    ///< face colour (material colour unless the file had one)
};

class SurfaceSet {
 public:
  /// Adds a mesh; degenerate triangles (zero area, non-finite vertices) are skipped and counted.
  /// Vertices are stored in the space `toSpace` maps world points to (the volume's space, where
  /// rays are walked and tested); shading normals stay in world space.
  std::uint32_t addObject(const TriangleMesh& mesh, const Material& material, bool solid,
                          const std::string& name, const Affine3& toSpace = Affine3::identity());

  const std::vector<SurfaceTriangle>& triangles() const { return m_triangles; }
  const std::vector<SurfaceObject>& objects() const { return m_objects; }
  std::size_t size() const { return m_triangles.size(); }
  std::size_t skippedDegenerate() const { return m_skipped; }
  Box3 bounds() const { return m_bounds; }
  /// Bounds of the solid objects only (rays starting inside them are extended backwards).
  Box3 solidBounds() const { return m_solidBounds; }
  /// Largest absolute coordinate: scales the duplicate-hit tolerance for far-from-origin scenes.
  double coordinateScale() const { return m_coordScale; }

 private:
  std::vector<SurfaceTriangle> m_triangles;
  std::vector<SurfaceObject> m_objects;
  std::size_t m_skipped = 0;
  Box3 m_bounds, m_solidBounds;
  double m_coordScale = 0;
};

}  // namespace voxsurf
