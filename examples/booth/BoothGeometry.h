#pragma once
// Polygon models of the booth's furniture: the work table, the balancer, the ceiling grid and
// the fluorescent lights (about 100 polygons in all, as in the paper's figures 6-8).
//
// Meshes are kept as polygons (quads, octagon caps) so the polygon count matches the paper's
// way of counting and the OBJ files keep them; the renderer's loader triangulates. Faces are
// convex, planar and counter-clockwise seen from outside. Every face carries one normal per
// corner: flat for the box faces, radial on the balancer's cylinder sides.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "base/Vec3.h"
#include "booth/BoothLayout.h"
#include "surface/TriangleMesh.h"

namespace voxsurf::booth {

struct PolygonFace {
  std::vector<std::uint32_t> vertices;  ///< indices into PolygonMesh::positions, CCW from outside
  std::vector<Vec3> normals;            ///< one unit shading normal per corner
};

struct PolygonMesh {
  std::string name;
  std::vector<Vec3> positions;
  std::vector<PolygonFace> faces;

  std::size_t polygonCount() const { return faces.size(); }
};

/// Table top slab and four legs: five disjoint closed boxes (30 quads).
PolygonMesh makeTable(const BoothLayout& layout);
/// Spring balancer over the work point: a rod from the ceiling, a box housing and an
/// octagonal tool prism whose tip hangs just above the work point; three disjoint closed parts.
PolygonMesh makeBalancer(const BoothLayout& layout);
/// Open sheet of flat bars in the plane z = gridHeight, facing down into the booth. The bars
/// form a conforming quad mesh (no overlaps, no T-junctions) with the openings left out.
PolygonMesh makeCeilingGrid(const BoothLayout& layout);
/// Two fluorescent light boxes hung just under the ceiling grid, along y.
PolygonMesh makeLights(const BoothLayout& layout);

/// All four meshes in the order table, balancer, ceiling_grid, lights.
std::vector<PolygonMesh> makeBoothMeshes(const BoothLayout& layout);

/// True when every undirected edge is used by exactly two faces, once in each direction
/// (a consistently oriented closed surface).
bool isClosedPolygonMesh(const PolygonMesh& mesh);

/// Fan triangulation with the per-corner normals kept; `closed` set from isClosedPolygonMesh.
TriangleMesh toTriangleMesh(const PolygonMesh& mesh);

/// Writes Wavefront OBJ text (v, vn, f v//vn), one polygon per face line. Throws RenderError
/// when the file cannot be written.
void writeObj(const std::filesystem::path& file, const PolygonMesh& mesh);

}  // namespace voxsurf::booth
