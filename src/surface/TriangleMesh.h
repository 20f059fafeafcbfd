#pragma once
// One mesh as the core sees it: plain triangles, no OpenMesh types. Produced by meshio
// (file loaders) or built in code by tests and example generators.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "base/Color.h"
#include "base/Vec3.h"

namespace voxsurf {

struct TriangleMesh {
  std::string name;                                     ///< source file or generator name
  std::vector<Vec3> positions;                          ///< world units (after any transform)
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< indices into positions, CCW seen from outside
  std::vector<std::array<Vec3f, 3>> cornerNormals;      ///< unit shading normal per triangle corner
  std::vector<Rgb> faceColors;                          ///< empty, or one linear colour per triangle
  /// True when every edge of the source polygon mesh is shared by exactly two faces (no
  /// boundary edges): the mesh bounds a solid. Open meshes are thin sheets.
  bool closed = false;

  std::size_t triangleCount() const { return triangles.size(); }
};

/// Geometric normal (unnormalised, length = 2*area) of triangle t.
inline Vec3 faceNormal(const TriangleMesh& m, std::size_t t) {
  const auto& tri = m.triangles[t];
  return cross(m.positions[tri[1]] - m.positions[tri[0]], m.positions[tri[2]] - m.positions[tri[0]]);
}

/// Fills cornerNormals with flat face normals (for meshes built in code).
void setFlatNormals(TriangleMesh& m);
/// True when every undirected edge is used by exactly two triangles with opposite directions.
bool isClosedTriangleMesh(const TriangleMesh& m);

}  // namespace voxsurf
