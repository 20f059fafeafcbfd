// One route from scene to files: the same scene over every volume kind (legacy .vtk, .vtr, a
// one-step .pvd, .vdb) rendered by the real binary, each flag checked on each kind, through the
// command line as a user runs it: where files land, what they carry, what is printed.
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <openvdb/openvdb.h>

#include "cli/CliRunner.h"
#include "support/TestSupport.h"
#include "imageio/ExrReader.h"
#include "vdb/VdbIo.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::listTree;

// The 3x3x3 grid x {0, 0.5, 2}, y {0, 1, 2}, z {0, 1, 1.5}; node n (x fastest) holds n / 26.
std::string values27() {
  std::string v;
  for (int n = 0; n < 27; ++n) v += std::to_string(double(n) / 26.0) + " ";
  return v;
}

std::string legacyVtk() {
  return "# vtk DataFile Version 3.0\none route\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 3 3 3\n"
         "X_COORDINATES 3 float\n0 0.5 2\nY_COORDINATES 3 float\n0 1 2\nZ_COORDINATES 3 float\n0 1 1.5\n"
         "POINT_DATA 27\nSCALARS density float 1\nLOOKUP_TABLE default\n" +
         values27() + "\n";
}

std::string asciiVtr() {
  return "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"RectilinearGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "<RectilinearGrid WholeExtent=\"0 2 0 2 0 2\"><Piece Extent=\"0 2 0 2 0 2\">\n"
         "<PointData Scalars=\"density\"><DataArray type=\"Float32\" Name=\"density\" format=\"ascii\">" +
         values27() +
         "</DataArray></PointData>\n<Coordinates>\n"
         "<DataArray type=\"Float32\" format=\"ascii\">0 0.5 2</DataArray>\n"
         "<DataArray type=\"Float32\" format=\"ascii\">0 1 2</DataArray>\n"
         "<DataArray type=\"Float32\" format=\"ascii\">0 1 1.5</DataArray>\n"
         "</Coordinates></Piece></RectilinearGrid></VTKFile>\n";
}

// A dense 5x5x5 block of voxels 0.5 apart over [0, 2]^3, value (i + j + k) / 12.
void writeVdbVolume(const fs::path& file) {
  initializeOpenVdb();
  auto grid = openvdb::FloatGrid::create(0.0f);
  grid->setName("density");
  grid->setTransform(openvdb::math::Transform::createLinearTransform(0.5));
  auto acc = grid->getAccessor();
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) acc.setValue({i, j, k}, float(i + j + k) / 12.0f);
  writeVdb(file, {grid});
}

const char* const kLook =
    "transfer_function:\n"
    "  points:\n"
    "    - {value: 0, color: [0, 0, 1], opacity: 0.3}\n"
    "    - {value: 1, color: [1, 0.5, 0], opacity: 0.9}\n"
    "camera: {position: [1, -5, 0.75], look_at: [1, 1, 0.75]}\n"
    "image: {width: 32, height: 24}\n"
    "render: {tile_size: 8}\n";

struct Kind {
  const char* name;
  const char* volumeKey;  // the scene's volume line
};

class OneRoute : public ::testing::TestWithParam<Kind> {
 protected:
  void SetUp() override {
    m_dir = test::testDir();
    test::writeFile(m_dir / "grid.vtk", legacyVtk());
    test::writeFile(m_dir / "grid.vtr", asciiVtr());
    test::writeFile(m_dir / "one.pvd",
                    "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\"><Collection>\n"
                    "<DataSet timestep=\"0\" file=\"grid.vtr\"/>\n</Collection></VTKFile>\n");
    writeVdbVolume(m_dir / "grid.vdb");
    test::writeFile(m_dir / "still.yaml", std::string(GetParam().volumeKey) + "\n" + kLook +
                                              "output: {exr: out/still.exr, png: out/still.png}\n");
    m_inputs = listTree(m_dir);
  }
  CliRun run(std::vector<std::string> args) const { return test::runVoxsurf(m_dir, args); }
  std::set<std::string> added() const {
    std::set<std::string> out;
    for (const auto& e : listTree(m_dir))
      if (!m_inputs.count(e)) out.insert(e);
    return out;
  }
  static std::string summary(const CliRun& r) {
    return "exit " + std::to_string(r.exitCode) + "\nstdout:\n" + r.out + "stderr:\n" + r.err;
  }

  fs::path m_dir;
  std::set<std::string> m_inputs;
};

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST_P(OneRoute, TheScenesOwnOutputPathsAreHonouredExactly) {
  const CliRun r = run({"render", "still.yaml"});
  ASSERT_EQ(r.exitCode, 0) << summary(r);
  EXPECT_EQ(added(), (std::set<std::string>{"out/", "out/still.exr", "out/still.png"}));
  // The single-frame summary, the same for every kind.
  EXPECT_TRUE(contains(r.err, "voxsurf: still.yaml 32x24 in ")) << r.err;
  EXPECT_TRUE(contains(r.err, "volume samples")) << r.err;
  EXPECT_TRUE(contains(r.err, "wrote out/still.exr and out/still.png")) << r.err;
  EXPECT_FALSE(contains(r.err, "time step")) << r.err;
}

TEST_P(OneRoute, DefaultOutputOfAStillHasNoFrameNumber) {
  test::writeFile(m_dir / "plain.yaml", std::string(GetParam().volumeKey) + "\n" + kLook);
  m_inputs = listTree(m_dir);
  const CliRun r = run({"render", "plain.yaml"});
  ASSERT_EQ(r.exitCode, 0) << summary(r);
  EXPECT_EQ(added(), (std::set<std::string>{"out/", "out/plain.exr"}));
}

TEST_P(OneRoute, NoWriteAndRepeatRenderWithoutWriting) {
  const CliRun r = run({"render", "still.yaml", "--no-write", "--repeat", "3"});
  ASSERT_EQ(r.exitCode, 0) << summary(r);
  EXPECT_EQ(added(), std::set<std::string>{});
  EXPECT_TRUE(contains(r.err, "(median of 3, min ")) << r.err;
  EXPECT_FALSE(contains(r.err, "wrote")) << r.err;
}

TEST_P(OneRoute, OutMovesThePreviewAndPngOrNoPngOverrideIt) {
  CliRun r = run({"render", "still.yaml", "--out", "a/x.exr"});
  ASSERT_EQ(r.exitCode, 0) << summary(r);
  EXPECT_EQ(added(), (std::set<std::string>{"a/", "a/x.exr", "a/x.png"}));
  r = run({"render", "still.yaml", "--out", "b/y.exr", "--png", "c/z.png"});
  ASSERT_EQ(r.exitCode, 0) << summary(r);
  EXPECT_TRUE(added().count("b/y.exr") && added().count("c/z.png") && !added().count("b/y.png"));
  r = run({"render", "still.yaml", "--out", "d/w.exr", "--no-png"});
  ASSERT_EQ(r.exitCode, 0) << summary(r);
  EXPECT_TRUE(added().count("d/w.exr") && !added().count("d/w.png"));
  EXPECT_FALSE(added().count("out/")) << "the scene's own output directory was written";
  r = run({"render", "still.yaml", "--png", "e.png", "--no-png"});
  EXPECT_EQ(r.exitCode, 2) << summary(r);
  EXPECT_TRUE(contains(r.err, "--png and --no-png")) << r.err;
}

TEST_P(OneRoute, EveryImageCarriesTheStandardAttributes) {
  const CliRun r = run({"render", "still.yaml", "--size", "16x8", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << summary(r);
  EXPECT_EQ(r.err, "");
  Imf::InputFile in((m_dir / "out/still.exr").c_str());
  const Imf::Header& h = in.header();
  EXPECT_TRUE(Imf::hasWorldToCamera(h));
  EXPECT_TRUE(Imf::hasWorldToNDC(h));
  EXPECT_TRUE(Imf::hasFramesPerSecond(h));
  EXPECT_NE(h.findTypedAttribute<Imf::IntAttribute>("voxsurf:frame"), nullptr);
  const Imath::Box2i dw = h.dataWindow();
  EXPECT_EQ(dw.max.x - dw.min.x + 1, 16);
  EXPECT_EQ(dw.max.y - dw.min.y + 1, 8);
}

TEST_P(OneRoute, StepIndexAndThreadsMeanTheSameEverywhere) {
  ASSERT_EQ(run({"render", "still.yaml", "--out", "ref.exr", "--no-png", "--threads", "2"}).exitCode, 0);
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--threads", "1"}, {"--index", "none"}, {"--index", "minmax"}}) {
    std::vector<std::string> args = {"render", "still.yaml", "--out", "alt.exr", "--no-png"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliRun r = run(args);
    ASSERT_EQ(r.exitCode, 0) << summary(r);
    const Image a = readExr(m_dir / "ref.exr").image, b = readExr(m_dir / "alt.exr").image;
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Rgba)), 0)
        << extra[0] << " " << extra[1] << " changed the image";
  }
  const CliRun r = run({"render", "still.yaml", "--no-write", "--step", "0.0625"});
  ASSERT_EQ(r.exitCode, 0) << summary(r);
  EXPECT_TRUE(contains(r.err, "step 0.0625\n")) << r.err;
}

TEST_P(OneRoute, InfoHonoursTheRenderFlags) {
  const CliRun r = run({"info", "still.yaml", "--size", "100x50", "--out", "o/q.exr"});
  ASSERT_EQ(r.exitCode, 0) << summary(r);
  EXPECT_TRUE(contains(r.out, "mono, 100x50\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "volume steps needed: 1 of 1\n")) << r.out;
  EXPECT_TRUE(contains(r.out, " (1 resident step(s) of ~")) << r.out;
  EXPECT_TRUE(contains(r.out, "o/q.exr")) << r.out;
  EXPECT_EQ(added(), std::set<std::string>{});
}

TEST_P(OneRoute, AVolumeErrorNamesTheKeyAndNoTimeStep) {
  test::writeFile(m_dir / "bad.yaml", std::string(GetParam().volumeKey) + "\n" + kLook);
  // Break the data file the scene names, keeping its name.
  const std::string file = std::string(GetParam().volumeKey).find("vdb") != std::string::npos ? "grid.vdb"
                           : std::string(GetParam().volumeKey).find("vtr") != std::string::npos ||
                                   std::string(GetParam().volumeKey).find("pvd") != std::string::npos
                               ? "grid.vtr"
                               : "grid.vtk";
  test::writeFile(m_dir / file, "garbage\n");
  m_inputs = listTree(m_dir);
  const CliRun r = run({"render", "bad.yaml"});
  EXPECT_EQ(r.exitCode, 2) << summary(r);
  EXPECT_EQ(r.err.rfind("voxsurf: bad.yaml:1:", 0), 0u) << r.err;
  EXPECT_FALSE(contains(r.err, "time step")) << r.err;
}

INSTANTIATE_TEST_SUITE_P(EveryVolumeKind, OneRoute,
                         ::testing::Values(Kind{"vtk", "volume: {file: grid.vtk}"},
                                           Kind{"vtr", "volume: {file: grid.vtr}"},
                                           Kind{"pvd", "volume: {pvd: one.pvd}"},
                                           Kind{"vdb", "volume: {file: grid.vdb}"}),
                         [](const ::testing::TestParamInfo<Kind>& i) { return std::string(i.param.name); });

// Multi-view stereo: the default (left) view's matrices as the standard attributes, and each
// view's own as <view>.worldToCamera / <view>.worldToNDC.
TEST(OneRouteStereo, AStereoFileCarriesBothEyesMatrices) {
  const fs::path dir = test::testDir();
  test::writeFile(dir / "grid.vtk", legacyVtk());
  test::writeFile(dir / "stereo.yaml", std::string("volume: {file: grid.vtk}\n") + kLook +
                                           "stereo: {interaxial: 0.2, convergence: 5}\n");
  const CliRun r = test::runVoxsurf(dir, {"render", "stereo.yaml", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Imf::InputFile in((dir / "out/stereo.exr").c_str());
  const Imf::Header& h = in.header();
  const auto* left = h.findTypedAttribute<Imf::M44fAttribute>("left.worldToCamera");
  const auto* right = h.findTypedAttribute<Imf::M44fAttribute>("right.worldToCamera");
  const auto* leftNdc = h.findTypedAttribute<Imf::M44fAttribute>("left.worldToNDC");
  const auto* rightNdc = h.findTypedAttribute<Imf::M44fAttribute>("right.worldToNDC");
  ASSERT_TRUE(left && right && leftNdc && rightNdc);
  ASSERT_TRUE(Imf::hasWorldToCamera(h));
  EXPECT_EQ(Imf::worldToCamera(h), left->value());
  EXPECT_NE(left->value(), right->value());
  // The eyes differ by the interaxial along the camera's x axis only: translation row 3.
  const Imath::M44f& L = left->value();
  const Imath::M44f& R = right->value();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_FLOAT_EQ(L[i][j], R[i][j]) << i << "," << j;
  EXPECT_NEAR(std::fabs(L[3][0] - R[3][0]), 0.2, 1e-5);
}

}  // namespace
}  // namespace voxsurf
