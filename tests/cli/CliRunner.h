#pragma once
// Runs the real voxsurf binary (VOXSURF_BINARY) in a working directory and captures its exit
// code, stdout and stderr; lists what a run left on disk; compares images bit for bit. Used by
// the CLI end-to-end tests.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "base/Image.h"
#include "support/TestSupport.h"

namespace voxsurf::test {

struct CliRun {
  int exitCode = -1;  ///< the process's exit status; 128 + signal number when a signal killed it
  std::string out;    ///< everything written to stdout
  std::string err;    ///< everything written to stderr
};

/// The running test's working directory, <testDir()>/work, created empty; runVoxsurf keeps the
/// captured output beside it, so listings of it show only what the command wrote.
inline std::filesystem::path workDir() {
  const std::filesystem::path dir = testDir() / "work";
  std::filesystem::create_directories(dir);
  return dir;
}

/// `s` as one single-quoted POSIX shell word.
inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Runs `voxsurf args...` with `cwd` as working directory and stdin from /dev/null. Its stdout
/// and stderr are captured in files beside `cwd` (not inside it), so listings of `cwd` show
/// only what the command itself wrote. With timeoutSeconds > 0 a run still going then is
/// killed (exit code 137).
inline CliRun runVoxsurf(const std::filesystem::path& cwd, const std::vector<std::string>& args,
                         int timeoutSeconds = 0) {
  const std::filesystem::path outFile = cwd.parent_path() / (cwd.filename().string() + ".stdout");
  const std::filesystem::path errFile = cwd.parent_path() / (cwd.filename().string() + ".stderr");
  std::string command = "cd " + shellQuote(cwd.string()) + " && exec ";
  if (timeoutSeconds > 0) command += "timeout -s KILL " + std::to_string(timeoutSeconds) + " ";
  command += shellQuote(VOXSURF_BINARY);
  for (const std::string& a : args) command += " " + shellQuote(a);
  command += " </dev/null >" + shellQuote(outFile.string()) + " 2>" + shellQuote(errFile.string());
  const int status = std::system(command.c_str());
  CliRun run;
  if (status != -1 && WIFEXITED(status)) run.exitCode = WEXITSTATUS(status);
  if (status != -1 && WIFSIGNALED(status)) run.exitCode = 128 + WTERMSIG(status);
  run.out = readFile(outFile);
  run.err = readFile(errFile);
  return run;
}

/// The run's exit code and output, for failure messages.
inline std::string runSummary(const CliRun& r) {
  return "exit code " + std::to_string(r.exitCode) + "\n--- stdout:\n" + r.out + "--- stderr:\n" + r.err;
}

/// Whether two images are bit-identical in size, RGBA and depth.
inline ::testing::AssertionResult sameBits(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height)
    return ::testing::AssertionFailure()
           << a.width << "x" << a.height << " vs " << b.width << "x" << b.height;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    if (std::memcmp(&a.pixels[i], &b.pixels[i], sizeof(Rgba)) != 0 ||
        std::memcmp(&a.depth[i], &b.depth[i], sizeof(float)) != 0)
      return ::testing::AssertionFailure()
             << "first difference at pixel " << i % std::size_t(a.width) << ", " << i / std::size_t(a.width);
  }
  return ::testing::AssertionSuccess();
}

/// Every file and directory under `dir`, relative and '/'-separated; directories end in '/'.
inline std::set<std::string> listTree(const std::filesystem::path& dir) {
  std::set<std::string> entries;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string rel = std::filesystem::relative(e.path(), dir).generic_string();
    entries.insert(e.is_directory() ? rel + "/" : rel);
  }
  return entries;
}

}  // namespace voxsurf::test
