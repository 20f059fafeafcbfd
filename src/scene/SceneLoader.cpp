#include "scene/SceneLoader.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "base/Error.h"
#include "meshio/MeshLoader.h"
#include "meshio/Transform.h"
#include "scene/AnimationParser.h"
#include "scene/SceneParser.h"
#include "scene/SceneValidator.h"

namespace voxsurf {
namespace {

using namespace detail::scene;

SceneObject loadObject(const ParseContext& ctx, const MeshDesc& m) {
  SceneObject object;
  object.name = m.name;
  object.material = m.material;
  try {
    MeshLoadOptions options;
    options.creaseAngleDegrees = m.creaseAngleDegrees;
    MeshLoadResult loaded = loadMeshWithInfo(m.file.value, options);
    object.mesh = std::move(loaded.mesh);
    for (const std::string& w : loaded.info.warnings)
      object.warnings.push_back(m.file.value.string() + ": " + w);
  } catch (const InputError& e) {
    ctx.fail(m.file.loc, m.path + ".file: " + e.what());
  }
  if (object.mesh.triangleCount() == 0) {
    ctx.fail(m.file.loc, m.path + ".file: '" + m.file.value.string() + "' holds no triangles");
  }
  try {
    applyTransform(object.mesh, m.transform);
  } catch (const InputError& e) {
    ctx.fail(m.file.loc, m.path + ".transform: " + e.what());
  }
  object.solid = object.mesh.closed && !m.sheet;
  return object;
}

/// The camera a single-frame render uses: the static one, else the first pose of the path or
/// orbit (no interpolation: the pipeline owns that).
CameraDesc singleFrameCamera(const CameraSpec& spec) {
  CameraDesc c = spec.desc;
  if (spec.staticGiven) return c;
  if (spec.path) {
    const CameraPathKeyDesc& first = spec.path->keys.front();
    c.position = first.position;
    c.lookAt = first.lookAt;
    c.up = first.up;
    c.fovYDegrees = first.fovYDegrees;
  } else if (spec.orbit) {
    const CameraOrbitDesc& o = *spec.orbit;
    const double a = o.startDegrees * std::numbers::pi / 180;
    c.position = {o.center.x + o.radius * std::cos(a), o.center.y + o.radius * std::sin(a), o.height};
    c.lookAt = {o.center.x, o.center.y, o.targetHeight};
    c.up = {0, 0, 1};
  }
  return c;
}

MeshAnimationDesc meshAnimation(const ParseContext& ctx, const MeshDesc& m, std::size_t listIndex,
                                std::optional<std::size_t> objectIndex) {
  MeshAnimationDesc a;
  a.listIndex = listIndex;
  a.objectIndex = objectIndex;
  a.name = m.name;
  if (m.sequence) {
    a.sequence = m.file.value;
    a.sequenceLoc = locate(ctx, m.file.loc);
  }
  a.material = m.material;
  a.sheet = m.sheet;
  a.creaseAngleDegrees = m.creaseAngleDegrees;
  a.transform = m.transform;
  a.keyframes = m.keyframes;
  return a;
}

Scene buildScene(SceneDesc&& d) {
  const ParseContext ctx(d.displayName);
  Scene s;
  s.sourceFile = d.sourceFile;
  s.animation = std::move(d.animation);
  if (d.volume) s.animation.volume = d.volume->series;
  for (std::size_t i = 0; i < d.meshes.size(); ++i) {
    const MeshDesc& m = d.meshes[i];
    std::optional<std::size_t> objectIndex;
    if (!m.sequence) {
      objectIndex = s.objects.size();
      s.objects.push_back(loadObject(ctx, m));
    }
    if (m.sequence || !m.keyframes.empty())
      s.animation.meshes.push_back(meshAnimation(ctx, m, i, objectIndex));
  }
  s.transferFunction = std::move(d.transferFunction);
  s.volumeShading = d.volumeShading;
  s.lighting = std::move(d.lighting);
  s.camera = singleFrameCamera(d.camera);
  s.animation.cameraPath = std::move(d.camera.path);
  s.animation.cameraOrbit = std::move(d.camera.orbit);
  s.settings = d.settings;
  s.output = std::move(d.output);
  return s;
}

}  // namespace

Scene parseScene(const std::string& yamlText, const std::filesystem::path& baseDirForRelativePaths,
                 const std::string& displayName, const SceneLoadOptions& options) {
  SceneDesc desc = parseSceneDesc(yamlText, baseDirForRelativePaths, displayName, options.qualityPreset);
  validateSceneDesc(desc);
  return buildScene(std::move(desc));
}

Scene loadScene(const std::filesystem::path& yamlFile) { return loadScene(yamlFile, SceneLoadOptions{}); }

Scene loadScene(const std::filesystem::path& yamlFile, const SceneLoadOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(yamlFile, ec))
    throw InputError("'" + yamlFile.string() + "' is a directory, not a scene file");
  std::ifstream in(yamlFile, std::ios::binary);
  if (!in) throw InputError("cannot open scene file '" + yamlFile.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError("cannot read scene file '" + yamlFile.string() + "'");
  const std::filesystem::path baseDir = yamlFile.parent_path().empty() ? "." : yamlFile.parent_path();
  Scene scene = parseScene(text.str(), baseDir, yamlFile.string(), options);
  scene.sourceFile = yamlFile;
  return scene;
}

}  // namespace voxsurf
