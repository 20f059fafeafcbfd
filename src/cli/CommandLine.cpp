#include "cli/CommandLine.h"

#include <charconv>
#include <cmath>

#include "surface/IndexBuilder.h"

namespace voxsurf::cli {

const char* usageText() {
  return R"(voxsurf - unified voxel/polygon ray caster (Miyazawa & Sugimoto)

Usage:
  voxsurf render SCENE.yaml [options]
  voxsurf info SCENE.yaml [--frames SPEC] [--chunk I/N] [--out PATTERN]
  voxsurf --help | --version

render options:
  --out PATH.exr       write the EXR here instead of the scene's output.exr
  --png PATH.png       also write an sRGB PNG preview here (overrides output.png)
  --threads N          worker threads (default: render.threads, 0 = all cores)
  --step S             volume sampling step in world units (overrides render.step; 0 = auto)
  --index KIND         voxel-polygon index: exact | minmax | none (overrides render.index)
  --size WxH           image size (overrides image.width / image.height)
  --repeat N           render N times and report the median time (benchmarking)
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

info prints the plan: which files, grids, time steps and index builds the frames need, and a
memory estimate; it loads no volume data.

The scene file format is documented in docs/scene-reference.md.
Exit codes: 0 success, 2 bad scene, arguments or input data, 1 render or I/O failure,
130 interrupted (SIGINT; frames already written are complete).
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
  cmd.kind = first == "info" ? Command::Kind::Info : Command::Kind::Render;
  RenderArgs& r = cmd.render;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      cmd.kind = Command::Kind::Help;
      return cmd;
    } else if (a == "--out" || a == "-o") {
      r.out = value();
    } else if (a == "--png") {
      r.png = value();
    } else if (a == "--threads") {
      r.threads = number<int>(a, value());
      if (*r.threads < 0) throw UsageError("--threads must be >= 0");
    } else if (a == "--step") {
      const std::string& text = value();
      r.step = number<double>(a, text);
      if (!(std::isfinite(*r.step) && *r.step >= 0))
        throw UsageError("--step must be a finite number >= 0, got '" + text + "'");
    } else if (a == "--index") {
      r.index = value();
      if (!parseIndexBuilder(*r.index))
        throw UsageError("--index must be " + indexBuilderChoices() + ", got '" + *r.index + "'");
    } else if (a == "--size") {
      const std::string& v = value();
      const auto x = v.find('x');
      if (x == std::string::npos) throw UsageError("--size expects WxH, e.g. 1280x720");
      r.width = number<int>(a, v.substr(0, x));
      r.height = number<int>(a, v.substr(x + 1));
      if (*r.width < 1 || *r.height < 1 || *r.width > 16384 || *r.height > 16384)
        throw UsageError("--size must be between 1x1 and 16384x16384");
    } else if (a == "--repeat") {
      r.repeat = number<int>(a, value());
      if (r.repeat < 1) throw UsageError("--repeat must be >= 1");
    } else if (a == "--frames") {
      r.frames = value();
    } else if (a == "--chunk") {
      r.chunk = value();
    } else if (a == "--resident") {
      r.resident = number<int>(a, value());
      if (*r.resident < 1) throw UsageError("--resident must be >= 1");
    } else if (a == "--resume") {
      r.resume = true;
    } else if (a == "--sequential") {
      r.sequential = true;
    } else if (a == "--no-write") {
      r.noWrite = true;
    } else if (a == "--quiet" || a == "-q") {
      r.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option '" + a + "' (see voxsurf --help)");
    } else if (r.scene.empty()) {
      r.scene = a;
    } else {
      throw UsageError("unexpected argument '" + a + "': only one scene file is rendered per call");
    }
  }
  if (r.scene.empty()) throw UsageError(first + " needs a scene file: voxsurf " + first + " SCENE.yaml");
  return cmd;
}

}  // namespace voxsurf::cli
