#include "surface/TriangleBoxOverlap.h"

#include <algorithm>
#include <cmath>

namespace voxsurf {

namespace {
// Projects the (box-centred) triangle and the box onto `axis`; true when they are separated.
bool separated(const Vec3& axis, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& h) {
  const double pa = dot(axis, a), pb = dot(axis, b), pc = dot(axis, c);
  const double r = h.x * std::abs(axis.x) + h.y * std::abs(axis.y) + h.z * std::abs(axis.z);
  return std::min({pa, pb, pc}) > r || std::max({pa, pb, pc}) < -r;
}
}  // namespace

bool triangleOverlapsBox(const Vec3& v0, const Vec3& v1, const Vec3& v2, const Vec3& boxLo,
                         const Vec3& boxHi) {
  const Vec3 centre = (boxLo + boxHi) * 0.5;
  const Vec3 h = (boxHi - boxLo) * 0.5;
  const Vec3 a = v0 - centre, b = v1 - centre, c = v2 - centre;
  // Box face normals: the triangle's bounding box against the box.
  for (std::size_t k = 0; k < 3; ++k) {
    if (std::min({a[k], b[k], c[k]}) > h[k] || std::max({a[k], b[k], c[k]}) < -h[k]) return false;
  }
  // Triangle normal.
  const Vec3 e0 = b - a, e1 = c - b, e2 = a - c;
  const Vec3 n = cross(e0, e1);
  if (separated(n, a, b, c, h)) return false;
  // Edge x box-axis cross products.
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const Vec3& e : {e0, e1, e2})
    for (const Vec3& u : axes) {
      const Vec3 ax = cross(e, u);
      if (ax == Vec3{}) continue;
      if (separated(ax, a, b, c, h)) return false;
    }
  return true;
}

}  // namespace voxsurf
