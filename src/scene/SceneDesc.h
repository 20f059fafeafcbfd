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

/// `volume`: one of file | sequence | pvd. series.path is the given path resolved against the
/// scene directory; pathLoc is its value's location.
struct VolumeDesc {
  AnimatedVolumeDesc series;
  SourceLoc pathLoc;
  std::string key;  ///< "volume.file", "volume.sequence" or "volume.pvd", for messages
};

struct NamedMaterial {
  std::string name;
  Material material;
  SourceLoc loc;
};

struct MeshDesc {
  std::string path;  ///< "meshes[1]", for messages
  Located<std::filesystem::path>
      file;               ///< `file`, or the `sequence` pattern; resolved against the scene directory
  bool sequence = false;  ///< `file` is a per-frame pattern, not loaded by the scene
  std::string name;
  /// A name from SceneDesc::materials, replaced by that material in validation.
  std::optional<Located<std::string>> materialName;
  Material material;   ///< inline, default, or (after validation) the named one
  bool sheet = false;  ///< `solid: sheet`: never a solid, even when closed
  double creaseAngleDegrees = 30.0;
  Transform transform;
  std::vector<MeshKeyframe> keyframes;
  std::vector<SourceLoc> keyframeFrameLocs;  ///< parallel to keyframes
};

/// Locations of one camera.path key, for the validator's messages.
struct PathKeyLocs {
  SourceLoc timing;  ///< of its frame or time value
  SourceLoc lookAt;
  SourceLoc up;  ///< the key map's when `up` was not given
  bool upGiven = false;
};

struct CameraSpec {
  CameraDesc desc;
  SourceLoc loc, lookAtLoc, upLoc;  ///< upLoc is the camera map's when `up` was not given
  bool upGiven = false;
  bool staticGiven = true;  ///< position and look_at were given (else path or orbit is)
  std::optional<CameraPathDesc> path;
  std::vector<PathKeyLocs> pathKeyLocs;  ///< parallel to path->keys
  std::optional<CameraOrbitDesc> orbit;
};

/// A quality preset (configs/quality/): applied under the scene's own keys.
struct QualityPreset {
  double imageScale = 1;  ///< multiplies image.width / height
  double stepScale = 1;   ///< multiplies the step (RenderSettings::stepScale)
  std::optional<float> terminationOpacity;
  std::optional<bool> previews;  ///< false: no PNG preview; true: one beside the EXR if none is given
  std::string name;              ///< as given, for messages
};

struct SceneDesc {
  std::string displayName;  ///< prefix of every message
  std::filesystem::path sourceFile;
  std::optional<VolumeDesc> volume;
  TransferFunctionDesc transferFunction;
  std::vector<SourceLoc> tfPointValueLocs;  ///< parallel to transferFunction.points
  bool tfPointsFromPreset = false;          ///< checked when the preset was read, not by the validator
  std::optional<QualityPreset> quality;
  VolumeShading volumeShading;
  std::vector<NamedMaterial> materials;
  std::vector<MeshDesc> meshes;
  Lighting lighting;
  CameraSpec camera;
  RenderSettings settings;
  OutputSettings output;
  /// output.exr / output.png as written (placeholders are checked in this text, not in the
  /// resolved path, whose directory may hold any characters); empty when not given.
  Located<std::string> outputExrText, outputPngText;
  /// The `animation` and `stereo` sections. The build step moves in the volume, mesh and
  /// camera parts (from `volume`, `meshes` and `camera`).
  AnimationDesc animation;
  SourceLoc stereoLayoutLoc;  ///< of stereo.layout's value; the stereo map's when not given
};

}  // namespace voxsurf::detail::scene
