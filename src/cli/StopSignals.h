#pragma once
// SIGINT and SIGTERM (what Ctrl-C, scancel, time limits and preemption send) as a request to
// stop: while a StopSignals is alive they set `requested` instead of killing the process, so
// the frames in flight finish and are written whole. The previous handlers come back when it
// is destroyed.
#include <atomic>
#include <csignal>

namespace voxsurf::cli {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// Set by either signal; the frame graph polls it.
  const std::atomic<bool>& requested() const;
  /// 128 + the signal that arrived first (130 SIGINT, 143 SIGTERM); 0 if none did.
  int exitCode() const;

 private:
  struct sigaction m_oldInt {};
  struct sigaction m_oldTerm {};
};

}  // namespace voxsurf::cli
