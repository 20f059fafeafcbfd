#pragma once
// FrameSource for a scene file: loads the plan's volume steps (.vtk, .vtr, .vdb; see
// scene/VolumeFile.h) on demand, builds each frame's surfaces through MeshTrack, and writes
// frames with FrameWriter, or keeps them in memory (FrameSink::Keep: benchmarks, tests, and
// `--no-write`). Counts loads, so tests can prove that nothing outside the plan is read.
#include <atomic>
#include <map>
#include <mutex>

#include "pipeline/AnimationPlan.h"
#include "pipeline/FrameSource.h"
#include "pipeline/FrameWriter.h"
#include "pipeline/MeshTrack.h"

namespace voxsurf {

/// Where finished frames go.
enum class FrameSink {
  Write,    ///< the plan's files (EXR, PNG preview)
  Keep,     ///< memory only: takeImages(frame)
  Discard,  ///< nothing (render only)
};

/// Loaded volume steps by step number, shared between sources that render the same plan with
/// other settings (a benchmark's variants), so each file is read once.
using VolumeStepStore = std::map<int, std::shared_ptr<const Volume>>;

class SceneFrameSource : public FrameSource {
 public:
  /// `scene`, `plan` (and `store`, if given) must outlive the source.
  SceneFrameSource(const Scene& scene, const AnimationPlan& plan, FrameSink sink = FrameSink::Write,
                   VolumeStepStore* store = nullptr);

  std::shared_ptr<const Volume> loadStep(int step) override;
  void buildSurfaces(const FrameJob& job, const Affine3& worldToVolume, SurfaceSet& out) override;
  const RenderScene& sceneTemplate() const override { return m_template; }
  const RenderSettings& settings() const override { return m_scene.settings; }
  void writeFrame(const FrameJob& job, const std::vector<Image>& views,
                  const std::vector<ErrorEstimate>& errors) override;

  /// Files read (a step found in the store is not a load).
  int volumeLoads() const { return m_loads; }
  /// The views of `frame` (FrameSink::Keep), moved out; empty if it was not rendered.
  std::vector<Image> takeImages(int frame);

 private:
  const Scene& m_scene;
  const AnimationPlan& m_plan;
  FrameSink m_sink;
  VolumeStepStore* m_store;
  MeshTrack m_meshes;
  RenderScene m_template;
  FrameOutputOptions m_output;
  std::atomic<int> m_loads{0};
  /// A VDB series without volume.grid: the grid of its first file every step reads (empty:
  /// each file's first float grid, as volume.grid's default).
  std::string m_seriesGrid;
  std::atomic<bool> m_levelSetWarned{false};  ///< the level-set warning was printed
  std::mutex m_keptMutex;
  std::map<int, std::vector<Image>> m_kept;
};

}  // namespace voxsurf
