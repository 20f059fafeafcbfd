#include "cli/CommandLine.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <tuple>
#include <utility>

#include <CLI/CLI.hpp>

#include "render/RenderSettings.h"
#include "surface/IndexBuilder.h"

namespace voxsurf::cli {

const char* usageText() {
  return R"(voxsurf - unified voxel/polygon ray caster (Miyazawa & Sugimoto)

Usage:
  voxsurf render SCENE.yaml [options]
  voxsurf info SCENE.yaml [--frames SPEC] [--chunk I/N] [--out PATTERN] [--size WxH]
  voxsurf verify SCENE.yaml [--frames SPEC] [--out PATTERN] [--size WxH] ...
  voxsurf submit slurm SCENE.yaml [--frames SPEC] [--frames-per-task K] [--script FILE]
                       [render options] [-- sbatch options]
  voxsurf preview SCENE.yaml [--frames SPEC] [--every N] [--thumb WxH] [--path-png P] [--sheet-png P]
  voxsurf movie SCENE.yaml --out MOVIE.mp4 [--frames SPEC] [--stereo side-by-side|separate] [render options]
  voxsurf --help | --version

render options:
  --out PATH.exr       write the EXR here instead of the scene's output.exr; a scene preview
                       (output.png) moves with it: same path and stem, .png
  --png PATH.png       write the sRGB PNG preview here (overrides output.png and --out's)
  --no-png             write no PNG preview
  --threads N          worker threads (default: render.threads, 0 = all cores)
  --step S             volume sampling step in world units (overrides render.step; 0 = auto)
  --target-error E     choose the step so that the true error (render.error_metric, RMSE by
                       default) is <= E: its estimate <= E/2, the estimate's 2x accuracy
                       (overrides render.target_error; 0 = off)
  --index KIND         voxel-polygon index: exact | minmax | none (overrides render.index)
  --size WxH           image size (overrides image.width / image.height)
  --repeat N           render every frame N times and report the median time (benchmarking)
  --no-write           render only, write no files (benchmarking)
  --quiet              no progress or summary on stderr
  --preset NAME|FILE   quality preset (configs/quality/: draft, preview, final) instead of
                       render.preset; the scene's own render keys and these flags still win

animation options (render and info):
  --frames SPEC        frames to render: 1-240x2, 1,5,10-20, 7 (overrides animation.frames)
  --chunk I/N          render only the I-th of N contiguous chunks of the frames (render farms)
  --chunk slurm        the chunk from the Slurm job array: index SLURM_ARRAY_TASK_ID, count the
                       array's size (slurm/N: N chunks); an array that is not exactly 1-N is an
                       error before any frame, naming the --array to submit
  --frames-per-task K  chunks of K frames (the last may be shorter) instead of N chunks; with
                       --chunk slurm or --chunk I (the I-th chunk)
  --resume             skip frames already complete on disk (readable EXR of the right size,
                       views and frame number, preview present) and remove stale temporaries
  --resident N         volume time steps kept loaded at once (overrides animation.resident_steps)
  --sequential         render frames one after another without overlapping loads and writes
  --out PATTERN        output pattern: #### or %04d for the frame, %V / %v for the view (stereo)

A still image is a one-frame animation: every scene, whatever its volume kind (.vtk, .vtr,
.vdb, sequences, .pvd) and frame count, takes the same route and honours the same flags.

verify lists the frames that are missing, partial (unreadable, truncated, preview without its
files) or foreign (another size, views or frame number) and exits 3 if there are any.

submit slurm prints (or writes, --script) an sbatch script for a job array over the frames: the
array size from --frames-per-task (default: at most 1000 tasks), per-task logs
voxsurf-<scene>-%A_%a.log, --signal=B:TERM@60 for a clean stop before the time limit, --requeue,
and --chunk slurm --resume on every task. Options after "--" go to sbatch as #SBATCH lines.

preview draws the camera path over the scene's bounds from the top and the side (frame numbers,
look-at points) into --path-png (default out/<stem>-path.png beside the scene), and renders every
Nth frame at thumbnail size with the draft preset (or --preset) into a contact sheet, --sheet-png
(default out/<stem>-sheet.png). --every N (default: about 12 thumbnails), --thumb WxH (default
192 wide, the scene's aspect).

movie renders the frames' PNG previews (no EXR) into MOVIE.frames/ and encodes them with ffmpeg
(found on PATH, or VOXSURF_FFMPEG) at the animation's fps, H.264 in the container of the
extension (.mp4, .mov, .mkv). Stereo: --stereo side-by-side (default, one movie, left|right) or
separate (MOVIE-left.mp4 and MOVIE-right.mp4). It takes the render options; --resume reuses the
previews already there.

info prints the plan: which files, grids, time steps and index builds the frames need, and a
memory estimate, the work estimate of the first step the frames need (the only volume data it
reads; a warning if render would refuse it) and the estimated size of the first frame's
voxel-polygon index (a warning if its build needs over half of the memory). It takes the
render options that change the plan.

The scene file format is documented in docs/scene-reference.md.
Exit codes (docs/farms.md): permanent 1 internal error, 2 bad scene, arguments or input data;
3 verify found incomplete frames; transient (retry with --resume) 74 an output could not be
written, 75 out of memory, 130 interrupted (SIGINT), 143 terminated (SIGTERM). Frames already
written are complete.
)";
}

namespace {
template <typename T>
T number(const std::string& flag, const std::string& text) {
  T v{};
  const auto* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (r.ec != std::errc{} || r.ptr != end) throw UsageError(flag + " expects a number, got '" + text + "'");
  return v;
}

// Every option is taken as text by CLI11 (which owns the grammar: subcommands, flags, values,
// unknown options) and converted here, so each value error names its flag the same way.
struct RawArgs {
  std::string scene, out, png, threads, step, targetError, index, size, repeat, frames, chunk, framesPerTask,
      resident;
  std::string script, preset;
  std::string every, thumb, pathPng, sheetPng, stereo;
  bool noPng = false, resume = false, sequential = false, quiet = false, noWrite = false;
};

void addOptions(CLI::App& app, RawArgs& raw, bool submit) {
  if (submit) app.add_option("--script", raw.script);
  app.add_option("scene", raw.scene);
  app.add_option("--out,-o", raw.out);
  app.add_option("--png", raw.png);
  app.add_flag("--no-png", raw.noPng);
  app.add_option("--threads", raw.threads);
  app.add_option("--step", raw.step);
  app.add_option("--target-error", raw.targetError);
  app.add_option("--index", raw.index);
  app.add_option("--size", raw.size);
  app.add_option("--repeat", raw.repeat);
  app.add_option("--frames", raw.frames);
  app.add_option("--chunk", raw.chunk);
  app.add_option("--frames-per-task", raw.framesPerTask);
  app.add_option("--resident", raw.resident);
  app.add_flag("--resume", raw.resume);
  app.add_flag("--sequential", raw.sequential);
  app.add_flag("--no-write", raw.noWrite);
  app.add_flag("--quiet,-q", raw.quiet);
  app.add_option("--preset", raw.preset);
  app.add_option("--every", raw.every);
  app.add_option("--thumb", raw.thumb);
  app.add_option("--path-png", raw.pathPng);
  app.add_option("--sheet-png", raw.sheetPng);
  app.add_option("--stereo", raw.stereo);
}

std::pair<int, int> sizeArg(const std::string& flag, const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos) throw UsageError(flag + " expects WxH, e.g. 1280x720");
  const int w = number<int>(flag, text.substr(0, x)), h = number<int>(flag, text.substr(x + 1));
  if (w < 1 || h < 1 || w > 16384 || h > 16384)
    throw UsageError(flag + " must be between 1x1 and 16384x16384");
  return {w, h};
}

/// Options that belong to one command only are errors elsewhere, naming the command.
void checkCommandOptions(const RawArgs& raw, const std::string& command) {
  const auto only = [&](const std::string& value, const char* flag, const char* owner) {
    if (!value.empty() && command != owner)
      throw UsageError(std::string(flag) + " applies to 'voxsurf " + owner + "' only");
  };
  only(raw.every, "--every", "preview");
  only(raw.thumb, "--thumb", "preview");
  only(raw.pathPng, "--path-png", "preview");
  only(raw.sheetPng, "--sheet-png", "preview");
  only(raw.stereo, "--stereo", "movie");
}

// CLI11's messages, in this command's words.
[[noreturn]] void rethrowParseError(const CLI::ParseError& e, const CLI::App& sub) {
  const std::string what = e.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    for (const std::string& extra : sub.remaining()) {
      if (!extra.empty() && extra[0] == '-')
        throw UsageError("unknown option '" + extra + "' (see voxsurf --help)");
      throw UsageError("unexpected argument '" + extra + "': only one scene file is rendered per call");
    }
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e)) {
    const auto colon = what.find(':');
    throw UsageError(what.substr(0, colon) + " needs a value");
  }
  throw UsageError(what + " (see voxsurf --help)");
}

RenderArgs convert(const RawArgs& raw, const std::string& command) {
  RenderArgs r;
  if (raw.scene.empty())
    throw UsageError(command + " needs a scene file: voxsurf " + command + " SCENE.yaml");
  r.scene = raw.scene;
  if (!raw.out.empty()) r.out = raw.out;
  if (!raw.png.empty()) r.png = raw.png;
  if (raw.noPng && r.png) throw UsageError("--png and --no-png contradict each other; give one");
  r.noPng = raw.noPng;
  if (!raw.threads.empty()) {
    r.threads = number<int>("--threads", raw.threads);
    if (*r.threads < 0 || *r.threads > kMaxThreads)
      throw UsageError("--threads must be 0 (all cores) to " + std::to_string(kMaxThreads));
  }
  if (!raw.step.empty()) {
    r.step = number<double>("--step", raw.step);
    if (!(std::isfinite(*r.step) && *r.step >= 0))
      throw UsageError("--step must be a finite number >= 0, got '" + raw.step + "'");
  }
  if (!raw.targetError.empty()) {
    r.targetError = number<double>("--target-error", raw.targetError);
    if (!(std::isfinite(*r.targetError) && *r.targetError >= 0))
      throw UsageError("--target-error must be a finite number >= 0, got '" + raw.targetError + "'");
  }
  if (!raw.index.empty()) {
    r.index = parseIndexBuilder(raw.index);
    if (!r.index) throw UsageError("--index must be " + indexBuilderChoices() + ", got '" + raw.index + "'");
  }
  if (!raw.size.empty()) std::tie(r.width, r.height) = sizeArg("--size", raw.size);
  checkCommandOptions(raw, command);
  if (!raw.preset.empty()) r.preset = raw.preset;
  if (!raw.every.empty()) {
    r.every = number<int>("--every", raw.every);
    if (r.every < 1) throw UsageError("--every must be >= 1");
  }
  if (!raw.thumb.empty()) std::tie(r.thumbWidth, r.thumbHeight) = sizeArg("--thumb", raw.thumb);
  if (!raw.pathPng.empty()) r.pathPng = raw.pathPng;
  if (!raw.sheetPng.empty()) r.sheetPng = raw.sheetPng;
  if (!raw.stereo.empty()) {
    if (raw.stereo != "side-by-side" && raw.stereo != "separate")
      throw UsageError("--stereo must be side-by-side or separate, got '" + raw.stereo + "'");
    r.stereoMovie = raw.stereo;
  }
  if (command == "movie" && raw.out.empty())
    throw UsageError("movie needs --out MOVIE.mp4 (or .mov, .mkv): voxsurf movie SCENE.yaml --out movie.mp4");
  if (!raw.repeat.empty()) {
    r.repeat = number<int>("--repeat", raw.repeat);
    if (r.repeat < 1) throw UsageError("--repeat must be >= 1");
  }
  if (!raw.frames.empty()) r.frames = raw.frames;
  if (!raw.chunk.empty()) r.chunk = raw.chunk;
  if (!raw.framesPerTask.empty()) {
    r.framesPerTask = number<int>("--frames-per-task", raw.framesPerTask);
    if (*r.framesPerTask < 1) throw UsageError("--frames-per-task must be >= 1");
    if (!r.chunk)
      throw UsageError(
          "--frames-per-task needs --chunk: --chunk slurm in a job array, or --chunk I for the I-th task");
  }
  if (!raw.resident.empty()) {
    r.resident = number<int>("--resident", raw.resident);
    if (*r.resident < 1) throw UsageError("--resident must be >= 1");
  }
  r.resume = raw.resume;
  r.sequential = raw.sequential;
  r.noWrite = raw.noWrite;
  r.quiet = raw.quiet;
  return r;
}
/// The render options of a `submit` line, as given, minus those the script sets itself.
std::vector<std::string> renderOptionsOf(const std::vector<std::string>& tokens) {
  static const std::vector<std::string> kOwn = {"--script", "--frames", "--frames-per-task"};
  std::vector<std::string> out;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    bool own = false;
    for (const std::string& o : kOwn) {
      if (t == o) {
        ++i;  // and its value
        own = true;
      } else if (t.rfind(o + "=", 0) == 0) {
        own = true;
      }
    }
    if (t == "--resume") own = true;  // the script always resumes
    if (t == "--chunk" || t.rfind("--chunk=", 0) == 0)
      throw UsageError("submit sets --chunk slurm itself; give --frames-per-task K to size the tasks");
    if (!own) out.push_back(t);
  }
  return out;
}

Command parseTool(const std::vector<std::string>& args, Command::Kind kind, const std::string& name,
                  std::size_t first) {
  Command cmd;
  cmd.kind = kind;
  std::vector<std::string> tokens(args.begin() + std::ptrdiff_t(first), args.end());
  if (kind == Command::Kind::Submit) {
    const auto dashes = std::find(tokens.begin(), tokens.end(), "--");
    if (dashes != tokens.end()) {
      cmd.submit.sbatchOptions.assign(dashes + 1, tokens.end());
      tokens.erase(dashes, tokens.end());
    }
  }
  CLI::App app{"voxsurf"};
  app.set_help_flag();  // --help is handled above, with this command's own usage text
  app.allow_extras(false);
  RawArgs raw;
  addOptions(app, raw, kind == Command::Kind::Submit);
  // CLI11 parses a reversed vector of arguments (argv without the program name).
  std::vector<std::string> rest(tokens.rbegin(), tokens.rend());
  try {
    app.parse(rest);
  } catch (const CLI::ParseError& e) {
    rethrowParseError(e, app);
  }
  if (kind == Command::Kind::Submit) {
    if (!raw.chunk.empty())
      throw UsageError("submit sets --chunk slurm itself; give --frames-per-task K to size the tasks");
    raw.chunk = "slurm";  // what every task runs with; --frames-per-task is then allowed
    if (!raw.script.empty()) cmd.submit.script = raw.script;
    std::vector<std::string> options = tokens;
    const auto scene = std::find(options.begin(), options.end(), raw.scene);
    if (scene != options.end()) options.erase(scene);
    cmd.submit.renderOptions = renderOptionsOf(options);
  }
  cmd.render = convert(raw, kind == Command::Kind::Submit ? name + " slurm" : name);
  return cmd;
}
}  // namespace

Command parseCommandLine(const std::vector<std::string>& args) {
  Command cmd;
  if (args.empty()) throw UsageError("no command given; try 'voxsurf render SCENE.yaml' or 'voxsurf --help'");
  const std::string& first = args[0];
  if (first == "--help" || first == "-h" || first == "help") return cmd;
  if (first == "--version") {
    cmd.kind = Command::Kind::Version;
    return cmd;
  }
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--") break;                              // sbatch's options (submit)
    if (args[i] == "--help" || args[i] == "-h") return cmd;  // help wins wherever it stands
  }
  if (first == "render") return parseTool(args, Command::Kind::Render, first, 1);
  if (first == "info") return parseTool(args, Command::Kind::Info, first, 1);
  if (first == "verify") return parseTool(args, Command::Kind::Verify, first, 1);
  if (first == "preview") return parseTool(args, Command::Kind::Preview, first, 1);
  if (first == "movie") return parseTool(args, Command::Kind::Movie, first, 1);
  if (first == "submit") {
    if (args.size() < 2 || args[1] != "slurm")
      throw UsageError(
          "submit needs a scheduler: voxsurf submit slurm SCENE.yaml (other farms: docs/farms.md)");
    return parseTool(args, Command::Kind::Submit, first, 2);
  }
  throw UsageError(
      "unknown command '" + first +
      "'; the commands are 'render', 'info', 'verify', 'submit', 'preview' and 'movie' (see --help)");
}

}  // namespace voxsurf::cli
