#pragma once
// Scene files: parse (YAML -> description), validate (cross-key rules, referenced files),
// build (load the static meshes into a Scene). The animation keys are parsed and validated
// into Scene::animation but not expanded: the volume (one file of any kind, a sequence or a
// .pvd) and `sequence` meshes are described there and not loaded (the meshes
// are not in Scene::objects); the frame pipeline loads them. Every key is documented in
// docs/scene-reference.md; knownSceneKeys() (SceneSchema.h) lists them for the test that keeps
// the page in sync.
#include <filesystem>
#include <optional>
#include <string>

#include "scene/Scene.h"
#include "scene/SceneSchema.h"

namespace voxsurf {

/// Reads, validates and builds the scene in `yamlFile`. Relative paths in it are relative to
/// its directory. Throws InputError "file:line:col: what is wrong and how to fix it".
Scene loadScene(const std::filesystem::path& yamlFile);

/// What the command line changes in how a scene file is read.
struct SceneLoadOptions {
  /// A quality preset (name or file) used instead of the scene's render.preset; the scene's
  /// explicit render keys still win over it.
  std::optional<std::string> qualityPreset;
};
Scene loadScene(const std::filesystem::path& yamlFile, const SceneLoadOptions& options);

/// As loadScene for text in memory: relative paths resolve against `baseDirForRelativePaths`,
/// messages start with `displayName`, whose stem names the default output.
Scene parseScene(const std::string& yamlText, const std::filesystem::path& baseDirForRelativePaths,
                 const std::string& displayName, const SceneLoadOptions& options = {});

}  // namespace voxsurf
