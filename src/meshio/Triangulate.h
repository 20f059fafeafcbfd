#pragma once
// Polygon -> triangles for mesh loading. Ear clipping on the polygon projected onto the plane
// of its Newell normal, so concave polygons triangulate correctly (a fan does not) and the
// triangles keep the polygon's winding. Load-time code: allocates freely.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "base/Vec3.h"

namespace voxsurf {

/// Newell normal of the closed polygon p0..pn-1: direction by the right-hand rule around the
/// winding, length = 2 * area for a planar polygon (projected area for a non-planar one).
Vec3 newellNormal(std::span<const Vec3> polygon);

/// Why a whole polygon was rejected.
enum class PolygonDefect {
  None,            ///< triangulated
  TooFewVertices,  ///< fewer than 3 corners
  NonFinite,       ///< a corner has a NaN or infinite coordinate
  ZeroArea,        ///< |Newell normal| <= kRelativeAreaEpsilon * (bounding-box diagonal)^2
};

/// Relative area below which a polygon or triangle counts as degenerate: twice the area must
/// exceed this times the squared diagonal of the polygon's bounding box.
inline constexpr double kRelativeAreaEpsilon = 1e-12;

struct PolygonTriangles {
  PolygonDefect defect = PolygonDefect::None;  ///< not None: `triangles` is empty
  /// newellNormal(polygon) when the corners are finite, else zero.
  Vec3 normal;
  /// Corner indices into the input polygon; every triangle is wound like the polygon (its
  /// normal points to the same side as the Newell normal) and has non-degenerate area.
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /// Zero-area triangles the clipping produced (collinear or coincident corners) and dropped.
  std::size_t degenerateTriangles = 0;
};

/// The first step of triangulatePolygon: its `defect` (None, TooFewVertices, NonFinite or
/// ZeroArea) and, for finite corners, its Newell `normal` (else zero). A triangle without a
/// defect triangulates to itself, {0, 1, 2}, so callers can skip triangulatePolygon for it.
PolygonDefect polygonDefect(std::span<const Vec3> polygon, Vec3& normal);

/// Triangulates a simple polygon (convex or concave; collinear and repeated corners allowed)
/// into at most n-2 triangles whose areas sum to the polygon's area. Self-intersecting input
/// still terminates and yields consistently wound triangles, but they may overlap.
/// O(n^2 * r) for n corners and r reflex corners.
PolygonTriangles triangulatePolygon(std::span<const Vec3> polygon);

}  // namespace voxsurf
