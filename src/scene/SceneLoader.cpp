#include "scene/SceneLoader.h"

#include <fstream>
#include <sstream>

#include "base/Error.h"
#include "meshio/MeshLoader.h"
#include "meshio/Transform.h"
#include "scene/SceneParser.h"
#include "scene/SceneValidator.h"
#include "volumeio/VtkRectilinear.h"

namespace voxsurf {
namespace {

using namespace detail::scene;

ScalarField loadVolume(const ParseContext& ctx, const VolumeDesc& v) {
  try {
    return readVtkRectilinear(v.file.value, v.arrayName);
  } catch (const InputError& e) {
    ctx.fail(v.file.loc, std::string("volume.file: ") + e.what());
  }
}

SceneObject loadObject(const ParseContext& ctx, const MeshDesc& m) {
  SceneObject object;
  object.name = m.name;
  object.material = m.material;
  try {
    MeshLoadOptions options;
    options.creaseAngleDegrees = m.creaseAngleDegrees;
    MeshLoadResult loaded = loadMeshWithInfo(m.file.value, options);
    object.mesh = std::move(loaded.mesh);
    for (const std::string& w : loaded.info.warnings) object.warnings.push_back(m.file.value.string() + ": " + w);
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

Scene buildScene(SceneDesc&& d) {
  const ParseContext ctx(d.displayName);
  Scene s;
  s.sourceFile = d.sourceFile;
  if (d.volume) s.volume = loadVolume(ctx, *d.volume);
  for (const MeshDesc& m : d.meshes) s.objects.push_back(loadObject(ctx, m));
  s.transferFunction = std::move(d.transferFunction);
  s.volumeShading = d.volumeShading;
  s.lighting = std::move(d.lighting);
  s.camera = d.camera.desc;
  s.settings = d.settings;
  s.output = std::move(d.output);
  return s;
}

}  // namespace

Scene parseScene(const std::string& yamlText, const std::filesystem::path& baseDirForRelativePaths,
                 const std::string& displayName) {
  SceneDesc desc = parseSceneDesc(yamlText, baseDirForRelativePaths, displayName);
  validateSceneDesc(desc);
  return buildScene(std::move(desc));
}

Scene loadScene(const std::filesystem::path& yamlFile) {
  std::error_code ec;
  if (std::filesystem::is_directory(yamlFile, ec))
    throw InputError("'" + yamlFile.string() + "' is a directory, not a scene file");
  std::ifstream in(yamlFile, std::ios::binary);
  if (!in) throw InputError("cannot open scene file '" + yamlFile.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError("cannot read scene file '" + yamlFile.string() + "'");
  const std::filesystem::path baseDir = yamlFile.parent_path().empty() ? "." : yamlFile.parent_path();
  Scene scene = parseScene(text.str(), baseDir, yamlFile.string());
  scene.sourceFile = yamlFile;
  return scene;
}

}  // namespace voxsurf
