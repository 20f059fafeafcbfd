#include "scene/SceneSchema.h"

#include <algorithm>

namespace voxsurf {
namespace detail::scene {

bool KeyTable::contains(std::string_view key) const {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

namespace schema {
namespace {
using K = const std::string_view;
K kRoot[] = {"animation",      "volume",    "transfer_function",
             "volume_shading", "materials", "meshes",
             "lighting",       "camera",    "stereo",
             "image",          "render",    "output"};
K kAnimation[] = {"fps", "frames", "time_offset", "resident_steps"};
K kVolume[] = {"file",      "sequence",        "pvd",           "grid",          "array",       "inactive",
               "cell_data", "first_step_time", "step_interval", "interpolation", "sequence_end"};
K kTransferFunction[] = {"preset",     "colormap", "range",       "unit_length",
                         "table_size", "points",   "iso_contours"};
K kTfPoint[] = {"value", "color", "opacity"};
K kIsoContour[] = {"value", "color", "opacity", "thickness"};
K kVolumeShading[] = {"enabled", "emission", "diffuse", "specular", "shininess"};
K kMaterial[] = {"color",       "ambient", "diffuse", "specular", "shininess",
                 "translucent", "kt0",     "kt1",     "kt_power", "color_mapped"};
K kMesh[] = {"file", "sequence", "name", "material", "solid", "crease_angle", "transform", "keyframes"};
K kTransform[] = {"scale", "rotate_degrees", "translate"};
K kMeshKeyframe[] = {"frame", "scale", "rotate_degrees", "translate"};
K kLighting[] = {"lights", "headlight", "depth_cue"};
K kLight[] = {"direction", "intensity"};
K kHeadlight[] = {"intensity"};
K kDepthCue[] = {"k1", "k2"};
K kCamera[] = {"projection", "position", "look_at", "up", "fov_y", "ortho_height", "near", "path", "orbit"};
K kCameraPath[] = {"constant_speed", "keys"};
K kCameraPathKey[] = {"frame", "time", "position", "look_at", "up", "fov_y"};
K kCameraOrbit[] = {"center", "radius", "height", "target_height", "start_degrees", "degrees_per_second",
                    "turns"};
K kStereo[] = {"preset", "interaxial", "convergence", "layout"};
K kImage[] = {"width", "height", "background"};
K kRender[] = {"preset",       "step",        "show_volume_inside", "termination_opacity", "tile_size",
               "index",        "threads",     "sampling",           "error_estimate",      "target_error",
               "error_metric", "step_choice", "sample_budget",      "max_samples"};
K kOutput[] = {"exr", "pixel_type", "compression", "depth", "png", "legend", "burn_in"};
K kLegend[] = {"title", "units", "ticks"};
K kBurnIn[] = {"frame", "time"};
K kQualityPreset[] = {"image_scale", "step_scale", "termination_opacity", "previews"};
}  // namespace

const KeyTable root{"", kRoot};
const KeyTable animation{"animation", kAnimation};
const KeyTable volume{"volume", kVolume};
const KeyTable transferFunction{"transfer_function", kTransferFunction};
const KeyTable tfPoint{"transfer_function.points[]", kTfPoint};
const KeyTable isoContour{"transfer_function.iso_contours[]", kIsoContour};
const KeyTable volumeShading{"volume_shading", kVolumeShading};
const KeyTable material{"materials.<name>", kMaterial};
const KeyTable mesh{"meshes[]", kMesh};
const KeyTable transform{"meshes[].transform", kTransform};
const KeyTable meshKeyframe{"meshes[].keyframes[]", kMeshKeyframe};
const KeyTable lighting{"lighting", kLighting};
const KeyTable light{"lighting.lights[]", kLight};
const KeyTable headlight{"lighting.headlight", kHeadlight};
const KeyTable depthCue{"lighting.depth_cue", kDepthCue};
const KeyTable camera{"camera", kCamera};
const KeyTable cameraPath{"camera.path", kCameraPath};
const KeyTable cameraPathKey{"camera.path.keys[]", kCameraPathKey};
const KeyTable cameraOrbit{"camera.orbit", kCameraOrbit};
const KeyTable stereo{"stereo", kStereo};
const KeyTable image{"image", kImage};
const KeyTable render{"render", kRender};
const KeyTable output{"output", kOutput};
const KeyTable legend{"output.legend", kLegend};
const KeyTable burnIn{"output.burn_in", kBurnIn};
const KeyTable qualityPreset{"quality preset", kQualityPreset};

std::span<const KeyTable* const> allTables() {
  static const KeyTable* const tables[] = {
      &root,          &animation, &volume,   &transferFunction, &tfPoint,      &isoContour,
      &volumeShading, &material,  &mesh,     &transform,        &meshKeyframe, &lighting,
      &light,         &headlight, &depthCue, &camera,           &cameraPath,   &cameraPathKey,
      &cameraOrbit,   &stereo,    &image,    &render,           &output,       &legend,
      &burnIn};
  return tables;
}
}  // namespace schema

}  // namespace detail::scene

std::vector<std::string> knownSceneKeys() {
  std::vector<std::string> keys;
  for (const detail::scene::KeyTable* table : detail::scene::schema::allTables()) {
    for (std::string_view key : table->keys) {
      keys.push_back(table->path.empty() ? std::string(key)
                                         : std::string(table->path) + "." + std::string(key));
    }
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace voxsurf
