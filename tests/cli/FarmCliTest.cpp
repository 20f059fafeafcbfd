// End-to-end tests of what a render farm relies on: --resume trusts only complete frames and
// removes stale temporaries, `verify` finds every missing, partial and foreign frame, a bad step
// file fails before the first frame, SIGTERM abandons a long frame at once, job arrays that do
// not cover the frames are refused, and `submit slurm` writes a script with everything a task
// needs. The real binary on data the tests write; tests/farm runs the same on a real Slurm.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "cli/CliRunner.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;
using test::BackgroundRun;
using test::CliRun;
using test::contains;
using test::listTree;
using test::readFile;
using test::runSummary;
using test::ScopedEnv;
using test::writeFile;

/// Step `step` of a 3x3x3 legacy VTK sequence, node n holding n / 26 * (0.5 + 0.1 step).
std::string stepVtk(int step) {
  std::string values;
  for (int n = 0; n < 27; ++n) values += std::to_string(double(n) / 26.0 * (0.5 + 0.1 * step)) + " ";
  return "# vtk DataFile Version 3.0\nfarm test step\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 3 3 3\n"
         "X_COORDINATES 3 float\n0 1 2\nY_COORDINATES 3 float\n0 1 2\nZ_COORDINATES 3 float\n0 1 2\n"
         "POINT_DATA 27\nSCALARS density float 1\nLOOKUP_TABLE default\n" +
         values + "\n";
}

std::string name(const char* pattern, int frame) {
  char s[64];
  std::snprintf(s, sizeof s, pattern, frame);
  return s;
}

/// Four steps, one a frame; frame f shows step f-1.
const char* const kScene =
    "animation: {fps: 4, frames: \"1-4\"}\n"
    "volume: {sequence: seq/d.####.vtk, step_interval: 0.25}\n"
    "transfer_function:\n"
    "  points:\n"
    "    - {value: 0, color: [0, 0, 1], opacity: 0.3}\n"
    "    - {value: 1, color: [1, 0.5, 0], opacity: 0.9}\n"
    "camera: {position: [1, -5, 1], look_at: [1, 1, 1]}\n"
    "image: {width: 24, height: 16}\n"
    "output: {exr: out/a.####.exr}\n";

class FarmCli : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = test::workDir();
    for (int s = 1; s <= 4; ++s) writeFile(m_dir / name("seq/d.%04d.vtk", s), stepVtk(s));
    writeFile(m_dir / "scene.yaml", kScene);
  }
  CliRun run(std::vector<std::string> args) const { return test::runVoxsurf(m_dir, args); }
  fs::path frame(int f) const { return m_dir / name("out/a.%04d.exr", f); }

  fs::path m_dir;
};

// Regression: --resume counted a 0-byte or 100-byte file under the final name as complete, and
// never removed the temporaries a killed run left.
TEST_F(FarmCli, ResumeRedoesEmptyTruncatedAndForeignFramesAndRemovesStaleTemporaries) {
  ASSERT_EQ(run({"render", "scene.yaml", "--quiet"}).exitCode, 0);
  std::vector<std::string> reference;
  for (int f = 1; f <= 4; ++f) reference.push_back(readFile(frame(f)));
  writeFile(frame(1), "");
  writeFile(frame(2), reference[1].substr(0, 100));
  writeFile(frame(3), reference[3]);  // frame 4's file under frame 3's name
  writeFile(m_dir / "out/a.0002.exr.tmp-999999-3", "half a frame");
  writeFile(m_dir / "out/notes.tmp-1-2", "not ours");

  const CliRun before = run({"verify", "scene.yaml"});
  EXPECT_EQ(before.exitCode, 3) << runSummary(before);
  EXPECT_TRUE(contains(before.out, "partial  frame 1: out/a.0001.exr is empty\n")) << before.out;
  EXPECT_TRUE(contains(before.out, "partial  frame 2: out/a.0002.exr is not a readable EXR")) << before.out;
  EXPECT_TRUE(contains(before.out, "foreign  frame 3: out/a.0003.exr holds frame 4, not frame 3\n"))
      << before.out;
  EXPECT_TRUE(contains(before.out, "stale    out/a.0002.exr.tmp-999999-3")) << before.out;
  EXPECT_TRUE(contains(before.out,
                       "verify: 1 of 4 frames complete: 0 missing, 2 partial, 1 foreign; 1 stale "
                       "temporary\n"))
      << before.out;

  const CliRun resumed = run({"render", "scene.yaml", "--resume"});
  ASSERT_EQ(resumed.exitCode, 0) << runSummary(resumed);
  EXPECT_TRUE(contains(resumed.err, "voxsurf: --resume: 1 of 4 frames already complete\n")) << resumed.err;
  EXPECT_TRUE(contains(resumed.err, "voxsurf: --resume: removed 1 stale temporary file of an earlier run\n"))
      << resumed.err;
  EXPECT_TRUE(contains(resumed.err, "voxsurf: --resume: frame 3 is foreign, rendering it again"))
      << resumed.err;
  for (int f = 1; f <= 4; ++f)
    EXPECT_TRUE(readFile(frame(f)) == reference[std::size_t(f - 1)]) << "frame " << f;
  EXPECT_EQ(listTree(m_dir / "out"),
            (std::set<std::string>{"a.0001.exr", "a.0002.exr", "a.0003.exr", "a.0004.exr", "notes.tmp-1-2"}));

  const CliRun after = run({"verify", "scene.yaml"});
  EXPECT_EQ(after.exitCode, 0) << runSummary(after);
  EXPECT_EQ(after.out,
            "verify: 4 of 4 frames complete: 0 missing, 0 partial, 0 foreign; 0 stale temporaries\n");
}

TEST_F(FarmCli, VerifyFindsMissingFramesAndFramesOfAnotherSize) {
  ASSERT_EQ(run({"render", "scene.yaml", "--frames", "1-3", "--quiet"}).exitCode, 0);
  const CliRun missing = run({"verify", "scene.yaml"});
  EXPECT_EQ(missing.exitCode, 3) << runSummary(missing);
  EXPECT_TRUE(contains(missing.out, "missing  frame 4: out/a.0004.exr does not exist\n")) << missing.out;
  const CliRun bigger = run({"verify", "scene.yaml", "--frames", "1-3", "--size", "48x32"});
  EXPECT_EQ(bigger.exitCode, 3) << runSummary(bigger);
  EXPECT_TRUE(contains(bigger.out, "foreign  frame 1: out/a.0001.exr is 24x16, the frame is 48x32\n"))
      << bigger.out;
}

TEST_F(FarmCli, PreviewMissingMakesTheFramePartial) {
  ASSERT_EQ(run({"render", "scene.yaml", "--frames", "1", "--png", "out/p.####.png", "--quiet"}).exitCode, 0);
  fs::remove(m_dir / "out/p.0001.png");
  const CliRun r = run({"verify", "scene.yaml", "--frames", "1", "--png", "out/p.####.png"});
  EXPECT_EQ(r.exitCode, 3) << runSummary(r);
  EXPECT_TRUE(contains(r.out, "partial  frame 1: out/p.0001.png does not exist\n")) << r.out;
}

// Regression: a corrupt step was found only at the frame that needed it, after the earlier
// frames were written.
TEST_F(FarmCli, CorruptStepFailsBeforeTheFirstFrame) {
  writeFile(m_dir / "seq/d.0004.vtk", "garbage\n");
  for (const std::string cmd : {"render", "info"}) {
    const CliRun r = run({cmd, "scene.yaml"});
    EXPECT_EQ(r.exitCode, 2) << runSummary(r);
    EXPECT_TRUE(contains(r.err, "scene.yaml:2:")) << r.err;
    EXPECT_TRUE(contains(r.err, "volume.sequence: time step 3: '")) << r.err;
    EXPECT_TRUE(contains(r.err,
                         "d.0004.vtk' is not a legacy VTK file (it starts with 'garbage.', not '# vtk "
                         "DataFile Version') (checked before the first frame)"))
        << r.err;
  }
  EXPECT_FALSE(fs::exists(m_dir / "out"));
  fs::remove(m_dir / "seq/d.0004.vtk");
  writeFile(m_dir / "seq/d.0005.vtk", stepVtk(5));  // a gap: step 3 is now d.0005.vtk
  EXPECT_EQ(run({"render", "scene.yaml", "--quiet"}).exitCode, 0);
}

// Regression: only "no new frame starts" on a stop; a long frame ran to its end (a time limit's
// SIGKILL came first). Now the frame in flight is abandoned at its next tile.
TEST_F(FarmCli, SigtermAbandonsALongFrameWithinTwoSeconds) {
  // ~8 s a frame on one thread, ~60 ms a tile: a stop must not wait for the frame.
  BackgroundRun slow(m_dir, {"render", "scene.yaml", "--frames", "1", "--size", "200x150", "--step", "0.0002",
                             "--threads", "1"});
  ASSERT_TRUE(slow.started());
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // past start-up, inside the frame
  const auto sent = std::chrono::steady_clock::now();
  slow.signal(SIGTERM);
  const CliRun r = slow.wait();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  EXPECT_EQ(r.exitCode, 143) << runSummary(r);
  EXPECT_TRUE(contains(r.err, "voxsurf: terminated: 0 of 1 frames written; rerun with --resume to finish\n"))
      << r.err << "(the frame must take longer than 1.5 s for this test)";
  EXPECT_LT(seconds, 2.0);
  EXPECT_FALSE(fs::exists(m_dir / "out") && !listTree(m_dir / "out").empty())
      << "an abandoned frame left files";
}

// Regression: --array=1-3 with slurm/4 lost frames silently; every task must refuse.
TEST_F(FarmCli, ArrayThatDoesNotCoverTheChunksIsRefusedBeforeAnyFrame) {
  const ScopedEnv id("SLURM_ARRAY_TASK_ID", "1"), min("SLURM_ARRAY_TASK_MIN", "1"),
      max("SLURM_ARRAY_TASK_MAX", "3"), count("SLURM_ARRAY_TASK_COUNT", "3");
  const CliRun r = run({"render", "scene.yaml", "--chunk", "slurm/4"});
  EXPECT_EQ(r.exitCode, 2) << runSummary(r);
  EXPECT_EQ(
      r.err,
      "voxsurf: --chunk slurm/4: the job array 1-3 (3 tasks) does not match the 4 chunks of these 4 frames: "
      "frame 4 (chunk 4) would never be rendered; submit with --array=1-4 (voxsurf submit slurm writes the "
      "script)\n");
  EXPECT_FALSE(fs::exists(m_dir / "out"));
}

TEST_F(FarmCli, ArrayTaskRendersItsChunkAndSaysWhichOfHowMany) {
  const ScopedEnv id("SLURM_ARRAY_TASK_ID", "2"), min("SLURM_ARRAY_TASK_MIN", "1"),
      max("SLURM_ARRAY_TASK_MAX", "2"), count("SLURM_ARRAY_TASK_COUNT", "2");
  const CliRun r = run({"render", "scene.yaml", "--chunk", "slurm", "--frames-per-task", "3"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_TRUE(contains(r.err, "voxsurf: chunk 2 of 2: 1 of 4 frames (4..4)\n")) << r.err;
  EXPECT_EQ(listTree(m_dir / "out"), (std::set<std::string>{"a.0004.exr"}));
}

TEST_F(FarmCli, SubmitSlurmWritesTheJobArrayScript) {
  const CliRun r = run({"submit", "slurm", "scene.yaml", "--frames-per-task", "3", "--size", "48x32", "--",
                        "--time", "1:00:00", "--signal=B:USR1@30"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  const std::string exe = fs::canonical(VOXSURF_BINARY).string();
  const std::string scene = (m_dir / "scene.yaml").string();
  for (const std::string& line : std::vector<std::string>{
           "#!/bin/bash\n", "#SBATCH --job-name=voxsurf-scene\n", "#SBATCH --array=1-2\n",
           "#SBATCH --output=voxsurf-scene-%A_%a.log\n", "#SBATCH --open-mode=append\n",
           "#SBATCH --requeue\n", "#SBATCH --time 1:00:00\n", "#SBATCH --signal=B:USR1@30\n",
           "exec " + exe + " render " + scene + " --frames-per-task 3 --chunk slurm --resume --size 48x32\n"})
    EXPECT_TRUE(contains(r.out, line)) << line << "\n" << r.out;
  EXPECT_FALSE(contains(r.out, "B:TERM")) << "the user's --signal replaces the default\n" << r.out;

  const CliRun defaults = run({"submit", "slurm", "scene.yaml", "--script", "job.sbatch"});
  ASSERT_EQ(defaults.exitCode, 0) << runSummary(defaults);
  const std::string script = readFile(m_dir / "job.sbatch");
  EXPECT_TRUE(contains(script, "#SBATCH --array=1-4\n")) << script;
  EXPECT_TRUE(contains(script, "#SBATCH --signal=B:TERM@60\n")) << script;
  EXPECT_TRUE(contains(script, " --frames-per-task 1 --chunk slurm --resume\n")) << script;
  EXPECT_TRUE((fs::status(m_dir / "job.sbatch").permissions() & fs::perms::owner_exec) != fs::perms::none);
}

TEST_F(FarmCli, SubmitRefusesWhatWouldBreakTheSplit) {
  const CliRun array = run({"submit", "slurm", "scene.yaml", "--", "--array=1-8"});
  EXPECT_EQ(array.exitCode, 2) << runSummary(array);
  EXPECT_EQ(
      array.err,
      "voxsurf: submit: the array follows from the frames (--array=1-4); size it with --frames-per-task K "
      "instead of --array\n");
  const CliRun chunk = run({"submit", "slurm", "scene.yaml", "--chunk", "2/4"});
  EXPECT_EQ(chunk.exitCode, 2) << runSummary(chunk);
  EXPECT_EQ(chunk.err,
            "voxsurf: submit sets --chunk slurm itself; give --frames-per-task K to size the tasks\n");
  const CliRun other = run({"submit", "pbs", "scene.yaml"});
  EXPECT_EQ(other.exitCode, 2) << runSummary(other);
  writeFile(m_dir / "seq/d.0002.vtk", "");
  const CliRun empty = run({"submit", "slurm", "scene.yaml"});
  EXPECT_EQ(empty.exitCode, 2) << runSummary(empty);
  EXPECT_TRUE(contains(empty.err, "d.0002.vtk' is empty (checked before the first frame)")) << empty.err;
}

}  // namespace
}  // namespace voxsurf
