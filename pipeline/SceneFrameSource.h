#pragma once
// FrameSource for a scene file: loads the plan's volume steps (.vtk, .vtr, .vdb) on demand,
// builds each frame's surfaces through MeshTrack, writes frames with FrameWriter. Counts loads,
// so tests can prove that nothing outside the plan is read.
#include <atomic>

#include "pipeline/AnimationPlan.h"
#include "pipeline/FrameSource.h"
#include "pipeline/FrameWriter.h"
#include "pipeline/MeshTrack.h"

namespace voxsurf {

class SceneFrameSource : public FrameSource {
 public:
  SceneFrameSource(const Scene& scene, const AnimationPlan& plan);

  std::shared_ptr<const Volume> loadStep(int step) override;
  void buildSurfaces(const FrameJob& job, const Affine3& worldToVolume, SurfaceSet& out) override;
  const RenderScene& sceneTemplate() const override { return m_template; }
  const RenderSettings& settings() const override { return m_scene.settings; }
  void writeFrame(const FrameJob& job, const std::vector<Image>& views) override;

  int volumeLoads() const { return m_loads; }

 private:
  const Scene& m_scene;
  const AnimationPlan& m_plan;
  MeshTrack m_meshes;
  RenderScene m_template;
  FrameOutputOptions m_output;
  std::atomic<int> m_loads{0};
};

/// Loads one volume file by its extension: .vdb (OpenVDB grid `grid`), .vtr (VTK XML), else
/// legacy VTK. Throws InputError.
std::shared_ptr<const Volume> loadVolumeFile(const std::filesystem::path& file, const std::string& grid,
                                             const std::string& array);

}  // namespace voxsurf
