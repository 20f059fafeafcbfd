#pragma once
// Argument parsing for the voxsurf command. Errors throw UsageError (exit code 2).
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "surface/IndexBuilder.h"

namespace voxsurf::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// SIGINT (exit code 130) or SIGTERM (143) stopped a render; frames written so far are complete.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(const std::string& what, int code) : std::runtime_error(what), exitCode(code) {}
  int exitCode;
};

struct RenderArgs {
  std::filesystem::path scene;
  std::optional<std::filesystem::path> out;  ///< overrides output.exr
  std::optional<std::filesystem::path> png;  ///< overrides output.png (and the one --out moves)
  bool noPng = false;                        ///< write no preview
  std::optional<int> threads;                ///< overrides render.threads
  std::optional<double> step;                ///< overrides render.step
  std::optional<double> targetError;         ///< overrides render.target_error (0 = off)
  std::optional<IndexBuilder> index;         ///< overrides render.index
  std::optional<int> width, height;          ///< override image size
  std::optional<std::string> frames;         ///< --frames spec (animation)
  std::optional<std::string> chunk;          ///< --chunk I/N, I, slurm or slurm/N
  std::optional<int> framesPerTask;          ///< --frames-per-task K (chunks of K frames)
  bool resume = false;                       ///< skip frames whose outputs exist
  std::optional<int> resident;               ///< overrides animation.resident_steps
  bool sequential = false;                   ///< no overlap between frames (reference for the graph)
  bool quiet = false;
  bool noWrite = false;               ///< render only (benchmarks)
  int repeat = 1;                     ///< render this many times, report the median time
  std::optional<std::string> preset;  ///< --preset: a quality preset instead of render.preset
  // preview
  int every = 0;                               ///< contact sheet: every Nth frame; 0 = about 12 thumbnails
  std::optional<int> thumbWidth, thumbHeight;  ///< contact-sheet thumbnail size
  std::optional<std::filesystem::path> pathPng, sheetPng;
  // movie
  std::string stereoMovie = "side-by-side";  ///< --stereo side-by-side | separate
};

/// `voxsurf submit slurm SCENE [render options] [-- sbatch options]`.
struct SubmitArgs {
  std::optional<std::filesystem::path> script;  ///< --script PATH: write it here (default: stdout)
  std::vector<std::string> renderOptions;       ///< the render options as given, for the task line
  std::vector<std::string> sbatchOptions;       ///< everything after "--"
};

struct Command {
  enum class Kind { Help, Version, Render, Info, Verify, Submit, Preview, Movie } kind = Kind::Help;
  RenderArgs render;
  SubmitArgs submit;
};

Command parseCommandLine(const std::vector<std::string>& args);
const char* usageText();

}  // namespace voxsurf::cli
