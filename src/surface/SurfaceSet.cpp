#include "surface/SurfaceSet.h"

#include <algorithm>
#include <cmath>

namespace voxsurf {

std::uint32_t SurfaceSet::addObject(const TriangleMesh& mesh, const Material& material, bool solid,
                                    const std::string& name, const Affine3& toSpace) {
  const bool identity = toSpace.isIdentity();
  const auto id = std::uint32_t(m_objects.size());
  SurfaceObject obj;
  obj.name = name;
  obj.material = material;
  obj.solid = solid;
  std::uint32_t prim = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    SurfaceTriangle st;
    st.v0 = identity ? mesh.positions[tri[0]] : toSpace.apply(mesh.positions[tri[0]]);
    st.v1 = identity ? mesh.positions[tri[1]] : toSpace.apply(mesh.positions[tri[1]]);
    st.v2 = identity ? mesh.positions[tri[2]] : toSpace.apply(mesh.positions[tri[2]]);
    const Vec3 e1 = st.v1 - st.v0, e2 = st.v2 - st.v0;
    const Vec3 n = cross(e1, e2);
    // Degenerate: non-finite, zero area, or a sliver whose corner sine |e1 x e2| / (|e1| |e2|)
    // is below 1e-10 (the watertight test can hit such triangles with a rounding-decided
    // facing, see RayTriangle.h).
    if (!isFinite(st.v0) || !isFinite(st.v1) || !isFinite(st.v2) || !isFinite(n) ||
        !(length(n) > 1e-10 * length(e1) * length(e2))) {
      ++m_skipped;
      continue;
    }
    const Vec3f flat(normalize(identity ? n
                                        : cross(mesh.positions[tri[1]] - mesh.positions[tri[0]],
                                                mesh.positions[tri[2]] - mesh.positions[tri[0]])));
    if (t < mesh.cornerNormals.size()) {
      st.normals = mesh.cornerNormals[t];
      for (auto& cn : st.normals)
        if (!isFinite(cn) || dot(cn, cn) == 0.0f) cn = flat;
    } else {
      st.normals = {flat, flat, flat};
    }
    st.object = id;
    st.primitive = prim++;
    st.color = t < mesh.faceColors.size() ? mesh.faceColors[t] : material.color;
    for (const Vec3* v : {&st.v0, &st.v1, &st.v2}) {
      obj.bounds.extend(*v);
      m_coordScale = std::max({m_coordScale, std::abs(v->x), std::abs(v->y), std::abs(v->z)});
    }
    m_triangles.push_back(st);
  }
  if (solid && !obj.bounds.empty()) {
    // Signed volume (about the box centre, for precision far from the origin).
    const Vec3 c = (obj.bounds.lo + obj.bounds.hi) * 0.5;
    double vol = 0;
    for (std::size_t i = m_triangles.size() - prim; i < m_triangles.size(); ++i) {
      const auto& t = m_triangles[i];
      vol += dot(t.v0 - c, cross(t.v1 - c, t.v2 - c));
    }
    obj.inverted = vol < 0;
  }
  if (!obj.bounds.empty()) {
    m_bounds.extend(obj.bounds.lo);
    m_bounds.extend(obj.bounds.hi);
    if (solid) {
      m_solidBounds.extend(obj.bounds.lo);
      m_solidBounds.extend(obj.bounds.hi);
    }
  }
  m_objects.push_back(std::move(obj));
  return id;
}

}  // namespace voxsurf
