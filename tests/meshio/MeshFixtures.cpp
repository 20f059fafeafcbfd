#include "meshio/MeshFixtures.h"

// OpenMesh's colour vectors default-construct uninitialised and its property arrays copy them
// on resize, which GCC's -Wmaybe-uninitialized flags inside OpenMesh's templates.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <stdexcept>

namespace voxsurf::test {

std::filesystem::path writeOmCube(const std::string& name) {
  using Mesh = OpenMesh::PolyMesh_ArrayKernelT<>;
  Mesh mesh;
  mesh.request_vertex_normals();
  mesh.request_face_colors();
  std::vector<Mesh::VertexHandle> v;
  for (int i = 0; i < 8; ++i) {
    const Vec3 p = cubeVertex(i);
    v.push_back(mesh.add_vertex(Mesh::Point(float(p.x), float(p.y), float(p.z))));
    const Vec3 n = normalize(p - Vec3{0.5, 0.5, 0.5});
    mesh.set_normal(v.back(), Mesh::Normal(float(n.x), float(n.y), float(n.z)));
  }
  for (int f = 0; f < 6; ++f) {
    const auto& q = kCubeQuads[std::size_t(f)];
    const auto fh =
        mesh.add_face(v[std::size_t(q[0])], v[std::size_t(q[1])], v[std::size_t(q[2])], v[std::size_t(q[3])]);
    mesh.set_color(
        fh, Mesh::Color(static_cast<unsigned char>(40 * f), static_cast<unsigned char>(255 - 40 * f), 128));
  }
  const auto path = tmpPath(name);
  OpenMesh::IO::Options options = OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::FaceColor;
  if (!OpenMesh::IO::write_mesh(mesh, path.string(), options))
    throw std::runtime_error("cannot write " + path.string());
  return path;
}

}  // namespace voxsurf::test
