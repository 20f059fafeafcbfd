// End-to-end tests of the animation path of the voxsurf command: the real binary on a scene with
// a 10-step VTK sequence, a keyframed cube and a camera path, all written by the test. Frame
// lists, EXR attributes, stereo views, `info`, --resume after SIGKILL, SIGINT, chunks and argument
// errors, each checked against exact expectations and what is on disk afterwards.
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cli/CliRunner.h"
#include "imageio/ExrReader.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;
using test::BackgroundRun;
using test::CliRun;
using test::contains;
using test::finalExrs;
using test::listTree;
using test::readFile;
using test::runSummary;
using test::sameBits;
using test::ScopedEnv;
using test::writeFile;

/// Step `step` of the sequence: the 3x3x3 grid x {0, 0.5, 2}, y {0, 1, 2}, z {0, 1, 1.5} with
/// node n (x fastest) holding (n / 26) (0.5 + 0.05 step), so every step looks different.
std::string stepVtk(int step) {
  std::string values;
  for (int n = 0; n < 27; ++n)
    values += std::to_string(double(n) / 26.0 * (0.5 + 0.05 * step)) + (n % 9 == 8 ? "\n" : " ");
  return "# vtk DataFile Version 3.0\n"
         "voxsurf pipeline cli test step\n"
         "ASCII\n"
         "DATASET RECTILINEAR_GRID\n"
         "DIMENSIONS 3 3 3\n"
         "X_COORDINATES 3 float\n0 0.5 2\n"
         "Y_COORDINATES 3 float\n0 1 2\n"
         "Z_COORDINATES 3 float\n0 1 1.5\n"
         "POINT_DATA 27\n"
         "SCALARS density float 1\n"
         "LOOKUP_TABLE default\n" +
         values;
}

std::string stepName(int step) {
  char name[32];
  std::snprintf(name, sizeof name, "seq/d.%04d.vtk", step);
  return name;
}

const char* const kCubeObj =
    "v 0.5 0.5 0.25\nv 1.5 0.5 0.25\nv 1.5 1.5 0.25\nv 0.5 1.5 0.25\n"
    "v 0.5 0.5 1.25\nv 1.5 0.5 1.25\nv 1.5 1.5 1.25\nv 0.5 1.5 1.25\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 1 5 8 4\nf 2 3 7 6\n";

/// Step s is at 0.5 s scene time, i.e. frame 1 + 2 s at 4 fps; even frames blend two steps.
/// The cube moves on every frame 1..12, the camera on every frame 1..24.
const char* const kAnimatedScene =
    "animation: {fps: 4}\n"
    "volume:\n"
    "  sequence: seq/d.####.vtk\n"
    "  step_interval: 0.5\n"
    "  interpolation: linear\n"
    "transfer_function:\n"
    "  points:\n"
    "    - {value: 0, color: [0, 0, 1], opacity: 0.3}\n"
    "    - {value: 1, color: [1, 0.5, 0], opacity: 0.9}\n"
    "meshes:\n"
    "  - file: cube.obj\n"
    "    material: {color: [0.7, 0.7, 0.75], translucent: true}\n"
    "    keyframes:\n"
    "      - {frame: 1, translate: [0, 0, 0]}\n"
    "      - {frame: 12, translate: [0.4, 0, 0]}\n"
    "camera:\n"
    "  path:\n"
    "    keys:\n"
    "      - {frame: 1, position: [1, -5, 0.75], look_at: [1, 1, 0.75]}\n"
    "      - {frame: 24, position: [3, -4, 1.5], look_at: [1, 1, 0.75]}\n"
    "image: {width: 32, height: 24}\n"
    "render: {tile_size: 8}\n";

/// Arguments that make a frame take ~0.1 s on two cores (tiny sampling step, 64x48), so that
/// a signal can arrive while frames are still in flight.
const std::vector<std::string> kSlow = {"--size", "64x48", "--step", "0.0003"};

std::set<std::string> frameNames(const std::string& prefix, std::initializer_list<int> frames) {
  std::set<std::string> names;
  for (int f : frames) {
    char name[64];
    std::snprintf(name, sizeof name, "%s.%04d.exr", prefix.c_str(), f);
    names.insert(name);
  }
  return names;
}

std::set<std::string> frameRange(const std::string& prefix, int first, int last) {
  std::set<std::string> names;
  for (int f = first; f <= last; ++f) names.merge(frameNames(prefix, {f}));
  return names;
}

/// A fresh working directory per test (test::workDir()), holding the
/// ten steps, the cube and scene.yaml (output out/a.####.exr).
class PipelineCli : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = test::workDir();
    for (int s = 0; s < 10; ++s) writeFile(m_dir / stepName(s), stepVtk(s));
    writeFile(m_dir / "cube.obj", kCubeObj);
    writeScene("scene.yaml", "output: {exr: out/a.####.exr}\n");
  }

  void writeScene(const std::string& name, const std::string& extra) const {
    writeFile(m_dir / name, std::string(kAnimatedScene) + extra);
  }

  CliRun run(const std::vector<std::string>& args) const { return test::runVoxsurf(m_dir, args); }
  CliRun render(std::vector<std::string> args) const {
    args.insert(args.begin(), {"render", "scene.yaml"});
    return run(args);
  }

  std::set<std::string> inputs() const {
    std::set<std::string> s{"cube.obj", "scene.yaml", "seq/"};
    for (int i = 0; i < 10; ++i) s.insert(stepName(i));
    return s;
  }
  std::set<std::string> inputsAnd(const std::set<std::string>& more) const {
    std::set<std::string> s = inputs();
    s.insert(more.begin(), more.end());
    return s;
  }

  /// Runs the render and expects exit 2 with exactly `message` and nothing written.
  void expectUsageError(const std::vector<std::string>& args, const std::string& message) const {
    const CliRun r = render(args);
    EXPECT_EQ(r.exitCode, 2) << runSummary(r);
    EXPECT_EQ(r.err, "voxsurf: " + message + "\n");
    EXPECT_EQ(listTree(m_dir), inputs());
  }

  fs::path m_dir;
};

// --- frames and files ------------------------------------------------------------------------

TEST_F(PipelineCli, FrameListWritesExactlyTheseFilesEachAsRenderedAlone) {
  const CliRun r = render({"--frames", "1-6x2", "--out", "out/a.####.exr"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(contains(r.err, "voxsurf: frame 1 (1/3) rendered in ")) << r.err;
  EXPECT_TRUE(contains(r.err, "voxsurf: frame 3 (2/3) rendered in ")) << r.err;
  EXPECT_TRUE(contains(r.err, "voxsurf: frame 5 (3/3) rendered in ")) << r.err;
  // Frames 1, 3, 5 are exactly steps 0, 1, 2; the cube is at a new place in each.
  EXPECT_TRUE(contains(r.err, "; 3 volume loads, 3 index builds, ")) << r.err;
  EXPECT_EQ(listTree(m_dir), inputsAnd({"out/", "out/a.0001.exr", "out/a.0003.exr", "out/a.0005.exr"}));

  for (int f : {1, 3, 5}) {
    const CliRun alone = render({"--frames", std::to_string(f), "--out", "out/single.####.exr", "--quiet"});
    ASSERT_EQ(alone.exitCode, 0) << runSummary(alone);
    char name[32];
    std::snprintf(name, sizeof name, "%04d.exr", f);
    const Image single = readExr(m_dir / "out" / ("single." + std::string(name))).image;
    EXPECT_TRUE(sameBits(readExr(m_dir / "out" / ("a." + std::string(name))).image, single)) << "frame " << f;
  }
  EXPECT_FALSE(sameBits(readExr(m_dir / "out/a.0001.exr").image, readExr(m_dir / "out/a.0003.exr").image));
}

TEST_F(PipelineCli, SequentialWritesTheSameFilesAsTheGraph) {
  ASSERT_EQ(render({"--frames", "1-4", "--out", "graph/g.####.exr", "--quiet"}).exitCode, 0);
  const CliRun r = render({"--frames", "1-4", "--out", "sequential/s.####.exr", "--sequential"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_TRUE(contains(r.err, "sequential")) << r.err;
  for (int f = 1; f <= 4; ++f) {
    char g[32], s[32];
    std::snprintf(g, sizeof g, "graph/g.%04d.exr", f);
    std::snprintf(s, sizeof s, "sequential/s.%04d.exr", f);
    EXPECT_TRUE(readFile(m_dir / g) == readFile(m_dir / s)) << "frame " << f;
  }
}

TEST_F(PipelineCli, SequentialPrintsProgressLines) {
  const CliRun r = render({"--frames", "1-4", "--sequential"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  for (int f = 1; f <= 4; ++f)
    EXPECT_TRUE(contains(
        r.err, "voxsurf: frame " + std::to_string(f) + " (" + std::to_string(f) + "/4) rendered in "))
        << r.err;
}

// --- EXR attributes --------------------------------------------------------------------------

TEST_F(PipelineCli, ExrCarriesCameraFrameTimeAndStepAttributes) {
  const CliRun r = render({"--frames", "1,4", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_EQ(listTree(m_dir), inputsAnd({"out/", "out/a.0001.exr", "out/a.0004.exr"}));

  // Frame 1: the camera is at the first path key, looking 6 units along +y.
  {
    Imf::InputFile in((m_dir / "out/a.0001.exr").c_str());
    const Imf::Header& h = in.header();
    ASSERT_TRUE(Imf::hasWorldToCamera(h));
    ASSERT_TRUE(Imf::hasWorldToNDC(h));
    ASSERT_TRUE(Imf::hasFramesPerSecond(h));
    EXPECT_EQ(Imf::framesPerSecond(h), Imf::Rational(4, 1));
    const Imath::M44f w2c = Imf::worldToCamera(h);
    const Imath::V3f eye = Imath::V3f(1, -5, 0.75f) * w2c, target = Imath::V3f(1, 1, 0.75f) * w2c;
    EXPECT_NEAR(eye.length(), 0, 1e-5);
    EXPECT_NEAR(target.x, 0, 1e-5);
    EXPECT_NEAR(target.y, 0, 1e-5);
    EXPECT_NEAR(target.z, 6, 1e-5);
    // The look-at point projects to the image centre.
    const Imath::V3f ndc = Imath::V3f(1, 1, 0.75f) * Imf::worldToNDC(h);
    EXPECT_NEAR(ndc.x, 0.5, 1e-5);
    EXPECT_NEAR(ndc.y, 0.5, 1e-5);
    const auto* frame = h.findTypedAttribute<Imf::IntAttribute>("voxsurf:frame");
    const auto* time = h.findTypedAttribute<Imf::DoubleAttribute>("voxsurf:time");
    const auto* steps = h.findTypedAttribute<Imf::StringAttribute>("voxsurf:timeSteps");
    ASSERT_TRUE(frame && time && steps);
    EXPECT_EQ(frame->value(), 1);
    EXPECT_EQ(time->value(), 0.0);
    EXPECT_EQ(steps->value(), "0:1");
  }
  // Frame 4 is at 0.75 s, half-way between step 1 (0.5 s) and step 2 (1.0 s).
  {
    Imf::InputFile in((m_dir / "out/a.0004.exr").c_str());
    const Imf::Header& h = in.header();
    const auto* frame = h.findTypedAttribute<Imf::IntAttribute>("voxsurf:frame");
    const auto* time = h.findTypedAttribute<Imf::DoubleAttribute>("voxsurf:time");
    const auto* steps = h.findTypedAttribute<Imf::StringAttribute>("voxsurf:timeSteps");
    ASSERT_TRUE(frame && time && steps);
    EXPECT_EQ(frame->value(), 4);
    EXPECT_EQ(time->value(), 0.75);
    EXPECT_EQ(steps->value(), "1:0.5,2:0.5");
    EXPECT_TRUE(Imf::hasWorldToCamera(h));
    EXPECT_TRUE(Imf::hasWorldToNDC(h));
  }
}

// --- stereo ----------------------------------------------------------------------------------

TEST_F(PipelineCli, StereoMultiviewFileHoldsLeftAndRightViews) {
  writeScene("stereo.yaml", "stereo: {interaxial: 0.2}\noutput: {exr: out/s.####.exr}\n");
  const CliRun r = run({"render", "stereo.yaml", "--frames", "2", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_EQ(listTree(m_dir), inputsAnd({"stereo.yaml", "out/", "out/s.0002.exr"}));
  const ExrReadResult left = readExr(m_dir / "out/s.0002.exr", "left");
  const ExrReadResult right = readExr(m_dir / "out/s.0002.exr", "right");
  EXPECT_EQ(left.views, (std::vector<std::string>{"left", "right"}));
  EXPECT_EQ(left.view, "left");
  EXPECT_EQ(right.view, "right");
  EXPECT_EQ(left.image.width, 32);
  EXPECT_EQ(right.image.height, 24);
  EXPECT_FALSE(sameBits(left.image, right.image)) << "the two eyes should see different images";
}

// --- info ------------------------------------------------------------------------------------

/// A legacy VTK file whose header is right and whose data is not: only a load finds out.
const char* const kCorruptBody =
    "# vtk DataFile Version 3.0\ncorrupt\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 3 3\n";

// Every step file is corrupt past its header: `info` reads only the headers, so it succeeds, and
// it names exactly the steps the frames need.
TEST_F(PipelineCli, InfoPrintsThePlanAndLoadsNothing) {
  for (int s = 0; s < 10; ++s) writeFile(m_dir / stepName(s), kCorruptBody);
  const CliRun r = run({"info", "scene.yaml", "--frames", "3-5"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(contains(r.out, "frames: 3 (3 .. 5) at 4 fps, mono, 32x24\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "volume steps needed: 2 of 10\n")) << r.out;
  for (int s = 0; s < 10; ++s)
    EXPECT_EQ(contains(r.out, stepName(s)), s == 1 || s == 2) << "step " << s << "\n" << r.out;
  EXPECT_TRUE(contains(r.out, "out/a.0003.exr\n  out/a.0004.exr\n  out/a.0005.exr\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "files checked: 2 step and mesh files exist with readable headers\n")) << r.out;
  EXPECT_EQ(listTree(m_dir), inputs());

  // The same frames rendered do read the corrupt steps.
  const CliRun broken = render({"--frames", "3-5"});
  EXPECT_EQ(broken.exitCode, 2) << runSummary(broken);
  EXPECT_TRUE(contains(broken.err, "time step 1")) << broken.err;
}

// Only steps 1 and 2 are valid VTK: rendering frames 3-5 never touches the others.
TEST_F(PipelineCli, RenderLoadsOnlyTheStepsTheFramesNeed) {
  for (int s : {0, 3, 4, 5, 6, 7, 8, 9}) writeFile(m_dir / stepName(s), "corrupt\n");
  const CliRun r = render({"--frames", "3-5"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_TRUE(contains(r.err, "; 2 volume loads, ")) << r.err;
  EXPECT_EQ(listTree(m_dir), inputsAnd({"out/", "out/a.0003.exr", "out/a.0004.exr", "out/a.0005.exr"}));
}

// --- resume after a kill, interruption -------------------------------------------------------

TEST_F(PipelineCli, ResumeAfterAKilledRunGivesTheSameFilesAsAnUninterruptedRun) {
  std::vector<std::string> args{"render", "scene.yaml", "--frames", "1-12"};
  args.insert(args.end(), kSlow.begin(), kSlow.end());
  const auto withOut = [&](const std::string& out, std::initializer_list<std::string> more) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--out", out});
    a.insert(a.end(), more);
    return a;
  };
  const CliRun reference = run(withOut("ref/k.####.exr", {"--quiet"}));
  ASSERT_EQ(reference.exitCode, 0) << runSummary(reference);
  ASSERT_EQ(finalExrs(m_dir / "ref"), frameRange("k", 1, 12));

  BackgroundRun killed(m_dir, withOut("out/k.####.exr", {}));
  ASSERT_TRUE(killed.started());
  ASSERT_TRUE(killed.waitForOutputs(m_dir / "out", 2, 60)) << killed.wait().err;
  killed.signal(SIGKILL);
  EXPECT_EQ(killed.wait().exitCode, 128 + SIGKILL);

  // Whatever has a final name is a complete frame; anything else is a temporary.
  const std::set<std::string> survivors = finalExrs(m_dir / "out");
  ASSERT_GE(survivors.size(), 2u);
  ASSERT_LT(survivors.size(), 12u) << "the run finished before it was killed; the test needs slower frames";
  for (const auto& e : fs::directory_iterator(m_dir / "out")) {
    const std::string name = e.path().filename().string();
    if (survivors.count(name) == 0) {
      EXPECT_TRUE(contains(name, ".exr.tmp-")) << "unexpected file " << name;
      continue;
    }
    const ExrReadResult exr = readExr(e.path());
    EXPECT_EQ(exr.image.width, 64) << name;
    EXPECT_EQ(exr.image.height, 48) << name;
    EXPECT_EQ(readFile(e.path()), readFile(m_dir / "ref" / name)) << name;
  }

  const CliRun resumed = run(withOut("out/k.####.exr", {"--resume"}));
  ASSERT_EQ(resumed.exitCode, 0) << runSummary(resumed);
  EXPECT_TRUE(contains(resumed.err, "voxsurf: --resume: " + std::to_string(survivors.size()) +
                                        " of 12 frames already complete\n"))
      << resumed.err;
  ASSERT_EQ(finalExrs(m_dir / "out"), frameRange("k", 1, 12));
  for (const std::string& name : frameRange("k", 1, 12))
    EXPECT_TRUE(readFile(m_dir / "out" / name) == readFile(m_dir / "ref" / name)) << name << " differs";
}

TEST_F(PipelineCli, ResumeWithEverythingDoneRendersNothing) {
  ASSERT_EQ(render({"--frames", "1-3", "--quiet"}).exitCode, 0);
  const std::string before = readFile(m_dir / "out/a.0002.exr");
  const CliRun r = render({"--frames", "1-3", "--resume"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_EQ(r.err, "voxsurf: --resume: 3 of 3 frames already complete\n");
  EXPECT_TRUE(readFile(m_dir / "out/a.0002.exr") == before);
}

/// Starts a slow 24-frame render, sends SIGINT once the first frame is on disk and returns the
/// finished run.
CliRun interruptAfterFirstFrame(const fs::path& dir, std::vector<std::string> extra) {
  std::vector<std::string> args{"render", "scene.yaml", "--frames", "1-24"};
  args.insert(args.end(), kSlow.begin(), kSlow.end());
  args.insert(args.end(), extra.begin(), extra.end());
  BackgroundRun run(dir, args);
  EXPECT_TRUE(run.started());
  EXPECT_TRUE(run.waitForOutputs(dir / "out", 1, 60));
  run.signal(SIGINT);
  return run.wait();
}

TEST_F(PipelineCli, SigintStopsAfterTheFramesInFlightWithExit130) {
  const CliRun r = interruptAfterFirstFrame(m_dir, {});
  EXPECT_EQ(r.exitCode, 130) << runSummary(r);
  const std::set<std::string> written = finalExrs(m_dir / "out");
  ASSERT_GE(written.size(), 1u);
  ASSERT_LT(written.size(), 24u) << "SIGINT did not stop the render\n" << r.err;
  // The frames written are a prefix of the plan, every one complete, and no temporary is left.
  EXPECT_EQ(written, frameRange("a", 1, int(written.size())));
  EXPECT_EQ(listTree(m_dir / "out").size(), written.size()) << "temporaries left behind";
  for (const std::string& name : written) {
    const ExrReadResult exr = readExr(m_dir / "out" / name);
    EXPECT_EQ(exr.image.width, 64) << name;
    EXPECT_EQ(exr.image.height, 48) << name;
  }
  const std::string message = "voxsurf: interrupted: " + std::to_string(written.size()) +
                              " of 24 frames written; rerun with --resume to finish\n";
  EXPECT_TRUE(r.err.size() >= message.size() &&
              r.err.compare(r.err.size() - message.size(), message.size(), message) == 0)
      << r.err;
  EXPECT_TRUE(contains(r.err, "voxsurf: frame 1 (1/24) rendered in ")) << r.err;
}

TEST_F(PipelineCli, SigintStopsASequentialRender) {
  const CliRun r = interruptAfterFirstFrame(m_dir, {"--sequential"});
  EXPECT_EQ(r.exitCode, 130) << runSummary(r);
  const std::set<std::string> written = finalExrs(m_dir / "out");
  ASSERT_GE(written.size(), 1u);
  EXPECT_LT(written.size(), 24u) << "SIGINT did not stop the render\n" << r.err;
  EXPECT_TRUE(
      contains(r.err, "voxsurf: interrupted: " + std::to_string(written.size()) + " of 24 frames written"))
      << r.err;
}

// --- chunks ----------------------------------------------------------------------------------

TEST_F(PipelineCli, ChunkRendersExactlyItsThird) {
  const CliRun r = render({"--frames", "1-10", "--chunk", "2/3", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_EQ(finalExrs(m_dir / "out"), frameNames("a", {5, 6, 7}));
}

TEST_F(PipelineCli, SlurmChunkTakesItsIndexFromTheEnvironment) {
  const ScopedEnv env("SLURM_ARRAY_TASK_ID", "3");
  const CliRun r = render({"--frames", "1-10", "--chunk", "slurm/3", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_EQ(finalExrs(m_dir / "out"), frameNames("a", {8, 9, 10}));
}

TEST_F(PipelineCli, SlurmChunkWithoutATaskIdIsAnError) {
  {
    const ScopedEnv env("SLURM_ARRAY_TASK_ID", std::nullopt);
    expectUsageError({"--frames", "1-10", "--chunk", "slurm/3"},
                     "--chunk: environment variable SLURM_ARRAY_TASK_ID is not set (is this an array job?)");
  }
  {
    const ScopedEnv env("SLURM_ARRAY_TASK_ID", "0");
    const CliRun r = render({"--frames", "1-10", "--chunk", "slurm/3"});
    EXPECT_EQ(r.exitCode, 2) << runSummary(r);
    EXPECT_EQ(listTree(m_dir), inputs());
  }
}

TEST_F(PipelineCli, SlurmTaskIdZeroExplainsThatChunksAre1Based) {
  const ScopedEnv env("SLURM_ARRAY_TASK_ID", "0");
  const CliRun r = render({"--frames", "1-10", "--chunk", "slurm/3"});
  EXPECT_EQ(r.exitCode, 2) << runSummary(r);
  EXPECT_TRUE(contains(r.err, "chunks are 1-based")) << r.err;
  EXPECT_TRUE(contains(r.err, "--array=1-3")) << r.err;
}

// Regression: more chunks than frames exited 0 and printed nothing, so an array task (or a
// whole array) silently rendered nothing.
TEST_F(PipelineCli, MoreChunksThanFramesIsAnErrorBeforeAnything) {
  expectUsageError(
      {"--frames", "1-2", "--chunk", "3/3"},
      "--chunk 3/3: 3 chunks for 2 frames: chunks 3-3 would have nothing to render; use at most 2 "
      "chunks");
  const CliRun info = run({"info", "scene.yaml", "--frames", "1-2", "--chunk", "3/3"});
  EXPECT_EQ(info.exitCode, 2) << runSummary(info);
}

// --- argument errors -------------------------------------------------------------------------

TEST_F(PipelineCli, BadFrameSpecsAreUsageErrors) {
  expectUsageError({"--frames", "1-x"},
                   "--frames: '1-x' is not a frame range; use e.g. 1-240x2 or 1,5,10-20");
  expectUsageError({"--frames", "10-1"},
                   "--frames: '10-1' counts down; write the smaller frame first (1-10)");
  expectUsageError({"--chunk", "4/3"}, "--chunk: '4/3': need 1 <= I <= N in I/N");
  expectUsageError(
      {"--chunk", "3"},
      "--chunk: '3' is not a chunk; use I/N (e.g. 3/8), slurm, slurm/N, or I with --frames-per-task K");
  expectUsageError(
      {"--frames-per-task", "3"},
      "--frames-per-task needs --chunk: --chunk slurm in a job array, or --chunk I for the I-th task");
  expectUsageError({"--frames-per-task", "0", "--chunk", "1"}, "--frames-per-task must be >= 1");
}

TEST_F(PipelineCli, OutputWithoutFramePlaceholderForSeveralFramesIsAnError) {
  expectUsageError(
      {"--frames", "1-3", "--out", "out/a.exr"},
      "--out: 'out/a.exr' has no frame placeholder, so all 3 frames would write one file; add #### or "
      "%04d (e.g. frame_####.exr)");
}

}  // namespace
}  // namespace voxsurf
