// volume.cell_data through the real binary, as a user has such data: a ParaView .pvd series of
// .vtr files that VTK itself wrote with cell-centred arrays (tests/data/vtr/vtk_cells_*.vtr,
// two compressors), rendered as `constant` with the default gradient shading. Checked against
// the closed form of one axis-parallel ray, against a still of one step, and for finiteness.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>

#include "cli/CliRunner.h"
#include "imageio/ExrReader.h"
#include "support/TestSupport.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;

fs::path vtrData() { return fs::path(VOXSURF_SOURCE_DIR) / "tests" / "data" / "vtr"; }

// The fixtures' cells (make_vtk_fixtures.py): pressure = 1000.5 + i + 10 j + 100 k on x {0, 0.5,
// 1.5, 3, 5}, y {-1, 0, 0.25, 2}, z {10, 10.125, 10.5}. The transfer function's sigma is linear
// in the value between its two entries (table_size 2, unit_length 1).
constexpr double kV0 = 1000, kV1 = 1130, kOpacity0 = 0.1, kOpacity1 = 0.7;
double sigmaOf(double v) {
  const double s0 = -std::log(1 - kOpacity0), s1 = -std::log(1 - kOpacity1);
  return s0 + (s1 - s0) * (v - kV0) / (kV1 - kV0);
}

std::string scene(const std::string& volume, const std::string& out) {
  return "animation: {fps: 1}\nvolume: " + volume +
         "\n"
         "transfer_function:\n"
         "  unit_length: 1\n"
         "  table_size: 2\n"
         "  points: [{value: 1000, color: [0.3, 0.6, 0.9], opacity: 0.1},\n"
         "           {value: 1130, color: [0.3, 0.6, 0.9], opacity: 0.7}]\n"
         "lighting: {lights: [{direction: [0.3, -0.4, -1], intensity: 1}]}\n"
         // Looking down -z at (1, 0.1): the centre pixel's ray is x = 1, y = 0.1, inside the cells
         // i = 1 (0.5..1.5) and j = 1 (0..0.25), through k = 1 (0.375 long) and k = 0 (0.125).
         "camera: {projection: orthographic, ortho_height: 3.3, position: [1, 0.1, 20], look_at: [1, 0.1, "
         "10],"
         " up: [0, 1, 0]}\n"
         "image: {width: 41, height: 31}\n"
         "render: {termination_opacity: 1}\n"
         "output: {exr: " +
         out + ", pixel_type: float}\n";
}

bool sameBits(const Image& a, const Image& b) {
  return a.pixels.size() == b.pixels.size() &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Rgba)) == 0;
}

TEST(CellDataCli, APvdOfVtkWrittenCellArraysRendersConstantCellsShaded) {
  const fs::path dir = test::workDir();
  fs::copy_file(vtrData() / "vtk_cells_zlib.vtr", dir / "step0.vtr");
  fs::copy_file(vtrData() / "vtk_cells_lzma.vtr", dir / "step1.vtr");
  test::writeFile(
      dir / "run.pvd",
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n"
      "<DataSet timestep=\"0\" file=\"step0.vtr\"/>\n<DataSet timestep=\"1\" file=\"step1.vtr\"/>\n"
      "</Collection>\n</VTKFile>\n");
  test::writeFile(dir / "series.yaml",
                  scene("{pvd: run.pvd, cell_data: constant, interpolation: nearest}", "frame.####.exr"));
  test::writeFile(dir / "still.yaml", scene("{file: step0.vtr, cell_data: constant}", "still.exr"));
  test::writeFile(dir / "nodes.yaml", scene("{file: step0.vtr, cell_data: nodes}", "nodes.exr"));
  for (const auto& [yaml, extra] :
       {std::pair<std::string, std::string>{"series.yaml", "1-2"}, {"still.yaml", ""}, {"nodes.yaml", ""}}) {
    std::vector<std::string> args{"render", yaml, "--quiet"};
    if (!extra.empty()) args.insert(args.end(), {"--frames", extra});
    const test::CliRun r = test::runVoxsurf(dir, args, 120);
    ASSERT_EQ(r.exitCode, 0) << yaml << ": " << r.err;
  }
  const Image f1 = readExr(dir / "frame.0001.exr").image, f2 = readExr(dir / "frame.0002.exr").image;
  const Image still = readExr(dir / "still.exr").image, nodes = readExr(dir / "nodes.exr").image;
  ASSERT_EQ(f1.width, 41);
  ASSERT_EQ(f1.height, 31);
  EXPECT_TRUE(sameBits(f1, still)) << "the series' first step renders as the still of that file";
  EXPECT_TRUE(sameBits(f1, f2)) << "zlib and LZMA steps of the same data render the same";
  int visible = 0;
  for (const Rgba& p : f1.pixels) {
    ASSERT_TRUE(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b) && p.a >= 0 && p.a <= 1);
    visible += p.a > 0.05f;
  }
  EXPECT_GT(visible, 41 * 31 / 3) << "the grid should fill much of the view";
  // Closed form of the centre pixel: alpha = 1 - exp(-sum sigma(v_k) len_k); shading changes
  // the colour, never the opacity.
  const double tau = sigmaOf(1000.5 + 1 + 10 + 100) * 0.375 + sigmaOf(1000.5 + 1 + 10) * 0.125;
  EXPECT_NEAR(f1.at(20, 15).a, 1 - std::exp(-tau), 2e-6);
  EXPECT_GT(f1.at(20, 15).b, 0.0f);
  // Averaged to the nodes, the same ray sees other values.
  EXPECT_GT(std::abs(nodes.at(20, 15).a - f1.at(20, 15).a), 1e-3);
}

}  // namespace
}  // namespace voxsurf
