// VdbVolume as a Volume: the index-space lattice, the world -> index map, corner data,
// gradients and trilinear values, the inactive-space and non-finite policies.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "VdbFixtures.h"
#include "base/Error.h"

namespace voxsurf::test {
namespace {

// Under NoData the lattice is the active bounding box (a one-voxel-thick axis extended by one
// node, as a cell needs two). Under Value (the default) inactive voxels hold values, so the
// field goes on to the background past the box: one more node on each side of every axis.
TEST(VdbVolume, LatticeHasOneNodePerVoxelCentreOverTheActiveBoundingBox) {
  FloatGrid::Ptr g = FloatGrid::create(0.0f);
  g->tree().setValueOn(Coord(2, -3, 5), 1.0f);
  g->tree().setValueOn(Coord(6, 1, 5), 2.0f);
  g->tree().setValueOff(Coord(40, 40, 40), 9.0f);  // inactive: not part of the box
  {
    const VdbVolume v(g, "", VdbInactive::NoData);
    const Lattice& L = v.lattice();
    ASSERT_EQ(L.nodeCount(0), 5);
    ASSERT_EQ(L.nodeCount(1), 5);
    ASSERT_EQ(L.nodeCount(2), 2) << "a one-voxel-thick axis is extended by one node";
    EXPECT_EQ(L.coord(0, 0), 2.0);
    EXPECT_EQ(L.coord(0, 4), 6.0);
    EXPECT_EQ(L.coord(1, 0), -3.0);
    EXPECT_EQ(L.coord(2, 0), 5.0);
    EXPECT_EQ(L.coord(2, 1), 6.0);
    EXPECT_EQ(v.origin(), Coord(2, -3, 5));
    EXPECT_EQ(v.stats().latticeBytes, (5 + 5 + 2) * sizeof(double));
  }
  const VdbVolume v(g);
  ASSERT_EQ(v.inactive(), VdbInactive::Value);
  const Lattice& L = v.lattice();
  ASSERT_EQ(L.nodeCount(0), 7);
  ASSERT_EQ(L.nodeCount(1), 7);
  ASSERT_EQ(L.nodeCount(2), 3) << "a one-voxel-thick axis: the voxel and one node on each side";
  EXPECT_EQ(L.coord(0, 0), 1.0);
  EXPECT_EQ(L.coord(0, 6), 7.0);
  EXPECT_EQ(L.coord(1, 0), -4.0);
  EXPECT_EQ(L.coord(2, 0), 4.0);
  EXPECT_EQ(L.coord(2, 2), 6.0);
  EXPECT_EQ(v.origin(), Coord(1, -4, 4));
  EXPECT_EQ(v.stats().activeVoxels, 2u);
  EXPECT_EQ(v.stats().gridBytes, std::size_t(g->memUsage()));
  EXPECT_EQ(v.stats().latticeBytes, (7 + 7 + 3) * sizeof(double));
  EXPECT_EQ(v.name(), "");  // unnamed grids keep their (empty) name
  // The field fades to the background over the voxel past the box: halfway, half the value.
  EXPECT_FLOAT_EQ(v.valueAt({1.5, -3, 5}, nullptr), 0.5f);
  EXPECT_FLOAT_EQ(v.valueAt({6, 1, 5.5}, nullptr), 1.0f);
  EXPECT_FLOAT_EQ(v.valueAt({7, 1, 5}, nullptr), 0.0f);
  EXPECT_TRUE(std::isnan(v.valueAt({7.01, 1, 5}, nullptr))) << "beyond the lattice";
}

TEST(VdbVolume, WorldToVolumeInvertsTheGridTransformIncludingRotationShearAndMirror) {
  const Transform::Ptr xf = rotatedScaledTransform();
  const VdbVolume v(boxGrid(Coord(0, 0, 0), Coord(3, 3, 3), 1.0f, xf));
  ASSERT_LT(v.worldToVolume().determinant(), 0) << "the fixture mirrors";
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-20, 20);
  for (int i = 0; i < 100; ++i) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    const Vec3 expectIndex = toVec3(xf->worldToIndex(toVdb(p)));
    const Vec3 gotIndex = v.worldToVolume().apply(p);
    const Vec3 expectWorld = toVec3(xf->indexToWorld(toVdb(p)));
    const Vec3 gotWorld = v.volumeToWorld().apply(p);
    for (std::size_t a = 0; a < 3; ++a) {
      EXPECT_NEAR(gotIndex[a], expectIndex[a], 1e-11 * (1 + std::abs(expectIndex[a])));
      EXPECT_NEAR(gotWorld[a], expectWorld[a], 1e-12 * (1 + std::abs(expectWorld[a])));
    }
  }
}

TEST(VdbVolume, FrustumTransformIsRejected) {
  const Transform::Ptr xf =
      Transform::createFrustumTransform(openvdb::BBoxd(Vec3d(0, 0, 0), Vec3d(10, 10, 10)), 0.5, 2.0, 0.1);
  FloatGrid::Ptr g = boxGrid(Coord(0, 0, 0), Coord(2, 2, 2), 1.0f, xf);
  g->setName("smoke");
  try {
    const VdbVolume v(g, "'f.vdb'");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grid 'smoke' in 'f.vdb' has a non-linear transform"),
              std::string::npos)
        << e.what();
  }
}

TEST(VdbVolume, CornerValuesAreTheStoredVoxelsAndAnyInactiveCornerMeansNoData) {
  const auto f = [](const Coord& c) { return float(100 * c.x() + 10 * c.y() + c.z()); };
  FloatGrid::Ptr g =
      gridFrom(CoordBBox(Coord(1, 2, 3), Coord(4, 5, 6)), f, axisAlignedTransform(0.5, {1, 2, 3}));
  g->tree().setValueOff(Coord(3, 4, 5));
  const VdbVolume v(g, "", VdbInactive::NoData);
  const auto acc = v.makeAccessor();
  int withData = 0;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        CellData d;
        const bool ok = v.loadCell({i, j, k}, d, acc.get());
        // Cells touching voxel (3,4,5) = node (2,2,2): cells (1..2)^3.
        const bool touches = i >= 1 && j >= 1 && k >= 1;
        EXPECT_EQ(ok, !touches) << i << j << k;
        if (!ok) continue;
        ++withData;
        for (int n = 0; n < 8; ++n)
          EXPECT_EQ(d.value[n], f(Coord(1 + i + (n & 1), 2 + j + ((n >> 1) & 1), 3 + k + ((n >> 2) & 1))));
        CellData d2;
        ASSERT_TRUE(v.loadCell({i, j, k}, d2, nullptr)) << "no accessor: same answer";
        for (int n = 0; n < 8; ++n) {
          EXPECT_EQ(d2.value[n], d.value[n]);
          EXPECT_EQ(d2.gradient[n], d.gradient[n]);
        }
      }
  EXPECT_EQ(withData, 27 - 8);
}

TEST(VdbVolume, NonFiniteActiveValuesAreNoData) {
  FloatGrid::Ptr g = boxGrid(Coord(0, 0, 0), Coord(3, 3, 3), 2.0f, axisAlignedTransform(1.0, {0, 0, 0}));
  g->tree().setValueOn(Coord(0, 0, 0), std::numeric_limits<float>::infinity());
  g->tree().setValueOn(Coord(3, 3, 3), std::numeric_limits<float>::quiet_NaN());
  const VdbVolume v(g);
  const auto acc = v.makeAccessor();
  CellData d;
  EXPECT_FALSE(v.loadCell(cellOf(v, Coord(0, 0, 0)), d, acc.get()));
  EXPECT_FALSE(v.loadCell(cellOf(v, Coord(2, 2, 2)), d, acc.get()));
  EXPECT_FALSE(v.loadCell(cellOf(v, Coord(-1, -1, -1)), d, acc.get())) << "touches the Inf voxel";
  ASSERT_TRUE(v.loadCell(cellOf(v, Coord(1, 1, 1)), d, acc.get()));
  // Node (1,0,0)'s -x neighbour is the Inf voxel: one-sided forward difference, finite.
  ASSERT_TRUE(v.loadCell(cellOf(v, Coord(1, 0, 0)), d, acc.get()));
  for (const Vec3f& gr : d.gradient) EXPECT_TRUE(isFinite(gr));
  EXPECT_TRUE(std::isnan(v.valueAt({0.5, 0.5, 0.5}, acc.get())));
  EXPECT_FLOAT_EQ(v.valueAt({1.5, 1.5, 1.5}, acc.get()), 2.0f);
}

TEST(VdbVolume, GradientOfALinearFieldIsExactAndMapsToWorldWithTheTransposedMap) {
  const Transform::Ptr xf = rotatedScaledTransform();
  const Vec3 gIndex{2.0, -3.0, 0.5};
  const auto f = [&](const Coord& c) {
    return float(1 + gIndex.x * c.x() + gIndex.y * c.y() + gIndex.z * c.z());
  };
  const VdbVolume v(gridFrom(CoordBBox(Coord(-2, 0, 1), Coord(3, 4, 5)), f, xf), "", VdbInactive::NoData);
  const Vec3 expectWorld = v.worldToVolume().linearTransposed(gIndex);
  // Independently: the world gradient of f(worldToIndex(p)) by central differences through
  // OpenVDB's own inverse map (f is linear, so this is exact up to rounding).
  const Vec3 p0 = toVec3(xf->indexToWorld(Vec3d(0.3, 2.1, 3.2)));
  const auto fw = [&](const Vec3& p) { return 1 + dot(gIndex, toVec3(xf->worldToIndex(toVdb(p)))); };
  const double h = 1e-3;
  for (std::size_t a = 0; a < 3; ++a) {
    Vec3 e;
    e[a] = h;
    EXPECT_NEAR(expectWorld[a], (fw(p0 + e) - fw(p0 - e)) / (2 * h), 1e-6 * length(expectWorld));
  }
  const auto acc = v.makeAccessor();
  for (int k = 0; k < v.lattice().cellCount(2); ++k)
    for (int j = 0; j < v.lattice().cellCount(1); ++j)
      for (int i = 0; i < v.lattice().cellCount(0); ++i) {
        CellData d;
        ASSERT_TRUE(v.loadCell({i, j, k}, d, acc.get()));
        for (const Vec3f& gr : d.gradient)  // interior (central) and border (one-sided) alike
          for (std::size_t a = 0; a < 3; ++a) EXPECT_NEAR(gr[a], expectWorld[a], 2e-6 * length(expectWorld));
      }
}

TEST(VdbVolume, GradientIsCentralInsideAndOneSidedNextToInactiveVoxels) {
  // f = i^2 on x in [0, 4]: central difference at i is 2i; at the last active voxel (i = 4)
  // the +x neighbour is inactive, so the backward difference f(4) - f(3) = 7.
  const VdbVolume v(gridFrom(
                        CoordBBox(Coord(0, 0, 0), Coord(4, 1, 1)),
                        [](const Coord& c) { return float(c.x() * c.x()); }, axisAlignedTransform(1.0, {})),
                    "", VdbInactive::NoData);
  const auto acc = v.makeAccessor();
  CellData d;
  ASSERT_TRUE(v.loadCell({2, 0, 0}, d, acc.get()));
  EXPECT_EQ(d.gradient[0].x, 4.0f);  // node 2: (9 - 1) / 2
  EXPECT_EQ(d.gradient[1].x, 6.0f);  // node 3: (16 - 4) / 2
  ASSERT_TRUE(v.loadCell({3, 0, 0}, d, acc.get()));
  EXPECT_EQ(d.gradient[1].x, 7.0f);  // node 4: one-sided
  ASSERT_TRUE(v.loadCell({0, 0, 0}, d, acc.get()));
  EXPECT_EQ(d.gradient[0].x, 1.0f);  // node 0: forward 1 - 0
  EXPECT_EQ(d.gradient[0].y, 0.0f);  // constant in y: one-sided differences are 0
}

TEST(VdbVolume, InactiveVoxelsHoldTheBackgroundUnderValueSoGradientsStayCentral) {
  // The same f = i^2 on x in [0, 4], y, z in [0, 1], in a grid whose background is 0. Under
  // Value (the default) the inactive neighbours hold 0, as OpenVDB's samplers read them, so
  // every difference is central: node 4 sees f(5) = 0, node 0 sees f(-1) = 0.
  const VdbVolume v(gridFrom(
      CoordBBox(Coord(0, 0, 0), Coord(4, 1, 1)), [](const Coord& c) { return float(c.x() * c.x()); },
      axisAlignedTransform(1.0, {})));
  ASSERT_EQ(v.inactive(), VdbInactive::Value);
  const auto acc = v.makeAccessor();
  CellData d;
  ASSERT_TRUE(v.loadCell(cellOf(v, Coord(2, 0, 0)), d, acc.get()));
  EXPECT_EQ(d.gradient[0].x, 4.0f);  // node 2: (9 - 1) / 2, as before
  EXPECT_EQ(d.gradient[0].y, 2.0f);  // node (2,0,0): (f(2,1) - f(2,-1)) / 2 = (4 - 0) / 2
  ASSERT_TRUE(v.loadCell(cellOf(v, Coord(3, 0, 0)), d, acc.get()));
  EXPECT_EQ(d.gradient[1].x, -4.5f);  // node 4: (0 - 9) / 2, no longer one-sided
  ASSERT_TRUE(v.loadCell(cellOf(v, Coord(0, 0, 0)), d, acc.get()));
  EXPECT_EQ(d.gradient[0].x, 0.5f);  // node 0: (1 - 0) / 2
  // The cell past the last active voxel: its far corners are the background, 0, so the field
  // fades from f(4) = 16 to 0 over the voxel, and node 5's gradient is (0 - 16) / 2.
  ASSERT_TRUE(v.loadCell(cellOf(v, Coord(4, 0, 0)), d, acc.get()));
  EXPECT_EQ(d.value[0], 16.0f);
  EXPECT_EQ(d.value[1], 0.0f);
  EXPECT_EQ(d.gradient[1].x, -8.0f);
  EXPECT_FLOAT_EQ(v.valueAt({4.25, 0, 0}, acc.get()), 12.0f);
  // A point between active voxels and an inactive one with a stored value blends them.
  FloatGrid::Ptr g = boxGrid(Coord(0, 0, 0), Coord(2, 2, 2), 2.0f, axisAlignedTransform(1.0, {}));
  g->tree().setValueOff(Coord(2, 2, 2), 7.0f);  // inactive, but its stored value is 7
  const VdbVolume w(g);
  EXPECT_FLOAT_EQ(w.valueAt({1.5, 1.5, 1.5}, nullptr), (7 * 2.0f + 7.0f) / 8);
  ASSERT_TRUE(w.loadCell(cellOf(w, Coord(1, 1, 1)), d, w.makeAccessor().get()));
  EXPECT_EQ(d.value[7], 7.0f);
  const VdbVolume none(g, "", VdbInactive::NoData);
  EXPECT_FALSE(none.loadCell(cellOf(none, Coord(1, 1, 1)), d, none.makeAccessor().get()));
}

TEST(VdbVolume, InactiveTilesHoldTheirValueUnderValue) {
  // An inactive tile's value (e.g. a level set's -background inside) is what the cell sees.
  FloatGrid::Ptr g = FloatGrid::create(0.0f);
  g->sparseFill(CoordBBox(Coord(0, 0, 0), Coord(7, 7, 7)), -3.0f, false);  // inactive tile
  g->sparseFill(CoordBBox(Coord(8, 0, 0), Coord(15, 7, 7)), 5.0f, true);   // active tile
  ASSERT_EQ(g->tree().leafCount(), 0u);
  const VdbVolume v(g);
  // The lattice spans the active tile and one voxel on each side: its first cell's lower
  // corners sit at x = 7, in the inactive tile. At x = 8 the -x neighbour is the -3 tile.
  const auto acc = v.makeAccessor();
  CellData d;
  ASSERT_TRUE(v.loadCell(cellOf(v, Coord(8, 2, 2)), d, acc.get()));
  EXPECT_EQ(d.value[0], 5.0f);
  EXPECT_EQ(d.gradient[0].x, 4.0f);  // (5 - (-3)) / 2
  ASSERT_TRUE(v.loadCell(cellOf(v, Coord(7, 2, 2)), d, acc.get()));
  EXPECT_EQ(cellOf(v, Coord(7, 2, 2))[0], 0);
  EXPECT_EQ(d.value[0], -3.0f);
  EXPECT_EQ(d.value[1], 5.0f);
  const VdbVolume none(g, "", VdbInactive::NoData);
  EXPECT_EQ(none.origin(), Coord(8, 0, 0));
  ASSERT_TRUE(none.loadCell(cellOf(none, Coord(8, 2, 2)), d, none.makeAccessor().get()));
  EXPECT_EQ(d.gradient[0].x, 0.0f);  // one-sided forward difference 5 - 5
}

TEST(VdbVolume, ValueAtIsTrilinearInIndexSpaceAndNaNOutsideActiveVoxels) {
  const auto f = [](const Coord& c) {
    return float(1 + 2 * c.x() - c.y() + 3 * c.z() + 0.5 * c.x() * c.y() * c.z());
  };
  const auto exact = [](const Vec3& p) { return 1 + 2 * p.x - p.y + 3 * p.z + 0.5 * p.x * p.y * p.z; };
  FloatGrid::Ptr g = gridFrom(CoordBBox(Coord(0, 0, 0), Coord(5, 5, 5)), f, rotatedScaledTransform());
  g->tree().setValueOff(Coord(5, 5, 5));
  const VdbVolume v(g, "", VdbInactive::NoData);
  const auto acc = v.makeAccessor();
  // Trilinear reproduces a trilinear function exactly (per cell: xyz is trilinear).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 4);
  for (int i = 0; i < 200; ++i) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    EXPECT_NEAR(v.valueAt(p, acc.get()), exact(p), 1e-4) << i;
  }
  EXPECT_FLOAT_EQ(v.valueAt({5, 2, 2}, acc.get()), float(exact({5, 2, 2}))) << "upper face of the last cell";
  EXPECT_TRUE(std::isnan(v.valueAt({4.5, 4.5, 4.5}, acc.get()))) << "touches the inactive voxel";
  EXPECT_TRUE(std::isnan(v.valueAt({-0.1, 2, 2}, acc.get())));
  EXPECT_TRUE(std::isnan(v.valueAt({2, 2, 5.01}, acc.get())));
  EXPECT_TRUE(std::isnan(v.valueAt({NAN, 2, 2}, acc.get())));
  EXPECT_NEAR(v.valueAt({1.25, 2.5, 3.75}, nullptr), exact({1.25, 2.5, 3.75}), 1e-4);
}

TEST(VdbVolume, ActiveTilesAreDataLikeVoxels) {
  FloatGrid::Ptr g = FloatGrid::create(0.0f);
  g->sparseFill(CoordBBox(Coord(0, 0, 0), Coord(15, 15, 15)), 3.0f, true);  // 8^3 tiles, no leaves
  ASSERT_EQ(g->tree().leafCount(), 0u);
  const VdbVolume v(g);
  EXPECT_EQ(v.stats().activeVoxels, 16u * 16u * 16u);
  EXPECT_EQ(v.lattice().cellCount(0), 17);  // the 16 voxels and one more on each side
  const auto acc = v.makeAccessor();
  CellData d;
  ASSERT_TRUE(v.loadCell(cellOf(v, Coord(7, 7, 7)), d, acc.get()));  // straddles 8 tiles
  for (int n = 0; n < 8; ++n) {
    EXPECT_EQ(d.value[n], 3.0f);
    EXPECT_EQ(d.gradient[n], Vec3f{});
  }
}

TEST(VdbVolume, EmptyGridIsAnEmptyVolumeWithoutData) {
  // Whatever the inactive policy: with no active voxel the one-cell lattice is arbitrary.
  const VdbVolume v(FloatGrid::create(1.0f));
  EXPECT_EQ(v.inactive(), VdbInactive::NoData);
  EXPECT_TRUE(v.empty());
  EXPECT_EQ(v.lattice().totalCells(), 1u);
  CellData d;
  EXPECT_FALSE(v.loadCell({0, 0, 0}, d, v.makeAccessor().get()));
  EXPECT_TRUE(std::isnan(v.valueAt({0.5, 0.5, 0.5}, nullptr)));
}

TEST(VdbVolume, NullGridIsAnInputError) { EXPECT_THROW(VdbVolume(nullptr), InputError); }

}  // namespace
}  // namespace voxsurf::test

namespace voxsurf::test {
namespace {

// The brute force every VdbVolume block query must agree with: the block's nodes probed one
// voxel at a time (the data rule: finite, and active under NoData).
struct NodeScan {
  BlockRange r;
  float gLo = INFINITY, gHi = -INFINITY;
};
NodeScan scanBlock(const VdbVolume& v, const CellIndex& first, const CellIndex& end, int grow) {
  const bool inactiveHolds = v.inactive() == VdbInactive::Value;
  NodeScan s;
  const auto acc = v.grid().getConstAccessor();
  s.r.allData = true;
  for (int k = first[2] - grow; k <= end[2] + grow; ++k)
    for (int j = first[1] - grow; j <= end[1] + grow; ++j)
      for (int i = first[0] - grow; i <= end[0] + grow; ++i) {
        const Coord ijk = v.origin() + Coord(i, j, k);
        float f = 0;
        const bool on = acc.probeValue(ijk, f);
        const bool data = (on || inactiveHolds) && std::isfinite(f);
        const bool inner =
            i >= first[0] && i <= end[0] && j >= first[1] && j <= end[1] && k >= first[2] && k <= end[2];
        if (data) {
          s.gLo = std::min(s.gLo, f);
          s.gHi = std::max(s.gHi, f);
        }
        if (!inner) continue;
        if (!data) {
          s.r.allData = false;
          continue;
        }
        s.r.anyData = true;
        s.r.lo = std::min(s.r.lo, f);
        s.r.hi = std::max(s.r.hi, f);
      }
  return s;
}

// blockRange reads tiles (and the background) once per leaf-sized block and leaves voxel by
// voxel: on grids mixing leaves, active and inactive tiles of several values, non-finite voxels
// in leaves, it must give what probing every node gives, for blocks at every alignment.
TEST(VdbVolume, BlockRangeMatchesANodeByNodeScanOverLeavesAndTiles) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> pos(0, 60), len(1, 12);
  std::uniform_real_distribution<float> val(-2, 2);
  // Grids 6-8 have leaves and the background only (a few voxels, most leaf-sized blocks without
  // a leaf, background 0, 0.125 and NaN): blockRange reads those blocks without probing the
  // tree (VdbVolume::indexLeaves).
  for (int g = 0; g < 9; ++g) {
    const bool backgroundOnly = g >= 6;
    FloatGrid::Ptr grid = FloatGrid::create(g == 7 ? 0.125f : g == 8 ? NAN : 0.0f);
    // Tiles: 8-aligned boxes (sparseFill makes tiles where it can), some inactive, one NaN.
    for (int t = 0; t < 6 && !backgroundOnly; ++t) {
      const Coord o(8 * (pos(rng) / 8), 8 * (pos(rng) / 8), 8 * (pos(rng) / 8));
      grid->sparseFill(CoordBBox(o, o.offsetBy(15)), t == 5 ? NAN : val(rng), t % 3 != 0);
    }
    auto acc = grid->getAccessor();
    for (int n = 0; n < (backgroundOnly ? 60 : 3000); ++n)
      acc.setValueOn(Coord(pos(rng), pos(rng), pos(rng)), val(rng));
    for (int n = 0; n < (backgroundOnly ? 10 : 300); ++n)
      acc.setValueOff(Coord(pos(rng), pos(rng), pos(rng)));
    // Non-finite voxels in leaves (no data, whether active or not).
    for (int n = 0; n < 4; ++n) {
      acc.setValueOn(Coord(pos(rng), pos(rng), pos(rng)), n % 2 ? INFINITY : NAN);
      acc.setValueOff(Coord(pos(rng), pos(rng), pos(rng)), -INFINITY);
    }
    for (const VdbInactive mode : {VdbInactive::Value, VdbInactive::NoData}) {
      const VdbVolume v(grid, "", mode);
      const auto va = v.makeAccessor();
      for (int b = 0; b < 60; ++b) {
        CellIndex first{}, end{};
        for (std::size_t a = 0; a < 3; ++a) {
          first[a] = std::min(pos(rng), v.lattice().cellCount(int(a)) - 1);
          end[a] = std::min(first[a] + len(rng), v.lattice().cellCount(int(a)));
        }
        for (const bool withGradient : {false, true}) {
          const BlockRange r = v.blockRange(first, end, withGradient, va.get());
          const NodeScan s = scanBlock(v, first, end, withGradient ? 1 : 0);
          EXPECT_EQ(r.anyData, s.r.anyData) << g << " " << b;
          EXPECT_EQ(r.allData, s.r.allData) << g << " " << b;
          if (s.r.anyData) {
            EXPECT_EQ(r.lo, s.r.lo);
            EXPECT_EQ(r.hi, s.r.hi);
          }
          if (withGradient && s.gHi > s.gLo) {
            EXPECT_GT(r.maxGradient, 0.0f);
          }
          if (withGradient && !(s.gHi >= s.gLo)) {
            EXPECT_EQ(r.maxGradient, 0.0f);
          }
        }
      }
    }
  }
}

// blockRanges (every brick's range in one pass over the leaves) gives, brick for brick, what
// the node-by-node scan gives: grids whose active box starts at every residue mod 8 (so the
// bricks split the leaves anywhere), at negative and far coordinates, one voxel thick on an axis,
// with non-finite voxels, a background of 0.125 and bricks that are all background, and grids
// with tiles of several values (one NaN) that the pass probes region by region. A NaN
// background or inactive voxels as no data take the per-brick route: the same ranges.
TEST(VdbVolume, BlockRangesOfEveryBrickMatchANodeByNodeScan) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<float> val(-2, 2);
  int bricks = 0, background = 0, nonFinite = 0, aboveBackground = 0;
  for (int g = 0; g < 17; ++g) {
    const float bg = g == 3 ? 0.125f : g == 12 ? NAN : 0.0f;
    FloatGrid::Ptr grid = FloatGrid::create(bg);
    auto acc = grid->getAccessor();
    const Coord shift(g * 3 - 20 + (g == 5 ? 1000000 : 0), 7 * g - 41, (g * 5) % 8 - 8 * g);
    const int extent = 10 + 9 * (g % 4);
    std::uniform_int_distribution<int> pos(0, extent);
    for (int n = 0; n < 40 + 30 * g; ++n) {
      Coord c(pos(rng), pos(rng), pos(rng));
      if (g == 6) c[2] = 0;  // one voxel thick along z
      acc.setValueOn(shift + c, val(rng));
    }
    for (int n = 0; n < 20; ++n) acc.setValueOff(shift + Coord(pos(rng), pos(rng), pos(rng)), val(rng));
    if (g >= 7 && g <= 10) {
      // Whole leaves of values above the background, some leaf-sized regions left out: the
      // bricks that meet a region without a leaf take the background from it alone.
      std::uniform_real_distribution<float> high(1, 2);
      const Coord leaf0(8 * (shift.x() / 8), 8 * (shift.y() / 8), 8 * (shift.z() / 8));
      for (int lx = 0; lx < 4; ++lx)
        for (int ly = 0; ly < 4; ++ly)
          for (int lz = 0; lz < 4; ++lz) {
            if ((lx * 7 + ly * 3 + lz * 5 + g) % 4 == 0) continue;
            for (int i = 0; i < 512; ++i)
              acc.setValueOn(leaf0 + Coord(8 * lx + (i >> 6), 8 * ly + ((i >> 3) & 7), 8 * lz + (i & 7)),
                             high(rng));
          }
    }
    if (g % 3 == 1)
      for (int n = 0; n < 3; ++n)
        acc.setValueOn(shift + Coord(pos(rng), pos(rng), pos(rng)), n == 1 ? INFINITY : NAN);
    if (g >= 13) {
      // Tiles (sparseFill makes a tile of each leaf-sized block it covers whole), active and
      // inactive, of several values, one NaN, some next to leaves and some far from them.
      std::uniform_int_distribution<int> at(-1, extent / 8 + 1);
      for (int t = 0; t < 2 + 3 * (g - 13); ++t) {
        const Coord o = shift + Coord(8 * at(rng), 8 * at(rng), 8 * at(rng)) + Coord(g == 15 ? 3 : 0);
        grid->sparseFill(CoordBBox(o, o.offsetBy(15 + 8 * (t % 2))), val(rng), t % 3 != 2);
      }
      // A NaN tile, and an inactive one of another value, among the others (addTile: sparseFill
      // would not make a tile of NaN, which equals nothing).
      if (g == 16) {
        grid->tree().addTile(1, shift + Coord(16, 8, 8), NAN, true);
        grid->tree().addTile(1, shift + Coord(8, 16, 8), 1.75f, false);
      }
    }
    for (const VdbInactive mode : {VdbInactive::Value, VdbInactive::NoData}) {
      const VdbVolume v(grid, "", mode);
      std::vector<BlockRange> ranges;
      v.blockRanges(8, false, ranges);
      const Lattice& L = v.lattice();
      int count[3];
      for (int a = 0; a < 3; ++a) count[a] = (L.cellCount(a) + 7) / 8;
      ASSERT_EQ(ranges.size(), std::size_t(count[0] * count[1] * count[2]));
      for (int bz = 0; bz < count[2]; ++bz)
        for (int by = 0; by < count[1]; ++by)
          for (int bx = 0; bx < count[0]; ++bx) {
            const CellIndex first{8 * bx, 8 * by, 8 * bz};
            const CellIndex end{std::min(first[0] + 8, L.cellCount(0)),
                                std::min(first[1] + 8, L.cellCount(1)),
                                std::min(first[2] + 8, L.cellCount(2))};
            const BlockRange& r = ranges[std::size_t(bx + count[0] * (by + count[1] * bz))];
            const NodeScan s = scanBlock(v, first, end, 0);
            ++bricks;
            if (s.r.lo == bg && s.r.hi == bg) ++background;
            if (!s.r.allData) ++nonFinite;
            if (s.r.anyData && s.r.lo > bg + 0.5f) ++aboveBackground;  // no background in it
            ASSERT_EQ(r.anyData, s.r.anyData) << g << " brick " << bx << " " << by << " " << bz;
            ASSERT_EQ(r.allData, s.r.allData) << g << " brick " << bx << " " << by << " " << bz;
            if (s.r.anyData) {
              ASSERT_EQ(r.lo, s.r.lo) << g << " brick " << bx << " " << by << " " << bz;
              ASSERT_EQ(r.hi, s.r.hi) << g << " brick " << bx << " " << by << " " << bz;
            }
            EXPECT_EQ(r.maxGradient, 0.0f);
          }
    }
  }
  // The cases the grids are for: many bricks, some all background, some with non-finite voxels.
  EXPECT_GT(bricks, 500);
  EXPECT_GT(background, 20);
  EXPECT_GT(nonFinite, 5);
  EXPECT_GT(aboveBackground, 20);
}

// loadNodes (the brick sampler's nodes, leaf by leaf) gives the values and gradients loadCell
// (the walker's, voxel by voxel) gives, to the bit: the one-sided differences next to inactive
// and non-finite voxels, tiles of several values, a rotated, sheared and mirrored transform and
// blocks at every alignment; a block with a node without data is refused. Also an axis-aligned,
// non-uniformly scaled transform, whose gradients take the diagonal map's three products.
TEST(VdbVolume, LoadNodesGivesLoadCellsValuesAndGradientsToTheBit) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> pos(0, 40), len(1, 9);
  std::uniform_real_distribution<float> val(-2, 2);
  int compared = 0, refused = 0, shadedCompared = 0;
  for (int g = 0; g < 4; ++g) {
    FloatGrid::Ptr grid = FloatGrid::create(0.0f);
    if (g % 2 == 0) {
      grid->setTransform(rotatedScaledTransform());
    } else {
      openvdb::math::Mat4d m = openvdb::math::Mat4d::identity();
      m.preScale(openvdb::math::Vec3d(0.5, 2.0, 1.25));
      m.postTranslate(openvdb::math::Vec3d(3.0, -1.0, 0.5));
      grid->setTransform(openvdb::math::Transform::createLinearTransform(m));
    }
    grid->sparseFill(CoordBBox(Coord(0), Coord(47)), 0.5f, true);  // a dense start: blocks with data
    for (int t = 0; t < 4; ++t) {
      const Coord o(8 * (pos(rng) / 8), 8 * (pos(rng) / 8), 8 * (pos(rng) / 8));
      grid->sparseFill(CoordBBox(o, o.offsetBy(7)), val(rng), t != 0);
    }
    auto acc = grid->getAccessor();
    for (int n = 0; n < 20000; ++n) acc.setValueOn(Coord(pos(rng), pos(rng), pos(rng)), val(rng));
    for (int n = 0; n < 60; ++n) acc.setValueOff(Coord(pos(rng), pos(rng), pos(rng)), val(rng));
    acc.setValueOn(Coord(pos(rng), pos(rng), pos(rng)), std::numeric_limits<float>::quiet_NaN());
    for (const VdbInactive mode : {VdbInactive::Value, VdbInactive::NoData}) {
      const VdbVolume v(grid, "", mode);
      const auto va = v.makeAccessor();
      for (int b = 0; b < 80; ++b) {
        CellIndex first{}, nodes{};
        for (std::size_t a = 0; a < 3; ++a) {
          first[a] = std::min(pos(rng), v.lattice().cellCount(int(a)) - 1);
          nodes[a] = std::min(len(rng), v.lattice().cellCount(int(a)) - first[a]) + 1;
        }
        const std::size_t count = std::size_t(nodes[0]) * std::size_t(nodes[1]) * std::size_t(nodes[2]);
        std::vector<float> values(count);
        std::vector<Vec3f> gradients(count);
        const bool ok = v.loadNodes(first, nodes, values.data(), gradients.data(), va.get());
        bool allCells = true;
        for (int k = 0; k + 1 < nodes[2]; ++k)
          for (int j = 0; j + 1 < nodes[1]; ++j)
            for (int i = 0; i + 1 < nodes[0]; ++i) {
              CellData d;
              if (!v.loadCell({first[0] + i, first[1] + j, first[2] + k}, d, va.get())) {
                allCells = false;
                continue;
              }
              if (!ok) continue;
              for (int n = 0; n < 8; ++n) {
                const std::size_t at =
                    std::size_t(i + (n & 1)) +
                    std::size_t(nodes[0]) *
                        (std::size_t(j + ((n >> 1) & 1)) + std::size_t(nodes[1]) * std::size_t(k + (n >> 2)));
                ASSERT_EQ(values[at], d.value[n]);
                for (std::size_t a = 0; a < 3; ++a) {
                  ASSERT_EQ(gradients[at][a], d.gradient[n][a]) << a;
                  ASSERT_EQ(std::signbit(gradients[at][a]), std::signbit(d.gradient[n][a])) << a;
                }
              }
              ++compared;
            }
        EXPECT_EQ(ok, allCells) << "a block has data exactly when every cell in it has";
        refused += !ok;
        // The brick sampler's records: the same values and gradients, written in one pass.
        std::vector<float> values2(count);
        std::vector<ShadedNode> shaded(count);
        ASSERT_EQ(v.loadShadedNodes(first, nodes, values2.data(), shaded.data(), va.get()), ok);
        if (!ok) continue;
        for (std::size_t at = 0; at < count; ++at) {
          const ShadedNode want{gradients[at].x, gradients[at].y, gradients[at].z, values[at]};
          ASSERT_EQ(std::memcmp(&shaded[at], &want, sizeof want), 0) << "node " << at;
          ASSERT_EQ(std::memcmp(&values2[at], &values[at], sizeof(float)), 0) << "node " << at;
        }
        ++shadedCompared;
      }
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(refused, 10);
  EXPECT_GT(shadedCompared, 100);
}

}  // namespace
}  // namespace voxsurf::test

namespace voxsurf::test {
namespace {

// A non-finite voxel is no data, wherever it sits in a leaf's z row: with inactive voxels
// holding values the fill copies rows four at a time and flags non-finite values by their
// exponent (nonFiniteCarry), so every position in a row and every block alignment is tried. A
// block of nodes has data exactly when none of its nodes is non-finite.
TEST(VdbVolume, LoadNodesRefusesABlockWithANonFiniteNodeAtAnyRowPosition) {
  const float bad[3] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                        -std::numeric_limits<float>::infinity()};
  int refused = 0, accepted = 0;
  for (int zBad = 0; zBad < 8; ++zBad) {
    FloatGrid::Ptr grid = FloatGrid::create(0.0f);
    grid->sparseFill(CoordBBox(Coord(0), Coord(31)), 0.25f, true);
    const Coord badAt(12, 13, 8 + zBad);
    grid->getAccessor().setValueOn(badAt, bad[zBad % 3]);
    const VdbVolume v(grid, "", VdbInactive::Value);
    const auto va = v.makeAccessor();
    for (int z0 = 0; z0 < 12; ++z0)
      for (const int len : {2, 5, 9}) {
        const CellIndex first{9, 10, z0}, nodes{6, 6, len};
        std::vector<float> values(std::size_t(nodes[0] * nodes[1] * nodes[2]));
        const Coord o = v.origin() + Coord(first[0], first[1], first[2]);  // the block's first voxel
        const bool holdsBad = badAt.x() >= o.x() && badAt.x() < o.x() + nodes[0] && badAt.y() >= o.y() &&
                              badAt.y() < o.y() + nodes[1] && badAt.z() >= o.z() &&
                              badAt.z() < o.z() + nodes[2];
        EXPECT_EQ(v.loadNodes(first, nodes, values.data(), nullptr, va.get()), !holdsBad)
            << "non-finite at z " << badAt.z() << ", block z " << z0 << " + " << len;
        (holdsBad ? refused : accepted) += 1;
      }
  }
  EXPECT_GT(refused, 20);
  EXPECT_GT(accepted, 20);
}

}  // namespace
}  // namespace voxsurf::test
