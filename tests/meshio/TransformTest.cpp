#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "base/Error.h"
#include "meshio/MeshFixtures.h"
#include "meshio/Transform.h"

namespace voxsurf {
namespace {

using test::cubeMesh;
using test::signedVolume;

TEST(Transform, ScaleThenRotateThenTranslate) {
  Transform t;
  t.scale = {2, 1, 1};
  t.rotateDegrees = {0, 0, 90};
  t.translate = {0, 0, 5};
  // Scale first: (1,0,0) -> (2,0,0); a quarter turn about Z -> (0,2,0); then the offset.
  EXPECT_EQ(transformPoint(t, {1, 0, 0}), Vec3(0, 2, 5));
  // Rotating before scaling would have given (0,1,5).
}

TEST(Transform, RotationsApplyXThenYThenZ) {
  Transform t;
  t.rotateDegrees = {90, 90, 0};
  // X: (0,1,0) -> (0,0,1); then Y: (0,0,1) -> (1,0,0). (Y first would leave (0,0,1).)
  EXPECT_EQ(transformPoint(t, {0, 1, 0}), Vec3(1, 0, 0));
  t.rotateDegrees = {0, 90, 90};
  // Y: (1,0,0) -> (0,0,-1); Z leaves it. (Z first: (0,1,0), then Y leaves it.)
  EXPECT_EQ(transformPoint(t, {1, 0, 0}), Vec3(0, 0, -1));
  t.rotateDegrees = {-90, 0, 270};
  EXPECT_EQ(transformPoint(t, {0, 0, 1}), Vec3(1, 0, 0));  // X(-90): (0,1,0); Z(270): (1,0,0)
}

TEST(Transform, GeneralAngleRotatesByThatAngle) {
  Transform t;
  t.rotateDegrees = {0, 0, 30};
  const Vec3 p = transformPoint(t, {2, 0, 0});
  EXPECT_NEAR(p.x, 2 * std::sqrt(3.0) / 2, 1e-15);
  EXPECT_NEAR(p.y, 1.0, 1e-15);
  EXPECT_EQ(p.z, 0.0);
}

TEST(Transform, NormalsUseTheInverseTranspose) {
  // The triangle lies in the plane x + y = 1 (normal along (1,1,0)). Stretching x by 2 makes
  // the plane x/2 + y = 1, whose normal is along (1,2,0), not the stretched (2,1,0).
  TriangleMesh m;
  m.positions = {{1, 0, 0}, {0, 1, 0}, {1, 0, 1}};
  m.triangles = {{0, 1, 2}};
  setFlatNormals(m);
  ASSERT_NEAR(m.cornerNormals[0][0].x, std::sqrt(0.5), 1e-7);
  Transform t;
  t.scale = {2, 1, 1};
  applyTransform(m, t);
  const Vec3 expected = Vec3(1, 2, 0) / std::sqrt(5.0);
  for (const Vec3f& n : m.cornerNormals[0]) {
    EXPECT_NEAR(n.x, expected.x, 1e-7);
    EXPECT_NEAR(n.y, expected.y, 1e-7);
    EXPECT_EQ(n.z, 0.0f);
  }
  EXPECT_NEAR(length(normalize(faceNormal(m, 0)) - expected), 0.0, 1e-15);
  EXPECT_NEAR(length(transformNormal(t, {1, 1, 0}) - expected), 0.0, 1e-15);
}

TEST(Transform, MirrorReversesWindingSoTheCubeStaysOutward) {
  TriangleMesh m = cubeMesh();
  const auto before = m.triangles;
  Transform t;
  t.scale = {-1, 1, 1};
  applyTransform(m, t);
  ASSERT_EQ(m.triangles.size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(m.triangles[i], (std::array<std::uint32_t, 3>{before[i][0], before[i][2], before[i][1]}));
  }
  EXPECT_DOUBLE_EQ(signedVolume(m), 1.0);  // would be -1 without the flip
  EXPECT_TRUE(isClosedTriangleMesh(m));
  EXPECT_TRUE(m.closed);
  const Vec3 center{-0.5, 0.5, 0.5};
  for (std::size_t i = 0; i < m.triangleCount(); ++i) {
    const auto& tri = m.triangles[i];
    const Vec3 centroid = (m.positions[tri[0]] + m.positions[tri[1]] + m.positions[tri[2]]) / 3.0;
    const Vec3 geometric = normalize(faceNormal(m, i));
    EXPECT_GT(dot(geometric, centroid - center), 0.0) << "triangle " << i << " faces inward";
    for (const Vec3f& n : m.cornerNormals[i]) EXPECT_EQ(Vec3(n), geometric) << "triangle " << i;
  }
}

TEST(Transform, TwoMirrorsAreARotationAndKeepWinding) {
  TriangleMesh m = cubeMesh();
  const auto before = m.triangles;
  Transform t;
  t.scale = {-1, -2, 1};
  applyTransform(m, t);
  EXPECT_EQ(m.triangles, before);
  EXPECT_DOUBLE_EQ(signedVolume(m), 2.0);
}

TEST(Transform, ThreeMirrorsFlip) {
  TriangleMesh m = cubeMesh();
  Transform t;
  t.scale = {-1, -1, -3};
  t.rotateDegrees = {10, 20, 30};
  applyTransform(m, t);
  EXPECT_NEAR(signedVolume(m), 3.0, 1e-12);
  for (std::size_t i = 0; i < m.triangleCount(); ++i) {
    const Vec3 geometric = normalize(faceNormal(m, i));
    for (const Vec3f& n : m.cornerNormals[i]) EXPECT_NEAR(length(Vec3(n) - geometric), 0.0, 1e-6);
  }
}

TEST(Transform, InvalidScaleOrOffsetThrowsInputError) {
  TriangleMesh m = cubeMesh();
  Transform t;
  t.scale = {1, 0, 1};
  try {
    applyTransform(m, t);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scale.y"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("non-zero"), std::string::npos) << e.what();
  }
  EXPECT_EQ(m.positions[7], Vec3(1, 1, 1)) << "a rejected transform leaves the mesh untouched";
  t.scale = {1, 1, 1};
  t.translate = {0, std::numeric_limits<double>::quiet_NaN(), 0};
  EXPECT_THROW(applyTransform(m, t), InputError);
  t.translate = {};
  t.scale = {std::numeric_limits<double>::infinity(), 1, 1};
  EXPECT_THROW(transformPoint(t, {}), InputError);
}

}  // namespace
}  // namespace voxsurf
