// The plume generator's grids: sparse, thresholded, above the table, in booth coordinates,
// rising over time and readable as VdbVolumes.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "plume/Plume.h"
#include "support/TestSupport.h"
#include "vdb/VdbIo.h"

namespace voxsurf::plume {
namespace {

const booth::BoothLayout& layout() { return booth::defaultLayout(); }

TEST(Plume, GridIsSparseThresholdedAndAboveTheTable) {
  const PlumeParams p;
  const PlumeState s(4.0, p, layout());
  const openvdb::FloatGrid::Ptr g = makePlumeGrid(s, p);
  EXPECT_EQ(g->getName(), "density");
  EXPECT_DOUBLE_EQ(g->voxelSize().x(), 0.02);
  EXPECT_FLOAT_EQ(g->metaValue<float>("time"), 4.0f);
  const double boothVoxels = (3.0 / 0.02) * (2.4 / 0.02) * (2.6 / 0.02);
  EXPECT_GT(g->activeVoxelCount(), 1000u);
  EXPECT_LT(double(g->activeVoxelCount()), 0.05 * boothVoxels);
  for (auto it = g->cbeginValueOn(); it; ++it) {
    ASSERT_GT(*it, p.threshold);
    const openvdb::Vec3d w = g->indexToWorld(it.getCoord());
    ASSERT_GE(w.z(), layout().tableCentre.z) << "no smoke inside the table";
    ASSERT_LE(w.z(), layout().height);
    ASSERT_NEAR(*it, s.density({w.x(), w.y(), w.z()}), 1e-6);
  }
  // The source voxel just above the work point.
  const openvdb::Coord src = g->transform().worldToIndexCellCentered(
      openvdb::Vec3d(layout().workPoint.x, layout().workPoint.y, layout().workPoint.z + 0.02));
  float v = 0;
  ASSERT_TRUE(g->tree().probeValue(src, v));
  EXPECT_GT(v, 0.5f);
}

TEST(Plume, NothingAboveTheThresholdOutsideTheBounds) {
  const PlumeParams p;
  std::mt19937 rng(2);
  for (double t : {0.25, 3.0, 9.0}) {
    const PlumeState s(t, p, layout());
    const Box3 b = s.bounds();
    std::uniform_real_distribution<double> ux(0, 3.0), uy(0, 2.4), uz(0, 2.6);
    int outside = 0;
    for (int i = 0; i < 20000; ++i) {
      const Vec3 q{ux(rng), uy(rng), uz(rng)};
      const bool in =
          q.x >= b.lo.x && q.x <= b.hi.x && q.y >= b.lo.y && q.y <= b.hi.y && q.z >= b.lo.z && q.z <= b.hi.z;
      if (in) continue;
      ++outside;
      ASSERT_LE(s.density(q), p.threshold) << t;
    }
    EXPECT_GT(outside, 1000);
  }
}

TEST(Plume, FrontRisesAndStaysUnderTheCeiling) {
  const PlumeParams p;
  double lastTop = 0;
  for (int step = 1; step <= 36; step += 5) {
    const openvdb::FloatGrid::Ptr g = makePlumeGrid(PlumeState(step * 0.25, p, layout()), p);
    const double top = g->indexToWorld(g->evalActiveVoxelBoundingBox().max()).z();
    EXPECT_GT(top, lastTop) << step;
    EXPECT_LT(top, 2.55) << "below the ceiling grid";
    lastTop = top;
  }
  EXPECT_GT(lastTop, 1.9);
}

TEST(Plume, LoadsAsAVdbVolumeInBoothCoordinates) {
  const PlumeParams p;
  const auto path = test::testDir() / "plume.vdb";
  const openvdb::FloatGrid::Ptr g = makePlumeGrid(PlumeState(2.0, p, layout()), p);
  writeVdb(path, {g});
  const auto v = loadVdbVolume(path);
  EXPECT_EQ(v->name(), "density");
  EXPECT_EQ(v->stats().activeVoxels, g->activeVoxelCount());
  const Vec3 wp = layout().workPoint + Vec3{0, 0, 0.05};
  const Vec3 i = v->worldToVolume().apply(wp);
  EXPECT_NEAR(i.x, wp.x / 0.02, 1e-9);
  EXPECT_NEAR(v->valueAt(i, nullptr), PlumeState(2.0, p, layout()).density(wp), 0.05);
}

}  // namespace
}  // namespace voxsurf::plume
