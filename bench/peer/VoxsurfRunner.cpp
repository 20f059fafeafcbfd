#include "peer/VoxsurfRunner.h"

#include <chrono>
#include <cstdio>

#include "base/Error.h"
#include "pipeline/AnimationPlan.h"
#include "pipeline/FramePreparation.h"
#include "pipeline/SceneFrameSource.h"
#include "scene/SceneLoader.h"

namespace voxsurf::peer {

std::vector<std::string> voxsurfArgs(const std::string& binary, const std::filesystem::path& scene, int width,
                                     int height, double step, int threads) {
  char s[64];
  std::snprintf(s, sizeof s, "%.9g", step);
  return {binary,
          "render",
          scene.string(),
          "--no-write",
          "--quiet",
          "--size",
          std::to_string(width) + "x" + std::to_string(height),
          "--step",
          s,
          "--threads",
          std::to_string(threads)};
}

struct VoxsurfInProcess::State {
  Scene scene;
  AnimationPlan plan;
  std::unique_ptr<SceneFrameSource> source;
  std::unique_ptr<PreparedFrame> prepared;
};

VoxsurfInProcess::VoxsurfInProcess(const std::filesystem::path& scenePath)
    : m_state(std::make_unique<State>()) {
  const auto t0 = std::chrono::steady_clock::now();
  State& s = *m_state;
  s.scene = loadScene(scenePath);
  s.plan = makePlan(s.scene, {});
  if (s.plan.jobs.empty()) throw InputError(scenePath.string() + ": the plan has no frames");
  s.source = std::make_unique<SceneFrameSource>(s.scene, s.plan, FrameSink::Discard);
  s.prepared = prepareFrame(*s.source, s.plan.jobs.front());
  m_loadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

VoxsurfInProcess::~VoxsurfInProcess() = default;

Image VoxsurfInProcess::render(int width, int height, double step, int threads, RenderStats& stats) const {
  RenderSettings settings = m_state->scene.settings;
  settings.width = width;
  settings.height = height;
  settings.step = step;
  settings.threads = threads;
  const CameraDesc& camera = m_state->plan.jobs.front().views.front().camera;
  return renderImage(m_state->prepared->scene, camera, settings, &stats);
}

}  // namespace voxsurf::peer
