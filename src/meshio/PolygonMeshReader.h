#pragma once
// Internal to meshio: reads a mesh file through OpenMesh into plain polygon arrays plus what
// OpenMesh's topology says about it, so nothing past this file sees OpenMesh types. The file
// is pre-checked first (MeshFileChecks.h), OpenMesh's callbacks are range-checked
// (RecordingImporter.h) and its console output is captured (OpenMeshLog.h).
// loadMesh (MeshLoader.h) is the public entry point.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "base/Color.h"
#include "base/Vec3.h"

namespace voxsurf::detail {

/// Extensions readPolygonMesh accepts (case-insensitive), for messages: ".obj, .off, ...".
const char* supportedMeshExtensions();

struct PolygonSoup {
  std::string format;           ///< "OBJ", "OFF", "PLY", "STL" or "OM"
  std::vector<Vec3> positions;  ///< file units; may hold non-finite values and unused vertices
  /// Polygon p has corners [polygonStart[p], polygonStart[p+1]); polygonStart.size() = polygons+1.
  std::vector<std::uint32_t> polygonStart{0};
  std::vector<std::uint32_t> cornerVertex;  ///< index into positions, in the file's winding order
  /// Empty, or one per corner: the file's normal for that corner, the zero vector where the
  /// file gave none. OBJ normals are per corner (`f v//vn`); PLY/OFF/OM ones per vertex.
  std::vector<Vec3> cornerNormals;
  /// Empty, or one per polygon: the file's colour, sRGB-encoded in [0,1] (8-bit values / 255);
  /// polygons the file left uncoloured are white and counted in uncoloredPolygons.
  std::vector<Rgb> polygonColorsSrgb;
  std::size_t uncoloredPolygons = 0;

  /// Face records in the file: counted by a light pre-scan for OBJ, OFF, PLY and STL, taken
  /// as the number OpenMesh's reader handed over for OM.
  std::size_t faceRecords = 0;
  /// Records the reader skipped before building a face: fewer than 3 distinct vertices
  /// (OBJ collapses repeated indices, STL drops facets whose corners merged), so zero area.
  std::size_t readerSkippedFaces = 0;
  /// Faces OpenMesh refused outright: a repeated vertex index or fewer than 3 corners (an
  /// index past the vertices is an InputError).
  std::size_t rejectedFaces = 0;
  /// Faces OpenMesh could not link to their neighbours ("complex edge"/"complex vertex":
  /// an edge with > 2 faces, inconsistent winding, a pinched vertex). OpenMesh 9 keeps them on
  /// duplicated vertices, detached from the rest of the mesh.
  std::size_t nonManifoldFaces = 0;
  /// Edges of OpenMesh's polygon mesh with a face on one side only.
  std::size_t boundaryEdges = 0;
  /// What OpenMesh printed during a successful read that the counts above do not already say
  /// (a missing material file, ...), one "OpenMesh said: '...'" entry per distinct line.
  std::vector<std::string> readerMessages;

  std::size_t polygonCount() const { return polygonStart.size() - 1; }
};

/// Throws InputError naming the file (and the line or record where known) when it is missing,
/// its extension is not supported, it is malformed or truncated, a header count is not backed
/// by the file's size, an index is out of range, or OpenMesh cannot parse it; never lets OpenMesh
/// crash, hang or print. An empty mesh is returned as such (the caller decides).
PolygonSoup readPolygonMesh(const std::filesystem::path& file);

/// Fastest: binary PLY in the common layout goes through the direct reader (PlyDirectReader.h)
/// when it gives the same soup; OpenMesh: always OpenMesh's route (for tests comparing the two).
enum class MeshReadRoute { Fastest, OpenMesh };
PolygonSoup readPolygonMesh(const std::filesystem::path& file, MeshReadRoute route);

}  // namespace voxsurf::detail
