#include "pipeline/FrameGraph.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <map>
#include <memory>
#include <mutex>

#include <tbb/flow_graph.h>

#include "pipeline/FramePreparation.h"
#include "pipeline/InterpolatedVolume.h"
#include "pipeline/TargetStep.h"
#include "render/Renderer.h"

namespace voxsurf {

namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Volume steps shared by in-flight frames. A step stays while an in-flight frame holds it or
// the next frame to be loaded needs it.
class StepCache {
 public:
  StepCache(const std::vector<FrameJob>& jobs, FrameSource& source, FrameGraphStats& stats)
      : m_jobs(jobs), m_source(source), m_stats(stats) {}

  // Loads job i's steps (missing ones only) and returns the frame's volume.
  std::shared_ptr<const Volume> acquire(std::size_t i) {
    std::vector<std::shared_ptr<const Volume>> steps;
    std::lock_guard lock(m_mutex);
    m_nextToLoad = i + 1;
    for (const auto& [step, weight] : m_jobs[i].steps.steps) {
      auto it = m_steps.find(step);
      if (it == m_steps.end()) {
        std::shared_ptr<const Volume> v = m_source.loadStep(step);  // under the lock: loads are serial anyway
        ++m_stats.stepLoads;
        it = m_steps.emplace(step, Entry{std::move(v), 0}).first;
      }
      ++it->second.holders;
      steps.push_back(it->second.volume);
    }
    int count = 0;
    std::size_t bytes = 0;
    for (const auto& [s, e] : m_steps) {
      ++count;
      bytes += e.volume->memoryBytes();
    }
    m_stats.peakResidentSteps = std::max(m_stats.peakResidentSteps, count);
    m_stats.peakResidentBytes = std::max(m_stats.peakResidentBytes, bytes);
    if (steps.empty()) return nullptr;
    if (steps.size() == 1) return steps[0];
    return std::make_shared<InterpolatedVolume>(steps[0], steps[1], m_jobs[i].steps.steps[1].second);
  }

  void release(std::size_t i) {
    std::lock_guard lock(m_mutex);
    for (const auto& [step, weight] : m_jobs[i].steps.steps) {
      auto it = m_steps.find(step);
      if (it == m_steps.end() || --it->second.holders > 0) continue;
      if (!neededNext(step)) m_steps.erase(it);
    }
  }

 private:
  bool neededNext(int step) const {
    if (m_nextToLoad >= m_jobs.size()) return false;
    for (const auto& [s, w] : m_jobs[m_nextToLoad].steps.steps)
      if (s == step) return true;
    return false;
  }
  struct Entry {
    std::shared_ptr<const Volume> volume;
    int holders;
  };
  const std::vector<FrameJob>& m_jobs;
  FrameSource& m_source;
  FrameGraphStats& m_stats;
  std::mutex m_mutex;
  std::map<int, Entry> m_steps;
  std::size_t m_nextToLoad = 0;
};

// Reuses the previous frame's surfaces and index while its (lattice, surfaces) state holds.
class Preparer {
 public:
  Preparer(FrameSource& source, FrameGraphStats& stats) : m_source(source), m_stats(stats) {}

  std::shared_ptr<PreparedSurfaces> prepare(const FrameJob& job, const std::shared_ptr<const Volume>& volume,
                                            FrameReport& report) {
    if (m_last && m_last->fits(job.meshStateKey, volume.get())) return m_last;
    const auto t0 = std::chrono::steady_clock::now();
    m_last = prepareSurfaces(m_source, job, volume.get());
    ++m_stats.indexBuilds;
    report.indexBuilt = true;
    report.prepareSeconds = since(t0);
    return m_last;
  }

 private:
  FrameSource& m_source;
  FrameGraphStats& m_stats;
  std::shared_ptr<PreparedSurfaces> m_last;
};

struct InFlight {
  std::size_t index = 0;
  std::shared_ptr<const Volume> volume;
  std::shared_ptr<PreparedSurfaces> prepared;
  std::vector<Image> images;
  FrameReport report;
};
using Msg = std::shared_ptr<InFlight>;

std::shared_ptr<const Volume> loadVolume(StepCache& cache, std::size_t index, FrameReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  auto v = cache.acquire(index);
  report.loadSeconds = since(t0);
  return v;
}

/// Thrown from the tile callback when a stop is requested: the frame in flight is abandoned
/// (never written), so SIGTERM/SIGINT end a long frame within one tile's time.
struct FrameAbandoned {};

/// options.renderProgress, plus the stop check after every tile.
ProgressFn tileCallback(const FrameGraphOptions& options) {
  if (!options.cancel) return options.renderProgress;
  return [&options](double fraction) {
    if (options.cancel->load()) throw FrameAbandoned{};
    if (options.renderProgress) options.renderProgress(fraction);
  };
}

// Renders every view `options.repeat` times, at the step `target` gives; the report gets the
// median time and the last repeat's statistics, summed over the views, and each view's error
// estimate (after the timed renders).
std::vector<Image> renderViews(const FrameJob& job, InFlight& m, FrameSource& source,
                               const FrameGraphOptions& options, TargetStep& target) {
  const RenderScene scene = frameRenderScene(source, m.volume.get(), *m.prepared);
  FrameReport& r = m.report;
  const RenderSettings settings = target.settingsFor(scene, job, source.settings(), r.stepChoice);
  std::vector<Image> images;
  const ProgressFn progress = tileCallback(options);
  // The estimate's first stage is traced with the frame, tile by tile (render/Renderer.h,
  // SideRender); its share of the render's time is moved to the estimate's seconds.
  std::vector<SideRender> stage1(job.views.size());
  for (int rep = 0; rep < std::max(1, options.repeat); ++rep) {
    images.clear();
    r.render = RenderStats{};
    double seconds = 0;
    for (std::size_t vi = 0; vi < job.views.size(); ++vi) {
      const ViewJob& v = job.views[vi];
      RenderStats st;
      SideRender* side = nullptr;
      if (settings.error.estimate) {
        stage1[vi] = errorEstimateSide(scene, v.camera, settings);
        if (!stage1[vi].pixels.empty()) side = &stage1[vi];
      }
      images.push_back(renderImage(scene, v.camera, settings, &st, progress, side));
      if (side) st.seconds = std::max(0.0, st.seconds - side->threadSeconds / std::max(1, side->threads));
      seconds += st.seconds;
      r.render.seconds += st.seconds;
      r.render.rays += st.rays;
      r.render.samples += st.samples;
      r.render.triangleTests += st.triangleTests;
      r.render.step = st.step;
    }
    r.repeatSeconds.push_back(seconds);
  }
  std::sort(r.repeatSeconds.begin(), r.repeatSeconds.end());
  r.renderSeconds = r.repeatSeconds[r.repeatSeconds.size() / 2];
  r.errors.clear();
  for (std::size_t v = 0; v < job.views.size(); ++v) {
    ErrorEstimate e;
    if (settings.error.estimate)
      e = estimateError(scene, job.views[v].camera, settings, images[v], stage1[v]);
    e.step = r.render.step;
    r.errors.push_back(e);
  }
  const PreparedSurfaces& p = *m.prepared;
  r.index = p.accel.index.stats();
  r.indexBuilder = p.accel.index.builder();
  for (int a = 0; a < 3; ++a) r.indexCells[a] = p.accel.grid.lattice.cellCount(a);
  r.triangles = p.surfaces.size();
  r.degenerateTriangles = p.surfaces.skippedDegenerate();
  return images;
}

}  // namespace

FrameGraphStats runFrameGraph(const std::vector<FrameJob>& jobs, FrameSource& source,
                              const FrameGraphOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  FrameGraphStats stats;
  StepCache cache(jobs, source, stats);
  Preparer preparer(source, stats);
  TargetStep target;
  std::mutex errorMutex;
  std::exception_ptr error;
  // The first failing frame (lowest index) wins; frames before it still complete, so the
  // frames written are always a prefix of the plan.
  std::atomic<std::size_t> failedAt{SIZE_MAX};
  auto fail = [&](std::size_t index) {
    std::lock_guard lock(errorMutex);
    if (index < failedAt) {
      error = std::current_exception();
      failedAt = index;
    }
  };
  auto skip = [&](const Msg& m) { return !m || m->index >= failedAt.load(); };
  auto stopped = [&] { return failedAt.load() != SIZE_MAX || (options.cancel && options.cancel->load()); };

  using namespace tbb::flow;
  graph g;
  std::size_t next = 0;
  input_node<Msg> frames(g, [&](tbb::flow_control& fc) -> Msg {
    if (next >= jobs.size() || stopped()) {
      if (next < jobs.size() && options.cancel && options.cancel->load()) stats.cancelled = true;
      fc.stop();
      return {};
    }
    auto m = std::make_shared<InFlight>();
    m->index = next++;
    return m;
  });
  limiter_node<Msg> limiter(g, std::size_t(std::max(1, options.residentFrames)));
  function_node<Msg, Msg> load(g, serial, [&](Msg m) -> Msg {
    if (skip(m)) return m;
    try {
      m->volume = loadVolume(cache, m->index, m->report);
    } catch (...) {
      fail(m->index);
    }
    return m;
  });
  function_node<Msg, Msg> prepare(g, serial, [&](Msg m) -> Msg {
    if (skip(m)) return m;
    try {
      m->prepared = preparer.prepare(jobs[m->index], m->volume, m->report);
    } catch (...) {
      fail(m->index);
    }
    return m;
  });
  std::atomic<bool> abandoned{false};
  function_node<Msg, Msg> render(g, serial, [&](Msg m) -> Msg {
    if (skip(m)) return m;
    try {
      m->images = renderViews(jobs[m->index], *m, source, options, target);
      m->prepared.reset();
    } catch (const FrameAbandoned&) {
      m->prepared.reset();
      abandoned = true;
    } catch (...) {
      fail(m->index);
    }
    return m;
  });
  function_node<Msg, continue_msg> write(g, serial, [&](Msg m) -> continue_msg {
    if (!m) return {};
    try {
      if (!skip(m) && !m->images.empty()) {
        source.writeFrame(jobs[m->index], m->images, m->report.errors);
        ++stats.framesWritten;
        if (options.onFrameWritten) options.onFrameWritten(jobs[m->index], m->report);
      }
      m->volume.reset();
      cache.release(m->index);
    } catch (...) {
      fail(m->index);
    }
    return {};
  });
  make_edge(frames, limiter);
  make_edge(limiter, load);
  make_edge(load, prepare);
  make_edge(prepare, render);
  make_edge(render, write);
  make_edge(write, limiter.decrementer());
  frames.activate();
  g.wait_for_all();
  if (abandoned) stats.cancelled = true;
  stats.seconds = since(start);
  if (error) std::rethrow_exception(error);
  return stats;
}

FrameGraphStats runFramesSequentially(const std::vector<FrameJob>& jobs, FrameSource& source,
                                      const FrameGraphOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  FrameGraphStats stats;
  StepCache cache(jobs, source, stats);
  Preparer preparer(source, stats);
  TargetStep target;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (options.cancel && options.cancel->load()) {
      stats.cancelled = true;
      break;
    }
    auto m = std::make_shared<InFlight>();
    m->index = i;
    m->volume = loadVolume(cache, i, m->report);
    m->prepared = preparer.prepare(jobs[i], m->volume, m->report);
    try {
      m->images = renderViews(jobs[i], *m, source, options, target);
    } catch (const FrameAbandoned&) {
      stats.cancelled = true;
      break;
    }
    m->prepared.reset();
    source.writeFrame(jobs[i], m->images, m->report.errors);
    ++stats.framesWritten;
    if (options.onFrameWritten) options.onFrameWritten(jobs[i], m->report);
    m->volume.reset();
    cache.release(i);
  }
  stats.seconds = since(start);
  return stats;
}

}  // namespace voxsurf
