#include "pipeline/MeshTrack.h"

#include <algorithm>
#include <sstream>

#include "meshio/MeshLoader.h"
#include "pipeline/FramePattern.h"

namespace voxsurf {

MeshTrack::MeshTrack(const Scene& scene) : m_scene(scene), m_animatedObject(scene.objects.size(), false) {
  for (const auto& m : scene.animation.meshes)
    if (m.objectIndex && *m.objectIndex < m_animatedObject.size()) m_animatedObject[*m.objectIndex] = true;
}

Transform MeshTrack::keyframeAt(const std::vector<MeshKeyframe>& keys, double frame) {
  if (keys.empty()) return {};
  if (frame <= keys.front().frame) return keys.front().transform;
  if (frame >= keys.back().frame) return keys.back().transform;
  std::size_t i = 1;
  while (keys[i].frame < frame) ++i;
  const MeshKeyframe& a = keys[i - 1];
  const MeshKeyframe& b = keys[i];
  const double w = (frame - a.frame) / (b.frame - a.frame);
  auto mix = [&](const Vec3& x, const Vec3& y) { return x * (1 - w) + y * w; };
  Transform t;
  t.scale = mix(a.transform.scale, b.transform.scale);
  t.rotateDegrees = mix(a.transform.rotateDegrees, b.transform.rotateDegrees);
  t.translate = mix(a.transform.translate, b.transform.translate);
  return t;
}

std::string MeshTrack::stateKey(int frame) const {
  std::ostringstream os;
  os.precision(17);
  for (const auto& m : m_scene.animation.meshes) {
    os << m.listIndex << ':';
    if (!m.sequence.empty()) os << expandPattern(m.sequence.string(), frame) << ';';
    if (!m.keyframes.empty()) {
      const Transform t = keyframeAt(m.keyframes, frame);
      os << t.scale.x << ',' << t.scale.y << ',' << t.scale.z << ',' << t.rotateDegrees.x << ','
         << t.rotateDegrees.y << ',' << t.rotateDegrees.z << ',' << t.translate.x << ',' << t.translate.y
         << ',' << t.translate.z;
    }
    os << '|';
  }
  return os.str();
}

std::vector<std::filesystem::path> MeshTrack::filesFor(int frame) const {
  std::vector<std::filesystem::path> files;
  for (const auto& m : m_scene.animation.meshes)
    if (!m.sequence.empty()) files.emplace_back(expandPattern(m.sequence.string(), frame));
  return files;
}

void MeshTrack::build(int frame, const Affine3& toVolume, SurfaceSet& out) const {
  // Scene order is object order (it decides the composite order of coplanar surfaces).
  for (std::size_t i = 0; i < m_scene.objects.size(); ++i) {
    if (m_animatedObject[i]) continue;
    const SceneObject& o = m_scene.objects[i];
    out.addObject(o.mesh, o.material, o.solid, o.name, toVolume);
  }
  for (const auto& m : m_scene.animation.meshes) {
    TriangleMesh mesh;
    Material material = m.material;
    bool solid = false;
    std::string name = m.name;
    if (m.objectIndex) {
      const SceneObject& o = m_scene.objects[*m.objectIndex];
      mesh = o.mesh;
      material = o.material;
      solid = o.solid;
      name = o.name;
    } else {
      MeshLoadOptions opt;
      opt.creaseAngleDegrees = m.creaseAngleDegrees;
      mesh = loadMesh(expandPattern(m.sequence.string(), frame), opt);
      applyTransform(mesh, m.transform);
      solid = mesh.closed && !m.sheet;
    }
    if (!m.keyframes.empty()) applyTransform(mesh, keyframeAt(m.keyframes, frame));
    out.addObject(mesh, material, solid, name, toVolume);
  }
}

}  // namespace voxsurf
