#pragma once
#include "base/Vec3.h"

namespace voxsurf {

/// Exact separating-axis triangle/box overlap test (13 axes: 3 box normals, the triangle
/// normal, 9 edge cross products), closed: touching counts as overlap. Double precision.
bool triangleOverlapsBox(const Vec3& v0, const Vec3& v1, const Vec3& v2, const Vec3& boxLo,
                         const Vec3& boxHi);

}  // namespace voxsurf
