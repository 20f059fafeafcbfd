#pragma once
// What a scene file says, before anything is loaded: the parse step's output and the validate
// step's input. Keeps the file locations that later checks need for their messages.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "meshio/Transform.h"
#include "scene/Scene.h"
#include "scene/YamlReader.h"

namespace voxsurf::detail::scene {

template <typename T>
struct Located {
  T value{};
  SourceLoc loc;
};

struct VolumeDesc {
  Located<std::filesystem::path> file;  ///< resolved against the scene directory
  std::string arrayName;                ///< empty: the first SCALARS array
};

struct NamedMaterial {
  std::string name;
  Material material;
  SourceLoc loc;
};

struct MeshDesc {
  std::string path;                     ///< "meshes[1]", for messages
  Located<std::filesystem::path> file;  ///< resolved against the scene directory
  std::string name;
  /// A name from SceneDesc::materials, replaced by that material in validation.
  std::optional<Located<std::string>> materialName;
  Material material;   ///< inline, default, or (after validation) the named one
  bool sheet = false;  ///< `solid: sheet`: never a solid, even when closed
  double creaseAngleDegrees = 30.0;
  Transform transform;
};

struct CameraSpec {
  CameraDesc desc;
  SourceLoc loc, lookAtLoc, upLoc;  ///< upLoc is the camera map's when `up` was not given
  bool upGiven = false;
};

struct SceneDesc {
  std::string displayName;  ///< prefix of every message
  std::filesystem::path sourceFile;
  std::optional<VolumeDesc> volume;
  TransferFunctionDesc transferFunction;
  std::vector<SourceLoc> tfPointValueLocs;  ///< parallel to transferFunction.points
  VolumeShading volumeShading;
  std::vector<NamedMaterial> materials;
  std::vector<MeshDesc> meshes;
  Lighting lighting;
  CameraSpec camera;
  RenderSettings settings;
  OutputSettings output;
};

}  // namespace voxsurf::detail::scene
