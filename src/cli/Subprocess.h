#pragma once
// Running another program (ffmpeg) as voxsurf's child: no shell, the arguments as given.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace voxsurf::cli {

/// `name` found as an executable file on PATH (or `name` itself when it holds a '/').
std::optional<std::filesystem::path> findProgram(const std::string& name);

/// Runs `argv` (argv[0] a path), stdin from /dev/null, stdout and stderr to `logFile`, and waits.
/// Returns its exit status (128 + signal when killed). Throws RenderError if it cannot start.
int runProgram(const std::vector<std::string>& argv, const std::filesystem::path& logFile);

/// The last `lines` lines of a text file (for error messages quoting a log).
std::string tailOfFile(const std::filesystem::path& file, int lines);

}  // namespace voxsurf::cli
