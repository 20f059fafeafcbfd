#include "scene/SceneValidator.h"

#include <system_error>

#include "scene/FilePattern.h"

namespace voxsurf::detail::scene {
namespace {

namespace fs = std::filesystem;

void checkTransferFunction(const ParseContext& ctx, const SceneDesc& d) {
  const auto& points = d.transferFunction.points;
  if (d.tfPointsFromPreset) return;  // checked in the preset file's own terms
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

/// One camera pose: `prefix` is "camera" or "camera.path.keys[2]".
void checkPose(const ParseContext& ctx, const std::string& prefix, const Vec3& position, const Vec3& lookAt,
               const Vec3& upVector, bool upGiven, SourceLoc lookAtLoc, SourceLoc upLoc) {
  const Vec3 view = lookAt - position;
  if (length(view) == 0) {
    ctx.fail(lookAtLoc, prefix + ".look_at must differ from " + prefix + ".position (both are " +
                            formatVec3(position) + ")");
  }
  const std::string up = upGiven ? prefix + ".up " + formatVec3(upVector)
                                 : prefix + ".up (default " + formatVec3(upVector) + ")";
  if (length(upVector) == 0) ctx.fail(upLoc, prefix + ".up must not be the zero vector");
  // sin of the angle between up and the view direction; below ~1e-4 degrees the camera
  // basis is numerically meaningless.
  if (length(cross(normalize(upVector), normalize(view))) < 1e-6) {
    ctx.fail(upLoc, up + " is parallel to the view direction " + formatVec3(view) + " (from " + prefix +
                        ".position to " + prefix +
                        ".look_at); choose an up vector that is not, e.g. [0, 1, 0]");
  }
}

std::string describeTiming(const CameraPathKeyDesc& k) {
  return k.frame ? "frame (" + formatNumber(*k.frame) + ")" : "time (" + formatNumber(*k.time) + ")";
}

/// Path keys strictly increasing on the time axis; a frame key is at animation.timeOfFrame.
void checkPathOrder(const ParseContext& ctx, const CameraSpec& spec, const AnimationDesc& a) {
  const std::vector<CameraPathKeyDesc>& keys = spec.path->keys;
  auto timeOf = [&](const CameraPathKeyDesc& k) { return k.frame ? a.timeOfFrame(*k.frame) : *k.time; };
  for (std::size_t i = 1; i < keys.size(); ++i) {
    const CameraPathKeyDesc &prev = keys[i - 1], &key = keys[i];
    if (timeOf(key) > timeOf(prev)) continue;
    const std::string name = "camera.path.keys[" + std::to_string(i) + "]." + describeTiming(key);
    const std::string rule = ": path keys must be strictly increasing in time";
    if (prev.frame.has_value() == key.frame.has_value()) {
      ctx.fail(spec.pathKeyLocs[i].timing,
               name + " must be greater than the previous key's " + describeTiming(prev) + rule);
    }
    const std::string here = key.frame ? name + " is at time " + formatNumber(timeOf(key)) + ", not after"
                                       : name + " is not after";
    const std::string there = prev.frame ? ", which is at time " + formatNumber(timeOf(prev)) : "";
    ctx.fail(spec.pathKeyLocs[i].timing,
             here + " the previous key's " + describeTiming(prev) + there +
                 " (frame f is at animation.time_offset + (f - 1) / animation.fps, here " +
                 formatNumber(a.timeOffset) + " + (f - 1) / " + formatNumber(a.fps) + ")" + rule);
  }
}

void checkCamera(const ParseContext& ctx, const CameraSpec& spec, const AnimationDesc& a) {
  const CameraDesc& c = spec.desc;
  if (spec.staticGiven)
    checkPose(ctx, "camera", c.position, c.lookAt, c.up, spec.upGiven, spec.lookAtLoc, spec.upLoc);
  if (!spec.path) return;
  for (std::size_t i = 0; i < spec.path->keys.size(); ++i) {
    const CameraPathKeyDesc& k = spec.path->keys[i];
    const PathKeyLocs& locs = spec.pathKeyLocs[i];
    checkPose(ctx, "camera.path.keys[" + std::to_string(i) + "]", k.position, k.lookAt, k.up, locs.upGiven,
              locs.lookAt, locs.up);
  }
  checkPathOrder(ctx, spec, a);
}

void checkKeyframes(const ParseContext& ctx, const MeshDesc& mesh) {
  for (std::size_t i = 1; i < mesh.keyframes.size(); ++i) {
    const double frame = mesh.keyframes[i].frame, prev = mesh.keyframes[i - 1].frame;
    if (frame > prev) continue;
    ctx.fail(mesh.keyframeFrameLocs[i],
             mesh.path + ".keyframes[" + std::to_string(i) + "].frame (" + formatNumber(frame) +
                 ") must be greater than the previous keyframe's (" + formatNumber(prev) +
                 "): keyframes must be sorted by frame, strictly increasing");
  }
}

/// stereo against the camera and the output patterns.
void checkStereo(const ParseContext& ctx, const SceneDesc& d) {
  const StereoDesc& stereo = *d.animation.stereo;
  const SourceLoc stereoLoc{stereo.loc.line, stereo.loc.column};
  if (d.camera.desc.projection == CameraDesc::Projection::Orthographic) {
    ctx.fail(stereoLoc,
             "stereo needs a perspective camera, and camera.projection is orthographic (two "
             "parallel orthographic views show no parallax); remove stereo or use a perspective camera");
  }
  if (stereo.layout != StereoDesc::Layout::Separate) return;
  const std::string why =
      " (the view name, left / right): stereo.layout separate writes each view to its own file";
  if (d.outputExrText.value.empty()) {
    ctx.fail(d.stereoLayoutLoc,
             "stereo.layout separate writes each view to its own file, so output.exr must "
             "contain %V or %v (the view name, left / right), and the default '" +
                 d.output.exr.filename().string() + "' does not; set output.exr, e.g. out/shot.%V.####.exr");
  }
  if (!scanFilePattern(d.outputExrText.value).view) {
    ctx.fail(d.outputExrText.loc, "output.exr must contain %V or %v" + why + "; got '" +
                                      d.outputExrText.value + "', e.g. use out/shot.%V.####.exr");
  }
  if (!d.outputPngText.value.empty() && !scanFilePattern(d.outputPngText.value).view) {
    ctx.fail(d.outputPngText.loc,
             "output.png must contain %V or %v" + why + "; got '" + d.outputPngText.value + "'");
  }
}

void checkFile(const ParseContext& ctx, const Located<fs::path>& file, const std::string& key) {
  std::error_code ec;
  if (fs::is_regular_file(file.value, ec)) return;
  const bool exists = fs::exists(file.value, ec);
  // "plume.####.vdb" under `file`: the user meant a sequence.
  const std::string sequenceKey = key.substr(0, key.rfind('.')) + ".sequence";
  const std::string hint = !exists && scanFilePattern(file.value.filename().string()).frame
                               ? "; for numbered files use " + sequenceKey
                               : "";
  ctx.fail(file.loc, key + ": " + (exists ? "not a regular file: '" : "file not found: '") +
                         file.value.string() +
                         "' (relative paths are resolved against the scene file's directory)" + hint);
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
  checkCamera(ctx, d.camera, d.animation);
  for (const MeshDesc& mesh : d.meshes) checkKeyframes(ctx, mesh);
  if (d.animation.stereo) checkStereo(ctx, d);
  // Sequence files are the pipeline's to find; files named directly must exist.
  if (d.volume && d.volume->series.source != AnimatedVolumeDesc::Source::Sequence) {
    checkFile(ctx, {d.volume->series.path, d.volume->pathLoc}, d.volume->key);
  }
  for (const MeshDesc& mesh : d.meshes) {
    if (!mesh.sequence) checkFile(ctx, mesh.file, mesh.path + ".file");
  }
}

}  // namespace voxsurf::detail::scene
