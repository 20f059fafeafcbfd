#include "pipeline/FrameGraph.h"

#include <chrono>
#include <cstring>
#include <exception>
#include <map>
#include <memory>
#include <mutex>

#include <tbb/flow_graph.h>

#include "pipeline/InterpolatedVolume.h"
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

// Surfaces, index and render scene of one (lattice, surfaces) state; shared by frames.
struct Prepared {
  bool hasVolume = false;  // the lattice and map the index was built on (copies: no step is kept alive)
  Lattice lattice;
  Affine3 map;
  std::string meshKey;
  SurfaceSet surfaces;
  SurfaceAccel accel;
};

class Preparer {
 public:
  Preparer(FrameSource& source, FrameGraphStats& stats) : m_source(source), m_stats(stats) {}

  std::shared_ptr<Prepared> prepare(const FrameJob& job, const std::shared_ptr<const Volume>& volume) {
    if (m_last && m_last->meshKey == job.meshStateKey && sameLattice(*m_last, volume.get())) return m_last;
    auto p = std::make_shared<Prepared>();
    p->hasVolume = volume != nullptr;
    if (volume) {
      p->lattice = volume->lattice();
      p->map = volume->worldToVolume();
    }
    p->meshKey = job.meshStateKey;
    m_source.buildSurfaces(job, volume ? volume->worldToVolume() : Affine3::identity(), p->surfaces);
    p->accel = SurfaceAccel::build(volume ? &volume->lattice() : nullptr, p->surfaces,
                                   m_source.settings().indexBuilder);
    ++m_stats.indexBuilds;
    m_last = p;
    return p;
  }

 private:
  static bool sameLattice(const Prepared& p, const Volume* v) {
    if (!p.hasVolume || !v) return !p.hasVolume && !v;
    for (int a = 0; a < 3; ++a)
      if (p.lattice.coords(a) != v->lattice().coords(a)) return false;
    return std::memcmp(&p.map, &v->worldToVolume(), sizeof(Affine3)) == 0;
  }
  FrameSource& m_source;
  FrameGraphStats& m_stats;
  std::shared_ptr<Prepared> m_last;
};

struct InFlight {
  std::size_t index = 0;
  std::shared_ptr<const Volume> volume;
  std::shared_ptr<Prepared> prepared;
  std::vector<Image> images;
  double renderSeconds = 0;
};
using Msg = std::shared_ptr<InFlight>;

std::vector<Image> renderViews(const FrameJob& job, const Msg& m, FrameSource& source, double& seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  RenderScene scene = source.sceneTemplate();
  scene.volume = m->volume.get();
  scene.surfaces = &m->prepared->surfaces;
  scene.accel = &m->prepared->accel;
  scene.activeCells = ActiveCells();  // per-visit exact skipping (RayIntegrator)
  std::vector<Image> images;
  for (const ViewJob& v : job.views) images.push_back(renderImage(scene, v.camera, source.settings()));
  seconds = since(t0);
  return images;
}

}  // namespace

FrameGraphStats runFrameGraph(const std::vector<FrameJob>& jobs, FrameSource& source,
                              const FrameGraphOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  FrameGraphStats stats;
  StepCache cache(jobs, source, stats);
  Preparer preparer(source, stats);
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
      m->volume = cache.acquire(m->index);
    } catch (...) {
      fail(m->index);
    }
    return m;
  });
  function_node<Msg, Msg> prepare(g, serial, [&](Msg m) -> Msg {
    if (skip(m)) return m;
    try {
      m->prepared = preparer.prepare(jobs[m->index], m->volume);
    } catch (...) {
      fail(m->index);
    }
    return m;
  });
  function_node<Msg, Msg> render(g, serial, [&](Msg m) -> Msg {
    if (skip(m)) return m;
    try {
      m->images = renderViews(jobs[m->index], m, source, m->renderSeconds);
      m->prepared.reset();
    } catch (...) {
      fail(m->index);
    }
    return m;
  });
  function_node<Msg, continue_msg> write(g, serial, [&](Msg m) -> continue_msg {
    if (!m) return {};
    try {
      if (!skip(m) && !m->images.empty()) {
        source.writeFrame(jobs[m->index], m->images);
        ++stats.framesWritten;
        if (options.onFrameWritten) options.onFrameWritten(jobs[m->index], m->renderSeconds);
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
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (options.cancel && options.cancel->load()) {
      stats.cancelled = true;
      break;
    }
    auto m = std::make_shared<InFlight>();
    m->index = i;
    m->volume = cache.acquire(i);
    m->prepared = preparer.prepare(jobs[i], m->volume);
    m->images = renderViews(jobs[i], m, source, m->renderSeconds);
    source.writeFrame(jobs[i], m->images);
    ++stats.framesWritten;
    if (options.onFrameWritten) options.onFrameWritten(jobs[i], m->renderSeconds);
    m->volume.reset();
    cache.release(i);
  }
  stats.seconds = since(start);
  return stats;
}

}  // namespace voxsurf
