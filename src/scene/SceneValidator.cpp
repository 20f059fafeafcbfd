#include "scene/SceneValidator.h"

#include <system_error>

namespace voxsurf::detail::scene {
namespace {

namespace fs = std::filesystem;

void checkTransferFunction(const ParseContext& ctx, const SceneDesc& d) {
  const auto& points = d.transferFunction.points;
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (!(points[i].value > points[i - 1].value)) {
      ctx.fail(d.tfPointValueLocs[i],
               "transfer_function.points[" + std::to_string(i) + "].value (" + formatNumber(points[i].value) +
                   ") must be greater than the previous point's value (" + formatNumber(points[i - 1].value) +
                   "): points must be sorted by value, strictly increasing");
    }
  }
}

void resolveMaterials(const ParseContext& ctx, SceneDesc& d) {
  std::vector<std::string> names;
  for (const NamedMaterial& m : d.materials) names.push_back(m.name);
  for (MeshDesc& mesh : d.meshes) {
    if (!mesh.materialName) continue;
    const Located<std::string>& ref = *mesh.materialName;
    bool found = false;
    for (const NamedMaterial& m : d.materials) {
      if (m.name == ref.value) {
        mesh.material = m.material;
        found = true;
      }
    }
    if (found) continue;
    std::string message = mesh.path + ".material: unknown material '" + ref.value + "'";
    if (names.empty()) {
      message += "; no materials are defined (add it under 'materials', or give the material keys inline)";
    } else if (auto guess = closestMatch(ref.value, names)) {
      message += "; did you mean '" + *guess + "'? (defined: " + joinNames(names) + ")";
    } else {
      message += "; defined materials are " + joinNames(names);
    }
    ctx.fail(ref.loc, message);
  }
}

void checkCamera(const ParseContext& ctx, const CameraSpec& spec) {
  const CameraDesc& c = spec.desc;
  const Vec3 view = c.lookAt - c.position;
  if (length(view) == 0) {
    ctx.fail(spec.lookAtLoc,
             "camera.look_at must differ from camera.position (both are " + formatVec3(c.position) + ")");
  }
  const std::string up =
      spec.upGiven ? "camera.up " + formatVec3(c.up) : "camera.up (default " + formatVec3(c.up) + ")";
  if (length(c.up) == 0) ctx.fail(spec.upLoc, "camera.up must not be the zero vector");
  // sin of the angle between up and the view direction; below ~1e-4 degrees the camera
  // basis is numerically meaningless.
  if (length(cross(normalize(c.up), normalize(view))) < 1e-6) {
    ctx.fail(spec.upLoc, up + " is parallel to the view direction " + formatVec3(view) +
                             " (from camera.position to camera.look_at); choose an up vector "
                             "that is not, e.g. [0, 1, 0]");
  }
}

void checkFile(const ParseContext& ctx, const Located<fs::path>& file, const std::string& key) {
  std::error_code ec;
  if (fs::is_regular_file(file.value, ec)) return;
  const bool exists = fs::exists(file.value, ec);
  ctx.fail(file.loc, key + ": " + (exists ? "not a regular file: '" : "file not found: '") +
                         file.value.string() +
                         "' (relative paths are resolved against the scene file's directory)");
}

}  // namespace

void validateSceneDesc(SceneDesc& d) {
  const ParseContext ctx(d.displayName);
  if (!d.volume && d.meshes.empty()) {
    ctx.fail({},
             "nothing to render: the scene has no volume and no meshes; add a 'volume' "
             "section or a 'meshes' list");
  }
  checkTransferFunction(ctx, d);
  resolveMaterials(ctx, d);
  checkCamera(ctx, d.camera);
  if (d.volume) checkFile(ctx, d.volume->file, "volume.file");
  for (const MeshDesc& mesh : d.meshes) checkFile(ctx, mesh.file, mesh.path + ".file");
}

}  // namespace voxsurf::detail::scene
