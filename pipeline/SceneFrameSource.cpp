#include "pipeline/SceneFrameSource.h"

#include "base/Error.h"
#include "pipeline/StepFileCheck.h"
#include "pipeline/PreviewLabels.h"
#include "render/WorkEstimate.h"
#include "scene/VolumeFile.h"

namespace voxsurf {

SceneFrameSource::SceneFrameSource(const Scene& scene, const AnimationPlan& plan, FrameSink sink,
                                   VolumeStepStore* store)
    : m_scene(scene), m_plan(plan), m_sink(sink), m_store(store), m_meshes(scene) {
  m_template.transferFunction = TransferFunction(scene.transferFunction);
  m_template.volumeShading = scene.volumeShading;
  m_template.lighting = scene.lighting;
  m_output.exr = scene.output.exrOptions;
  m_output.fps = plan.fps;
  m_output.previewBackground = scene.settings.background;
  m_output.colorBar = sceneColorBar(scene);
  if (scene.output.burnInFrame || scene.output.burnInTime)
    m_output.burnIn = [&scene](const FrameJob& job) { return burnInLines(scene, job); };
}

std::shared_ptr<const Volume> SceneFrameSource::loadStep(int step) {
  if (m_store) {
    const auto it = m_store->find(step);
    if (it != m_store->end()) return it->second;
  }
  if (!m_scene.animation.volume) throw RenderError("frame needs a volume step but the scene has none");
  const StepFile& f = m_plan.steps.at(std::size_t(step));
  const auto& v = *m_scene.animation.volume;
  ++m_loads;
  std::shared_ptr<const Volume> volume;
  try {
    volume = loadVolumeFile(f.file, v);
  } catch (const CellDataMismatch& e) {
    const std::string which = m_plan.steps.size() > 1 ? "time step " + std::to_string(step) + ": " : "";
    throw InputError(v.cellDataLoc.where() + ": volume.cell_data: " + which + e.what());
  } catch (const InputError& e) {
    // "time step N" only where there are steps to tell apart.
    const std::string which = m_plan.steps.size() > 1 ? "time step " + std::to_string(step) + ": " : "";
    throw InputError(v.pathLoc.where() + ": " + volumeKey(v.source) + ": " + which + e.what());
  }
  // The work bound, before the frames of this step are rendered (a step cannot be rendered at
  // all if it cannot be rendered once).
  const std::string tooMuch =
      workBoundViolation(estimateWork(*volume, m_scene.settings, m_plan.stereo ? 2 : 1), m_scene.settings);
  if (!tooMuch.empty()) throw InputError(m_scene.sourceFile.string() + ": " + tooMuch);
  if (m_store) m_store->emplace(step, volume);
  return volume;
}

void SceneFrameSource::buildSurfaces(const FrameJob& job, const Affine3& worldToVolume, SurfaceSet& out) {
  m_meshes.build(job.frame, worldToVolume, out);
}

void SceneFrameSource::writeFrame(const FrameJob& job, const std::vector<Image>& views,
                                  const std::vector<ErrorEstimate>& errors) {
  switch (m_sink) {
    case FrameSink::Write:
      writeFrameOutputs(job, views, m_output, errors);
      return;
    case FrameSink::Keep: {
      std::lock_guard lock(m_keptMutex);
      m_kept[job.frame] = views;
      return;
    }
    case FrameSink::Discard:
      return;
  }
}

std::vector<Image> SceneFrameSource::takeImages(int frame) {
  std::lock_guard lock(m_keptMutex);
  const auto it = m_kept.find(frame);
  if (it == m_kept.end()) return {};
  std::vector<Image> out = std::move(it->second);
  m_kept.erase(it);
  return out;
}

}  // namespace voxsurf
