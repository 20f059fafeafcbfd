// RegionTable (render/RegionTable.h) against brute force: a closed region's nodes, read voxel by
// voxel, hold no visible value range; regions that must close do, and those next to data or
// between two invisible values with a visible one between them stay open; the reach is the
// chessboard distance to the nearest open region less one; a region a triangle overlaps stays open.
#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "VdbFixtures.h"
#include "render/BrickTable.h"
#include "render/Camera.h"
#include "render/RegionTable.h"
#include "render/Renderer.h"
#include "render/VolumeFootprint.h"

namespace voxsurf::test {
namespace {

// Opacity only in a bump over [0.3, 0.7]: 0.1 and 0.9 are invisible, values between them are not.
TransferFunction bumpTransfer(bool iso) {
  TransferFunctionDesc d;
  d.points = {{0.0, {1, 1, 1}, 0.0f},
              {0.3, {1, 1, 1}, 0.0f},
              {0.5, {1, 1, 1}, 0.6f},
              {0.7, {1, 1, 1}, 0.0f},
              {1.0, {1, 1, 1}, 0.0f}};
  if (iso) d.isoContours = {{0.95, {1.0f, 1.0f, 1.0f}, 0.5f, 0.5}};
  return TransferFunction(d);
}

// Active voxels at the corners of the box 0..259, 5^3 regions: lattice nodes 0..259 under
// no_data, -1..260 under value (one voxel past the active box on each side).
FloatGrid::Ptr regionGrid() {
  FloatGrid::Ptr g = FloatGrid::create(0.0f);
  g->setTransform(axisAlignedTransform(0.25, Vec3d(-3e3, 50, 7)));
  auto acc = g->getAccessor();
  acc.setValueOn(Coord(0, 0, 0), 0.5f);
  acc.setValueOn(Coord(259, 259, 259), 0.5f);
  g->tree().addTile(2, Coord(128, 0, 0), 0.1f, true);       // 128^3, invisible
  g->tree().addTile(2, Coord(128, 128, 0), 0.9f, true);     // 128^3 beside it in y, invisible too
  g->tree().addTile(1, Coord(16, 200, 16), NAN, true);      // 8^3, no data
  g->tree().addTile(1, Coord(40, 200, 40), 0.5f, false);    // 8^3, inactive, visible as a value
  g->tree().addTile(1, Coord(200, 200, 200), 0.95f, true);  // 8^3, invisible, on the iso contour
  return g;
}

// The range of the data values of nodes [first, end) (VdbVolume's rule for data), voxel by voxel.
void bruteRange(const VdbVolume& v, const CellIndex& first, const CellIndex& end, float& lo, float& hi,
                bool& any) {
  auto acc = v.grid().getConstAccessor();
  lo = INFINITY, hi = -INFINITY, any = false;
  for (int z = first[2]; z < end[2]; ++z)
    for (int y = first[1]; y < end[1]; ++y)
      for (int x = first[0]; x < end[0]; ++x) {
        float f = 0;
        const bool on = acc.probeValue(v.origin() + Coord(x, y, z), f);
        if (!((on || v.inactive() == VdbInactive::Value) && std::isfinite(f))) continue;
        any = true;
        lo = std::min(lo, f);
        hi = std::max(hi, f);
      }
}

TEST(RegionTable, ClosedRegionsHoldNoVisibleValueAndTheReachIsTheChessboardDistance) {
  const FloatGrid::Ptr g = regionGrid();
  for (const VdbInactive mode : {VdbInactive::Value, VdbInactive::NoData})
    for (const bool iso : {false, true}) {
      VdbScene scene(g, mode);
      scene.finish();
      const VdbVolume& v = *scene.volume;
      const IndexGrid& grid = scene.f.accel.grid;
      const SurfaceIndex& index = scene.f.accel.index;
      const int cells = mode == VdbInactive::Value ? 261 : 259;
      ASSERT_EQ(v.lattice().cellCount(0), cells);
      const TransferFunction tf = bumpTransfer(iso);
      const RegionTable t(v, tf, true, grid, index);
      ASSERT_EQ(t.count(0), 5);
      const int K = RegionTable::kSize, m = iso ? 1 : 0;
      int closed = 0;
      for (int z = 0; z < 5; ++z)
        for (int y = 0; y < 5; ++y)
          for (int x = 0; x < 5; ++x) {
            const std::size_t id = t.id({x, y, z});
            if (!t.closed(id)) continue;
            ++closed;
            const CellIndex first{x * K - m, y * K - m, z * K - m};
            const CellIndex end{std::min((x + 1) * K, cells) + 1 + m, std::min((y + 1) * K, cells) + 1 + m,
                                std::min((z + 1) * K, cells) + 1 + m};
            float lo, hi;
            bool any;
            bruteRange(v, first, end, lo, hi, any);
            if (any) {
              EXPECT_FALSE(tf.mayBeVisible(lo, hi, 0.0f)) << x << " " << y << " " << z;
              if (iso) {
                EXPECT_EQ(lo, hi) << "one value, so every gradient is 0";
              }
            }
          }
      // Must close: in the background far from every tile and voxel, and in the 0.1 tile and
      // the background beyond it (nodes x 128..192, y 0..64, z 64..128 under no_data, one voxel
      // lower under value: values 0.1 and 0, both
      // below the bump; with the iso contour two values, so open).
      EXPECT_TRUE(t.closed(t.id({1, 1, 3})));
      EXPECT_EQ(t.closed(t.id({2, 0, 1})), !iso || mode == VdbInactive::NoData);
      // Must stay open: the data voxels' corners, the face between the 0.1 and 0.9 tiles (y = 128,
      // whose cells blend them through the visible bump), the visible inactive tile when inactive
      // voxels hold values, and with the iso contour the tile on it.
      EXPECT_FALSE(t.closed(t.id({0, 0, 0})));
      EXPECT_FALSE(t.closed(t.id({4, 4, 4})));
      // The face's cells (voxel y 127 to 128) lie in region y 1 under no_data (nodes y 64..128)
      // and in region y 2 under value (nodes y 127..191).
      const int faceRegion = (127 - v.origin().y()) / K;
      EXPECT_EQ(faceRegion, mode == VdbInactive::Value ? 2 : 1);
      EXPECT_FALSE(t.closed(t.id({2, faceRegion, 0})));
      EXPECT_EQ(t.closed(t.id({0, 3, 0})), mode == VdbInactive::NoData);
      if (iso) {
        EXPECT_FALSE(t.closed(t.id({3, 3, 3})));
      }
      EXPECT_EQ(std::size_t(closed), t.closedCount());
      EXPECT_GT(closed, 40);
      // The reach, by brute force from the closed flags.
      for (int z = 0; z < 5; ++z)
        for (int y = 0; y < 5; ++y)
          for (int x = 0; x < 5; ++x) {
            const std::size_t id = t.id({x, y, z});
            if (!t.closed(id)) continue;
            int nearest = INT_MAX;
            for (int qz = 0; qz < 5; ++qz)
              for (int qy = 0; qy < 5; ++qy)
                for (int qx = 0; qx < 5; ++qx)
                  if (!t.closed(t.id({qx, qy, qz})))
                    nearest =
                        std::min(nearest, std::max({std::abs(qx - x), std::abs(qy - y), std::abs(qz - z)}));
            EXPECT_EQ(t.reach(id), std::min(nearest - 1, RegionTable::kMaxReach))
                << x << " " << y << " " << z;
          }
      // Without empty-space skipping only regions without data close: none where the background
      // holds a value, the background's where it is no data.
      const std::size_t noData = RegionTable(v, tf, false, grid, index).closedCount();
      if (mode == VdbInactive::Value) {
        EXPECT_EQ(noData, 0u);
      } else {
        EXPECT_GT(noData, 40u);
      }

      // A small box mesh in region (1, 1, 3), index 80..90 x 80..90 x 200..210: that region
      // opens, and only that one.
      VdbScene withMesh(g, mode);
      const Transform& xf = g->transform();
      withMesh.addMesh(
          boxMesh(toVec3(xf.indexToWorld(Vec3d(80, 80, 200))), toVec3(xf.indexToWorld(Vec3d(90, 90, 210)))),
          flatMaterial({1, 0, 0}), true, "box");
      withMesh.finish();
      const RegionTable meshed(*withMesh.volume, tf, true, withMesh.f.accel.grid, withMesh.f.accel.index);
      EXPECT_FALSE(meshed.closed(meshed.id({1, 1, 3})));
      EXPECT_EQ(meshed.closedCount() + 1, t.closedCount());
    }
}

// Without a brick table the volume's footprint (where the error estimate spends its pixels) is
// the union of the regions that are not closed, not the whole box: two small blobs far apart
// in a huge box are two patches, and every pixel the blobs show in lies in them.
TEST(RegionTable, TheFootprintWithoutABrickTableIsTheOpenRegions) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> val(0.3f, 1.0f);
  FloatGrid::Ptr g = FloatGrid::create(0.0f);
  g->setTransform(axisAlignedTransform(0.5, Vec3d(300, -40, 1e3)));
  auto acc = g->getAccessor();
  const int far = 2100;
  for (const Coord c0 : {Coord(0, 0, 0), Coord(far, far, far)})
    for (int i = 0; i < 48; ++i)
      for (int j = 0; j < 48; ++j)
        for (int k = 0; k < 48; ++k) acc.setValueOn(c0 + Coord(i, j, k), val(rng));
  VdbScene s(g);
  TransferFunctionDesc d;
  d.points = {{0.0, {1, 1, 1}, 0.0f}, {0.2, {1, 1, 1}, 0.0f}, {1.0, {1, 1, 1}, 0.8f}};
  s.f.scene.transferFunction = TransferFunction(d);
  s.finish();
  ASSERT_GT(BrickTable::bricksFor(s.volume->lattice()), BrickTable::kMaxBricks);
  s.f.settings.width = 128;
  s.f.settings.height = 96;
  const Transform& xf = g->transform();
  CameraDesc cam;
  cam.lookAt = toVec3(xf.indexToWorld(Vec3d(far / 2, far / 2, far / 2)));
  cam.position = cam.lookAt + Vec3{600, 700, 900};
  cam.fovYDegrees = 60;
  const Camera camera(cam, 128, 96);
  const Footprint whole = volumeFootprint(s.f.scene, camera, 128, 96);
  s.f.scene.regions = makeRegionTable(s.f.scene, s.f.settings);
  ASSERT_TRUE(s.f.scene.regions);
  const Footprint patches = volumeFootprint(s.f.scene, camera, 128, 96);
  EXPECT_GT(whole.area(), 0.5 * 128 * 96) << "the box fills most of the view";
  EXPECT_LT(patches.area(), 0.05 * whole.area()) << "two blobs' regions";
  const Image image = renderImage(s.f.scene, cam, s.f.settings);
  int shown = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 128; ++x)
      if (image.at(x, y).a > 0) {
        ++shown;
        EXPECT_TRUE(patches.contains(x, y)) << x << "," << y;
      }
  std::printf("[ footprint] %d pixels show the blobs; footprint %.0f pixels with the regions, %.0f without\n",
              shown, patches.area(), whole.area());
  EXPECT_GT(shown, 4) << "both blobs show";
}

}  // namespace
}  // namespace voxsurf::test
