// A time series of OpenVDB files through the real binary: a step whose grid has no active voxel
// (the frames before the smoke appears) renders as no volume, with a warning, and the frames
// around it are the frames of their own steps; without volume.grid every step reads the grid
// named by the first file's first float grid, so a later file that lists another grid first
// is refused by name instead of rendered from the wrong grid. A level set gets a warning, once.
// A step cut short is refused at once.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetSphere.h>

#include "cli/CliRunner.h"
#include "imageio/ExrReader.h"
#include "support/TestSupport.h"
#include "vdb/VdbIo.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;
using test::CliRun;

// A grid named `name`: a ball of `value` of radius 4 voxels (0.25 world) at the origin, or
// nothing when value is 0.
openvdb::FloatGrid::Ptr ball(const std::string& name, float value) {
  auto g = openvdb::FloatGrid::create(0.0f);
  g->setName(name);
  g->setTransform(openvdb::math::Transform::createLinearTransform(0.25));
  auto acc = g->getAccessor();
  if (value > 0)
    for (int i = -4; i <= 4; ++i)
      for (int j = -4; j <= 4; ++j)
        for (int k = -4; k <= 4; ++k)
          if (i * i + j * j + k * k <= 16) acc.setValue({i, j, k}, value);
  return g;
}

const char* const kLook =
    "transfer_function:\n"
    "  points:\n"
    "    - {value: 0, color: [1, 1, 1], opacity: 0}\n"
    "    - {value: 1, color: [1, 1, 1], opacity: 0.9}\n"
    "camera: {position: [0, 0, 6], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 30}\n"
    "image: {width: 24, height: 24}\n"
    "animation: {fps: 1}\n";

std::string summary(const CliRun& r) {
  return "exit " + std::to_string(r.exitCode) + "\nstdout:\n" + r.out + "stderr:\n" + r.err;
}

float centreAlpha(const fs::path& exr) { return readExr(exr).image.at(12, 12).a; }

TEST(VdbSeries, AnEmptyStepRendersWithoutTheVolumeAndTheOthersAsTheirOwn) {
  const fs::path dir = test::testDir();
  initializeOpenVdb();
  writeVdb(dir / "s.0001.vdb", {ball("density", 0.8f)});
  writeVdb(dir / "s.0002.vdb", {ball("density", 0.0f)});  // no smoke in this step
  writeVdb(dir / "s.0003.vdb", {ball("density", 0.4f)});
  test::writeFile(dir / "series.yaml", std::string("volume: {sequence: s.####.vdb, step_interval: 1}\n") +
                                           kLook + "output: {exr: out/f.####.exr}\n");
  const CliRun r = test::runVoxsurf(dir, {"render", "series.yaml", "--frames", "1-3", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << summary(r);
  EXPECT_NE(r.err.find("warning: series.yaml:1:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("volume.sequence: time step 1: grid 'density' in"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("has no active voxels: its frames show no volume"), std::string::npos) << r.err;
  const float a1 = centreAlpha(dir / "out/f.0001.exr"), a2 = centreAlpha(dir / "out/f.0002.exr"),
              a3 = centreAlpha(dir / "out/f.0003.exr");
  EXPECT_GT(a1, 0.5f);
  EXPECT_EQ(a2, 0.0f) << "the empty step shows no volume";
  EXPECT_GT(a3, 0.1f);
  EXPECT_LT(a3, a1) << "step 3's own, thinner ball";

  // One file with an empty grid is still nothing to render.
  test::writeFile(dir / "still.yaml", std::string("volume: {file: s.0002.vdb}\n") + kLook);
  const CliRun still = test::runVoxsurf(dir, {"render", "still.yaml", "--no-write"});
  EXPECT_EQ(still.exitCode, 2) << summary(still);
  EXPECT_NE(still.err.find("has no active voxels: nothing to render"), std::string::npos) << still.err;
}

TEST(VdbSeries, WithoutAGridNameEveryStepReadsTheFirstFilesGrid) {
  const fs::path dir = test::testDir();
  initializeOpenVdb();
  // Files 1 and 2 hold 'density' and 'smoke' (written in either order; the first float grid is
  // the first by name), file 3 only 'smoke': its own first float grid, which step 3 read before.
  writeVdb(dir / "s.0001.vdb", {ball("density", 0.8f), ball("smoke", 0.1f)});
  writeVdb(dir / "s.0002.vdb", {ball("smoke", 0.1f), ball("density", 0.8f)});
  writeVdb(dir / "s.0003.vdb", {ball("smoke", 0.1f)});
  ASSERT_EQ(listFloatGrids(dir / "s.0002.vdb").front(), "density") << "listed by name";
  test::writeFile(dir / "series.yaml", std::string("volume: {sequence: s.####.vdb, step_interval: 1}\n") +
                                           kLook + "output: {exr: out/f.####.exr}\n");
  const CliRun two = test::runVoxsurf(dir, {"render", "series.yaml", "--frames", "1-2", "--quiet"});
  ASSERT_EQ(two.exitCode, 0) << summary(two);
  EXPECT_EQ(centreAlpha(dir / "out/f.0002.exr"), centreAlpha(dir / "out/f.0001.exr")) << "density in both";
  // A farm chunk starting at step 3 picks the grid from the first file too, and is refused.
  const CliRun third = test::runVoxsurf(dir, {"render", "series.yaml", "--frames", "3", "--quiet"});
  EXPECT_EQ(third.exitCode, 2) << summary(third);
  EXPECT_NE(third.err.find("time step 2: '"), std::string::npos) << third.err;
  EXPECT_NE(third.err.find("has no grid named 'density'; float grids in the file: 'smoke'"),
            std::string::npos)
      << third.err;
}

// A level set's signed distances render as a scalar field: the warning says so, once for a
// series of two level sets, and not for a fog.
TEST(VdbSeries, ALevelSetIsRenderedAsItsDistancesWithAWarningOnce) {
  const fs::path dir = test::testDir();
  initializeOpenVdb();
  for (const char* name : {"l.0001.vdb", "l.0002.vdb"}) {
    auto ls = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(1.0f, openvdb::Vec3f(0.0f), 0.25f);
    ls->setName("sphere");
    writeVdb(dir / name, {ls});
  }
  test::writeFile(dir / "ls.yaml", std::string("volume: {sequence: l.####.vdb, step_interval: 1}\n") + kLook);
  const CliRun r = test::runVoxsurf(dir, {"render", "ls.yaml", "--frames", "1-2", "--no-write", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << summary(r);
  const std::string warning = "grid 'sphere' in '";
  const std::size_t first = r.err.find("is a level set: its signed distances render as a scalar field");
  EXPECT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("is a level set", first + 1), std::string::npos) << "once: " << r.err;
  EXPECT_NE(r.err.find(warning), std::string::npos) << r.err;
  writeVdb(dir / "fog.vdb", {ball("density", 0.5f)});
  test::writeFile(dir / "fog.yaml", std::string("volume: {file: fog.vdb}\n") + kLook);
  const CliRun fog = test::runVoxsurf(dir, {"render", "fog.yaml", "--no-write", "--quiet"});
  ASSERT_EQ(fog.exitCode, 0) << summary(fog);
  EXPECT_EQ(fog.err.find("level set"), std::string::npos) << fog.err;
}

// A step cut short inside its header is refused at once, by the plan's memory estimate (which
// reads the first step's metadata) as by the load, with the file named; nothing is written.
// OpenVDB itself took 5-24 GB and up to a minute on such a file before it failed.
TEST(VdbSeries, AStepCutShortIsRefusedAtOnceWithTheFileNamed) {
  const fs::path dir = test::testDir();
  initializeOpenVdb();
  writeVdb(dir / "c.0002.vdb", {ball("density", 0.5f)});
  const std::string whole = test::readFile(dir / "c.0002.vdb");
  ASSERT_GT(whole.size(), 300u);
  test::writeFile(dir / "c.0001.vdb", whole.substr(0, 300));
  test::writeFile(dir / "cut.yaml", std::string("volume: {sequence: c.####.vdb, step_interval: 1}\n") +
                                        kLook + "output: {exr: out/f.####.exr}\n");
  const CliRun r = test::runVoxsurf(dir, {"render", "cut.yaml", "--frames", "1-2", "--quiet"}, 20);
  EXPECT_EQ(r.exitCode, 2) << summary(r);
  EXPECT_NE(r.err.find("c.0001.vdb' is truncated or damaged: grid 1 of 1 ('density') ends at byte"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("the file has 300 bytes"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out")) << "a refused series wrote frames";
}

}  // namespace
}  // namespace voxsurf
