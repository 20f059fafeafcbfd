// Where a frame's volume can show (render/VolumeFootprint.h), against brute force: every pixel
// whose value changes with the step lies inside the footprint, and the footprint is no larger
// than the projected box of the visible bricks needs. Also Camera::project against Camera::ray.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "TestScene.h"
#include "render/VolumeFootprint.h"

namespace voxsurf::test {
namespace {

TEST(Camera, ProjectInvertsTheRay) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (const auto projection : {CameraDesc::Projection::Perspective, CameraDesc::Projection::Orthographic}) {
    CameraDesc d;
    d.projection = projection;
    d.position = {1e6 + 3, -2, 7};  // far from the origin
    d.lookAt = {1e6 + 0.5, 4, -1};
    d.up = {0.2, 0, 1};
    d.fovYDegrees = 63;
    d.orthoHeight = 5;
    d.shiftX = 0.31, d.shiftY = -0.12;  // an off-axis window (stereo rigs)
    const Camera cam(d, 211, 97);
    for (int i = 0; i < 200; ++i) {
      const double px = 211 * (1.4 * u(rng) - 0.2), py = 97 * (1.4 * u(rng) - 0.2);  // also off the image
      Vec3 o, dir;
      cam.ray(px, py, o, dir);
      double qx = 0, qy = 0;
      ASSERT_TRUE(cam.project(o + dir * (0.5 + 40 * u(rng)), qx, qy));
      EXPECT_NEAR(qx, px, 1e-6) << i;
      EXPECT_NEAR(qy, py, 1e-6) << i;
    }
  }
  CameraDesc d;
  d.position = {0, 0, 0};
  d.lookAt = {1, 0, 0};
  const Camera cam(d, 16, 16);
  double qx = 0, qy = 0;
  EXPECT_FALSE(cam.project({-1, 0.5, 0}, qx, qy)) << "behind the eye";
  EXPECT_FALSE(cam.project({0, 3, 0}, qx, qy)) << "in the eye's plane";
}

// A blob in one corner of a 40^3-cell stretched lattice; zero (transparent) elsewhere, so only
// the bricks around the blob are visible.
struct CornerBlob {
  SceneFixture f;
  std::shared_ptr<const BrickTable> bricks;
  CornerBlob() {
    f.setField(Lattice(stretched(0, 4, 41, 6.0), stretched(0, 4, 41, 0.3), stretched(0, 4, 41, 1.0)),
               [](const Vec3& p) {
                 const Vec3 c{3.1, 0.8, 2.9};
                 return std::max(0.0, 1.0 - length(p - c) / 0.5);
               });
    f.setTransfer(0.0, 1.0, {0.9f, 0.6f, 0.2f}, {0.2f, 0.6f, 0.9f}, 0.0f, 0.95f, 0.2);
    f.finish();
    bricks = makeBrickTable(f.scene, f.settings);
    f.scene.bricks = bricks;
  }
};

// The bounding rectangle of the pixels whose primary ray meets box b (a chord > 0), by brute force.
PixelRect hitRect(const Camera& cam, int w, int h, const Box3& b) {
  PixelRect r{w, h, 0, 0};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Vec3 o, d;
      cam.ray(x + 0.5, y + 0.5, o, d);
      if (chord(b.lo, b.hi, o, d) > 0)
        r.x0 = std::min(r.x0, x), r.y0 = std::min(r.y0, y), r.x1 = std::max(r.x1, x + 1),
        r.y1 = std::max(r.y1, y + 1);
    }
  return r;
}

TEST(VolumeFootprint, HoldsEveryPixelWhoseValueDependsOnTheStep) {
  CornerBlob s;
  const Box3 vis = s.bricks->visibleBounds();
  ASSERT_FALSE(vis.empty());
  const Box3 all = s.f.field->lattice().bounds();
  EXPECT_LT(vis.hi.x - vis.lo.x, 0.6 * (all.hi.x - all.lo.x)) << "only the blob's bricks are visible";
  // The blob's support (radius 0.5 about the centre) lies inside the visible box.
  for (int a = 0; a < 3; ++a) {
    const double c = std::array<double, 3>{3.1, 0.8, 2.9}[std::size_t(a)];
    EXPECT_LE(vis.lo[std::size_t(a)], c - 0.5);
    EXPECT_GE(vis.hi[std::size_t(a)], c + 0.5);
  }
  const int W = 120, H = 90;
  std::vector<CameraDesc> cams(3);
  cams[0].position = {-6, -9, 8};
  cams[0].lookAt = {2, 2, 2};
  cams[0].fovYDegrees = 40;
  cams[1] = cams[0];
  cams[1].shiftX = 0.4, cams[1].shiftY = -0.2;
  cams[2].projection = CameraDesc::Projection::Orthographic;
  cams[2].position = {2, -9, 2.5};
  cams[2].lookAt = {2, 2, 2};
  cams[2].orthoHeight = 6;
  for (std::size_t c = 0; c < cams.size(); ++c) {
    const Camera cam(cams[c], W, H);
    const Footprint fp = volumeFootprint(s.f.scene, cam, W, H);
    ASSERT_FALSE(fp.empty()) << c;
    const PixelRect fb = fp.bounds();
    EXPECT_LT(fp.area(), 0.3 * W * H) << "camera " << c << ": a small part of the image";
    // As tight as the visible box allows: within 2 pixels of the brute-force rectangle.
    const PixelRect hit = hitRect(cam, W, H, vis);
    ASSERT_FALSE(hit.empty()) << c;
    EXPECT_LE(fb.x0, hit.x0) << c;
    EXPECT_LE(fb.y0, hit.y0) << c;
    EXPECT_GE(fb.x1, hit.x1) << c;
    EXPECT_GE(fb.y1, hit.y1) << c;
    EXPECT_GE(fb.x0, hit.x0 - 2) << c;
    EXPECT_GE(fb.y0, hit.y0 - 2) << c;
    EXPECT_LE(fb.x1, hit.x1 + 2) << c;
    EXPECT_LE(fb.y1, hit.y1 + 2) << c;
    // Every pixel whose value changes with the step is inside.
    const std::vector<PixelXY> changed =
        stepDependentPixels(s.f.scene, cams[c], s.f.settings, W, H, 0.05, 0.05 * 0.37);
    for (const PixelXY& p : changed)
      EXPECT_TRUE(fp.contains(p.x, p.y)) << "camera " << c << " pixel " << p.x << "," << p.y;
    EXPECT_GT(changed.size(), 20u) << c;
  }
}

// The footprint's union of rectangles against a brute-force pixel mask: random rectangles, some
// off the image or empty, on an image whose sides are not multiples of the cell.
TEST(Footprint, IsTheUnionOfItsRectanglesToThePixel) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> u(-6, 45);
  const int W = 37, H = 29;
  for (int trial = 0; trial < 50; ++trial) {
    Footprint f(W, H);
    std::vector<std::uint8_t> truth(std::size_t(W * H), 0);
    PixelRect bounds{W, H, 0, 0};
    const int n = 1 + trial % 6;
    for (int k = 0; k < n; ++k) {
      const PixelRect r{u(rng), u(rng), u(rng), u(rng)};
      f.add(r);
      for (int y = std::max(0, r.y0); y < std::min(H, r.y1); ++y)
        for (int x = std::max(0, r.x0); x < std::min(W, r.x1); ++x) {
          truth[std::size_t(y * W + x)] = 1;
          bounds = {std::min(bounds.x0, x), std::min(bounds.y0, y), std::max(bounds.x1, x + 1),
                    std::max(bounds.y1, y + 1)};
        }
    }
    int count = 0;
    for (int y = -1; y <= H; ++y)
      for (int x = -1; x <= W; ++x) {
        const bool in = x >= 0 && y >= 0 && x < W && y < H && truth[std::size_t(y * W + x)];
        count += in;
        ASSERT_EQ(f.contains(x, y), in) << "trial " << trial << " pixel " << x << "," << y;
      }
    EXPECT_EQ(f.area(), double(count)) << trial;
    EXPECT_EQ(f.empty(), count == 0) << trial;
    if (count > 0) {
      EXPECT_EQ(f.bounds().x0, bounds.x0) << trial;
      EXPECT_EQ(f.bounds().y0, bounds.y0) << trial;
      EXPECT_EQ(f.bounds().x1, bounds.x1) << trial;
      EXPECT_EQ(f.bounds().y1, bounds.y1) << trial;
    }
    for (int q = 0; q < 40; ++q) {
      const PixelRect r{u(rng), u(rng), u(rng), u(rng)};
      bool meets = false;
      for (int y = std::max(0, r.y0); y < std::min(H, r.y1); ++y)
        for (int x = std::max(0, r.x0); x < std::min(W, r.x1); ++x)
          meets = meets || truth[std::size_t(y * W + x)];
      ASSERT_EQ(f.meets(r), meets) << "trial " << trial << " query " << q;
    }
  }
  EXPECT_EQ(Footprint::whole(W, H).area(), double(W * H));
  EXPECT_TRUE(Footprint().empty());
}

// Two blobs in opposite corners of a lattice of 2^3 coarse blocks: the footprint is the two
// blobs' patches, not the rectangle around both, and still holds every pixel whose value
// changes with the step.
TEST(VolumeFootprint, TwoBlobsFarApartGiveTwoPatches) {
  SceneFixture f;
  const Vec3 c1{1.2, 1.4, 1.1}, c2{8.6, 8.9, 8.5};
  f.setField(Lattice(stretched(0, 10, 80, 1.0), stretched(0, 10, 80, 2.0), stretched(0, 10, 80, 0.5)),
             [&](const Vec3& p) {
               return std::max({0.0, 1.0 - length(p - c1) / 0.6, 1.0 - length(p - c2) / 0.6});
             });
  f.setTransfer(0.0, 1.0, {0.9f, 0.6f, 0.2f}, {0.2f, 0.6f, 0.9f}, 0.0f, 0.95f, 0.2);
  f.finish();
  f.scene.bricks = makeBrickTable(f.scene, f.settings);
  ASSERT_GE(f.scene.bricks->visibleBoxes().size(), 2u);
  const int W = 160, H = 120;
  CameraDesc cam;
  cam.position = {5, -14, 6};
  cam.lookAt = {5, 5, 5};
  cam.fovYDegrees = 40;
  const Footprint fp = volumeFootprint(f.scene, Camera(cam, W, H), W, H);
  ASSERT_FALSE(fp.empty());
  const PixelRect b = fp.bounds();
  EXPECT_GT(b.area(), 0.3 * W * H) << "the blobs lie far apart in the image";
  EXPECT_LT(fp.area(), 0.25 * b.area()) << "two patches, not their bounding rectangle";
  std::printf("footprint %g pixels within %gx%g\n", fp.area(), double(b.x1 - b.x0), double(b.y1 - b.y0));
  const std::vector<PixelXY> changed = stepDependentPixels(f.scene, cam, f.settings, W, H, 0.05, 0.05 * 0.37);
  for (const PixelXY& p : changed) EXPECT_TRUE(fp.contains(p.x, p.y)) << p.x << "," << p.y;
  EXPECT_GT(changed.size(), 40u);
}

TEST(VolumeFootprint, WholeImageFromInsideTheBoxEmptyBehindTheEyeOrWithNothingVisible) {
  CornerBlob s;
  CameraDesc inside;
  inside.position = {3.0, 0.9, 2.8};  // inside the visible bricks' box
  inside.lookAt = {0, 4, 0};
  const Footprint w = volumeFootprint(s.f.scene, Camera(inside, 64, 48), 64, 48);
  EXPECT_EQ(w.bounds().x0, 0);
  EXPECT_EQ(w.bounds().y0, 0);
  EXPECT_EQ(w.bounds().x1, 64);
  EXPECT_EQ(w.bounds().y1, 48);
  EXPECT_EQ(w.area(), 64.0 * 48.0);
  CameraDesc away;
  away.position = {-10, -10, -10};
  away.lookAt = {-20, -20, -20};  // the volume behind the eye
  EXPECT_TRUE(volumeFootprint(s.f.scene, Camera(away, 64, 48), 64, 48).empty());
  // A table under which no brick is visible (opacity only above the data's range).
  CornerBlob none;
  none.f.setTransfer(1.5, 2.0, {1, 1, 1}, {1, 1, 1}, 0.0f, 0.9f);
  none.f.scene.bricks = makeBrickTable(none.f.scene, none.f.settings);
  ASSERT_TRUE(none.f.scene.bricks);
  EXPECT_TRUE(none.f.scene.bricks->visibleBounds().empty());
  CameraDesc front;
  front.position = {-6, -9, 8};
  front.lookAt = {2, 2, 2};
  EXPECT_TRUE(volumeFootprint(none.f.scene, Camera(front, 64, 48), 64, 48).empty());
}

}  // namespace
}  // namespace voxsurf::test
