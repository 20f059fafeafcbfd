#include "cli/CommandLine.h"

#include <charconv>
#include <cmath>

#include <CLI/CLI.hpp>

#include "surface/IndexBuilder.h"

namespace voxsurf::cli {

const char* usageText() {
  return R"(voxsurf - unified voxel/polygon ray caster (Miyazawa & Sugimoto)

Usage:
  voxsurf render SCENE.yaml [options]
  voxsurf info SCENE.yaml [--frames SPEC] [--chunk I/N] [--out PATTERN] [--size WxH]
  voxsurf --help | --version

render options:
  --out PATH.exr       write the EXR here instead of the scene's output.exr; a scene preview
                       (output.png) moves with it: same path and stem, .png
  --png PATH.png       write the sRGB PNG preview here (overrides output.png and --out's)
  --no-png             write no PNG preview
  --threads N          worker threads (default: render.threads, 0 = all cores)
  --step S             volume sampling step in world units (overrides render.step; 0 = auto)
  --target-error E     choose the step so that the estimated error (render.error_metric, RMSE
                       by default) is <= E (overrides render.target_error; 0 = off)
  --index KIND         voxel-polygon index: exact | minmax | none (overrides render.index)
  --size WxH           image size (overrides image.width / image.height)
  --repeat N           render every frame N times and report the median time (benchmarking)
  --no-write           render only, write no files (benchmarking)
  --quiet              no progress or summary on stderr

animation options (render and info):
  --frames SPEC        frames to render: 1-240x2, 1,5,10-20, 7 (overrides animation.frames)
  --chunk I/N          render only the I-th of N contiguous chunks of the frames (render farms);
                       I = slurm takes I from SLURM_ARRAY_TASK_ID (submit with --array=1-N)
  --resume             skip frames whose output files already exist (outputs are written under a
                       temporary name and renamed, so an existing file is a complete frame)
  --resident N         volume time steps kept loaded at once (overrides animation.resident_steps)
  --sequential         render frames one after another without overlapping loads and writes
  --out PATTERN        output pattern: #### or %04d for the frame, %V / %v for the view (stereo)

A still image is a one-frame animation: every scene, whatever its volume kind (.vtk, .vtr,
.vdb, sequences, .pvd) and frame count, takes the same route and honours the same flags.

info prints the plan: which files, grids, time steps and index builds the frames need, and a
memory estimate; it loads no volume data. It takes the render options that change the plan.

The scene file format is documented in docs/scene-reference.md.
Exit codes: 0 success, 2 bad scene, arguments or input data, 1 render or I/O failure,
130 interrupted (SIGINT), 143 terminated (SIGTERM); frames already written are complete.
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
  std::string scene, out, png, threads, step, targetError, index, size, repeat, frames, chunk, resident;
  bool noPng = false, resume = false, sequential = false, quiet = false, noWrite = false;
};

void addOptions(CLI::App& app, RawArgs& raw) {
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
  app.add_option("--resident", raw.resident);
  app.add_flag("--resume", raw.resume);
  app.add_flag("--sequential", raw.sequential);
  app.add_flag("--no-write", raw.noWrite);
  app.add_flag("--quiet,-q", raw.quiet);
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
    if (*r.threads < 0) throw UsageError("--threads must be >= 0");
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
  if (!raw.size.empty()) {
    const auto x = raw.size.find('x');
    if (x == std::string::npos) throw UsageError("--size expects WxH, e.g. 1280x720");
    r.width = number<int>("--size", raw.size.substr(0, x));
    r.height = number<int>("--size", raw.size.substr(x + 1));
    if (*r.width < 1 || *r.height < 1 || *r.width > 16384 || *r.height > 16384)
      throw UsageError("--size must be between 1x1 and 16384x16384");
  }
  if (!raw.repeat.empty()) {
    r.repeat = number<int>("--repeat", raw.repeat);
    if (r.repeat < 1) throw UsageError("--repeat must be >= 1");
  }
  if (!raw.frames.empty()) r.frames = raw.frames;
  if (!raw.chunk.empty()) r.chunk = raw.chunk;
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
  if (first != "render" && first != "info")
    throw UsageError("unknown command '" + first + "'; the commands are 'render' and 'info' (see --help)");
  for (std::size_t i = 1; i < args.size(); ++i)
    if (args[i] == "--help" || args[i] == "-h") return cmd;  // help wins wherever it stands
  cmd.kind = first == "info" ? Command::Kind::Info : Command::Kind::Render;

  CLI::App app{"voxsurf"};
  app.set_help_flag();  // --help is handled above, with this command's own usage text
  app.allow_extras(false);
  RawArgs raw;
  addOptions(app, raw);
  // CLI11 parses a reversed vector of arguments (argv without the program name).
  std::vector<std::string> rest(args.rbegin(), args.rend() - 1);
  try {
    app.parse(rest);
  } catch (const CLI::ParseError& e) {
    rethrowParseError(e, app);
  }
  cmd.render = convert(raw, first);
  return cmd;
}

}  // namespace voxsurf::cli
