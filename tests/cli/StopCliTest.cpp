// Issue 9, "no bound on the work": Ctrl-C (SIGINT) and SIGTERM stop even one long frame within
// about a second of the signal, with the interrupted exit code, the usual report, and no file
// left behind; a frame whose work estimate exceeds the bound is refused before rendering.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "cli/CliRunner.h"
#include "support/TestSupport.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;

/// One frame that takes minutes: 1e9 samples per ray (the bound switched off).
void writeLongFrame(const fs::path& dir) {
  std::string values;
  for (int n = 0; n < 8; ++n) values += std::to_string(n / 7.0) + " ";
  test::writeFile(dir / "grid.vtk",
                  "# vtk DataFile Version 3.0\nlong\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 2 2 2\n"
                  "X_COORDINATES 2 float\n0 1\nY_COORDINATES 2 float\n0 1\nZ_COORDINATES 2 float\n0 1\n"
                  "POINT_DATA 8\nSCALARS d float 1\nLOOKUP_TABLE default\n" +
                      values + "\n");
  test::writeFile(dir / "scene.yaml",
                  "volume: {file: grid.vtk}\n"
                  "transfer_function: {points: [{value: 0, opacity: 0.001}, {value: 1, opacity: 0.002}]}\n"
                  "camera: {position: [0.5, -3, 0.5], look_at: [0.5, 0.5, 0.5]}\n"
                  "image: {width: 64, height: 48}\n"
                  "render: {step: 1e-9, max_samples: 0}\n"
                  "output: {exr: out/long.exr}\n");
}

struct Stopped {
  int exitCode = -1;
  double seconds = 0;
  std::string err;
};

/// Runs the long frame and sends `signal` (by name, for timeout(1)) after one second.
Stopped stopAfterOneSecond(const fs::path& dir, const std::string& signal) {
  const fs::path errFile = dir.parent_path() / "stop.stderr";
  const std::string command =
      "cd " + test::shellQuote(dir.string()) + " && exec timeout -s KILL 30 timeout --preserve-status -s " +
      signal + " 1 " + test::shellQuote(VOXSURF_BINARY) + " render scene.yaml </dev/null >/dev/null 2>" +
      test::shellQuote(errFile.string());
  const auto t0 = std::chrono::steady_clock::now();
  const int status = std::system(command.c_str());
  Stopped s;
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (status != -1 && WIFEXITED(status)) s.exitCode = WEXITSTATUS(status);
  s.err = test::readFile(errFile);
  return s;
}

// Regression: the frame graph only checked for a stop between frames, so Ctrl-C during one
// long frame (a tiny step) did nothing until the frame was done, hours later.
TEST(StopCli, SigintStopsOneLongFrameWithinAboutASecond) {
  const fs::path dir = test::workDir();
  writeLongFrame(dir);
  const Stopped s = stopAfterOneSecond(dir, "INT");
  EXPECT_EQ(s.exitCode, 130) << s.err;
  EXPECT_LT(s.seconds, 1.0 + 3.0) << "the frame in flight was not stopped";  // 1 s grace + slack
  EXPECT_CONTAINS(s.err, "voxsurf: interrupted: 0 of 1 frames written; rerun with --resume to finish\n");
  EXPECT_EQ(test::listTree(dir), (std::set<std::string>{"grid.vtk", "scene.yaml"})) << "files left behind";
}

TEST(StopCli, SigtermStopsOneLongFrameWithinAboutASecond) {
  const fs::path dir = test::workDir();
  writeLongFrame(dir);
  const Stopped s = stopAfterOneSecond(dir, "TERM");
  EXPECT_EQ(s.exitCode, 143) << s.err;
  EXPECT_LT(s.seconds, 1.0 + 3.0) << "the frame in flight was not stopped";
  EXPECT_CONTAINS(s.err, "voxsurf: terminated: 0 of 1 frames written; rerun with --resume to finish\n");
}

TEST(StopCli, TheSameFrameWithTheBoundOnIsRefusedBeforeRendering) {
  const fs::path dir = test::workDir();
  writeLongFrame(dir);
  std::string yaml = test::readFile(dir / "scene.yaml");
  yaml.replace(yaml.find(", max_samples: 0"), 16, "");
  test::writeFile(dir / "scene.yaml", yaml);
  const test::CliRun r = test::runVoxsurf(dir, {"render", "scene.yaml"}, 60);
  EXPECT_EQ(r.exitCode, 2) << test::runSummary(r);
  EXPECT_STARTS_WITH(
      r.err,
      "voxsurf: scene.yaml: the step 1e-09 (render.step or --step) needs up to 5.32e+12 volume "
      "samples per frame (1.73e+09 per ray over the volume's 1.73-unit diagonal, 3.07e+03 "
      "rays), above render.max_samples 1e+11");
  EXPECT_EQ(test::listTree(dir), (std::set<std::string>{"grid.vtk", "scene.yaml"}));
}

}  // namespace
}  // namespace voxsurf
