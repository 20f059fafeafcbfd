#pragma once
// The valid keys of every map in a scene file, one table per map. The typed accessors refuse
// to read a key that is not in its table, unknown-key suggestions come from the table, and
// knownSceneKeys() (checked against docs/scene-reference.md by a test) is generated from these
// tables, so code, errors and documentation cannot drift apart.
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace voxsurf {
namespace detail::scene {

struct KeyTable {
  /// Generic dotted path of the map: "" for the top level, "meshes[]" for every item of the
  /// `meshes` list, "materials.<name>" for every named material.
  std::string_view path;
  std::span<const std::string_view> keys;

  bool contains(std::string_view key) const;
};

namespace schema {
extern const KeyTable root;
extern const KeyTable animation;
extern const KeyTable volume;
extern const KeyTable transferFunction;
extern const KeyTable tfPoint;
extern const KeyTable isoContour;
extern const KeyTable volumeShading;
extern const KeyTable material;  ///< named materials and inline `meshes[].material` maps
extern const KeyTable mesh;
extern const KeyTable transform;
extern const KeyTable meshKeyframe;
extern const KeyTable lighting;
extern const KeyTable light;
extern const KeyTable headlight;
extern const KeyTable depthCue;
extern const KeyTable camera;
extern const KeyTable cameraPath;
extern const KeyTable cameraPathKey;
extern const KeyTable cameraOrbit;
extern const KeyTable stereo;
extern const KeyTable image;
extern const KeyTable render;
extern const KeyTable output;
extern const KeyTable legend;
extern const KeyTable burnIn;
/// A quality preset file (configs/quality/<name>.yaml); not a scene map, so not in allTables().
extern const KeyTable qualityPreset;

/// Every table, in the order of the reference page.
std::span<const KeyTable* const> allTables();
}  // namespace schema

}  // namespace detail::scene

/// Every key a scene file may contain, as a generic dotted path: `render.step`,
/// `meshes[].transform.scale`, `materials.<name>.color`, and the top-level sections
/// (`volume`, `meshes`, ...). Sorted.
std::vector<std::string> knownSceneKeys();

}  // namespace voxsurf
