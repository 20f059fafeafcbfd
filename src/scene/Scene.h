#pragma once
// A loaded scene: everything a render needs, built from a scene file by loadScene().
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "imageio/ExrWriter.h"
#include "render/Camera.h"
#include "render/RenderSettings.h"
#include "render/SceneObject.h"
#include "scene/AnimationDesc.h"
#include "shading/Lighting.h"
#include "shading/Material.h"
#include "shading/TransferFunctionDesc.h"

namespace voxsurf {

/// A colour bar on the PNG preview (never the EXR): the transfer function's colours over its
/// value range, with a title (the array name by default) and units.
struct LegendSettings {
  std::string title;
  std::string units;
  int ticks = 5;  ///< labelled values, the range's ends included
};

struct OutputSettings {
  std::filesystem::path exr;  ///< absolute, or relative to the working directory if the scene's was
  ExrOptions exrOptions;
  std::optional<std::filesystem::path> png;  ///< optional preview
  std::optional<LegendSettings> legend;      ///< colour bar on the preview
  bool burnInFrame = false;                  ///< frame number on the preview
  bool burnInTime = false;                   ///< scene time on the preview
};

struct Scene {
  std::filesystem::path sourceFile;  ///< the scene file (baseDir/displayName for parseScene)
  TransferFunctionDesc transferFunction;
  VolumeShading volumeShading;
  std::vector<SceneObject> objects;  ///< the `file` meshes; `sequence` meshes are in animation.meshes
  Lighting lighting;
  /// The static camera. Without camera.position / look_at (a path or orbit scene) it is the
  /// first path key, or the orbit at start_degrees, so a single-frame render shows a pose of the
  /// animation; projection, ortho height and near clip always come from here.
  CameraDesc camera;
  RenderSettings settings;
  OutputSettings output;  ///< exr / png may hold frame and view placeholders, not expanded
  /// Parsed and validated only; the pipeline expands it. animation.volume describes the volume
  /// (one file, a sequence or a .pvd) for still images too: the scene never loads volume data,
  /// the frame pipeline loads the steps its frames need (scene/VolumeFile.h).
  AnimationDesc animation;
};

}  // namespace voxsurf
