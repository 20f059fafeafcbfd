#pragma once
// Where presets come from: the configs/ folders a scene can name a preset from (docs/
// scene-reference.md, "Presets"). A preset value that looks like a path (it holds a '/' or ends
// in .yaml) is that file, relative to the scene's directory; a plain name is looked up as
// <root>/<kind>/<name>.yaml in each root of configRoots(), first match wins.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace voxsurf {

/// The preset kinds, each a sub-folder of a configs/ root.
enum class PresetKind { Quality, TransferFunction, Stereo };
/// "quality", "transfer_functions", "stereo": the folder of the kind.
const char* presetFolder(PresetKind kind);

/// The configs/ roots, in search order: `sceneDir`/configs, each directory of the
/// VOXSURF_CONFIG_PATH environment variable (':'-separated), configs/ beside the running
/// executable (the build tree's copy), <executable dir>/../share/voxsurf/configs (installed), and
/// the source tree's configs/ compiled in as VOXSURF_SOURCE_CONFIGS_DIR. Duplicates removed.
std::vector<std::filesystem::path> configRoots(const std::filesystem::path& sceneDir);

struct PresetLookup {
  std::optional<std::filesystem::path> file;    ///< the preset found
  std::vector<std::filesystem::path> searched;  ///< every place looked, for the message
  std::vector<std::string> knownNames;          ///< preset names of this kind in the roots
};

/// A value holding a '/' or ending in .yaml names a file, not a preset name.
bool looksLikePresetPath(const std::string& value);

/// Finds preset `value` of `kind` for a scene in `sceneDir` (see the header comment).
PresetLookup findPreset(PresetKind kind, const std::string& value, const std::filesystem::path& sceneDir);

}  // namespace voxsurf
