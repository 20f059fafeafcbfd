// End-to-end tests of looking before rendering: `voxsurf movie` encodes the booth flythrough's CI
// frames with ffmpeg and ffprobe reads back the frame count and rate; a missing ffmpeg says how
// to get one; `voxsurf preview` writes the path plot and the contact sheet in seconds; legends
// and burn-in land on the PNG preview, never in the EXR; --preset and its misuse.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli/CliRunner.h"
#include "imageio/ExrReader.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;
using test::runSummary;
using test::sameBits;
using test::writeFile;

const std::string kBooth = VOXSURF_BOOTH_DIR;

/// `ffprobe` on the first video stream: "width,height,r_frame_rate,nb_read_frames".
std::string probe(const fs::path& movie) {
  const fs::path out = movie.string() + ".probe";
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=width,height,r_frame_rate,nb_read_frames -of csv=p=0 " +
      test::shellQuote(movie.string()) + " > " + test::shellQuote(out.string()) + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "ffprobe (Debian package ffmpeg) is needed by this test";
  std::string text = test::readFile(out);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

/// Sets an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : m_name(name) {
    if (const char* old = std::getenv(name)) m_old = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (m_old)
      ::setenv(m_name, m_old->c_str(), 1);
    else
      ::unsetenv(m_name);
  }

 private:
  const char* m_name;
  std::optional<std::string> m_old;
};

TEST(MovieCli, EncodesTheFlythroughCiFramesAtTheAnimationsFps) {
  const fs::path work = test::workDir();
  const test::CliRun r = test::runVoxsurf(work, {"movie", kBooth + "/flythrough.yaml", "--size", "160x90",
                                                 "--frames", "1-72x24", "--out", "fly.mp4", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_EQ(probe(work / "fly.mp4"), "160,90,24/1,3");
  // The previews it encoded, no EXR.
  EXPECT_TRUE(fs::is_regular_file(work / "fly.frames/frame.000025.png"));
  EXPECT_FALSE(fs::exists(work / "fly.frames/frame.000025.exr"));
}

TEST(MovieCli, StereoSideBySideOrOneMoviePerEye) {
  const fs::path work = test::workDir();
  const std::vector<std::string> common{
      kBooth + "/stereo.yaml", "--size", "160x90", "--frames", "1-24x12", "--quiet"};
  std::vector<std::string> sbs{"movie"};
  sbs.insert(sbs.end(), common.begin(), common.end());
  sbs.insert(sbs.end(), {"--out", "pair.mp4"});
  const test::CliRun a = test::runVoxsurf(work, sbs);
  ASSERT_EQ(a.exitCode, 0) << runSummary(a);
  EXPECT_EQ(probe(work / "pair.mp4"), "320,90,24/1,2");
  std::vector<std::string> sep{"movie"};
  sep.insert(sep.end(), common.begin(), common.end());
  sep.insert(sep.end(), {"--out", "eyes.mkv", "--stereo", "separate"});
  const test::CliRun b = test::runVoxsurf(work, sep);
  ASSERT_EQ(b.exitCode, 0) << runSummary(b);
  EXPECT_EQ(probe(work / "eyes-left.mkv"), "160,90,24/1,2");
  EXPECT_EQ(probe(work / "eyes-right.mkv"), "160,90,24/1,2");
}

TEST(MovieCli, MissingFfmpegSaysHowToGetItAndRendersNothing) {
  const fs::path work = test::workDir();
  {
    ScopedEnv env("VOXSURF_FFMPEG", "/nonexistent/ffmpeg");
    const test::CliRun r = test::runVoxsurf(work, {"movie", kBooth + "/flythrough.yaml", "--out", "x.mp4"});
    EXPECT_EQ(r.exitCode, 1) << runSummary(r);
    EXPECT_CONTAINS(r.err, "VOXSURF_FFMPEG is '/nonexistent/ffmpeg', which is not an executable program");
  }
  {
    const fs::path empty = test::testDir() / "empty-path";
    fs::create_directories(empty);
    ScopedEnv path("PATH", empty.string());
    ::unsetenv("VOXSURF_FFMPEG");
    const test::CliRun r = test::runVoxsurf(work, {"movie", kBooth + "/flythrough.yaml", "--out", "x.mp4"});
    EXPECT_EQ(r.exitCode, 1) << runSummary(r);
    EXPECT_CONTAINS(
        r.err,
        "voxsurf movie needs ffmpeg, and there is none on PATH: install it (Debian: apt-get install "
        "ffmpeg) or set VOXSURF_FFMPEG to its path. Nothing was rendered.");
  }
  EXPECT_TRUE(fs::is_empty(work)) << "nothing rendered, nothing written";
}

TEST(MovieCli, Misuse) {
  const fs::path work = test::workDir();
  const std::string scene = kBooth + "/flythrough.yaml";
  const test::CliRun noOut = test::runVoxsurf(work, {"movie", scene});
  EXPECT_EQ(noOut.exitCode, 2);
  EXPECT_CONTAINS(noOut.err, "movie needs --out MOVIE.mp4");
  const test::CliRun avi = test::runVoxsurf(work, {"movie", scene, "--out", "x.avi"});
  EXPECT_EQ(avi.exitCode, 2);
  EXPECT_CONTAINS(avi.err, "movie --out must end in .mp4, .mov or .mkv, got 'x.avi'");
  const test::CliRun stereo = test::runVoxsurf(work, {"render", scene, "--stereo", "separate"});
  EXPECT_EQ(stereo.exitCode, 2);
  EXPECT_CONTAINS(stereo.err, "--stereo applies to 'voxsurf movie' only");
  const test::CliRun every = test::runVoxsurf(work, {"movie", scene, "--out", "x.mp4", "--every", "2"});
  EXPECT_EQ(every.exitCode, 2);
  EXPECT_CONTAINS(every.err, "--every applies to 'voxsurf preview' only");
}

TEST(PreviewCli, PathPlotAndContactSheetOfTheFlythroughInSeconds) {
  const fs::path work = test::workDir();
  const auto t0 = std::chrono::steady_clock::now();
  const test::CliRun r = test::runVoxsurf(work, {"preview", kBooth + "/flythrough.yaml", "--path-png",
                                                 "path.png", "--sheet-png", "sheet.png", "--quiet"});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  EXPECT_LT(seconds, 20.0) << "preview took " << seconds << " s";
  const std::string path = test::readFile(work / "path.png"), sheet = test::readFile(work / "sheet.png");
  ASSERT_GT(path.size(), 24u);
  ASSERT_GT(sheet.size(), 24u);
  // PNG IHDR: width and height, big-endian, at bytes 16-23.
  const auto be32 = [](const std::string& s, std::size_t at) {
    return (unsigned(std::uint8_t(s[at])) << 24) | (unsigned(std::uint8_t(s[at + 1])) << 16) |
           (unsigned(std::uint8_t(s[at + 2])) << 8) | unsigned(std::uint8_t(s[at + 3]));
  };
  EXPECT_EQ(be32(path, 16), 1120u);
  EXPECT_EQ(be32(path, 20), 474u);
  // 72 frames: every 6th, 12 thumbnails of 192x108 in 4 columns and 3 rows.
  EXPECT_EQ(be32(sheet, 16), 6u + 4 * (192 + 6));
  EXPECT_EQ(be32(sheet, 20), 28u + 3 * (108 + 16 + 6) + 6);
}

TEST(LegendCli, LegendAndBurnInOnThePngOnlyNeverTheExr) {
  const fs::path work = test::workDir();
  writeFile(work / "grid.vtk",
            "# vtk DataFile Version 3.0\nt\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 2 2 2\n"
            "X_COORDINATES 2 float\n0 1\nY_COORDINATES 2 float\n0 1\nZ_COORDINATES 2 float\n0 1\n"
            "POINT_DATA 8\nSCALARS d float 1\nLOOKUP_TABLE default\n0 1 2 3 4 5 6 7\n");
  const std::string base =
      "volume: {file: grid.vtk}\n"
      "transfer_function: {colormap: viridis, range: [0, 7], points: [{value: 0, opacity: 0.2}, {value: 7, "
      "opacity: "
      "0.9}]}\n"
      "camera: {position: [0.5, -3, 0.5], look_at: [0.5, 0.5, 0.5]}\n"
      "image: {width: 160, height: 120}\n";
  writeFile(work / "plain.yaml", base + "output: {exr: plain.exr, png: plain.png}\n");
  writeFile(work / "labelled.yaml",
            base +
                "output: {exr: labelled.exr, png: labelled.png, legend: {units: K}, burn_in: "
                "{frame: true, time: true}}\n");
  for (const char* scene : {"plain.yaml", "labelled.yaml"}) {
    const test::CliRun r = test::runVoxsurf(work, {"render", scene, "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  }
  EXPECT_TRUE(sameBits(readExr(work / "plain.exr").image, readExr(work / "labelled.exr").image));
  EXPECT_NE(test::readFile(work / "plain.png"), test::readFile(work / "labelled.png"));
}

TEST(PresetCli, PresetFlagAppliesAQualityPresetAndUnknownOnesAreErrors) {
  const fs::path work = test::workDir();
  const test::CliRun r = test::runVoxsurf(
      work, {"render", kBooth + "/fig6.yaml", "--preset", "draft", "--out", "draft.exr", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << runSummary(r);
  const Image draft = readExr(work / "draft.exr").image;
  EXPECT_EQ(draft.width, 320);  // fig6 is 1280x720
  EXPECT_EQ(draft.height, 180);
  EXPECT_TRUE(fs::is_regular_file(work / "draft.png"));  // draft turns previews on
  const test::CliRun bad = test::runVoxsurf(work, {"render", kBooth + "/fig6.yaml", "--preset", "drat"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_CONTAINS(bad.err, "voxsurf: --preset: no quality preset 'drat'; did you mean 'draft'?");
}

}  // namespace
}  // namespace voxsurf
