// End-to-end tests of the voxsurf command: the real binary on scenes and data written by the
// test, checking the exit code, the exact message and what is on disk afterwards.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "cli/CliRunner.h"
#include "imageio/ExrReader.h"

#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>

namespace voxsurf {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::listTree;
using test::readFile;
using test::runSummary;
using test::sameBits;
using test::writeFile;

/// 3x3x3 ASCII rectilinear grid, non-uniform: x {0, 0.5, 2}, y {0, 1, 2}, z {0, 1, 1.5}; node
/// (i, j, k) holds (i + 3j + 9k) / 26, so values run from 0 to 1.
std::string gridVtk(const std::string& xCoordinates = "0 0.5 2") {
  std::string values;
  for (int n = 0; n < 27; ++n) values += std::to_string(double(n) / 26.0) + (n % 9 == 8 ? "\n" : " ");
  return "# vtk DataFile Version 3.0\n"
         "voxsurf cli test grid\n"
         "ASCII\n"
         "DATASET RECTILINEAR_GRID\n"
         "DIMENSIONS 3 3 3\n"
         "X_COORDINATES 3 float\n" +
         xCoordinates +
         "\n"
         "Y_COORDINATES 3 float\n0 1 2\n"
         "Z_COORDINATES 3 float\n0 1 1.5\n"
         "POINT_DATA 27\n"
         "SCALARS density float 1\n"
         "LOOKUP_TABLE default\n" +
         values;
}

/// Closed cube [0.5, 1.5] x [0.5, 1.5] x [0.25, 1.25] as six quads, counter-clockwise seen
/// from outside: a solid inside the volume.
const char* const kCubeObj =
    "# closed cube, quads\n"
    "v 0.5 0.5 0.25\nv 1.5 0.5 0.25\nv 1.5 1.5 0.25\nv 0.5 1.5 0.25\n"
    "v 0.5 0.5 1.25\nv 1.5 0.5 1.25\nv 1.5 1.5 1.25\nv 0.5 1.5 1.25\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 1 5 8 4\nf 2 3 7 6\n";

/// Lines 1-11 of every scene; tests append lines 12 onwards, so error locations are known.
const char* const kScenePrefix =
    "volume:\n"
    "  file: grid.vtk\n"
    "transfer_function:\n"
    "  points:\n"
    "    - {value: 0, color: [0, 0, 1], opacity: 0.2}\n"
    "    - {value: 1, color: [1, 0.5, 0], opacity: 0.8}\n"
    "materials:\n"
    "  steel: {color: [0.7, 0.7, 0.75]}\n"
    "meshes:\n"
    "  - {file: cube.obj, material: steel}\n"
    "camera: {position: [1, -5, 0.75], look_at: [1, 1, 0.75]}\n";

/// The valid scene: 64x48, small tiles so several threads share the image.
const std::string kGoodScene = std::string(kScenePrefix) +
                               "image: {width: 64, height: 48}\n"
                               "render: {tile_size: 8}\n"
                               "output: {exr: out/scene.exr}\n";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the scene text";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// A fresh working directory per test (test::workDir()), holding the
/// grid, the cube and the valid scene; the captured output goes beside it.
class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = test::workDir();
    writeFile(m_dir / "grid.vtk", gridVtk());
    writeFile(m_dir / "cube.obj", kCubeObj);
    writeFile(m_dir / "scene.yaml", kGoodScene);
  }

  CliRun run(const std::vector<std::string>& args) const { return test::runVoxsurf(m_dir, args); }

  /// Writes `yaml` as bad.yaml, runs it and expects exit 2 with exactly `message` on stderr and
  /// nothing written: the directory holds only the inputs.
  void expectSceneError(const std::string& yaml, const std::string& message) const {
    writeFile(m_dir / "bad.yaml", yaml);
    const CliRun r = run({"render", "bad.yaml"});
    EXPECT_EQ(r.exitCode, 2) << runSummary(r);
    EXPECT_EQ(r.err, "voxsurf: " + message + "\n");
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(listTree(m_dir), (std::set<std::string>{"bad.yaml", "cube.obj", "grid.vtk", "scene.yaml"}));
  }

  /// Runs the valid scene with `args` appended and expects exit 2 with exactly `message`.
  void expectUsageError(const std::vector<std::string>& args, const std::string& message) const {
    std::vector<std::string> all{"render", "scene.yaml"};
    all.insert(all.end(), args.begin(), args.end());
    const CliRun r = run(all);
    EXPECT_EQ(r.exitCode, 2) << runSummary(r);
    EXPECT_EQ(r.err, "voxsurf: " + message + "\n");
    EXPECT_EQ(listTree(m_dir), inputs());
  }

  static std::set<std::string> inputs() { return {"cube.obj", "grid.vtk", "scene.yaml"}; }
  static std::set<std::string> inputsAnd(std::initializer_list<std::string> more) {
    std::set<std::string> s = inputs();
    s.insert(more);
    return s;
  }

  fs::path m_dir;
};

// --- help, version, no command ---------------------------------------------------------------

TEST_F(Cli, HelpPrintsUsageOnStdout) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"--help"}, {"-h"}, {"help"}, {"render", "--help"}, {"render", "scene.yaml", "-h"}}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.exitCode, 0) << args[0] << "\n" << runSummary(r);
    EXPECT_EQ(r.out.rfind("voxsurf - unified voxel/polygon ray caster", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("Usage:\n  voxsurf render SCENE.yaml [options]\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--threads N"), std::string::npos);
    EXPECT_NE(
        r.out.find("Exit codes (docs/farms.md): permanent 1 internal error, 2 bad scene, arguments or input "
                   "data;\n3 verify found incomplete frames; transient (retry with --resume) 74 an output "
                   "could not be\nwritten, 75 out of memory, 130 interrupted (SIGINT), 143 terminated "
                   "(SIGTERM)."),
        std::string::npos)
        << r.out;
    EXPECT_EQ(r.err, "");
  }
  EXPECT_EQ(listTree(m_dir), inputs());
}

TEST_F(Cli, VersionMatchesTheProjectVersion) {
  const CliRun r = run({"--version"});
  EXPECT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_EQ(r.out, "voxsurf " VOXSURF_VERSION "\n");
  EXPECT_EQ(r.err, "");
}

TEST_F(Cli, NoArgumentsIsAUsageErrorWithAHint) {
  const CliRun r = run({});
  EXPECT_EQ(r.exitCode, 2) << runSummary(r);
  EXPECT_EQ(r.err, "voxsurf: no command given; try 'voxsurf render SCENE.yaml' or 'voxsurf --help'\n");
  EXPECT_EQ(r.out, "");
}

TEST_F(Cli, UnknownCommandIsAUsageErrorWithAHint) {
  const CliRun r = run({"draw", "scene.yaml"});
  EXPECT_EQ(r.exitCode, 2) << runSummary(r);
  EXPECT_EQ(
      r.err,
      "voxsurf: unknown command 'draw'; the commands are 'render', 'info', 'verify', 'submit', 'preview' "
      "and 'movie' (see --help)\n");
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(listTree(m_dir), inputs());
}

// --- successful renders ----------------------------------------------------------------------

TEST_F(Cli, RendersTheSceneToItsExr) {
  const CliRun r = run({"render", "scene.yaml"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("voxsurf: scene.yaml 64x48 in ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("12 triangles (0 degenerate skipped)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("3072 rays"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\n  wrote out/scene.exr\n"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_EQ(listTree(m_dir), inputsAnd({"out/", "out/scene.exr"}));

  const ExrReadResult exr = readExr(m_dir / "out/scene.exr");
  ASSERT_EQ(exr.image.width, 64);
  ASSERT_EQ(exr.image.height, 48);
  EXPECT_TRUE(exr.hasDepth);
  // The cube fills the middle of the view; the corners see past the volume's box.
  EXPECT_EQ(exr.image.at(32, 24).a, 1.0f);
  EXPECT_EQ(exr.image.at(0, 0).a, 0.0f);
  EXPECT_EQ(exr.image.at(63, 47).a, 0.0f);
  int covered = 0;
  for (const Rgba& p : exr.image.pixels) covered += p.a > 0;
  EXPECT_GT(covered, 0);
  EXPECT_LT(covered, 64 * 48);
}

TEST_F(Cli, DefaultOutputIsOutSceneStemBesideTheScene) {
  writeFile(m_dir / "scenes/booth.yaml",
            replaced(replaced(replaced(kGoodScene, "output: {exr: out/scene.exr}\n", ""), "grid.vtk",
                              "../grid.vtk"),
                     "cube.obj", "../cube.obj"));
  const CliRun r = run({"render", "scenes/booth.yaml", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(listTree(m_dir),
            inputsAnd({"scenes/", "scenes/booth.yaml", "scenes/out/", "scenes/out/booth.exr"}));
  EXPECT_EQ(readExr(m_dir / "scenes/out/booth.exr").image.width, 64);
}

/// Width and height from a PNG's IHDR chunk (big-endian at bytes 16..23); 0x0 if not a PNG.
std::pair<std::uint32_t, std::uint32_t> pngSize(const std::string& bytes) {
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || bytes.compare(12, 4, "IHDR") != 0)
    return {0, 0};
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | std::uint8_t(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

TEST_F(Cli, WritesThePngSetInTheScene) {
  writeFile(m_dir / "scene.yaml", replaced(kGoodScene, "output: {exr: out/scene.exr}",
                                           "output: {exr: out/scene.exr, png: out/scene.png}"));
  const CliRun r = run({"render", "scene.yaml"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_NE(r.err.find("\n  wrote out/scene.exr and out/scene.png\n"), std::string::npos) << r.err;
  EXPECT_EQ(listTree(m_dir), inputsAnd({"out/", "out/scene.exr", "out/scene.png"}));
  EXPECT_EQ(pngSize(readFile(m_dir / "out/scene.png")), std::make_pair(64u, 48u));
}

TEST_F(Cli, PngFlagWritesAPreview) {
  const CliRun r = run({"render", "scene.yaml", "--png", "preview/p.png", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(listTree(m_dir), inputsAnd({"out/", "out/scene.exr", "preview/", "preview/p.png"}));
  EXPECT_EQ(pngSize(readFile(m_dir / "preview/p.png")), std::make_pair(64u, 48u));
}

TEST_F(Cli, OutFlagOverridesTheExrPath) {
  const CliRun r = run({"render", "scene.yaml", "--out", "elsewhere/custom.exr"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_NE(r.err.find("\n  wrote elsewhere/custom.exr\n"), std::string::npos) << r.err;
  EXPECT_EQ(listTree(m_dir), inputsAnd({"elsewhere/", "elsewhere/custom.exr"}));
  EXPECT_EQ(readExr(m_dir / "elsewhere/custom.exr").image.height, 48);
}

TEST_F(Cli, SizeFlagOverridesTheImageSize) {
  const CliRun r = run({"render", "scene.yaml", "--size", "32x24", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  const ExrReadResult exr = readExr(m_dir / "out/scene.exr");
  EXPECT_EQ(exr.image.width, 32);
  EXPECT_EQ(exr.image.height, 24);
  EXPECT_EQ(exr.image.at(16, 12).a, 1.0f);
}

TEST_F(Cli, ThreadCountDoesNotChangeTheImage) {
  ASSERT_EQ(run({"render", "scene.yaml", "--threads", "1", "--out", "t1.exr", "--quiet"}).exitCode, 0);
  ASSERT_EQ(run({"render", "scene.yaml", "--threads", "2", "--out", "t2.exr", "--quiet"}).exitCode, 0);
  EXPECT_EQ(listTree(m_dir), inputsAnd({"t1.exr", "t2.exr"}));
  EXPECT_TRUE(sameBits(readExr(m_dir / "t1.exr").image, readExr(m_dir / "t2.exr").image));
}

TEST_F(Cli, IndexKindDoesNotChangeTheImage) {
  for (const char* kind : {"none", "minmax", "exact"}) {
    const CliRun r = run({"render", "scene.yaml", "--index", kind, "--out", std::string(kind) + ".exr"});
    ASSERT_EQ(r.exitCode, 0) << runSummary(r);
    EXPECT_NE(r.err.find(std::string("index ") + kind + " over 2x2x2 cells"), std::string::npos) << r.err;
  }
  EXPECT_EQ(listTree(m_dir), inputsAnd({"none.exr", "minmax.exr", "exact.exr"}));
  const Image none = readExr(m_dir / "none.exr").image;
  EXPECT_TRUE(sameBits(none, readExr(m_dir / "minmax.exr").image));
  EXPECT_TRUE(sameBits(none, readExr(m_dir / "exact.exr").image));
}

TEST_F(Cli, NoWriteRendersWithoutWritingFiles) {
  const CliRun r = run({"render", "scene.yaml", "--no-write", "--repeat", "3"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_NE(r.err.find("(median of 3, min "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("wrote"), std::string::npos) << r.err;
  EXPECT_EQ(listTree(m_dir), inputs());
}

// --- scene errors: exit 2, file:line:col, nothing written -------------------------------------

TEST_F(Cli, UnknownKeySuggestsTheClosest) {
  expectSceneError(std::string(kScenePrefix) + "image: {width: 64, height: 48}\nrender: {stpe: 0.1}\n",
                   "bad.yaml:13:10: unknown key 'stpe' in 'render'; did you mean 'step'?");
}

TEST_F(Cli, WrongTypeNamesTheAcceptedRange) {
  expectSceneError(std::string(kScenePrefix) + "image: {width: 64, height: 48}\nrender: {step: abc}\n",
                   "bad.yaml:13:16: render.step must be a number >= 0, got 'abc'");
}

TEST_F(Cli, OutOfRangeValueNamesTheRange) {
  expectSceneError(std::string(kScenePrefix) + "image: {width: 0, height: 48}\n",
                   "bad.yaml:12:16: image.width must be an integer in 1..16384, got '0'");
}

TEST_F(Cli, MissingVolumeFile) {
  expectSceneError(replaced(kGoodScene, "file: grid.vtk", "file: nowhere.vtk"),
                   "bad.yaml:2:9: volume.file: file not found: 'nowhere.vtk' (relative paths are resolved "
                   "against the scene file's directory)");
}

TEST_F(Cli, MissingMeshFile) {
  expectSceneError(
      replaced(kGoodScene, "file: cube.obj", "file: nocube.obj"),
      "bad.yaml:10:12: meshes[0].file: file not found: 'nocube.obj' (relative paths are resolved "
      "against the scene file's directory)");
}

TEST_F(Cli, MalformedVtkNonIncreasingCoordinates) {
  writeFile(m_dir / "grid.vtk", gridVtk("0 2 1"));
  expectSceneError(kGoodScene,
                   "bad.yaml:2:9: volume.file: grid.vtk: line 6: X_COORDINATES are not strictly increasing: "
                   "x[2] = 1 is not greater than x[1] = 2; node coordinates must increase along each axis");
}

TEST_F(Cli, UnknownMaterialSuggestsTheClosest) {
  expectSceneError(replaced(kGoodScene, "material: steel", "material: steal"),
                   "bad.yaml:10:32: meshes[0].material: unknown material 'steal'; did you mean 'steel'? "
                   "(defined: steel)");
}

TEST_F(Cli, YamlSyntaxError) {
  expectSceneError(replaced(kGoodScene, "look_at: [1, 1, 0.75]}", "look_at: [1, 1, 0.75]"),
                   "bad.yaml:12:1: YAML syntax error: end of map flow not found");
}

TEST_F(Cli, SceneThatDoesNotExist) {
  const CliRun r = run({"render", "missing.yaml"});
  EXPECT_EQ(r.exitCode, 2) << runSummary(r);
  EXPECT_EQ(r.err, "voxsurf: cannot open scene file 'missing.yaml'\n");
  EXPECT_EQ(listTree(m_dir), inputs());
}

TEST_F(Cli, SceneErrorLeavesAPreviousExrUntouched) {
  ASSERT_EQ(run({"render", "scene.yaml", "--quiet"}).exitCode, 0);
  const std::string before = readFile(m_dir / "out/scene.exr");
  ASSERT_FALSE(before.empty());
  writeFile(m_dir / "scene.yaml", replaced(kGoodScene, "tile_size: 8", "tile_size: 8, stpe: 0.1"));
  const CliRun r = run({"render", "scene.yaml"});
  EXPECT_EQ(r.exitCode, 2) << runSummary(r);
  EXPECT_EQ(r.err, "voxsurf: scene.yaml:13:24: unknown key 'stpe' in 'render'; did you mean 'step'?\n");
  EXPECT_TRUE(readFile(m_dir / "out/scene.exr") == before) << "the previous EXR was changed";
  EXPECT_EQ(listTree(m_dir), inputsAnd({"out/", "out/scene.exr"}));
}

// --- bad arguments: exit 2, nothing written ---------------------------------------------------

TEST_F(Cli, OutMustEndInExr) {
  expectUsageError({"--out", "image.png"}, "output path 'image.png' must end in .exr");
  expectUsageError({"--out", "out/dir.exr/"}, "output path 'out/dir.exr/' must end in .exr");
}

TEST_F(Cli, SceneOutputMustEndInExr) {
  writeFile(m_dir / "scene.yaml", replaced(kGoodScene, "exr: out/scene.exr", "exr: out/scene.png"));
  const CliRun r = run({"render", "scene.yaml"});
  EXPECT_EQ(r.exitCode, 2) << runSummary(r);
  EXPECT_NE(r.err.find("scene.yaml:14:15: output.exr must be a path ending in .exr, got 'out/scene.png'"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(listTree(m_dir), inputs());
}

TEST_F(Cli, BadFlagValues) {
  expectUsageError({"--threads", "-1"}, "--threads must be 0 (all cores) to 4096");
  expectUsageError({"--threads", "65537"}, "--threads must be 0 (all cores) to 4096");  // oneTBB crashed
  expectUsageError({"--threads", "1.5"}, "--threads expects a number, got '1.5'");
  expectUsageError({"--threads"}, "--threads needs a value");
  expectUsageError({"--step", "abc"}, "--step expects a number, got 'abc'");
  expectUsageError({"--step", "-0.1"}, "--step must be a finite number >= 0, got '-0.1'");
  expectUsageError({"--step", "nan"}, "--step must be a finite number >= 0, got 'nan'");
  expectUsageError({"--step", "inf"}, "--step must be a finite number >= 0, got 'inf'");
  expectUsageError({"--size", "0x10"}, "--size must be between 1x1 and 16384x16384");
  expectUsageError({"--size", "16385x10"}, "--size must be between 1x1 and 16384x16384");
  expectUsageError({"--size", "64"}, "--size expects WxH, e.g. 1280x720");
  expectUsageError({"--index", "foo"}, "--index must be exact, minmax or none, got 'foo'");
  expectUsageError({"--repeat", "0"}, "--repeat must be >= 1");
  expectUsageError({"--bogus"}, "unknown option '--bogus' (see voxsurf --help)");
  expectUsageError({"other.yaml"},
                   "unexpected argument 'other.yaml': only one scene file is rendered per call");
  const CliRun r = run({"render", "--quiet"});
  EXPECT_EQ(r.exitCode, 2) << runSummary(r);
  EXPECT_EQ(r.err, "voxsurf: render needs a scene file: voxsurf render SCENE.yaml\n");
}

// --- error estimate and render-to-error -------------------------------------------------------

/// A double attribute of an EXR file; NaN when it is missing.
double exrDouble(const fs::path& file, const std::string& name) {
  Imf::InputFile in(file.c_str());
  const auto* a = in.header().findTypedAttribute<Imf::DoubleAttribute>(name);
  return a ? a->value() : std::nan("");
}

TEST_F(Cli, EveryImageCarriesItsErrorEstimate) {
  const CliRun r = run({"render", "scene.yaml"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_NE(r.err.find("\n  error estimate at step "), std::string::npos) << r.err;
  const fs::path exr = m_dir / "out/scene.exr";
  const double rmse = exrDouble(exr, "voxsurf:errorRMSE"), step = exrDouble(exr, "voxsurf:step");
  EXPECT_GT(rmse, 0);
  EXPECT_LT(rmse, 0.1);
  EXPECT_GE(exrDouble(exr, "voxsurf:errorMax"), rmse);
  EXPECT_GT(step, 0);
  EXPECT_NE(r.err.find("RMSE " +
                       [&] {
                         char buf[32];
                         std::snprintf(buf, sizeof buf, "%.3e", rmse);
                         return std::string(buf);
                       }()),
            std::string::npos)
      << "the summary prints the attribute's value: " << r.err;
}

TEST_F(Cli, ErrorEstimateOffWritesTheStepOnly) {
  writeFile(m_dir / "off.yaml",
            replaced(kGoodScene, "render: {tile_size: 8}", "render: {error_estimate: false}"));
  const CliRun r = run({"render", "off.yaml", "--out", "out/off.exr"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_NE(r.err.find("\n  error estimate: off (render.error_estimate: false)\n"), std::string::npos)
      << r.err;
  EXPECT_TRUE(std::isnan(exrDouble(m_dir / "out/off.exr", "voxsurf:errorRMSE")));
  EXPECT_GT(exrDouble(m_dir / "out/off.exr", "voxsurf:step"), 0);
}

TEST_F(Cli, TargetErrorFlagChoosesTheStepThatMeetsIt) {
  const CliRun coarse = run({"render", "scene.yaml", "--step", "0.2", "--out", "out/coarse.exr"});
  ASSERT_EQ(coarse.exitCode, 0) << runSummary(coarse);
  const double coarseError = exrDouble(m_dir / "out/coarse.exr", "voxsurf:errorRMSE");
  const double target = coarseError / 10;
  const CliRun r = run({"render", "scene.yaml", "--step", "0.2", "--target-error", std::to_string(target)});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_NE(r.err.find("\n  target error: step "), std::string::npos) << r.err;
  const fs::path exr = m_dir / "out/scene.exr";
  EXPECT_LE(exrDouble(exr, "voxsurf:errorRMSE"), target);
  EXPECT_LT(exrDouble(exr, "voxsurf:step"), 0.2);
  // The scene key does the same.
  writeFile(m_dir / "target.yaml",
            replaced(kGoodScene, "render: {tile_size: 8}",
                     "render: {step: 0.2, target_error: " + std::to_string(target) + "}"));
  const CliRun k = run({"render", "target.yaml", "--out", "out/target.exr"});
  ASSERT_EQ(k.exitCode, 0) << runSummary(k);
  EXPECT_EQ(exrDouble(m_dir / "out/target.exr", "voxsurf:step"), exrDouble(exr, "voxsurf:step"));
}

TEST_F(Cli, UnmeetableTargetErrorIsAMessage) {
  writeFile(m_dir / "tight.yaml",
            replaced(kGoodScene, "render: {tile_size: 8}", "render: {step: 0.1, sample_budget: 2}"));
  const CliRun r = run({"render", "tight.yaml", "--target-error", "1e-12"});
  EXPECT_EQ(r.exitCode, 2) << runSummary(r);
  EXPECT_NE(
      r.err.find("voxsurf: render.target_error 1e-12 (rmse) cannot be met within render.sample_budget 2: "),
      std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("raise render.target_error or render.sample_budget"), std::string::npos) << r.err;
  EXPECT_EQ(listTree(m_dir), inputsAnd({"tight.yaml"}));
}

TEST_F(Cli, ErrorKeysAndFlagAreChecked) {
  expectSceneError(
      std::string(kScenePrefix) + "image: {width: 64, height: 48}\nrender: {error_metric: mse}\n",
      "bad.yaml:13:24: render.error_metric must be one of rmse, max; got 'mse'; did you mean 'rmse'?");
  expectSceneError(std::string(kScenePrefix) + "image: {width: 64, height: 48}\nrender: {target_error: -1}\n",
                   "bad.yaml:13:24: render.target_error must be a number >= 0, got '-1'");
  expectSceneError(
      std::string(kScenePrefix) + "image: {width: 64, height: 48}\nrender: {step_choice: shots}\n",
      "bad.yaml:13:23: render.step_choice must be one of shot, frame; got 'shots'; did you mean 'shot'?");
}

TEST_F(Cli, TargetErrorFlagIsChecked) {
  expectUsageError({"--target-error", "-1"}, "--target-error must be a finite number >= 0, got '-1'");
  expectUsageError({"--target-error", "x"}, "--target-error expects a number, got 'x'");
}

// --- output failures: exit 74 (transient), the path in the message, nothing written ------------------------

TEST_F(Cli, ExrUnderARegularFileFailsWithThePath) {
  writeFile(m_dir / "blocker", "not a directory\n");
  for (const std::string out : {"blocker/x.exr", "blocker/sub/deeper/x.exr"}) {
    const CliRun r = run({"render", "scene.yaml", "--out", out});
    EXPECT_EQ(r.exitCode, 74) << runSummary(r);
    EXPECT_EQ(r.err, "voxsurf: error: cannot write '" + out +
                         "': 'blocker' is not a directory (transient: rerun with --resume)\n");
    EXPECT_EQ(listTree(m_dir), inputsAnd({"blocker"}));
  }
}

TEST_F(Cli, ExrPathThatIsADirectoryFails) {
  fs::create_directories(m_dir / "out/scene.exr");
  const CliRun r = run({"render", "scene.yaml", "--quiet"});
  EXPECT_EQ(r.exitCode, 74) << runSummary(r);
  EXPECT_EQ(
      r.err,
      "voxsurf: error: cannot write 'out/scene.exr': it is a directory (transient: rerun with --resume)\n");
  EXPECT_EQ(listTree(m_dir), inputsAnd({"out/", "out/scene.exr/"}));
}

TEST_F(Cli, UnwritablePngLeavesNoExrBehind) {
  writeFile(m_dir / "blocker", "not a directory\n");
  const CliRun r = run({"render", "scene.yaml", "--png", "blocker/p.png"});
  EXPECT_EQ(r.exitCode, 74) << runSummary(r);
  EXPECT_EQ(r.err,
            "voxsurf: error: cannot write 'blocker/p.png': 'blocker' is not a directory (transient: rerun "
            "with --resume)\n");
  EXPECT_EQ(listTree(m_dir), inputsAnd({"blocker"}));
}

TEST_F(Cli, OutputFailureLeavesAPreviousExrUntouched) {
  ASSERT_EQ(run({"render", "scene.yaml", "--quiet"}).exitCode, 0);
  const std::string before = readFile(m_dir / "out/scene.exr");
  writeFile(m_dir / "blocker", "not a directory\n");
  const CliRun r = run({"render", "scene.yaml", "--size", "32x24", "--png", "blocker/p.png"});
  EXPECT_EQ(r.exitCode, 74) << runSummary(r);
  EXPECT_TRUE(readFile(m_dir / "out/scene.exr") == before) << "the previous EXR was changed";
  EXPECT_EQ(listTree(m_dir), inputsAnd({"blocker", "out/", "out/scene.exr"}));
}

TEST_F(Cli, ReadOnlyOutputDirectoryFails) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  fs::create_directories(m_dir / "ro");
  fs::permissions(m_dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  const CliRun r = run({"render", "scene.yaml", "--out", "ro/x.exr"});
  fs::permissions(m_dir / "ro", fs::perms::owner_all);
  EXPECT_EQ(r.exitCode, 74) << runSummary(r);
  EXPECT_EQ(r.err,
            "voxsurf: error: cannot write 'ro/x.exr': directory 'ro' is not writable (Permission denied) "
            "(transient: rerun with --resume)\n");
  EXPECT_EQ(listTree(m_dir), inputsAnd({"ro/"}));
}

}  // namespace
}  // namespace voxsurf
