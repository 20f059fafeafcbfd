// BrickTable's empty-space levels against brute force: the per-brick reach (the chessboard
// distance to the nearest brick that ends an empty crossing) on random and elongated layouts.
#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <random>
#include <set>
#include <tuple>

#include "TestScene.h"
#include "render/BrickTable.h"

namespace voxsurf::test {
namespace {

constexpr int K = BrickTable::kSize;

// A dense unit lattice of bricks[0] x bricks[1] x bricks[2] bricks, 0 everywhere but 1 at the
// node in the middle of each brick of `visible` (no node on a brick face, so no neighbour sees
// it); a transfer function transparent below 0.5. `boxIn`: a brick that gets a small closed box
// of triangles, inside it.
struct BrickLayout {
  SceneFixture f;
  std::shared_ptr<const BrickTable> table;
  BrickLayout(const CellIndex& bricks, const std::set<std::tuple<int, int, int>>& visible,
              const CellIndex* boxIn = nullptr) {
    std::vector<double> c[3];
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i <= bricks[std::size_t(a)] * K; ++i) c[a].push_back(i);
    f.setField(Lattice(c[0], c[1], c[2]), [&](const Vec3& p) {
      const int x = int(p.x), y = int(p.y), z = int(p.z);
      if (x % K != K / 2 || y % K != K / 2 || z % K != K / 2) return 0.0;
      return visible.count({x / K, y / K, z / K}) ? 1.0 : 0.0;
    });
    TransferFunctionDesc d;
    d.points = {
        {0.0, {1, 1, 1}, 0.0f}, {0.49, {1, 1, 1}, 0.0f}, {0.5, {1, 1, 1}, 0.5f}, {1.0, {1, 1, 1}, 1.0f}};
    f.scene.transferFunction = TransferFunction(d);
    if (boxIn) {
      const Vec3 lo{(*boxIn)[0] * K + 2.3, (*boxIn)[1] * K + 2.3, (*boxIn)[2] * K + 2.3};
      f.surfaces.addObject(boxMesh(lo, lo + Vec3{2, 2, 2}), flatMaterial({1, 0, 0}), true, "box");
    }
    f.finish();
    table = makeBrickTable(f.scene, f.settings);
  }
};

// The reach by brute force, from the table's own states: every brick within chessboard distance
// `reach` (inside the lattice) is Empty without triangles, and one at reach + 1 is not (or the
// cap, kMaxReach, holds).
void expectBruteForceReach(const BrickTable& t) {
  const auto blocks = [&](std::size_t id) {
    const BrickTable::Brick& b = t.at(id);
    return b.state != BrickTable::State::Empty || b.triangles;
  };
  std::vector<CellIndex> blockers;
  for (int z = 0; z < t.count(2); ++z)
    for (int y = 0; y < t.count(1); ++y)
      for (int x = 0; x < t.count(0); ++x)
        if (blocks(t.id({x, y, z}))) blockers.push_back({x, y, z});
  int checked = 0, capped = 0, largest = 0;
  for (int z = 0; z < t.count(2); ++z)
    for (int y = 0; y < t.count(1); ++y)
      for (int x = 0; x < t.count(0); ++x) {
        const std::size_t id = t.id({x, y, z});
        int nearest = INT_MAX;
        for (const CellIndex& q : blockers)
          nearest = std::min(nearest, std::max({std::abs(q[0] - x), std::abs(q[1] - y), std::abs(q[2] - z)}));
        const int expected = blocks(id) ? 0 : std::min(nearest - 1, BrickTable::kMaxReach);
        ASSERT_EQ(int(t.at(id).reach), expected) << x << " " << y << " " << z;
        ++checked;
        capped += expected == BrickTable::kMaxReach;
        largest = std::max(largest, expected);
      }
  EXPECT_GT(checked, 0);
  std::printf("[ reach    ] %d bricks, largest reach %d, %d at the cap\n", checked, largest, capped);
}

TEST(BrickTable, ReachIsTheChessboardDistanceToTheNearestBlockingBrickLessOne) {
  // Random visible bricks (3 %), one brick with triangles, and an empty octant.
  std::mt19937 rng(20261224);
  const CellIndex bricks{13, 11, 9};
  std::set<std::tuple<int, int, int>> visible;
  std::uniform_real_distribution<double> u(0, 1);
  for (int z = 0; z < bricks[2]; ++z)
    for (int y = 0; y < bricks[1]; ++y)
      for (int x = 0; x < bricks[0]; ++x)
        if (u(rng) < 0.03 && !(x < 7 && y < 6 && z < 5)) visible.insert({x, y, z});
  const CellIndex boxIn{10, 2, 7};
  const BrickLayout layout(bricks, visible, &boxIn);
  ASSERT_TRUE(layout.table);
  EXPECT_TRUE(layout.table->at(layout.table->id(boxIn)).triangles);
  EXPECT_EQ(layout.table->at(layout.table->id({4, 4, 4})).state, BrickTable::State::Empty);
  expectBruteForceReach(*layout.table);
  EXPECT_GE(int(layout.table->at(layout.table->id({2, 2, 1})).reach), 1);
}

TEST(BrickTable, ReachIsCappedAndGrowsAlongALongEmptyRow) {
  // 45 x 3 x 3 bricks, one visible brick at x = 0: the reach along the row is x - 1 (the lattice's
  // own faces do not block), up to kMaxReach.
  const BrickLayout layout({45, 3, 3}, {{0, 1, 1}});
  ASSERT_TRUE(layout.table);
  expectBruteForceReach(*layout.table);
  EXPECT_EQ(int(layout.table->at(layout.table->id({10, 1, 1})).reach), 9);
  EXPECT_EQ(int(layout.table->at(layout.table->id({44, 0, 2})).reach), BrickTable::kMaxReach);
  // Nothing visible at all: every brick Empty at the cap.
  const BrickLayout none({5, 4, 3}, {});
  ASSERT_TRUE(none.table);
  expectBruteForceReach(*none.table);
  EXPECT_EQ(int(none.table->at(0).reach), BrickTable::kMaxReach);
}

}  // namespace
}  // namespace voxsurf::test
