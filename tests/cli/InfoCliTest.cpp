// `voxsurf info` on scenes with meshes: the estimate of the first frame's voxel-polygon index
// against the index `render` then builds (its log line), for both builders; a huge index is
// warned about without being built.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <openvdb/openvdb.h>

#include "cli/CliRunner.h"
#include "support/TestSupport.h"
#include "vdb/VdbIo.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::runSummary;

const std::string kBooth = VOXSURF_BOOTH_DIR;

struct IndexNumbers {
  double cells = -1, entries = -1;
};

// "index (frame 1): exact over 44x36x36 cells, 216 triangles (...): about 2.54e+03 cells listed,
// 4.94e+03 entries, ..." from info.
IndexNumbers estimated(const std::string& out, const std::string& head) {
  IndexNumbers n;
  const auto at = out.find(head);
  if (at == std::string::npos) return n;
  const auto about = out.find("about ", at);
  if (about == std::string::npos ||
      std::sscanf(out.c_str() + about, "about %lf cells listed, %lf entries", &n.cells, &n.entries) != 2)
    return {};
  return n;
}

// "index exact over 44x36x36 cells: 2704 occupied, 5253 entries, ..." from render's log.
IndexNumbers built(const std::string& err, const std::string& head) {
  IndexNumbers n;
  const auto at = err.find(head);
  if (at == std::string::npos ||
      std::sscanf(err.c_str() + at + head.size(), ": %lf occupied, %lf entries", &n.cells, &n.entries) != 2)
    return {};
  return n;
}

TEST(InfoCli, EstimatesTheIndexRenderBuildsForBothBuilders) {
  const fs::path work = test::workDir();
  for (const std::string builder : {"exact", "minmax"}) {
    SCOPED_TRACE(builder);
    const std::string head = "index (frame 1): " + builder + " over 44x36x36 cells, 216 triangles";
    const CliRun info = test::runVoxsurf(work, {"info", kBooth + "/fig6.yaml", "--index", builder});
    ASSERT_EQ(info.exitCode, 0) << runSummary(info);
    EXPECT_EQ(info.err, "");
    const IndexNumbers e = estimated(info.out, head);
    ASSERT_GT(e.entries, 0) << info.out;
    const CliRun render = test::runVoxsurf(
        work, {"render", kBooth + "/fig6.yaml", "--index", builder, "--size", "32x18", "--no-write"});
    ASSERT_EQ(render.exitCode, 0) << runSummary(render);
    const IndexNumbers b = built(render.err, "index " + builder + " over 44x36x36 cells");
    ASSERT_GT(b.entries, 0) << render.err;
    if (builder == "exact") {  // the bounds of IndexEstimateTest
      EXPECT_GT(e.cells / b.cells, 0.9) << e.cells << " vs " << b.cells;
      EXPECT_LT(e.cells / b.cells, 1.1) << e.cells << " vs " << b.cells;
      EXPECT_GT(e.entries / b.entries, 0.75) << e.entries << " vs " << b.entries;
      EXPECT_LT(e.entries / b.entries, 1.3) << e.entries << " vs " << b.entries;
    } else {  // entries exact (printed to 3 digits), occupied cells from below
      EXPECT_NEAR(e.entries / b.entries, 1.0, 0.005) << e.entries << " vs " << b.entries;
      EXPECT_GT(e.cells / b.cells, 0.25) << e.cells << " vs " << b.cells;
      EXPECT_LT(e.cells / b.cells, 1.05) << e.cells << " vs " << b.cells;
    }
  }
}

// Two voxels 200 000 apart make a 200 002^3-cell lattice (padded by a voxel a side); a cube of 12 triangles
// inside it would list ~5e11 cells. info says so at once, with a warning; it never builds the index.
TEST(InfoCli, WarnsOfAnIndexTooLargeForTheMachineWithoutBuildingIt) {
  const fs::path dir = test::testDir();
  initializeOpenVdb();
  auto g = openvdb::FloatGrid::create(0.0f);
  g->setName("density");
  g->tree().setValue({0, 0, 0}, 1.0f);
  g->tree().setValue({200000, 200000, 200000}, 1.0f);
  writeVdb(dir / "far.vdb", {g});
  test::writeFile(dir / "cube.obj",
                  "v 1000 1000 1000\nv 199000 1000 1000\nv 1000 199000 1000\nv 199000 199000 1000\n"
                  "v 1000 1000 199000\nv 199000 1000 199000\nv 1000 199000 199000\nv 199000 199000 199000\n"
                  "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\n"
                  "f 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n");
  test::writeFile(dir / "scene.yaml",
                  "volume: {file: far.vdb}\n"
                  "transfer_function: {points: [{value: 0, color: [1, 1, 1], opacity: 0}, "
                  "{value: 1, color: [1, 1, 1], opacity: 0.5}]}\n"
                  "meshes:\n  - {file: cube.obj, name: cube}\n"
                  "camera: {position: [100000, 100000, 900000], look_at: [100000, 100000, 100000], "
                  "up: [0, 1, 0], fov_y: 30}\n"
                  "image: {width: 16, height: 16}\n");
  const CliRun r = test::runVoxsurf(dir, {"info", "scene.yaml"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  const IndexNumbers e =
      estimated(r.out, "index (frame 1): exact over 200002x200002x200002 cells, 12 triangles");
  // 6 faces of 198 000^2 cells, in node planes: two layers each.
  EXPECT_GT(e.cells, 0.9 * 6 * 2 * 198000.0 * 198000.0) << r.out;
  EXPECT_LT(e.cells, 1.1 * 6 * 2 * 198000.0 * 198000.0) << r.out;
  EXPECT_NE(r.err.find("warning: scene.yaml: the index of frame 1 needs about "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("more than half of this machine's"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace voxsurf
