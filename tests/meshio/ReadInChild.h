#pragma once
// Runs a mesh read in a forked child process with a deadline, so a test of bad input can
// observe a crash (heap corruption, SIGSEGV), a hang or console output as a failure of that
// test instead of taking the whole test binary down or blocking it forever.
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
#include <iostream>
#include <string>

#include "base/Error.h"

namespace voxsurf::test {

struct ChildRead {
  enum class Outcome { Loaded, InputError, OtherException, Crashed, TimedOut } outcome = Outcome::Crashed;
  int signal = 0;           ///< when Crashed
  std::string message;      ///< what() of the exception thrown
  std::string consoleText;  ///< everything the child wrote to stdout and stderr
};

inline std::string describe(const ChildRead& r) {
  const char* names[] = {"loaded", "InputError", "another exception", "crashed", "timed out"};
  std::string s = names[int(r.outcome)];
  if (r.outcome == ChildRead::Outcome::Crashed) s += " (signal " + std::to_string(r.signal) + ")";
  if (!r.message.empty()) s += ": " + r.message;
  if (!r.consoleText.empty()) s += "\n--- console output:\n" + r.consoleText.substr(0, 2000);
  return s;
}

/// Runs `read` in a child; Loaded when it returns, InputError/OtherException when it throws.
inline ChildRead readInChild(const std::function<void()>& read, double timeoutSeconds = 20) {
  int result[2], console[2];
  if (::pipe(result) != 0 || ::pipe(console) != 0) throw std::runtime_error("pipe failed");
  std::fflush(nullptr);
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::close(result[0]);
    ::close(console[0]);
    ::dup2(console[1], 1);
    ::dup2(console[1], 2);
    std::string out;
    try {
      read();
      out = "L";
    } catch (const InputError& e) {
      out = std::string("I") + e.what();
    } catch (const std::exception& e) {
      out = std::string("E") + e.what();
    }
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    for (std::size_t done = 0; done < out.size();) {
      const ssize_t n = ::write(result[1], out.data() + done, out.size() - done);
      if (n <= 0) break;
      done += std::size_t(n);
    }
    ::_exit(0);
  }
  ::close(result[1]);
  ::close(console[1]);
  ChildRead r;
  std::string resultText;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  bool open[2] = {true, true};
  bool timedOut = false;
  char buffer[4096];
  while (open[0] || open[1]) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timedOut = true;
      break;
    }
    pollfd fds[2] = {{result[0], POLLIN, 0}, {console[0], POLLIN, 0}};
    if (::poll(fds, 2, int(left.count())) <= 0) continue;
    for (int k = 0; k < 2; ++k) {
      if (!open[k] || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = ::read(fds[k].fd, buffer, sizeof buffer);
      if (n <= 0) {
        open[k] = false;
      } else if (k == 0) {
        resultText.append(buffer, std::size_t(n));
      } else if (r.consoleText.size() < 65536) {
        r.consoleText.append(buffer, std::size_t(n));
      }
    }
  }
  if (timedOut) ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(result[0]);
  ::close(console[0]);
  if (timedOut) {
    r.outcome = ChildRead::Outcome::TimedOut;
  } else if (WIFSIGNALED(status)) {
    r.outcome = ChildRead::Outcome::Crashed;
    r.signal = WTERMSIG(status);
  } else if (resultText.empty()) {
    r.outcome = ChildRead::Outcome::Crashed;  // exited without reporting (std::exit, abort caught)
  } else {
    r.outcome = resultText[0] == 'L'   ? ChildRead::Outcome::Loaded
                : resultText[0] == 'I' ? ChildRead::Outcome::InputError
                                       : ChildRead::Outcome::OtherException;
    r.message = resultText.substr(1);
  }
  return r;
}

}  // namespace voxsurf::test
