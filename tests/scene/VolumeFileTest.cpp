// scene/VolumeFile: one reader per extension, and memory estimates that need no voxel data.
#include <gtest/gtest.h>

#include <openvdb/openvdb.h>

#include "field/ScalarField.h"
#include "scene/SceneTestFiles.h"
#include "scene/VolumeFile.h"
#include "vdb/VdbIo.h"
#include "vdb/VdbVolume.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;

// A 40^3 dense block plus a scattered shell, so the tree has leaves and internal nodes.
openvdb::FloatGrid::Ptr sampleGrid() {
  initializeOpenVdb();
  auto grid = openvdb::FloatGrid::create(0.0f);
  grid->setName("density");
  auto acc = grid->getAccessor();
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j)
      for (int k = 0; k < 40; ++k) acc.setValue({i, j, k}, 0.01f * float(i + j + k));
  for (int a = 0; a < 360; a += 3) acc.setValue({200 + a, 300 - a, a}, 1.0f);
  return grid;
}

TEST(VolumeFile, LoadsEachKindByItsExtension) {
  const fs::path dir = test::testDir();
  test::writeTinyVtk(dir / "a.vtk", "dust");
  writeVdb(dir / "b.VDB", {sampleGrid()});
  EXPECT_NE(dynamic_cast<const ScalarField*>(loadVolumeFile(dir / "a.vtk", "", "").get()), nullptr);
  EXPECT_NE(dynamic_cast<const VdbVolume*>(loadVolumeFile(dir / "b.VDB", "", "").get()), nullptr);
}

// `voxsurf info` once said 143 MiB for a 51.7 MiB VDB step (file size x 4): the estimate now
// comes from the grid's own metadata and must be close to what loading really takes.
TEST(VolumeFile, VdbMemoryEstimateMatchesTheLoadedGrid) {
  const fs::path dir = test::testDir();
  writeVdb(dir / "g.vdb", {sampleGrid()});
  const std::size_t estimate = estimateVolumeBytes(dir / "g.vdb", "");
  const std::size_t grid = std::size_t(sampleGrid()->memUsage());
  ASSERT_GT(estimate, 0u);
  EXPECT_GE(double(estimate), 0.9 * double(grid));
  EXPECT_LE(double(estimate), 1.1 * double(grid));
  EXPECT_EQ(estimateVolumeBytes(dir / "missing.vdb", ""), 0u);
}

}  // namespace
}  // namespace voxsurf
