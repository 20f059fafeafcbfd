#pragma once
// Parse step for presets (configs/, see scene/ConfigSearch.h): a section's `preset` value (or
// the command line's --preset) becomes the preset file's YAML, read with the same typed
// accessors and the same file:line:col messages as a scene, in the preset file's own name.
// The caller reads the preset's keys first and then the section's own keys over them, so
// explicit keys win.
#include <filesystem>
#include <memory>
#include <string>

#include "scene/ConfigSearch.h"
#include "scene/YamlReader.h"

namespace voxsurf::detail::scene {

/// A preset file, parsed. `ctx` names the file; `root` is its top-level map.
struct LoadedPreset {
  std::unique_ptr<ParseContext> ctx;  ///< stable address: MapReaders keep a reference
  YamlValue root;
};

/// The preset `value` (a scene's `<section>.preset`) of `kind`, found as ConfigSearch says.
/// A preset that is not found is an InputError at value.loc naming every place searched and
/// the nearest known name.
LoadedPreset loadPreset(const ParseContext& ctx, const YamlValue& value, PresetKind kind,
                        const std::filesystem::path& sceneDir);
/// As loadPreset for a name given on the command line as `flag` (no scene location).
LoadedPreset loadPresetNamed(const std::string& flag, const std::string& name, PresetKind kind,
                             const std::filesystem::path& sceneDir);

/// Fails if the preset's map `r` has a `preset` key: presets do not nest.
void refuseNestedPreset(MapReader& r);

}  // namespace voxsurf::detail::scene
