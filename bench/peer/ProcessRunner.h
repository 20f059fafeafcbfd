#pragma once
// Runs a program and times the whole process (spawn to exit), as a user waiting for it would.
#include <filesystem>
#include <string>
#include <vector>

namespace voxsurf::peer {

struct ProcessResult {
  int exitCode = -1;  ///< -1: could not start; 128 + n: killed by signal n
  double wallSeconds = 0;
  double cpuSeconds = 0;  ///< user + system time of the child (all its threads)
  std::string output;     ///< stdout and stderr, interleaved
};

/// Runs argv[0] (looked up in PATH when it has no '/') with its stdout and stderr sent to
/// `logFile`, which is then read back into `output`.
ProcessResult runProcess(const std::vector<std::string>& argv, const std::filesystem::path& logFile);

/// The command as one shell-quoted line (for the report: it can be pasted into a shell).
std::string shellLine(const std::vector<std::string>& argv);

/// `name` if it contains '/', else the first PATH entry holding an executable `name`; "" if none.
std::string findExecutable(const std::string& name);

}  // namespace voxsurf::peer
