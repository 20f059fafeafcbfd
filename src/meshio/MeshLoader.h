#pragma once
// Mesh files -> the core's TriangleMesh. Formats, closedness rule, triangulation, normals,
// colours and what is dropped: docs/formats/meshes.md.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "surface/TriangleMesh.h"

namespace voxsurf {

struct MeshLoadOptions {
  /// Computed normals: a corner averages (area-weighted) the faces around its vertex whose
  /// normal is within this angle of its own face's normal. 0 = flat; 180 = fully smooth.
  /// Must lie in [0, 180].
  double creaseAngleDegrees = 30.0;
  /// Use normals stored in the file (normalised) where it has them; otherwise compute all.
  bool useFileNormals = true;
  /// A closed mesh whose signed volume is negative (wound inside-out) gets every triangle
  /// reversed, so triangles are CCW seen from outside as TriangleMesh requires.
  bool orientClosedOutward = true;
};

/// What loading found and dropped. Counts are of polygons (file faces) unless named triangles.
struct MeshLoadInfo {
  std::string format;                   ///< "OBJ", "OFF", "PLY", "STL" or "OM"
  std::size_t faceRecords = 0;          ///< faces in the file
  std::size_t polygons = 0;             ///< faces OpenMesh built (including detached non-manifold ones)
  std::size_t readerSkippedFaces = 0;   ///< < 3 distinct vertices, skipped by OpenMesh's reader
  std::size_t rejectedFaces = 0;        ///< repeated vertex index or < 3 corners, refused by OpenMesh
  std::size_t nonManifoldFaces = 0;     ///< "complex edge/vertex": kept, but detached
  std::size_t nonFinitePolygons = 0;    ///< dropped: a NaN or infinite coordinate
  std::size_t zeroAreaPolygons = 0;     ///< dropped: collinear or coincident corners, or lobes that cancel
  std::size_t degenerateTriangles = 0;  ///< zero-area triangles from clipping, dropped
  std::size_t boundaryEdges = 0;        ///< in OpenMesh's polygon mesh
  std::size_t fileNormalCorners = 0;    ///< triangle corners whose normal came from the file
  bool fileColors = false;              ///< faceColors came from the file
  bool flippedInsideOut = false;        ///< orientClosedOutward reversed the winding
  /// One line each, prefixed with the file name; empty for a clean file.
  std::vector<std::string> warnings;
};

struct MeshLoadResult {
  TriangleMesh mesh;
  MeshLoadInfo info;
};

/// Loads OBJ, OFF, PLY (ASCII and binary), STL (ASCII and binary) or OM by extension
/// (case-insensitive). mesh.name is the file path; positions are in file units and hold only
/// vertices some triangle uses. Throws InputError naming the file for an unsupported
/// extension, a missing or unreadable file, bad options, or a mesh with no usable triangle.
MeshLoadResult loadMeshWithInfo(const std::filesystem::path& file, const MeshLoadOptions& options = {});

/// loadMeshWithInfo without the report (warnings are discarded).
TriangleMesh loadMesh(const std::filesystem::path& file, const MeshLoadOptions& options = {});

/// Writes positions and triangles as Wavefront OBJ (1-based, 17 significant digits). loadMesh
/// reads back the same triangles, and positions rounded to float (OpenMesh's OBJ reader
/// parses 32-bit floats). Throws RenderError on I/O failure or an out-of-range index.
void saveMeshObj(const std::filesystem::path& file, const TriangleMesh& mesh);

}  // namespace voxsurf
