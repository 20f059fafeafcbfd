// TriangleMesh (isClosedTriangleMesh, setFlatNormals) and SurfaceSet (degenerate triangles,
// inverted solids, bounds).
#include "surface/TriangleMesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "surface/SurfaceSet.h"
#include "surface/TestMeshes.h"

namespace voxsurf {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TriangleMesh flipped(TriangleMesh m) {
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

TEST(TriangleMesh, ClosedCubeIsClosed) {
  EXPECT_TRUE(isClosedTriangleMesh(testmesh::box({0, 0, 0}, {1, 2, 3})));
  EXPECT_TRUE(isClosedTriangleMesh(flipped(testmesh::box({0, 0, 0}, {1, 2, 3}))));  // consistently inward
  EXPECT_TRUE(isClosedTriangleMesh(testmesh::icosphere(2, {0, 0, 0}, 1)));
  EXPECT_TRUE(isClosedTriangleMesh(testmesh::uvSphere(12, 6, {0, 0, 0}, 1)));
  // Two disjoint closed cubes in one mesh.
  TriangleMesh two = testmesh::box({0, 0, 0}, {1, 1, 1});
  const TriangleMesh b = testmesh::box({3, 0, 0}, {4, 1, 1});
  const auto off = std::uint32_t(two.positions.size());
  two.positions.insert(two.positions.end(), b.positions.begin(), b.positions.end());
  for (auto t : b.triangles) two.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  EXPECT_TRUE(isClosedTriangleMesh(two));
}

TEST(TriangleMesh, CubeMissingAFaceIsOpen) {
  TriangleMesh m = testmesh::box({0, 0, 0}, {1, 1, 1});
  m.triangles.erase(m.triangles.begin(), m.triangles.begin() + 2);  // one quad face
  EXPECT_FALSE(isClosedTriangleMesh(m));
  TriangleMesh half = testmesh::box({0, 0, 0}, {1, 1, 1});
  half.triangles.pop_back();  // half a face: the quad diagonal becomes a boundary edge
  EXPECT_FALSE(isClosedTriangleMesh(half));
  EXPECT_FALSE(isClosedTriangleMesh(TriangleMesh{}));
}

TEST(TriangleMesh, InconsistentOrientationIsNotClosed) {
  for (std::size_t f = 0; f < 12; ++f) {
    TriangleMesh m = testmesh::box({0, 0, 0}, {1, 1, 1});
    std::swap(m.triangles[f][1], m.triangles[f][2]);
    EXPECT_FALSE(isClosedTriangleMesh(m)) << "triangle " << f << " flipped";
  }
  // A duplicated triangle: an edge used three times.
  TriangleMesh d = testmesh::box({0, 0, 0}, {1, 1, 1});
  d.triangles.push_back(d.triangles[0]);
  EXPECT_FALSE(isClosedTriangleMesh(d));
}

TEST(TriangleMesh, SetFlatNormalsGivesUnitFaceNormals) {
  TriangleMesh m = testmesh::box({-1, -2, -3}, {1, 2, 3});
  setFlatNormals(m);
  ASSERT_EQ(m.cornerNormals.size(), m.triangles.size());
  const Vec3 centre{0, 0, 0};
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3 n = normalize(faceNormal(m, t));
    const Vec3 c =
        (m.positions[m.triangles[t][0]] + m.positions[m.triangles[t][1]] + m.positions[m.triangles[t][2]]) *
        (1.0 / 3.0);
    EXPECT_GT(dot(n, c - centre), 0) << "outward";
    // Axis-aligned faces: exactly a unit axis vector.
    int nonZero = 0;
    for (std::size_t a = 0; a < 3; ++a) nonZero += n[a] != 0.0;
    EXPECT_EQ(nonZero, 1);
    for (const Vec3f& cn : m.cornerNormals[t]) {
      EXPECT_EQ(cn, Vec3f(n));
      EXPECT_NEAR(length(Vec3(cn)), 1.0, 1e-7);
    }
  }
}

TEST(SurfaceSet, SkipsDegenerateTrianglesAndCountsThem) {
  TriangleMesh m = testmesh::box({0, 0, 0}, {1, 1, 1});
  const auto n0 = std::uint32_t(m.positions.size());
  m.positions.push_back({0.5, 0.5, 0.5});
  m.positions.push_back({1.0, 1.0, 1.0});
  m.positions.push_back({1.5, 1.5, 1.5});  // collinear with the two before
  m.positions.push_back({kNaN, 0.0, 0.0});
  m.positions.push_back({0.0, kInf, 0.0});
  m.triangles.insert(m.triangles.begin() + 3, {n0, n0, n0 + 1});  // repeated vertex
  m.triangles.push_back({n0, n0 + 1, n0 + 2});                    // collinear
  m.triangles.push_back({n0 + 3, 1, 2});                          // NaN vertex
  m.triangles.push_back({0, n0 + 4, 2});                          // Inf vertex
  m.triangles.push_back({n0 + 1, n0 + 1, n0 + 1});                // a point
  SurfaceSet s;
  const auto id = s.addObject(m, Material{}, true, "cube");
  EXPECT_EQ(id, 0u);
  EXPECT_EQ(s.size(), 12u);
  EXPECT_EQ(s.skippedDegenerate(), 5u);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto& t = s.triangles()[i];
    EXPECT_EQ(t.primitive, i) << "primitive ids stay contiguous over skipped triangles";
    EXPECT_EQ(t.object, 0u);
    EXPECT_TRUE(isFinite(t.v0) && isFinite(t.v1) && isFinite(t.v2));
    EXPECT_GT(length(cross(t.v1 - t.v0, t.v2 - t.v0)), 0.0);
  }
  // The NaN / Inf vertices do not reach the bounds or the coordinate scale.
  EXPECT_EQ(s.bounds().lo, (Vec3{0, 0, 0}));
  EXPECT_EQ(s.bounds().hi, (Vec3{1, 1, 1}));
  EXPECT_EQ(s.coordinateScale(), 1.0);
  EXPECT_FALSE(s.objects()[0].inverted) << "degenerate triangles must not disturb the signed volume";
}

TEST(SurfaceSet, InwardWoundCubeIsInverted) {
  for (const Vec3& shift : {Vec3{0, 0, 0}, Vec3{1e6, -1e6, 1e6}}) {
    SurfaceSet s;
    const TriangleMesh out = testmesh::box(shift + Vec3{-1, -1, -1}, shift + Vec3{1, 2, 3});
    s.addObject(out, Material{}, true, "out");
    s.addObject(flipped(out), Material{}, true, "in");
    s.addObject(flipped(out), Material{}, false, "sheet");  // not solid: no inside, never inverted
    ASSERT_EQ(s.objects().size(), 3u);
    EXPECT_FALSE(s.objects()[0].inverted);
    EXPECT_TRUE(s.objects()[1].inverted);
    EXPECT_FALSE(s.objects()[2].inverted);
    EXPECT_TRUE(s.objects()[0].solid);
    EXPECT_FALSE(s.objects()[2].solid);
    EXPECT_EQ(s.size(), 36u);
    EXPECT_EQ(s.triangles()[12].object, 1u);
    EXPECT_EQ(s.triangles()[12].primitive, 0u);
    // Solid bounds cover the solids only; bounds everything.
    EXPECT_EQ(s.solidBounds().lo, (shift + Vec3{-1, -1, -1}));
    EXPECT_EQ(s.bounds().hi, (shift + Vec3{1, 2, 3}));
  }
  // Inward-wound spheres too.
  SurfaceSet sp;
  sp.addObject(flipped(testmesh::icosphere(2, {5, 5, 5}, 0.5)), Material{}, true, "ico");
  sp.addObject(testmesh::uvSphere(16, 8, {5, 5, 5}, 0.5), Material{}, true, "uv");
  EXPECT_TRUE(sp.objects()[0].inverted);
  EXPECT_FALSE(sp.objects()[1].inverted);
}

TEST(SurfaceSet, NormalsAndColoursFollowTheMesh) {
  TriangleMesh m = testmesh::box({0, 0, 0}, {1, 1, 1});
  setFlatNormals(m);
  m.cornerNormals[0][1] = Vec3f{0, 0, 0};           // invalid corner normal
  m.cornerNormals[1][2] = Vec3f{NAN, 0, 0};         // invalid corner normal
  m.cornerNormals[2][0] = Vec3f{0.6f, 0.8f, 0.0f};  // valid custom normal kept
  m.faceColors.assign(m.triangles.size(), Rgb{0.1f, 0.2f, 0.3f});
  m.faceColors[5] = Rgb{1, 0, 0};
  SurfaceSet s;
  Material mat;
  mat.color = Rgb{0, 1, 0};
  s.addObject(m, mat, false, "c");
  const Vec3f flat0(normalize(faceNormal(m, 0))), flat1(normalize(faceNormal(m, 1)));
  EXPECT_EQ(s.triangles()[0].normals[1], flat0);
  EXPECT_EQ(s.triangles()[1].normals[2], flat1);
  EXPECT_EQ(s.triangles()[2].normals[0], (Vec3f{0.6f, 0.8f, 0.0f}));
  EXPECT_EQ(s.triangles()[5].color, (Rgb{1, 0, 0}));
  EXPECT_EQ(s.triangles()[4].color, (Rgb{0.1f, 0.2f, 0.3f}));
  // Without face colours: the material colour; without corner normals: flat normals.
  SurfaceSet t;
  t.addObject(testmesh::box({0, 0, 0}, {1, 1, 1}), mat, false, "plain");
  EXPECT_EQ(t.triangles()[0].color, mat.color);
  EXPECT_EQ(t.triangles()[0].normals[0],
            Vec3f(normalize(faceNormal(testmesh::box({0, 0, 0}, {1, 1, 1}), 0))));
}

}  // namespace
}  // namespace voxsurf
