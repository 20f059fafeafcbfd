#pragma once
// Internal to meshio: a direct reader for the common binary PLY layout, the fast route of
// readPolygonMesh (PolygonMeshReader.h) for large meshes. It reads
//   element vertex: scalar properties only, x y z all float or all double (others skipped)
//   element face:   one property, list uchar|int int|uint vertex_indices
// (either byte order) into a PolygonSoup, and returns it only when OpenMesh's route would give
// the very same soup: the file is complete, every index is in range, no face repeats a vertex or
// has fewer than 3 corners, every coordinate is finite (and, for double, in float range, as
// useFilePositions needs), and the polygons form a closed, consistently oriented 2-manifold
// (every directed edge once, its reverse once, one fan of faces around each used vertex), which
// OpenMesh builds without refusing, detaching or leaving a boundary edge. Anything else gives
// nullopt and the caller takes OpenMesh's route, which reports every problem as before.
#include <filesystem>
#include <optional>

#include "meshio/PolygonMeshReader.h"

namespace voxsurf::detail {

/// The soup of `file` as readPolygonMesh would build it, or nullopt (see above). Never throws
/// for a bad file (the OpenMesh route reports it); may throw std::bad_alloc.
std::optional<PolygonSoup> readPlyDirect(const std::filesystem::path& file);

/// Whether the polygons of `soup` (positions.size() vertices) form a closed, consistently
/// oriented 2-manifold: each directed edge occurs once and its reverse once, and the faces around
/// every used vertex form a single fan. Faces must have >= 3 distinct corners.
bool isClosedOrientedManifold(const PolygonSoup& soup);

}  // namespace voxsurf::detail
