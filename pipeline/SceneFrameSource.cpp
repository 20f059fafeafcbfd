#include "pipeline/SceneFrameSource.h"

#include <algorithm>
#include <cctype>

#include "base/Error.h"
#include "vdb/VdbIo.h"
#include "volumeio/VtkRectilinear.h"
#include "volumeio/VtrReader.h"

namespace voxsurf {

std::shared_ptr<const Volume> loadVolumeFile(const std::filesystem::path& file, const std::string& grid,
                                             const std::string& array) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".vdb") return loadVdbVolume(file, grid);
  if (ext == ".vtr") return std::make_shared<ScalarField>(readVtr(file, array));
  return std::make_shared<ScalarField>(readVtkRectilinear(file, array));
}

SceneFrameSource::SceneFrameSource(const Scene& scene, const AnimationPlan& plan)
    : m_scene(scene), m_plan(plan), m_meshes(scene) {
  m_template.transferFunction = TransferFunction(scene.transferFunction);
  m_template.volumeShading = scene.volumeShading;
  m_template.lighting = scene.lighting;
  m_output.exr = scene.output.exrOptions;
  m_output.fps = plan.fps;
  m_output.previewBackground = scene.settings.background;
}

std::shared_ptr<const Volume> SceneFrameSource::loadStep(int step) {
  ++m_loads;
  if (m_plan.steps.empty()) {
    // The single volume loaded with the scene: shared without copying (the scene outlives the run).
    if (!m_scene.volume) throw RenderError("frame needs a volume step but the scene has none");
    return std::shared_ptr<const Volume>(std::shared_ptr<const Volume>{}, &*m_scene.volume);
  }
  const StepFile& f = m_plan.steps.at(std::size_t(step));
  const auto& v = *m_scene.animation.volume;
  try {
    return loadVolumeFile(f.file, v.grid, v.arrayName);
  } catch (const InputError& e) {
    throw InputError(v.pathLoc.where() + ": time step " + std::to_string(step) + ": " + e.what());
  }
}

void SceneFrameSource::buildSurfaces(const FrameJob& job, const Affine3& worldToVolume, SurfaceSet& out) {
  m_meshes.build(job.frame, worldToVolume, out);
}

void SceneFrameSource::writeFrame(const FrameJob& job, const std::vector<Image>& views) {
  writeFrameOutputs(job, views, m_output);
}

}  // namespace voxsurf
