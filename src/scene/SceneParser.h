#pragma once
// Parse step: scene YAML text -> SceneDesc. Checks syntax, key names, types and per-key
// ranges; cross-key rules and referenced files are the validator's job.
#include <filesystem>
#include <optional>
#include <string>

#include "scene/SceneDesc.h"

namespace voxsurf::detail::scene {

/// `baseDir` resolves relative paths; `displayName` prefixes messages ("scene.yaml:3:5: ...")
/// and its stem names the default output (baseDir/out/<stem>.exr). `qualityPreset` (the command
/// line's --preset) replaces render.preset.
SceneDesc parseSceneDesc(const std::string& yamlText, const std::filesystem::path& baseDir,
                         const std::string& displayName,
                         const std::optional<std::string>& qualityPreset = std::nullopt);

}  // namespace voxsurf::detail::scene
