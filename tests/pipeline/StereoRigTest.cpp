// Stereo rig through the real Camera: a point is projected into each eye's image with the
// camera's own basis, the projection is confirmed by shooting Camera::ray through that pixel, and
// the pixels of the two eyes are compared (zero parallax on the convergence plane, uncrossed
// behind it, crossed in front).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "base/Error.h"
#include "pipeline/StereoRig.h"

namespace voxsurf {
namespace {

constexpr int W = 640, H = 360;

struct Pixel {
  double x, y;
};

/// The image point of world point q: inverts Camera::ray's window mapping, then checks that the
/// ray through that point passes through q.
Pixel project(const CameraDesc& desc, const Vec3& q) {
  const Camera cam(desc, W, H);
  const Vec3 d = q - desc.position;
  const double z = dot(d, cam.forward()), sx = dot(d, cam.right()) / z, sy = dot(d, cam.up()) / z;
  const double hh = std::tan(desc.fovYDegrees * std::numbers::pi / 360), hw = hh * W / H;
  const Pixel p{((sx - desc.shiftX * hh) / hw + 1) * W / 2, (1 - (sy - desc.shiftY * hh) / hh) * H / 2};
  Vec3 o, dir;
  cam.ray(p.x, p.y, o, dir);
  const Vec3 toQ = q - o;
  EXPECT_LT(length(toQ - dir * dot(toQ, dir)), 1e-9 * length(toQ))
      << "ray through the projected pixel misses q";
  return p;
}

CameraDesc centreCamera() {
  CameraDesc c;
  c.position = {1, -8, 2};
  c.lookAt = {0, 0, 0.5};
  c.up = {0, 0, 1};
  c.fovYDegrees = 50;
  c.shiftX = 0.1;  // an off-axis centre camera keeps its own shift
  c.shiftY = 0.05;
  c.nearClip = 0.5;
  return c;
}

TEST(StereoRig, ZeroParallaxOnTheConvergencePlane) {
  const CameraDesc c = centreCamera();
  const double e = 0.3, C = 6;
  const StereoPair eyes = StereoRig(e, C).pair(c);
  const Camera centre(c, W, H);
  for (double a : {-2.0, 0.0, 1.3})
    for (double b : {-1.0, 0.0, 0.7}) {
      const Vec3 q = c.position + centre.forward() * C + centre.right() * a + centre.up() * b;
      const Pixel l = project(eyes.left, q), r = project(eyes.right, q);
      EXPECT_NEAR(r.x - l.x, 0.0, 1e-9) << a << " " << b;
      EXPECT_NEAR(r.y - l.y, 0.0, 1e-9) << a << " " << b;
      // The convergence plane also projects where the centre camera puts it.
      const Pixel m = project(c, q);
      EXPECT_NEAR(l.x - m.x, 0.0, 1e-9);
      EXPECT_NEAR(l.y - m.y, 0.0, 1e-9);
    }
}

TEST(StereoRig, ParallaxBehindAndInFrontOfTheConvergencePlane) {
  const CameraDesc c = centreCamera();
  const double e = 0.3, C = 6;
  const StereoPair eyes = StereoRig(e, C).pair(c);
  const Camera centre(c, W, H);
  const double hh = std::tan(c.fovYDegrees * std::numbers::pi / 360);
  for (double Z : {1.5, 3.0, 5.9, 6.1, 12.0, 100.0}) {
    const Vec3 q = c.position + centre.forward() * Z + centre.right() * 0.4 - centre.up() * 0.3;
    const Pixel l = project(eyes.left, q), r = project(eyes.right, q);
    const double parallax = r.x - l.x;  // pixels; > 0 uncrossed (behind the screen)
    if (Z > C) {
      EXPECT_GT(parallax, 0.0) << Z;
    } else {
      EXPECT_LT(parallax, 0.0) << Z;
    }
    EXPECT_NEAR(parallax, e * (1 / C - 1 / Z) * H / (2 * hh), 1e-9) << Z;
    EXPECT_NEAR(r.y - l.y, 0.0, 1e-9) << "no vertical parallax, Z " << Z;
  }
}

TEST(StereoRig, EyesAreParallelAndSeparatedAlongRight) {
  const CameraDesc c = centreCamera();
  const StereoPair eyes = StereoRig(0.3, 6).pair(c);
  const Camera centre(c, W, H), left(eyes.left, W, H), right(eyes.right, W, H);
  EXPECT_NEAR(length(left.forward() - centre.forward()), 0.0, 1e-15);
  EXPECT_NEAR(length(right.forward() - centre.forward()), 0.0, 1e-15);
  EXPECT_NEAR(length(left.up() - centre.up()), 0.0, 1e-15);
  EXPECT_NEAR(length(eyes.right.position - eyes.left.position - centre.right() * 0.3), 0.0, 1e-15);
  EXPECT_NEAR(length((eyes.right.position + eyes.left.position) * 0.5 - c.position), 0.0, 1e-15);
  EXPECT_EQ(eyes.left.shiftY, c.shiftY);
  EXPECT_EQ(eyes.left.nearClip, c.nearClip);
  EXPECT_EQ(eyes.left.fovYDegrees, c.fovYDegrees);
  EXPECT_GT(eyes.left.shiftX, c.shiftX);
  EXPECT_LT(eyes.right.shiftX, c.shiftX);
}

TEST(StereoRig, ZeroInteraxialGivesTheCentreCamera) {
  const CameraDesc c = centreCamera();
  const StereoPair eyes = StereoRig(0, 6).pair(c);
  EXPECT_EQ(eyes.left.position, c.position);
  EXPECT_EQ(eyes.right.shiftX, c.shiftX);
}

TEST(StereoRig, Errors) {
  EXPECT_THROW(StereoRig(-0.1, 6), InputError);
  EXPECT_THROW(StereoRig(0.1, 0), InputError);
  EXPECT_THROW(StereoRig(0.1, INFINITY), InputError);
  CameraDesc ortho = centreCamera();
  ortho.projection = CameraDesc::Projection::Orthographic;
  EXPECT_THROW(StereoRig(0.1, 6).eye(ortho, Eye::Left), InputError);
  CameraDesc bad = centreCamera();
  bad.lookAt = bad.position;
  EXPECT_THROW(StereoRig(0.1, 6).eye(bad, Eye::Right), InputError);
}

TEST(StereoRig, ViewNames) {
  EXPECT_EQ(viewName(Eye::Left), "left");
  EXPECT_EQ(viewName(Eye::Right), "right");
}

}  // namespace
}  // namespace voxsurf
