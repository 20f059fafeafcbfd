#include "cli/RenderLog.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>

namespace voxsurf::cli {

namespace {
std::string clock(double s) {
  char buf[32];
  const int t = int(s + 0.5);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%d:%02d:%02d", t / 3600, (t / 60) % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%d:%02d", t / 60, t % 60);
  return buf;
}
// "step 0.01, est. error RMSE 3.4e-04, max 3.1e-02": the worst of the frame's views.
std::string errorText(const FrameReport& r) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "step %.4g", r.render.step);
  std::string out = buf;
  double rmse = 0, maxAbs = 0;
  bool any = false;
  for (const ErrorEstimate& e : r.errors) {
    if (!e.valid) continue;
    any = true;
    rmse = std::max(rmse, e.rmse);
    maxAbs = std::max(maxAbs, e.maxAbs);
  }
  if (any) {
    std::snprintf(buf, sizeof buf, ", est. error RMSE %.2e, max %.2e", rmse, maxAbs);
    out += buf;
  }
  return out;
}
}  // namespace

RenderLog::RenderLog(std::string sceneName, int totalFrames, bool quiet, bool tty)
    : m_scene(std::move(sceneName)), m_total(totalFrames), m_quiet(quiet), m_tty(tty && !quiet) {}

ProgressFn RenderLog::tileProgress() {
  if (!m_tty || m_total != 1) return {};
  return [this](double f) {
    const int pct = int(f * 100);
    std::lock_guard lock(m_mutex);
    if (pct == m_lastPercent) return;
    m_lastPercent = pct;
    m_progressShown = true;
    std::fprintf(stderr, "\rrendering %s: %3d%%", m_scene.c_str(), pct);
    std::fflush(stderr);
  };
}

void RenderLog::frameWritten(const FrameJob& job, const FrameReport& report) {
  ++m_done;
  m_lastPercent = -1;
  if (m_quiet || m_total == 1) return;  // a single frame gets the summary instead
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  const double eta = elapsed / m_done * (m_total - m_done);
  if (m_tty) {
    const int width = 30, fill = m_done * width / m_total;
    std::fprintf(stderr, "\r[%.*s%*s] %d/%d frames  %.2f s/frame  ETA %s ", fill,
                 "##############################", width - fill, "", m_done, m_total, report.renderSeconds,
                 clock(eta).c_str());
    m_progressShown = true;
  } else {
    std::fprintf(stderr, "voxsurf: frame %d (%d/%d) rendered in %.3f s, %s, ETA %s\n", job.frame, m_done,
                 m_total, report.renderSeconds, errorText(report).c_str(), clock(eta).c_str());
  }
  std::fflush(stderr);
}

void RenderLog::finishProgress() {
  if (!m_progressShown) return;
  std::fprintf(stderr, m_total == 1 ? "\r\033[K" : "\n");
  m_progressShown = false;
}

void RenderLog::stillSummary(const FrameJob& job, const FrameReport& r, double sceneLoadSeconds, int width,
                             int height, int repeat, bool wrote) const {
  if (m_quiet) return;
  std::fprintf(stderr, "voxsurf: %s %dx%d in %.3f s", m_scene.c_str(), width, height, r.renderSeconds);
  if (repeat > 1)
    std::fprintf(stderr, " (median of %d, min %.3f, max %.3f)", repeat, r.repeatSeconds.front(),
                 r.repeatSeconds.back());
  std::fprintf(stderr,
               "\n  load %.3f s, index %s over %dx%dx%d cells: %zu occupied, %zu entries, %.1f KiB, built in "
               "%.2f ms\n",
               sceneLoadSeconds + r.loadSeconds, toString(r.indexBuilder), r.indexCells[0], r.indexCells[1],
               r.indexCells[2], r.index.occupiedCells, r.index.entries,
               double(r.index.bytes + r.index.occupancyBytes) / 1024.0, r.index.buildSeconds * 1e3);
  std::fprintf(stderr, "  prepare %.3f s, %zu triangles (%zu degenerate skipped), step %.5g\n",
               r.prepareSeconds, r.triangles, r.degenerateTriangles, r.render.step);
  std::fprintf(stderr, "  %llu rays, %llu volume samples (%.2f M samples/s), %llu triangle tests\n",
               (unsigned long long)r.render.rays, (unsigned long long)r.render.samples,
               double(r.render.samples) / std::max(r.render.seconds, 1e-9) / 1e6,
               (unsigned long long)r.render.triangleTests);
  errorSummary(r);
  if (!wrote) return;
  std::string files;
  for (const auto& o : job.outputs()) files += (files.empty() ? "" : ", ") + o.string();
  if (!job.png.empty()) files += " and " + job.png.string();
  std::fprintf(stderr, "  wrote %s\n", files.c_str());
}

void RenderLog::errorSummary(const FrameReport& r) const {
  const StepChoiceResult& c = r.stepChoice;
  if (c.trials > 0)
    std::fprintf(stderr, "  target error: step %.4g chosen in %d trial(s), %.3f s, %llu volume samples\n",
                 c.step, c.trials, c.seconds, (unsigned long long)c.samples);
  for (std::size_t v = 0; v < r.errors.size(); ++v) {
    const ErrorEstimate& e = r.errors[v];
    const std::string view = r.errors.size() > 1 ? " (view " + std::to_string(v) + ")" : "";
    if (!e.valid) {
      std::fprintf(stderr, "  error estimate%s: off (render.error_estimate: false)\n", view.c_str());
    } else if (e.pixels == 0) {
      std::fprintf(stderr, "  error estimate%s: exact (no visible volume is sampled)\n", view.c_str());
    } else {
      std::fprintf(
          stderr,
          "  error estimate%s at step %.4g: RMSE %.3e, max %.3e (order %.2f; %d pixels at h/2 and 2h, "
          "%d more at h/2 searching the max, %d at h/4 confirming it, %.3f s = %.1f %% of the render)\n",
          view.c_str(), e.step, e.rmse, e.maxAbs, e.order, e.pixels, e.searchPixels, e.confirmPixels,
          e.seconds, 100.0 * e.seconds / std::max(r.renderSeconds, 1e-9));
    }
  }
}

void RenderLog::animationSummary(const FrameGraphStats& stats, bool sequential) const {
  if (m_quiet) return;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::fprintf(stderr,
               "voxsurf: %d frames in %.2f s (%.2f frames/s, %s); %d volume loads, %d index builds, peak %d "
               "resident step(s) (%.1f MiB of volume data), max RSS %.1f MiB\n",
               stats.framesWritten, stats.seconds, stats.framesWritten / std::max(stats.seconds, 1e-9),
               sequential ? "sequential" : "task graph", stats.stepLoads, stats.indexBuilds,
               stats.peakResidentSteps, double(stats.peakResidentBytes) / (1024.0 * 1024.0),
               double(usage.ru_maxrss) / 1024.0);
}

}  // namespace voxsurf::cli
