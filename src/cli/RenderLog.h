#pragma once
// What `voxsurf render` prints on stderr: a progress bar on a terminal (tiles of a single
// frame, frames of an animation), one line per frame otherwise, and a summary: the detailed
// one for a single frame (timings, index, samples), the throughput one for several.
#include <chrono>
#include <filesystem>
#include <mutex>
#include <string>

#include "pipeline/FrameGraph.h"

namespace voxsurf::cli {

class RenderLog {
 public:
  /// `quiet` prints nothing; `tty` draws progress in place (\r) instead of printing lines.
  RenderLog(std::string sceneName, int totalFrames, bool quiet, bool tty);

  /// For FrameGraphOptions::renderProgress (a single frame on a terminal); empty otherwise.
  ProgressFn tileProgress();
  /// For FrameGraphOptions::onFrameWritten.
  void frameWritten(const FrameJob& job, const FrameReport& report);
  /// Ends the progress line (call before any other output).
  void finishProgress();

  /// The single-frame summary.
  void stillSummary(const FrameJob& job, const FrameReport& report, double sceneLoadSeconds, int width,
                    int height, int repeat, bool wrote) const;
  /// The error lines of the single-frame summary: the step search (render.target_error) and
  /// each view's estimate.
  void errorSummary(const FrameReport& report) const;
  /// The several-frames summary.
  void animationSummary(const FrameGraphStats& stats, bool sequential) const;

 private:
  std::string m_scene;
  int m_total;
  bool m_quiet, m_tty;
  int m_done = 0;
  std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
  std::mutex m_mutex;
  int m_lastPercent = -1;
  bool m_progressShown = false;
};

}  // namespace voxsurf::cli
