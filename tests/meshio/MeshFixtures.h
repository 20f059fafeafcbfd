#pragma once
// Mesh fixture files written in code with exactly known geometry, shared by the meshio tests.
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "base/Vec3.h"
#include "support/TestSupport.h"
#include "surface/TriangleMesh.h"

namespace voxsurf::test {

/// `name` in the running test's own directory (test::testDir()).
inline std::filesystem::path tmpPath(const std::string& name) { return testDir() / name; }

inline std::filesystem::path writeText(const std::string& name, const std::string& text) {
  return writeFile(tmpPath(name), text);
}

inline std::filesystem::path writeBytes(const std::string& name, const std::string& bytes) {
  return writeFile(tmpPath(name), bytes);
}

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Unit cube [0,1]^3: vertex i sits at (i&1, (i>>1)&1, (i>>2)&1).
inline Vec3 cubeVertex(int i) { return {double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)}; }
/// Its faces as quads, CCW seen from outside, in the order -z, +z, -y, +y, -x, +x.
inline constexpr std::array<std::array<int, 4>, 6> kCubeQuads = {
    {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
inline const std::array<Vec3, 6> kCubeQuadNormals = {
    {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}, {-1, 0, 0}, {1, 0, 0}}};

/// OBJ text of the cube. skipFace drops one quad; reverseFace winds one quad backwards;
/// reverseAll winds every quad backwards (an inside-out cube).
inline std::string cubeObj(int skipFace = -1, int reverseFace = -1, bool reverseAll = false) {
  std::ostringstream s;
  for (int i = 0; i < 8; ++i)
    s << "v " << cubeVertex(i).x << ' ' << cubeVertex(i).y << ' ' << cubeVertex(i).z << '\n';
  for (int f = 0; f < 6; ++f) {
    if (f == skipFace) continue;
    auto q = kCubeQuads[std::size_t(f)];
    if (reverseAll || f == reverseFace) q = {q[3], q[2], q[1], q[0]};
    s << "f " << q[0] + 1 << ' ' << q[1] + 1 << ' ' << q[2] + 1 << ' ' << q[3] + 1 << '\n';
  }
  return s.str();
}

/// OBJ text for polygons over the given vertices (0-based indices in `faces`).
inline std::string objText(const std::vector<Vec3>& vertices, const std::vector<std::vector<int>>& faces) {
  std::ostringstream s;
  s.precision(17);
  for (const Vec3& v : vertices) s << "v " << v.x << ' ' << v.y << ' ' << v.z << '\n';
  for (const auto& f : faces) {
    s << 'f';
    for (const int i : f) s << ' ' << i + 1;
    s << '\n';
  }
  return s.str();
}

/// Writes the cube as an OpenMesh .om file through OpenMesh's own writer: quad faces coloured
/// (40*f, 255 - 40*f, 128) for face f, and vertex normals pointing away from the centre.
/// (MeshFixtures.cpp, which keeps OpenMesh's headers out of the tests.)
std::filesystem::path writeOmCube(const std::string& name);

/// The cube as 12 triangles (each quad split along its 0-2 diagonal), CCW from outside.
inline std::vector<std::array<Vec3, 3>> cubeTriangles() {
  std::vector<std::array<Vec3, 3>> out;
  for (const auto& q : kCubeQuads) {
    out.push_back({cubeVertex(q[0]), cubeVertex(q[1]), cubeVertex(q[2])});
    out.push_back({cubeVertex(q[0]), cubeVertex(q[2]), cubeVertex(q[3])});
  }
  return out;
}

/// The cube as a TriangleMesh built in code (8 shared vertices, flat normals, closed).
inline TriangleMesh cubeMesh() {
  TriangleMesh m;
  m.name = "cube";
  for (int i = 0; i < 8; ++i) m.positions.push_back(cubeVertex(i));
  for (const auto& q : kCubeQuads) {
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])});
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
  }
  setFlatNormals(m);
  m.closed = true;
  return m;
}

template <typename T>
void appendLittleEndian(std::string& bytes, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));  // x86-64 is little-endian, as binary STL/PLY here
  bytes.append(raw, sizeof(T));
}

inline std::string binaryStl(const std::vector<std::array<Vec3, 3>>& facets) {
  std::string bytes(80, ' ');
  appendLittleEndian(bytes, std::uint32_t(facets.size()));
  for (const auto& f : facets) {
    const Vec3 n = normalize(cross(f[1] - f[0], f[2] - f[0]));
    for (const Vec3& v : {n, f[0], f[1], f[2]}) {
      appendLittleEndian(bytes, float(v.x));
      appendLittleEndian(bytes, float(v.y));
      appendLittleEndian(bytes, float(v.z));
    }
    appendLittleEndian(bytes, std::uint16_t(0));
  }
  return bytes;
}

/// Binary little-endian PLY: float x y z per vertex, faces as uchar-count int32 index lists.
inline std::string binaryPly(const std::vector<std::array<float, 3>>& vertices,
                             const std::vector<std::vector<int>>& faces) {
  std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex " +
                      std::to_string(vertices.size()) +
                      "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                      std::to_string(faces.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : vertices) {
    for (const float c : v) appendLittleEndian(bytes, c);
  }
  for (const auto& f : faces) {
    appendLittleEndian(bytes, std::uint8_t(f.size()));
    for (const int i : f) appendLittleEndian(bytes, std::int32_t(i));
  }
  return bytes;
}

inline std::string asciiStl(const std::vector<std::array<Vec3, 3>>& facets) {
  std::ostringstream s;
  s << "solid cube\n";
  for (const auto& f : facets) {
    const Vec3 n = normalize(cross(f[1] - f[0], f[2] - f[0]));
    s << "facet normal " << n.x << ' ' << n.y << ' ' << n.z << "\nouter loop\n";
    for (const Vec3& v : f) s << "vertex " << v.x << ' ' << v.y << ' ' << v.z << '\n';
    s << "endloop\nendfacet\n";
  }
  s << "endsolid cube\n";
  return s.str();
}

inline double triangleArea(const TriangleMesh& m, std::size_t t) { return 0.5 * length(faceNormal(m, t)); }

inline double surfaceArea(const TriangleMesh& m) {
  double a = 0;
  for (std::size_t t = 0; t < m.triangleCount(); ++t) a += triangleArea(m, t);
  return a;
}

inline double signedVolume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) v += dot(m.positions[t[0]], cross(m.positions[t[1]], m.positions[t[2]]));
  return v / 6.0;
}

}  // namespace voxsurf::test
