#pragma once
// Affine map p -> A p + b in double precision: world <-> volume lattice space. Identity for
// rectilinear volumes (their lattice is in world units); an OpenVDB grid's index-to-world
// transform otherwise (possibly rotated, sheared or mirrored).
#include <cmath>

#include "base/Vec3.h"

namespace voxsurf {

struct Affine3 {
  double a[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Vec3 b{};

  static Affine3 identity() { return {}; }
  bool isIdentity() const {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (a[i][j] != (i == j ? 1.0 : 0.0)) return false;
    return b == Vec3{};
  }
  Vec3 linear(const Vec3& v) const {
    return {a[0][0] * v.x + a[0][1] * v.y + a[0][2] * v.z, a[1][0] * v.x + a[1][1] * v.y + a[1][2] * v.z,
            a[2][0] * v.x + a[2][1] * v.y + a[2][2] * v.z};
  }
  /// A^T v (maps lattice-space gradients to world space when this is world -> lattice).
  Vec3 linearTransposed(const Vec3& v) const {
    return {a[0][0] * v.x + a[1][0] * v.y + a[2][0] * v.z, a[0][1] * v.x + a[1][1] * v.y + a[2][1] * v.z,
            a[0][2] * v.x + a[1][2] * v.y + a[2][2] * v.z};
  }
  Vec3 apply(const Vec3& p) const { return linear(p) + b; }
  double determinant() const {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
           a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  }
  /// Inverse map; the caller checks determinant() != 0.
  Affine3 inverse() const {
    Affine3 r;
    const double d = determinant();
    r.a[0][0] = (a[1][1] * a[2][2] - a[1][2] * a[2][1]) / d;
    r.a[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) / d;
    r.a[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) / d;
    r.a[1][0] = (a[1][2] * a[2][0] - a[1][0] * a[2][2]) / d;
    r.a[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) / d;
    r.a[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) / d;
    r.a[2][0] = (a[1][0] * a[2][1] - a[1][1] * a[2][0]) / d;
    r.a[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) / d;
    r.a[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) / d;
    r.b = -r.linear(b);
    return r;
  }
};

}  // namespace voxsurf
