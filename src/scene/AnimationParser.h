#pragma once
// Parse step for the animation keys (`animation`, `stereo`, the volume sources, mesh
// keyframes, camera path and orbit) and the path helpers SceneParser shares with them. Like
// SceneParser: syntax, key names, types, per-key ranges, and which alternative keys of one map
// go together; ordering across list items and rules across sections are the validator's.
#include <filesystem>
#include <string_view>
#include <vector>

#include "scene/SceneDesc.h"

namespace voxsurf::detail::scene {

SceneFileLocation locate(const ParseContext& ctx, SourceLoc loc);

/// `text` resolved against `baseDir` (absolute paths stay), lexically normalised.
std::filesystem::path resolveScenePath(const std::filesystem::path& baseDir, const std::string& text);
/// A non-empty path value, resolved.
Located<std::filesystem::path> readFilePath(const ParseContext& ctx, const YamlValue& value,
                                            const std::filesystem::path& baseDir);
/// A file pattern with a frame placeholder in its file name (not its directory) and no malformed
/// '%' sequence, resolved; `example` is shown in the message when the placeholder is missing.
Located<std::filesystem::path> readSequencePattern(const ParseContext& ctx, const YamlValue& value,
                                                   const std::filesystem::path& baseDir,
                                                   std::string_view example);

/// The `scale`, `rotate_degrees` and `translate` keys of `r` (a transform or a keyframe).
Transform readPlacement(MapReader& r);

void parseAnimation(const ParseContext& ctx, const YamlValue& value, AnimationDesc& out);
/// `layoutLoc` is set to the layout value's location, or the stereo map's when not given.
/// A `preset` names a stereo rig (configs/stereo/) whose keys the section's own keys override.
StereoDesc parseStereo(const ParseContext& ctx, const YamlValue& value, SourceLoc& layoutLoc,
                       const std::filesystem::path& sceneDir);
VolumeDesc parseVolume(const ParseContext& ctx, const YamlValue& value, const std::filesystem::path& baseDir);
/// Appends the keyframes of `meshes[i].keyframes` to `mesh`.
void parseMeshKeyframes(const ParseContext& ctx, const YamlValue& value, MeshDesc& mesh);
/// `base` is the static camera: its up and fov_y are the keys' defaults.
CameraPathDesc parseCameraPath(const ParseContext& ctx, const YamlValue& value, const CameraDesc& base,
                               std::vector<PathKeyLocs>& keyLocs);
CameraOrbitDesc parseCameraOrbit(const ParseContext& ctx, const YamlValue& value);

}  // namespace voxsurf::detail::scene
