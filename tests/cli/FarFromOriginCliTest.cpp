// Issue 9: a mesh and a grid in site or UTM coordinates render as they do at the origin. The
// scene (legacy VTK grid with double coordinates, OBJ cube inside it, camera) is written at
// offsets 0, 1e5 and 1e7 through the real binary; every pixel's RGBA must match the origin's
// within 1e-6. Before meshes were read in double, the alpha error at 1e5 was 2.2e-3.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/CliRunner.h"
#include "imageio/ExrReader.h"
#include "support/TestSupport.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string shifted(double o, const std::vector<double>& c) {
  std::string s;
  for (const double v : c) s += num(o + v) + " ";
  return s + "\n";
}

/// Renders the scene shifted by (o, o, o) and returns the image.
Image renderAt(const fs::path& dir, double o) {
  std::string values;
  for (int n = 0; n < 27; ++n) values += num(0.2 + 0.6 * double(n % 5) / 4.0) + " ";
  test::writeFile(dir / "grid.vtk",
                  "# vtk DataFile Version 3.0\nfar grid\nASCII\nDATASET RECTILINEAR_GRID\n"
                  "DIMENSIONS 3 3 3\nX_COORDINATES 3 double\n" +
                      shifted(o, {0, 0.5, 2}) + "Y_COORDINATES 3 double\n" + shifted(o, {0, 1, 2}) +
                      "Z_COORDINATES 3 double\n" + shifted(o, {0, 1, 1.5}) +
                      "POINT_DATA 27\nSCALARS d double 1\nLOOKUP_TABLE default\n" + values + "\n");
  std::string obj;
  for (int v = 0; v < 8; ++v)
    obj += "v " + num(o + 0.5 + 1.0 * (v & 1) + 1.0 / 3) + " " +
           num(o + 0.5 + 1.0 * ((v >> 1) & 1) + 1.0 / 7) + " " + num(o + 0.25 + 1.0 * ((v >> 2) & 1)) + "\n";
  obj += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  test::writeFile(dir / "cube.obj", obj);
  const std::string eye = "[" + num(o + 1) + ", " + num(o - 5) + ", " + num(o + 0.75) + "]";
  const std::string at = "[" + num(o + 1) + ", " + num(o + 1) + ", " + num(o + 0.75) + "]";
  test::writeFile(
      dir / "scene.yaml",
      "volume: {file: grid.vtk}\n"
      "transfer_function:\n"
      "  points: [{value: 0, color: [0, 0, 1], opacity: 0.2}, {value: 1, color: [1, 0.5, 0], opacity: "
      "0.8}]\n"
      "volume_shading: {enabled: false}\n"
      "meshes: [{file: cube.obj, material: glass}]\n"
      "materials: {glass: {color: [0.7, 0.7, 0.75], translucent: true}}\n"
      "camera: {position: " +
          eye + ", look_at: " + at +
          "}\n"
          "image: {width: 48, height: 36}\n"
          "render: {step: 0.05}\n"
          "output: {exr: out.exr, pixel_type: float}\n");
  const test::CliRun r = test::runVoxsurf(dir, {"render", "scene.yaml", "--quiet", "--no-png"}, 120);
  EXPECT_EQ(r.exitCode, 0) << test::runSummary(r);
  return readExr(dir / "out.exr").image;
}

TEST(FarFromOriginCli, MeshAndGridAt1e5And1e7RenderAsAtTheOrigin) {
  const Image origin = renderAt(test::testDir() / "o0", 0.0);
  ASSERT_GT(origin.pixels.size(), 0u);
  double covered = 0;
  for (const Rgba& p : origin.pixels) covered += p.a > 0.05f ? 1 : 0;
  ASSERT_GT(covered, 0.1 * double(origin.pixels.size())) << "the scene is not in view";
  for (const double o : {1e5, 1e7}) {
    const Image far = renderAt(test::testDir() / ("o" + num(o)), o);
    ASSERT_EQ(far.pixels.size(), origin.pixels.size());
    double worst = 0;
    for (std::size_t i = 0; i < far.pixels.size(); ++i) {
      const Rgba &a = far.pixels[i], &b = origin.pixels[i];
      worst = std::max({worst, std::abs(double(a.r - b.r)), std::abs(double(a.g - b.g)),
                        std::abs(double(a.b - b.b)), std::abs(double(a.a - b.a))});
    }
    EXPECT_LE(worst, 1e-6) << "offset " << o;
  }
}

}  // namespace
}  // namespace voxsurf
