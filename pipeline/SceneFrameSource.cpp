#include "pipeline/SceneFrameSource.h"

#include <cctype>
#include <cstdio>

#include "base/Error.h"
#include "pipeline/StepFileCheck.h"
#include "pipeline/PreviewLabels.h"
#include "render/WorkEstimate.h"
#include "scene/VolumeFile.h"
#include "vdb/VdbIo.h"
#include "vdb/VdbVolume.h"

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
  // A time series of OpenVDB files without volume.grid: every step reads the grid its first
  // file's first float grid is named by, not each file's own first float grid (which silently
  // switched from 'density' to 'smoke' where a later file listed another grid first). Fixed from
  // the sequence's first file, whatever frames are asked for, so that farm chunks agree; a step
  // without that grid is then the load error that names it.
  if (const auto& v = scene.animation.volume;
      v && v->source != AnimatedVolumeDesc::Source::File && v->grid.empty() && !plan.steps.empty()) {
    const StepFile& first = plan.steps.front();
    std::string ext = first.file.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".vdb") {
      try {
        const std::vector<std::string> grids = listFloatGrids(first.file);
        if (!grids.empty()) m_seriesGrid = grids.front();
      } catch (const InputError&) {
        // The first step's own load reports what is wrong with it.
      }
    }
  }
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
    if (m_seriesGrid.empty()) {
      volume = loadVolumeFile(f.file, v);
    } else {
      AnimatedVolumeDesc named = v;
      named.grid = m_seriesGrid;
      volume = loadVolumeFile(f.file, named);
    }
  } catch (const CellDataMismatch& e) {
    const std::string which = m_plan.steps.size() > 1 ? "time step " + std::to_string(step) + ": " : "";
    throw InputError(v.cellDataLoc.where() + ": volume.cell_data: " + which + e.what());
  } catch (const InputError& e) {
    // "time step N" only where there are steps to tell apart.
    const std::string which = m_plan.steps.size() > 1 ? "time step " + std::to_string(step) + ": " : "";
    throw InputError(v.pathLoc.where() + ": " + volumeKey(v.source) + ": " + which + e.what());
  }
  if (const auto* vdb = dynamic_cast<const VdbVolume*>(volume.get())) {
    // An empty step of a series (loadVolumeFile gives an empty volume there): its frames show
    // no volume, which is said, once per load.
    if (vdb->empty())
      std::fprintf(stderr,
                   "voxsurf: warning: %s: %s: time step %d: grid '%s' in '%s' has no active voxels: its "
                   "frames show no volume\n",
                   v.pathLoc.where().c_str(), volumeKey(v.source), step, vdb->name().c_str(),
                   f.file.string().c_str());
    // A level set's values are signed distances: rendered as a scalar field, its background
    // band (+-half-width) fills the whole box unless the transfer function says otherwise.
    // Said once.
    if (vdb->grid().getGridClass() == openvdb::GRID_LEVEL_SET && !m_levelSetWarned.exchange(true))
      std::fprintf(stderr,
                   "voxsurf: warning: %s: %s: grid '%s' in '%s' is a level set: its signed distances render "
                   "as a scalar field, so the transfer function must map the distances (the band's "
                   "background fills the box otherwise); or convert it to a fog volume first "
                   "(openvdb::tools::sdfToFogVolume)\n",
                   v.pathLoc.where().c_str(), volumeKey(v.source), vdb->name().c_str(),
                   f.file.string().c_str());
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
