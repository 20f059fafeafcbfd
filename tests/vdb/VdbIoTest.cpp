// Reading float grids from .vdb files: grid listing, default and named grids, and the error
// messages for every way the input can be wrong.
#include <gtest/gtest.h>

#include <fstream>

#include "VdbFixtures.h"
#include "base/Error.h"

namespace voxsurf::test {
namespace {

// Written as vel (vec3s), temperature (float), mask (bool), density (float).
std::filesystem::path mixedFile() {
  const auto path = tmpPath("mixed.vdb");
  auto vel = openvdb::Vec3SGrid::create();
  vel->setName("vel");
  vel->tree().setValueOn(Coord(1, 2, 3), openvdb::Vec3s(1, 0, 0));
  FloatGrid::Ptr density = boxGrid(Coord(0, 0, 0), Coord(3, 4, 5), 0.25f, rotatedScaledTransform());
  density->tree().setValueOn(Coord(2, 2, 2), 7.0f);
  auto mask = openvdb::BoolGrid::create();
  mask->setName("mask");
  mask->tree().setValueOn(Coord(0, 0, 0), true);
  FloatGrid::Ptr temperature =
      boxGrid(Coord(-2, -2, -2), Coord(2, 2, 2), 300.0f, axisAlignedTransform(0.5, {}));
  temperature->setName("temperature");
  writeVdb(path, {vel, temperature, mask, density});
  return path;
}

TEST(VdbIo, ListsFloatGridsByName) {
  EXPECT_EQ(listFloatGrids(mixedFile()), (std::vector<std::string>{"density", "temperature"}));
}

TEST(VdbIo, DefaultGridIsTheFirstFloatGridByNameWithValuesAndTransformPreserved) {
  const auto v = loadVdbVolume(mixedFile());
  ASSERT_TRUE(v);
  EXPECT_EQ(v->name(), "density");
  EXPECT_EQ(v->stats().activeVoxels, 4u * 5u * 6u);
  EXPECT_EQ(v->origin(), Coord(-1, -1, -1)) << "one voxel before the active box (0, 0, 0)";
  const auto acc = v->makeAccessor();
  CellData d;
  ASSERT_TRUE(v->loadCell(cellOf(*v, Coord(1, 1, 1)), d, acc.get()));
  EXPECT_EQ(d.value[0], 0.25f);
  EXPECT_EQ(d.value[7], 7.0f);  // voxel (2,2,2)
  const Affine3 expect =
      VdbVolume(boxGrid(Coord(0), Coord(1), 1.0f, rotatedScaledTransform())).worldToVolume();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(v->worldToVolume().a[i][j], expect.a[i][j]);
    EXPECT_DOUBLE_EQ(v->worldToVolume().b[std::size_t(i)], expect.b[std::size_t(i)]);
  }
}

TEST(VdbIo, NamedGrid) {
  const auto v = loadVdbVolume(mixedFile(), "temperature");
  EXPECT_EQ(v->name(), "temperature");
  EXPECT_EQ(v->origin(), Coord(-3, -3, -3));
  EXPECT_EQ(v->lattice().cellCount(0), 6);  // the voxels -2..2 and one more on each side
  EXPECT_FLOAT_EQ(v->valueAt({0.5, 0.5, 0.5}, nullptr), 300.0f);
}

TEST(VdbIo, MissingFile) {
  const std::string e = inputErrorOf([] { loadVdbVolume(tmpPath("nope.vdb")); });
  EXPECT_CONTAINS(e, "nope.vdb' does not exist");
  EXPECT_CONTAINS(inputErrorOf([] { listFloatGrids(tmpPath("nope.vdb")); }), "does not exist");
}

TEST(VdbIo, NotAVdbFile) {
  const auto path = tmpPath("text.vdb");
  std::ofstream(path) << "this is not a VDB file\n";
  EXPECT_CONTAINS(inputErrorOf([&] { loadVdbVolume(path); }), "text.vdb' is not a readable OpenVDB file");
  EXPECT_CONTAINS(inputErrorOf([] { loadVdbVolume(testDir()); }), "is not a regular file");
}

TEST(VdbIo, NoFloatGridListsTheGridsAndTheirTypes) {
  const auto path = tmpPath("nofloat.vdb");
  auto vel = openvdb::Vec3SGrid::create();
  vel->setName("vel");
  auto mask = openvdb::BoolGrid::create();
  mask->setName("mask");
  writeVdb(path, {vel, mask});
  const std::string e = inputErrorOf([&] { loadVdbVolume(path); });
  EXPECT_CONTAINS(e, "nofloat.vdb' has no float grid");
  EXPECT_CONTAINS(e, "'mask' (bool), 'vel' (vec3s)");
  EXPECT_TRUE(listFloatGrids(path).empty());
}

TEST(VdbIo, MissingNamedGridSuggestsTheClosestFloatGrid) {
  const auto path = mixedFile();
  const std::string e = inputErrorOf([&] { loadVdbVolume(path, "temprature"); });
  EXPECT_CONTAINS(e, "has no grid named 'temprature'; did you mean 'temperature'?");
  EXPECT_CONTAINS(e, "Float grids in the file: 'density', 'temperature'");
  const std::string far = inputErrorOf([&] { loadVdbVolume(path, "xyzzy"); });
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
  EXPECT_CONTAINS(inputErrorOf([&] { loadVdbVolume(path, "vel"); }),
                  "grid 'vel' in '" + path.string() + "' holds vec3s values, not float");
}

TEST(VdbIo, EmptyGridIsAnErrorUnlessAnEmptyVolumeIsAsked) {
  const auto path = tmpPath("empty.vdb");
  FloatGrid::Ptr g = FloatGrid::create(0.0f);
  g->setName("density");
  writeVdb(path, {g});
  EXPECT_CONTAINS(inputErrorOf([&] { loadVdbVolume(path); }),
                  "grid 'density' in '" + path.string() + "' has no active voxels");
  const auto v = loadVdbVolume(path, "", EmptyGridPolicy::EmptyVolume);
  ASSERT_TRUE(v);
  EXPECT_TRUE(v->empty());
}

TEST(VdbIo, LoadedGridNoLongerNeedsTheFile) {
  const auto path = tmpPath("removed.vdb");
  writeVdb(path, {boxGrid(Coord(0), Coord(9), 2.0f, axisAlignedTransform(1.0, {}))});
  const auto v = loadVdbVolume(path);
  std::filesystem::remove(path);
  std::ofstream(path) << "overwritten";
  const auto acc = v->makeAccessor();
  CellData d;
  for (int i = 0; i < 9; ++i) {
    ASSERT_TRUE(v->loadCell(cellOf(*v, Coord(i, i, i)), d, acc.get()));
    EXPECT_EQ(d.value[0], 2.0f);
  }
}

// The leaves are read in parallel from a mapped file (delayed loading, then every leaf at once):
// none may still be on disk when loadVdbVolume returns. Truncating the file in place (the same
// inode, so a mapping would see it) would make a leaf read afterwards fail or crash.
TEST(VdbIo, EveryLeafIsInMemoryWhenTheLoadReturns) {
  const auto path = tmpPath("leaves.vdb");
  const auto value = [](const Coord& c) { return 0.25f + 0.001f * float(c.x() + 3 * c.y() + 7 * c.z()); };
  writeVdb(path, {gridFrom(CoordBBox(Coord(0), Coord(47)), value, axisAlignedTransform(1.0, {}))});
  const auto v = loadVdbVolume(path);
  std::ofstream(path, std::ios::trunc) << "truncated";
  std::size_t leaves = 0, outOfCore = 0;
  for (auto it = v->grid().tree().cbeginLeaf(); it; ++it, ++leaves) outOfCore += it->buffer().isOutOfCore();
  EXPECT_EQ(leaves, 216u);  // 48^3 voxels in 8^3 leaves
  EXPECT_EQ(outOfCore, 0u);
  const auto acc = v->makeAccessor();
  CellData d;
  for (int i = 0; i < 47; i += 5) {
    ASSERT_TRUE(v->loadCell(cellOf(*v, Coord(i, 46 - i, i / 2)), d, acc.get()));
    EXPECT_EQ(d.value[0], value(Coord(i, 46 - i, i / 2)));
  }
}

}  // namespace
}  // namespace voxsurf::test
