#pragma once
// SIGINT and SIGTERM (what Ctrl-C, scancel, time limits and preemption send) as a request to
// stop: while a StopSignals is alive they set `requested` instead of killing the process, so
// the frames in flight finish and are written whole. A frame that is still running `grace`
// seconds after the signal (one tile that never ends: a huge step count with no work bound) is
// not waited for: the watchdog calls the give-up callback (report, remove temporaries) and ends
// the process with 128 + the signal. The previous handlers come back when it is destroyed.
#include <atomic>
#include <condition_variable>
#include <csignal>
#include <functional>
#include <mutex>
#include <thread>

namespace voxsurf::cli {

class StopSignals {
 public:
  /// Called on the watchdog thread just before the process exits, with the exit code (130 or
  /// 143); it must not throw.
  using GiveUp = std::function<void(int exitCode)>;

  explicit StopSignals(double graceSeconds = 1.0, GiveUp onGiveUp = {});
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// Replaces the give-up callback (the signals are installed before the scene is loaded; the
  /// report that names the frames is known only once they are planned). Returns the previous one.
  GiveUp setOnGiveUp(GiveUp onGiveUp);

  /// Set by either signal; the frame graph polls it.
  const std::atomic<bool>& requested() const;
  /// 128 + the signal that arrived first (130 SIGINT, 143 SIGTERM); 0 if none did.
  int exitCode() const;

 private:
  void watch();

  struct sigaction m_oldInt {};
  struct sigaction m_oldTerm {};
  double m_graceSeconds;
  std::mutex m_mutex;  ///< guards m_onGiveUp and m_finished
  GiveUp m_onGiveUp;
  std::condition_variable m_done;
  bool m_finished = false;
  std::thread m_watchdog;
};

}  // namespace voxsurf::cli
