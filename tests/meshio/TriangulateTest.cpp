#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <vector>

#include "meshio/Triangulate.h"

namespace voxsurf {
namespace {

struct P2 {
  double x, y;
};

/// Crossing-number point-in-polygon test for a point known not to lie on the boundary.
bool insidePolygon(const std::vector<P2>& poly, P2 p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const P2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

double shoelaceArea(const std::vector<P2>& poly) {
  double a = 0;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    a += poly[j].x * poly[i].y - poly[i].x * poly[j].y;
  return 0.5 * a;
}

/// Embeds 2D points in the plane through `origin` spanned by the orthonormal (u, v).
std::vector<Vec3> embed(const std::vector<P2>& poly, Vec3 origin = {}, Vec3 u = {1, 0, 0},
                        Vec3 v = {0, 1, 0}) {
  std::vector<Vec3> out;
  for (const P2& p : poly) out.push_back(origin + u * p.x + v * p.y);
  return out;
}

Vec3 triangleNormal(const std::vector<Vec3>& pts, const std::array<std::uint32_t, 3>& t) {
  return cross(pts[t[1]] - pts[t[0]], pts[t[2]] - pts[t[0]]);
}

/// Checks that the triangles tile the planar polygon exactly: same winding as the polygon,
/// areas summing to its area, and interior sample points of every triangle inside it.
void expectTiles(const std::vector<P2>& poly2, const std::vector<Vec3>& poly3, const PolygonTriangles& r) {
  ASSERT_EQ(r.defect, PolygonDefect::None);
  EXPECT_EQ(r.triangles.size() + r.degenerateTriangles, poly2.size() - 2);
  const Vec3 polygonNormal = newellNormal(poly3);
  double area = 0;
  for (const auto& t : r.triangles) {
    const Vec3 n = triangleNormal(poly3, t);
    EXPECT_GT(dot(n, polygonNormal), 0.0) << "triangle wound against the polygon";
    area += 0.5 * length(n);
    for (const auto& w : {std::array<double, 3>{1.0 / 3, 1.0 / 3, 1.0 / 3},
                          {0.6, 0.2, 0.2},
                          {0.2, 0.6, 0.2},
                          {0.2, 0.2, 0.6}}) {
      const P2 p{w[0] * poly2[t[0]].x + w[1] * poly2[t[1]].x + w[2] * poly2[t[2]].x,
                 w[0] * poly2[t[0]].y + w[1] * poly2[t[1]].y + w[2] * poly2[t[2]].y};
      EXPECT_TRUE(insidePolygon(poly2, p)) << "triangle sample (" << p.x << ", " << p.y << ") lies outside";
    }
  }
  EXPECT_NEAR(area, std::abs(shoelaceArea(poly2)), 1e-12);
}

// An L of area 3, listed from (2,1): a fan from that corner would leave the polygon, since the
// triangle (2,1),(1,1),(1,2) lies in the missing square.
const std::vector<P2> kL = {{2, 1}, {1, 1}, {1, 2}, {0, 2}, {0, 0}, {2, 0}};

TEST(Triangulate, NewellNormalOfUnitSquareIsTwiceItsArea) {
  const Vec3 n = newellNormal(embed({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_EQ(n, Vec3(0, 0, 2));
  const Vec3 reversed = newellNormal(embed({{0, 1}, {1, 1}, {1, 0}, {0, 0}}));
  EXPECT_EQ(reversed, Vec3(0, 0, -2));
}

TEST(Triangulate, ConvexQuadGivesTwoTrianglesWithItsWinding) {
  const auto pts = embed({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const PolygonTriangles r = triangulatePolygon(pts);
  ASSERT_EQ(r.triangles.size(), 2u);
  EXPECT_EQ(r.degenerateTriangles, 0u);
  for (const auto& t : r.triangles) EXPECT_EQ(normalize(triangleNormal(pts, t)), Vec3(0, 0, 1));
}

TEST(Triangulate, TriangleIsReturnedAsIs) {
  const PolygonTriangles r = triangulatePolygon(embed({{0, 0}, {1, 0}, {0, 1}}));
  ASSERT_EQ(r.triangles.size(), 1u);
  EXPECT_EQ(r.triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
}

TEST(Triangulate, ConcaveLTilesExactlyWhereAFanWouldNot) {
  const auto pts = embed(kL);
  // The premise: the fan triangle (0,1,2) falls outside the polygon.
  EXPECT_FALSE(insidePolygon(kL, {(2 + 1 + 1) / 3.0, (1 + 1 + 2) / 3.0}));
  const PolygonTriangles r = triangulatePolygon(pts);
  EXPECT_EQ(r.triangles.size(), 4u);
  EXPECT_EQ(r.degenerateTriangles, 0u);
  expectTiles(kL, pts, r);
}

TEST(Triangulate, ConcaveLInATiltedPlaneTilesExactly) {
  const double c = std::cos(0.7), s = std::sin(0.7);
  const Vec3 u{c, 0, s}, v{0, 1, 0};  // orthonormal, so 2D areas are preserved
  const auto pts = embed(kL, {3, -2, 5}, u, v);
  const PolygonTriangles r = triangulatePolygon(pts);
  EXPECT_EQ(r.triangles.size(), 4u);
  expectTiles(kL, pts, r);
  EXPECT_NEAR(0.5 * length(newellNormal(pts)), 3.0, 1e-12);
}

TEST(Triangulate, ClockwisePolygonKeepsClockwiseWinding) {
  std::vector<P2> cw(kL.rbegin(), kL.rend());
  const auto pts = embed(cw);
  const PolygonTriangles r = triangulatePolygon(pts);
  EXPECT_EQ(r.triangles.size(), 4u);
  for (const auto& t : r.triangles) EXPECT_EQ(normalize(triangleNormal(pts, t)), Vec3(0, 0, -1));
  expectTiles(cw, pts, r);
}

TEST(Triangulate, CollinearCornersAreUsedNotDropped) {
  // A 3x1 rectangle with two extra corners on its bottom edge.
  const std::vector<P2> poly = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {0, 1}};
  const auto pts = embed(poly);
  const PolygonTriangles r = triangulatePolygon(pts);
  EXPECT_EQ(r.triangles.size(), 4u);
  EXPECT_EQ(r.degenerateTriangles, 0u);
  expectTiles(poly, pts, r);
  std::set<std::uint32_t> used;
  for (const auto& t : r.triangles) used.insert(t.begin(), t.end());
  EXPECT_EQ(used.size(), 6u) << "every corner, collinear ones included, belongs to a triangle";
}

TEST(Triangulate, TriangleWithManyCollinearBaseCorners) {
  const std::vector<P2> poly = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {2, 2}};
  const auto pts = embed(poly);
  const PolygonTriangles r = triangulatePolygon(pts);
  EXPECT_EQ(r.triangles.size(), 4u);
  EXPECT_EQ(r.degenerateTriangles, 0u);
  expectTiles(poly, pts, r);
}

TEST(Triangulate, CombWithManyReflexCornersTilesExactly) {
  // Five teeth of width 1 and height 2, gaps of width 1, on a 9x1 spine: area 9 + 5*2 = 19.
  // CCW: (0,0) (9,0) (9,3) (8,3) (8,1) (7,1) (7,3) ... (1,1) (1,3) (0,3).
  std::vector<P2> poly = {{0, 0}, {9, 0}};
  for (int k = 4; k >= 0; --k) {
    const double x = 2.0 * k;
    poly.push_back({x + 1, 3});
    poly.push_back({x, 3});
    if (k > 0) {
      poly.push_back({x, 1});
      poly.push_back({x - 1, 1});
    }
  }
  const auto pts = embed(poly);
  ASSERT_DOUBLE_EQ(shoelaceArea(poly), 19.0);
  const PolygonTriangles r = triangulatePolygon(pts);
  EXPECT_EQ(r.degenerateTriangles, 0u);
  expectTiles(poly, pts, r);
}

TEST(Triangulate, RegularPolygonWithManyCorners) {
  std::vector<P2> poly;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    poly.push_back({std::cos(a), std::sin(a)});
  }
  const auto pts = embed(poly);
  const PolygonTriangles r = triangulatePolygon(pts);
  EXPECT_EQ(r.triangles.size(), std::size_t(n - 2));
  expectTiles(poly, pts, r);
}

TEST(Triangulate, RepeatedCornerPositionDropsOneZeroAreaTriangle) {
  const std::vector<P2> poly = {{0, 0}, {1, 0}, {1, 0}, {0, 1}};
  const PolygonTriangles r = triangulatePolygon(embed(poly));
  ASSERT_EQ(r.defect, PolygonDefect::None);
  ASSERT_EQ(r.triangles.size(), 1u);
  EXPECT_EQ(r.degenerateTriangles, 1u);
  EXPECT_EQ(r.triangles[0], (std::array<std::uint32_t, 3>{0, 1, 3}));
}

TEST(Triangulate, DegeneratePolygonsAreRejectedWithTheirReason) {
  EXPECT_EQ(triangulatePolygon(embed({{0, 0}, {1, 0}})).defect, PolygonDefect::TooFewVertices);
  EXPECT_EQ(triangulatePolygon(embed({{0, 0}, {1, 1}, {2, 2}, {3, 3}})).defect, PolygonDefect::ZeroArea);
  EXPECT_EQ(triangulatePolygon(embed({{0, 0}, {0, 0}, {0, 0}})).defect, PolygonDefect::ZeroArea);
  // Two lobes of equal area wound oppositely (a bow tie) cancel: zero net area.
  EXPECT_EQ(triangulatePolygon(embed({{0, 0}, {1, 1}, {1, 0}, {0, 1}})).defect, PolygonDefect::ZeroArea);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(triangulatePolygon(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {nan, 1, 0}}).defect,
            PolygonDefect::NonFinite);
  EXPECT_EQ(triangulatePolygon(std::vector<Vec3>{{0, 0, 0}, {inf, 0, 0}, {0, 1, 0}}).defect,
            PolygonDefect::NonFinite);
  const PolygonTriangles r = triangulatePolygon(embed({{0, 0}, {1, 1}, {2, 2}}));
  EXPECT_TRUE(r.triangles.empty());
}

TEST(Triangulate, SelfIntersectingPolygonTerminatesWithConsistentWinding) {
  // A bow tie with unequal lobes: positive net area, one lobe wound backwards.
  const std::vector<P2> poly = {{0, 0}, {2, 2}, {2, 0}, {0, 1}};
  const auto pts = embed(poly);
  const PolygonTriangles r = triangulatePolygon(pts);
  ASSERT_EQ(r.defect, PolygonDefect::None);
  EXPECT_LE(r.triangles.size(), 2u);
  const Vec3 n = newellNormal(pts);
  for (const auto& t : r.triangles) EXPECT_GT(dot(triangleNormal(pts, t), n), 0.0);
}

}  // namespace
}  // namespace voxsurf
