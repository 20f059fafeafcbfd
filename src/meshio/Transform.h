#pragma once
// Placing a loaded mesh in the world: scale, then rotate, then translate.
#include "base/Vec3.h"
#include "surface/TriangleMesh.h"

namespace voxsurf {

struct Transform {
  Vec3 scale{1, 1, 1};          ///< per-axis factors, applied first; each finite and non-zero
  Vec3 rotateDegrees{0, 0, 0};  ///< right-handed rotations about the world X, then Y, then Z axis
  Vec3 translate{0, 0, 0};      ///< world units, applied last
};

/// p' = translate + Rz * Ry * Rx * S * p. Multiples of 90 degrees rotate exactly.
/// Throws InputError for a zero or non-finite scale factor or a non-finite angle/offset.
Vec3 transformPoint(const Transform& t, const Vec3& p);
/// Inverse transpose of the linear part, normalised: n' = normalize(Rz * Ry * Rx * S^-1 * n).
Vec3 transformNormal(const Transform& t, const Vec3& n);

/// Transforms positions and corner normals in place. When the scale mirrors (an odd number of
/// negative factors) every triangle's winding is reversed, with its corner normals, so
/// triangles stay CCW seen from outside and `closed` stays true. Colours are untouched.
void applyTransform(TriangleMesh& mesh, const Transform& t);

}  // namespace voxsurf
