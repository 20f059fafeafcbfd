#include "cli/MovieCommand.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <system_error>

#include "base/Error.h"
#include "cli/RenderCommand.h"
#include "cli/SceneSetup.h"
#include "cli/Subprocess.h"
#include "imageio/AtomicFile.h"

namespace voxsurf::cli {

namespace {
namespace fs = std::filesystem;

std::string containerFormat(const fs::path& out) {
  const std::string ext = out.extension().string();
  if (ext == ".mp4") return "mp4";
  if (ext == ".mov") return "mov";
  if (ext == ".mkv") return "matroska";
  throw UsageError("movie --out must end in .mp4, .mov or .mkv, got '" + out.string() + "'");
}

std::string numbered(const std::string& view, int frame) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s.%06d.png", view.c_str(), frame);
  return buf;
}

/// The previews the movie needs, in `framesDir`, instead of the scene's outputs.
void redirectToPreviews(AnimationPlan& plan, const fs::path& framesDir) {
  for (FrameJob& job : plan.jobs) {
    job.output.clear();
    job.png.clear();
    for (ViewJob& v : job.views) {
      v.output.clear();
      v.png = framesDir / numbered(v.name.empty() ? "frame" : v.name, job.frame);
    }
  }
}

/// ffmpeg reads a gap-free numbered sequence: links 000001.png, 000002.png, ... in plan order.
std::string linkSequence(const AnimationPlan& plan, std::size_t view, const fs::path& dir) {
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  int n = 0;
  for (const FrameJob& job : plan.jobs) {
    char name[32];
    std::snprintf(name, sizeof name, "%06d.png", ++n);
    fs::create_symlink(fs::absolute(job.views[view].png), dir / name);
  }
  return (dir / "%06d.png").string();
}

void encode(const fs::path& ffmpeg, const std::vector<std::string>& inputs, double fps, const fs::path& out,
            const fs::path& log) {
  const std::string format = containerFormat(out);
  detail::writeFileAtomically(out, [&](const fs::path& temporary) {
    const int status = runProgram(ffmpegArguments(ffmpeg, inputs, fps, temporary, format), log);
    if (status != 0)
      throw RenderError("ffmpeg failed (exit status " + std::to_string(status) + "); the end of its log " +
                        log.string() + ":\n" + tailOfFile(log, 8));
  });
}
}  // namespace

fs::path ffmpegProgram() {
  if (const char* env = std::getenv("VOXSURF_FFMPEG"); env && *env) {
    if (auto p = findProgram(env)) return *p;
    throw RenderError(std::string("VOXSURF_FFMPEG is '") + env +
                      "', which is not an executable program; point it at ffmpeg or unset it");
  }
  if (auto p = findProgram("ffmpeg")) return *p;
  throw RenderError(
      "voxsurf movie needs ffmpeg, and there is none on PATH: install it (Debian: apt-get install ffmpeg) or "
      "set VOXSURF_FFMPEG to its path. Nothing was rendered.");
}

std::vector<std::string> ffmpegArguments(const fs::path& ffmpeg, const std::vector<std::string>& inputs,
                                         double fps, const fs::path& output, const std::string& format) {
  std::vector<std::string> a{ffmpeg.string(), "-hide_banner", "-nostdin", "-y"};
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.17g", fps);
  for (const std::string& in : inputs) {
    a.insert(a.end(), {"-framerate", rate, "-f", "image2", "-i", in});
  }
  // H.264 in 4:2:0 needs even sizes: pad by one pixel where needed.
  const std::string pad = "pad=ceil(iw/2)*2:ceil(ih/2)*2";
  if (inputs.size() == 2)
    a.insert(a.end(), {"-filter_complex", "[0:v][1:v]hstack=inputs=2," + pad});
  else
    a.insert(a.end(), {"-vf", pad});
  a.insert(a.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18", "-r", rate, "-f", format,
                     output.string()});
  return a;
}

void runMovie(const RenderArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path movie = *args.out;
  containerFormat(movie);
  const fs::path ffmpeg = ffmpegProgram();  // before rendering anything
  RenderArgs renderArgs = args;
  renderArgs.out.reset();
  renderArgs.png.reset();
  Scene scene = loadSceneFor(renderArgs);
  AnimationPlan plan = makePlan(scene, planOptions(renderArgs));
  const fs::path framesDir = fs::path(movie).replace_extension(".frames");
  redirectToPreviews(plan, framesDir);
  const AnimationPlan all = plan;  // renderPlan drops the frames --resume finds complete
  renderPlan(renderArgs, scene, plan,
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());

  const bool stereo = all.jobs.front().views.size() == 2;
  std::vector<fs::path> written;
  if (stereo && args.stereoMovie == "separate") {
    for (std::size_t v = 0; v < 2; ++v) {
      const std::string eye = all.jobs.front().views[v].name;
      const fs::path out =
          movie.parent_path() / (movie.stem().string() + "-" + eye + movie.extension().string());
      encode(ffmpeg, {linkSequence(all, v, framesDir / ("sequence-" + eye))}, all.fps, out,
             framesDir / ("ffmpeg-" + eye + ".log"));
      written.push_back(out);
    }
  } else {
    std::vector<std::string> inputs{linkSequence(all, 0, framesDir / "sequence-0")};
    if (stereo) inputs.push_back(linkSequence(all, 1, framesDir / "sequence-1"));
    encode(ffmpeg, inputs, all.fps, movie, framesDir / "ffmpeg.log");
    written.push_back(movie);
  }
  if (!args.quiet)
    for (const fs::path& w : written)
      std::fprintf(stderr, "voxsurf: movie %s: %zu frames at %g fps%s\n", w.c_str(), all.jobs.size(), all.fps,
                   stereo && written.size() == 1 ? " (left | right)" : "");
}

}  // namespace voxsurf::cli
