#pragma once
// voxsurf on a scene file, two ways:
//  - the real binary (`voxsurf render SCENE --no-write --quiet --size WxH --step S --threads N`),
//    timed as a process, nothing parsed from it: what a user waits for, load included;
//  - in process through the library route the binary takes (loadScene, makePlan,
//    prepareFrame, renderImage), loaded once: the render alone, with RenderStats' sample count.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "base/Image.h"
#include "render/Renderer.h"

namespace voxsurf::peer {

std::vector<std::string> voxsurfArgs(const std::string& binary, const std::filesystem::path& scene, int width,
                                     int height, double step, int threads);

class VoxsurfInProcess {
 public:
  /// Loads the scene and prepares its (only) frame; the volume stays loaded.
  explicit VoxsurfInProcess(const std::filesystem::path& scene);
  ~VoxsurfInProcess();
  VoxsurfInProcess(const VoxsurfInProcess&) = delete;
  VoxsurfInProcess& operator=(const VoxsurfInProcess&) = delete;

  double loadSeconds() const { return m_loadSeconds; }
  Image render(int width, int height, double step, int threads, RenderStats& stats) const;

 private:
  struct State;
  std::unique_ptr<State> m_state;
  double m_loadSeconds = 0;
};

}  // namespace voxsurf::peer
