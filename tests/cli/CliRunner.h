#pragma once
// Runs the real voxsurf binary (VOXSURF_BINARY) in a working directory and captures its exit
// code, stdout and stderr; lists what a run left on disk; compares images bit for bit. Used by
// the CLI end-to-end tests.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <thread>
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

/// Names of the files in `dir` that end in .exr (final names; temporaries end in "-<n>").
inline std::set<std::string> finalExrs(const std::filesystem::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".exr") names.insert(e.path().filename().string());
  return names;
}

/// Sets (or with nullopt unsets) an environment variable for the scope; restores it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, std::optional<std::string> value) : m_name(name) {
    if (const char* old = std::getenv(name)) m_old = old;
    if (value)
      ::setenv(name, value->c_str(), 1);
    else
      ::unsetenv(name);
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

/// `voxsurf args...` started in the background (fork + exec) in `cwd`, stderr to a file beside
/// it, so a test can watch its outputs appear and signal it. Killed if still running at the end.
class BackgroundRun {
 public:
  BackgroundRun(const std::filesystem::path& cwd, const std::vector<std::string>& args)
      : m_err(cwd.parent_path() / (cwd.filename().string() + ".bg.stderr")) {
    std::vector<std::string> words{VOXSURF_BINARY};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    const std::string dir = cwd.string(), err = m_err.string();
    m_pid = ::fork();
    if (m_pid == 0) {
      const int in = ::open("/dev/null", O_RDONLY);
      const int out = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (in < 0 || out < 0 || ::chdir(dir.c_str()) != 0) ::_exit(126);
      ::dup2(in, 0);
      ::dup2(in, 1);  // nothing is expected on stdout
      ::dup2(out, 2);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  ~BackgroundRun() {
    if (m_pid > 0 && !m_status) {
      ::kill(m_pid, SIGKILL);
      ::waitpid(m_pid, nullptr, 0);
    }
  }

  bool started() const { return m_pid > 0; }

  /// Waits until `dir` holds at least `count` final .exr files; false if the process exited
  /// first or `timeoutSeconds` passed.
  bool waitForOutputs(const std::filesystem::path& dir, std::size_t count, double timeoutSeconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
    while (std::chrono::steady_clock::now() < until) {
      if (finalExrs(dir).size() >= count) return true;
      int status = 0;
      if (::waitpid(m_pid, &status, WNOHANG) == m_pid) {
        m_status = status;
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }

  void signal(int sig) const { ::kill(m_pid, sig); }

  /// Waits for the process to end: its exit code (128 + signal if killed) and stderr.
  CliRun wait() {
    if (!m_status) {
      int status = 0;
      ::waitpid(m_pid, &status, 0);
      m_status = status;
    }
    CliRun run;
    if (WIFEXITED(*m_status)) run.exitCode = WEXITSTATUS(*m_status);
    if (WIFSIGNALED(*m_status)) run.exitCode = 128 + WTERMSIG(*m_status);
    run.err = readFile(m_err);
    return run;
  }

 private:
  std::filesystem::path m_err;
  pid_t m_pid = -1;
  std::optional<int> m_status;
};

}  // namespace voxsurf::test
