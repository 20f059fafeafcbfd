// triangleOverlapsBox (the index build's inline test, edge axes written out) against the generic
// 13-axis separating-axis loop it replaced: the same decision for every triangle and box,
// including the razor cases (vertices and edges on box faces, axis-aligned edges, far from the
// origin) where a different rounding would change the index.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "surface/TriangleBoxOverlap.h"

namespace voxsurf {
namespace {

bool separatedGeneric(const Vec3& axis, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& h) {
  const double pa = dot(axis, a), pb = dot(axis, b), pc = dot(axis, c);
  const double r = h.x * std::abs(axis.x) + h.y * std::abs(axis.y) + h.z * std::abs(axis.z);
  return std::min({pa, pb, pc}) > r || std::max({pa, pb, pc}) < -r;
}

bool overlapsGeneric(const Vec3& v0, const Vec3& v1, const Vec3& v2, const Vec3& boxLo, const Vec3& boxHi) {
  const Vec3 centre = (boxLo + boxHi) * 0.5;
  const Vec3 h = (boxHi - boxLo) * 0.5;
  const Vec3 a = v0 - centre, b = v1 - centre, c = v2 - centre;
  for (std::size_t k = 0; k < 3; ++k) {
    if (std::min({a[k], b[k], c[k]}) > h[k] || std::max({a[k], b[k], c[k]}) < -h[k]) return false;
  }
  const Vec3 e0 = b - a, e1 = c - b, e2 = a - c;
  if (separatedGeneric(cross(e0, e1), a, b, c, h)) return false;
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const Vec3& e : {e0, e1, e2})
    for (const Vec3& u : axes) {
      const Vec3 ax = cross(e, u);
      if (ax == Vec3{}) continue;
      if (separatedGeneric(ax, a, b, c, h)) return false;
    }
  return true;
}

TEST(TriangleBoxOverlap, SameDecisionsAsTheGenericThirteenAxisLoop) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::uniform_int_distribution<int> snap(-6, 6), pick(0, 5);
  std::size_t overlaps = 0, separated = 0;
  for (int trial = 0; trial < 400000; ++trial) {
    const double offset = trial % 4 == 0 ? 0.0 : (trial % 4 == 1 ? 1e6 : (trial % 4 == 2 ? -3e3 : 0.25));
    const Vec3 shift{offset, -offset * 0.5, offset * 0.25};
    const Vec3 lo = Vec3{0, 0, 0} + shift, hi = Vec3{1, 0.5, 2} + shift;
    Vec3 v[3];
    for (Vec3& p : v) {
      for (std::size_t a = 0; a < 3; ++a) {
        // Mostly on a quarter-cell grid (faces, edges and corners of the box), some random.
        p[a] = pick(rng) < 4 ? 0.25 * snap(rng) : u(rng);
      }
      p.y *= 0.5;
      p.z *= 2;
      p = p + shift;
    }
    if (trial % 7 == 0) v[1].y = v[0].y, v[1].z = v[0].z;  // an edge along x
    if (trial % 11 == 0) v[2].x = v[1].x;                  // an edge in a plane x = const
    const bool expected = overlapsGeneric(v[0], v[1], v[2], lo, hi);
    ASSERT_EQ(triangleOverlapsBox(v[0], v[1], v[2], lo, hi), expected)
        << "trial " << trial << ": (" << v[0].x << ", " << v[0].y << ", " << v[0].z << ") (" << v[1].x << ", "
        << v[1].y << ", " << v[1].z << ") (" << v[2].x << ", " << v[2].y << ", " << v[2].z << ")";
    (expected ? overlaps : separated) += 1;
  }
  // Both outcomes well represented, so the comparison means something.
  EXPECT_GT(overlaps, 50000u);
  EXPECT_GT(separated, 50000u);
}

TEST(TriangleBoxOverlap, TouchingCountsAndAGapDoesNot) {
  const Vec3 lo{0, 0, 0}, hi{1, 1, 1};
  EXPECT_TRUE(triangleOverlapsBox({1, 0, 0}, {2, 0, 0}, {2, 1, 0}, lo, hi));  // shares an edge point
  EXPECT_TRUE(triangleOverlapsBox({1, 0.2, 0.2}, {1, 0.8, 0.2}, {1, 0.5, 0.9}, lo, hi));  // on a face
  EXPECT_FALSE(triangleOverlapsBox({1.001, 0.2, 0.2}, {1.001, 0.8, 0.2}, {1.001, 0.5, 0.9}, lo, hi));
  EXPECT_TRUE(triangleOverlapsBox({-1, -1, 0.5}, {3, -1, 0.5}, {-1, 3, 0.5}, lo, hi));  // cuts through
}

}  // namespace
}  // namespace voxsurf
