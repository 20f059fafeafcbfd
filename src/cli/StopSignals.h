#pragma once
// SIGINT and SIGTERM (what Ctrl-C, scancel, time limits and preemption send) as a request to
// stop: while a StopSignals is alive they set `requested` instead of killing the process, so
// the frames in flight finish and are written whole. A frame that is still running `grace`
// seconds after the signal (one long still, a huge step count) is not waited for: the watchdog
// calls `onGiveUp` (report, remove temporaries) and ends the process with 128 + the signal.
// The previous handlers come back when it is destroyed.
#include <atomic>
#include <condition_variable>
#include <csignal>
#include <functional>
#include <mutex>
#include <thread>

namespace voxsurf::cli {

class StopSignals {
 public:
  /// `onGiveUp` runs on the watchdog thread just before the process exits; it must not throw.
  explicit StopSignals(double graceSeconds = 1.0, std::function<void()> onGiveUp = {});
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// Set by either signal; the frame graph polls it.
  const std::atomic<bool>& requested() const;
  /// 128 + the signal that arrived first (130 SIGINT, 143 SIGTERM); 0 if none did.
  int exitCode() const;

 private:
  void watch();

  struct sigaction m_oldInt {};
  struct sigaction m_oldTerm {};
  double m_graceSeconds;
  std::function<void()> m_onGiveUp;
  std::mutex m_mutex;
  std::condition_variable m_done;
  bool m_finished = false;
  std::thread m_watchdog;
};

}  // namespace voxsurf::cli
