#pragma once
// The look both renderers share and the voxsurf scene files that give it.
//
// vdb_render's volume integrator (tools::VolumeRender, no shadows) composites, front to back,
// per sample at density d >= cutoff (0.005):  dT = exp(-(absorb + scatter) d step) and
// colour += lightColour * scatter / (scatter + absorb) * T * (1 - dT), with the defaults
// absorb 0.1, scatter 1.5, light colour 0.7: an extinction of 1.6 per unit density per voxel
// and a grey premultiplied colour of albedo 0.65625. The voxsurf transfer function below is
// that: opacity 1 - exp(-1.6 d) per unit length 1, zero below the cutoff, colour 0.65625, and
// with volume shading off the two integrals are the same (up to sample placement and the
// termination rule, see docs/benchmarks-peer.md). `extinctionScale` scales absorb and scatter
// together (the albedo stays), for both renderers: vdb_render gets -absorb / -scatter.
#include <filesystem>
#include <string>

#include "peer/PeerCamera.h"
#include "shading/TransferFunctionDesc.h"

namespace voxsurf::peer {

inline constexpr double kVdbAbsorb = 0.1, kVdbScatter = 1.5, kVdbLightColour = 0.7, kVdbCutoff = 0.005;
inline constexpr double kExtinctionPerDensity = kVdbAbsorb + kVdbScatter;
inline constexpr double kAlbedo = kVdbLightColour * kVdbScatter / (kVdbScatter + kVdbAbsorb);

/// The transfer function above over [0, maxValue] (constant beyond, as voxsurf clamps), with
/// extinction extinctionScale * kExtinctionPerDensity per unit density per voxel.
TransferFunctionDesc vdbRenderLook(float maxValue, double extinctionScale = 1.0);

struct SceneSpec {
  std::filesystem::path volumeFile;  ///< written relative to the scene's directory when beside it
  TransferFunctionDesc transfer;
  bool shading = false;  ///< volume_shading.enabled (gradient shading)
  VdbRenderCamera camera;
  int width = 640, height = 480;
  double step = 0.5;
  double terminationOpacity = 0.999;
  double extinctionScale = 1.0;  ///< for the comment only (the transfer function has it)
};

/// The scene as YAML text (docs/scene-reference.md).
std::string sceneYaml(const SceneSpec& spec);
/// Writes sceneYaml(spec) to `path` (replacing it).
void writeScene(const std::filesystem::path& path, const SceneSpec& spec);

}  // namespace voxsurf::peer
