#pragma once
// A loaded scene: everything a render needs, built from a scene file by loadScene().
#include <filesystem>
#include <optional>
#include <vector>

#include "field/ScalarField.h"
#include "imageio/ExrWriter.h"
#include "render/Camera.h"
#include "render/RenderSettings.h"
#include "render/SceneObject.h"
#include "shading/Lighting.h"
#include "shading/Material.h"
#include "shading/TransferFunctionDesc.h"

namespace voxsurf {

struct OutputSettings {
  std::filesystem::path exr;  ///< absolute, or relative to the working directory if the scene's was
  ExrOptions exrOptions;
  std::optional<std::filesystem::path> png;  ///< optional preview
};

struct Scene {
  std::filesystem::path sourceFile;   ///< the scene file (baseDir/displayName for parseScene)
  std::optional<ScalarField> volume;  ///< absent for a meshes-only scene
  TransferFunctionDesc transferFunction;
  VolumeShading volumeShading;
  std::vector<SceneObject> objects;
  Lighting lighting;
  CameraDesc camera;
  RenderSettings settings;
  OutputSettings output;
};

}  // namespace voxsurf
