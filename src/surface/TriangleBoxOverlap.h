#pragma once
#include <algorithm>
#include <cmath>

#include "base/Vec3.h"

namespace voxsurf {

/// Exact separating-axis triangle/box overlap test (13 axes: 3 box normals, the triangle
/// normal, 9 edge cross products), closed: touching counts as overlap. Double precision.
///
/// Inline for the index build's inner loop. Each edge x box-axis product is written out with
/// its zero component dropped: e x (1,0,0) = (0, e.z, -e.y) and so on. That is the generic
/// cross product and dot product with the terms that are exactly +-0 removed, so every
/// projection and radius is the same double (up to the sign of a zero result, which no
/// comparison sees) and the decisions are those of the generic 13-axis loop
/// (TriangleBoxOverlapTest compares the two).
inline bool triangleOverlapsBox(const Vec3& v0, const Vec3& v1, const Vec3& v2, const Vec3& boxLo,
                                const Vec3& boxHi) {
  const Vec3 centre = (boxLo + boxHi) * 0.5;
  const Vec3 h = (boxHi - boxLo) * 0.5;
  const Vec3 a = v0 - centre, b = v1 - centre, c = v2 - centre;
  const auto outside = [](double pa, double pb, double pc, double r) {
    return std::min(pa, std::min(pb, pc)) > r || std::max(pa, std::max(pb, pc)) < -r;
  };
  // Box face normals: the triangle's bounding box against the box.
  if (outside(a.x, b.x, c.x, h.x) || outside(a.y, b.y, c.y, h.y) || outside(a.z, b.z, c.z, h.z)) return false;
  // Triangle normal (and the edges for the axes after it).
  const Vec3 e0 = b - a, e1 = c - b, e2 = a - c;
  const Vec3 n = cross(e0, e1);
  // Early accept, with the answer the 10 axis tests below would give: a corner q (one of the
  // rounded a, b, c the tests use) with |q_k| <= (1 - 1e-14) h_k on every axis lies inside the
  // box by d_k >= 0.9e-14 h_k. For any axis n the tests compute, exactly
  // |n.q| <= sum |n_k| (h_k - d_k) = r - sum |n_k| d_k, and the rounding of the dot product
  // and of the radius r (3-term sums, no FMA) is at most 2 * 3.4e-16 * sum |n_k| h_k, less than
  // sum |n_k| d_k: so the computed projection of q lies within the computed [-r, r] and no
  // axis separates. Underflow adds at most ~1e-323 per sum; h_k > 1e-100 and every axis
  // component (edges, normal) zero or above 1e-150 keep sum |n_k| d_k far above that.
  const auto clear = [](const Vec3& v) {
    const auto ok = [](double x) { return x == 0 || std::abs(x) > 1e-150; };
    return ok(v.x) && ok(v.y) && ok(v.z);
  };
  if (h.x > 1e-100 && h.y > 1e-100 && h.z > 1e-100 && clear(e0) && clear(e1) && clear(e2) && clear(n)) {
    const double sx = h.x * (1 - 1e-14), sy = h.y * (1 - 1e-14), sz = h.z * (1 - 1e-14);
    const auto inside = [&](const Vec3& q) {
      return std::abs(q.x) <= sx && std::abs(q.y) <= sy && std::abs(q.z) <= sz;
    };
    if (inside(a) || inside(b) || inside(c)) return true;
  }
  if (outside(dot(n, a), dot(n, b), dot(n, c),
              h.x * std::abs(n.x) + h.y * std::abs(n.y) + h.z * std::abs(n.z)))
    return false;
  // Edge x box-axis cross products (a zero axis separates nothing and is skipped).
  for (const Vec3* ep : {&e0, &e1, &e2}) {
    const Vec3& e = *ep;
    if (!(e.z == 0 && e.y == 0) &&  // e x X = (0, e.z, -e.y)
        outside(e.z * a.y - e.y * a.z, e.z * b.y - e.y * b.z, e.z * c.y - e.y * c.z,
                h.y * std::abs(e.z) + h.z * std::abs(e.y)))
      return false;
    if (!(e.z == 0 && e.x == 0) &&  // e x Y = (-e.z, 0, e.x)
        outside(e.x * a.z - e.z * a.x, e.x * b.z - e.z * b.x, e.x * c.z - e.z * c.x,
                h.x * std::abs(e.z) + h.z * std::abs(e.x)))
      return false;
    if (!(e.y == 0 && e.x == 0) &&  // e x Z = (e.y, -e.x, 0)
        outside(e.y * a.x - e.x * a.y, e.y * b.x - e.x * b.y, e.y * c.x - e.x * c.y,
                h.x * std::abs(e.y) + h.y * std::abs(e.x)))
      return false;
  }
  return true;
}

}  // namespace voxsurf
