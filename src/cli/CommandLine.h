#pragma once
// Argument parsing for the voxsurf command. Errors throw UsageError (exit code 2).
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace voxsurf::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RenderArgs {
  std::filesystem::path scene;
  std::optional<std::filesystem::path> out;  ///< overrides output.exr
  std::optional<std::filesystem::path> png;  ///< overrides output.png
  std::optional<int> threads;                ///< overrides render.threads
  std::optional<double> step;                ///< overrides render.step
  std::optional<std::string> index;          ///< overrides render.index
  std::optional<int> width, height;          ///< override image size
  bool quiet = false;
  bool noWrite = false;  ///< render only (benchmarks)
  int repeat = 1;        ///< render this many times, report the median time
};

struct Command {
  enum class Kind { Help, Version, Render } kind = Kind::Help;
  RenderArgs render;
};

Command parseCommandLine(const std::vector<std::string>& args);
const char* usageText();

}  // namespace voxsurf::cli
