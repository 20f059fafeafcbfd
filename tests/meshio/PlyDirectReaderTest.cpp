// The direct binary PLY reader (PlyDirectReader.h) against OpenMesh's route: for every layout
// it takes, the soup is the same field for field; for everything else it declines, and the
// OpenMesh route (errors, refused and detached faces, boundary edges) is what the caller gets.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "base/Error.h"
#include "meshio/MeshFixtures.h"
#include "meshio/MeshLoader.h"
#include "meshio/PlyDirectReader.h"
#include "meshio/PolygonMeshReader.h"

namespace voxsurf::detail {
namespace {

using namespace voxsurf::test;

struct PlyLayout {
  bool doubles = true;
  bool bigEndian = false;
  bool intCount = false;       ///< list count int (else uchar)
  bool unsignedIndex = false;  ///< uint indices (else int)
  bool extraProperty = false;  ///< a skipped 'quality' float before x and a uchar after z
};

template <typename T>
void put(std::string& out, T v, bool big) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

std::string plyBytes(const std::vector<Vec3>& vertices, const std::vector<std::vector<std::uint32_t>>& faces,
                     const PlyLayout& l) {
  const char* type = l.doubles ? "double" : "float";
  std::string s = std::string("ply\nformat ") + (l.bigEndian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\ncomment written by PlyDirectReaderTest\nelement vertex " +
                  std::to_string(vertices.size()) + "\n";
  if (l.extraProperty) s += "property float quality\n";
  for (const char* axis : {"x", "y", "z"}) s += std::string("property ") + type + " " + axis + "\n";
  if (l.extraProperty) s += "property uchar flags\n";
  s += "element face " + std::to_string(faces.size()) + "\nproperty list " + (l.intCount ? "int" : "uchar") +
       (l.unsignedIndex ? " uint" : " int") + " vertex_indices\nend_header\n";
  for (const Vec3& v : vertices) {
    if (l.extraProperty) put(s, 0.5f, l.bigEndian);
    for (std::size_t a = 0; a < 3; ++a) {
      if (l.doubles)
        put(s, v[a], l.bigEndian);
      else
        put(s, float(v[a]), l.bigEndian);
    }
    if (l.extraProperty) put(s, std::uint8_t(7), l.bigEndian);
  }
  for (const auto& f : faces) {
    if (l.intCount)
      put(s, std::int32_t(f.size()), l.bigEndian);
    else
      put(s, std::uint8_t(f.size()), l.bigEndian);
    for (const std::uint32_t i : f) {
      if (l.unsignedIndex)
        put(s, i, l.bigEndian);
      else
        put(s, std::int32_t(i), l.bigEndian);
    }
  }
  return s;
}

struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<std::vector<std::uint32_t>> faces;
};

/// A closed torus grid of nu x nv quads (as quads, or two triangles each), in double coordinates
/// that float cannot hold exactly (so positions show which precision was kept).
Mesh torus(int nu, int nv, bool quads) {
  Mesh m;
  for (int v = 0; v < nv; ++v)
    for (int u = 0; u < nu; ++u) {
      const double ph = 2 * M_PI * u / nu, th = 2 * M_PI * v / nv;
      m.vertices.push_back(
          {(3 + std::cos(th)) * std::cos(ph) + 1e-9, (3 + std::cos(th)) * std::sin(ph), std::sin(th) + 0.1});
    }
  const auto at = [&](int v, int u) { return std::uint32_t((v % nv) * nu + (u % nu)); };
  for (int v = 0; v < nv; ++v)
    for (int u = 0; u < nu; ++u) {
      if (quads) {
        m.faces.push_back({at(v, u), at(v, u + 1), at(v + 1, u + 1), at(v + 1, u)});
      } else {
        m.faces.push_back({at(v, u), at(v, u + 1), at(v + 1, u + 1)});
        m.faces.push_back({at(v, u), at(v + 1, u + 1), at(v + 1, u)});
      }
    }
  return m;
}

/// Faces in a random order, each starting at a random corner (same surface, same winding).
Mesh shuffled(Mesh m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::shuffle(m.faces.begin(), m.faces.end(), rng);
  for (auto& f : m.faces) std::rotate(f.begin(), f.begin() + std::ptrdiff_t(rng() % f.size()), f.end());
  return m;
}

/// The InputError `fn` throws, or "" when it throws nothing.
template <typename Fn>
std::string errorOrEmpty(Fn&& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

void expectSameSoup(const PolygonSoup& a, const PolygonSoup& b) {
  EXPECT_EQ(a.format, b.format);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    // Bitwise equal, NaN included.
    ASSERT_EQ(std::memcmp(&a.positions[i], &b.positions[i], sizeof(Vec3)), 0) << "vertex " << i;
  }
  EXPECT_EQ(a.polygonStart, b.polygonStart);
  EXPECT_EQ(a.cornerVertex, b.cornerVertex);
  EXPECT_EQ(a.cornerNormals.size(), b.cornerNormals.size());
  EXPECT_EQ(a.polygonColorsSrgb.size(), b.polygonColorsSrgb.size());
  EXPECT_EQ(a.uncoloredPolygons, b.uncoloredPolygons);
  EXPECT_EQ(a.faceRecords, b.faceRecords);
  EXPECT_EQ(a.readerSkippedFaces, b.readerSkippedFaces);
  EXPECT_EQ(a.rejectedFaces, b.rejectedFaces);
  EXPECT_EQ(a.nonManifoldFaces, b.nonManifoldFaces);
  EXPECT_EQ(a.boundaryEdges, b.boundaryEdges);
  EXPECT_EQ(a.readerMessages, b.readerMessages);
}

/// Writes `m`, checks whether the direct reader takes it, and that both routes give the same.
void checkBothRoutes(const std::string& name, const Mesh& m, const PlyLayout& l, bool direct) {
  SCOPED_TRACE(name);
  const auto file = writeBytes(name + ".ply", plyBytes(m.vertices, m.faces, l));
  EXPECT_EQ(readPlyDirect(file).has_value(), direct);
  std::string fastError, slowError;
  PolygonSoup fast, slow;
  fastError = errorOrEmpty([&] { fast = readPolygonMesh(file, MeshReadRoute::Fastest); });
  slowError = errorOrEmpty([&] { slow = readPolygonMesh(file, MeshReadRoute::OpenMesh); });
  EXPECT_EQ(fastError, slowError);
  if (fastError.empty()) expectSameSoup(fast, slow);
}

TEST(PlyDirectReader, EveryAcceptedLayoutGivesOpenMeshsSoup) {
  const Mesh tri = torus(12, 7, false), quad = torus(9, 5, true);
  int n = 0;
  for (const bool doubles : {true, false})
    for (const bool big : {false, true})
      for (const bool intCount : {false, true})
        for (const bool unsignedIndex : {false, true})
          for (const bool extra : {false, true}) {
            const PlyLayout l{doubles, big, intCount, unsignedIndex, extra};
            const std::string tag = "layout" + std::to_string(n++);
            checkBothRoutes(tag + "_tri", tri, l, true);
            checkBothRoutes(tag + "_quad", quad, l, true);
          }
}

TEST(PlyDirectReader, FaceOrderAndStartingCornerDoNotMatter) {
  // OpenMesh links faces added in any order; the direct reader keeps the file's order.
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    checkBothRoutes("shuffled_tri" + std::to_string(seed), shuffled(torus(10, 6, false), seed), {}, true);
    checkBothRoutes("shuffled_quad" + std::to_string(seed), shuffled(torus(7, 5, true), seed), {}, true);
  }
}

TEST(PlyDirectReader, HighValenceVerticesAndUnusedVertices) {
  // A UV sphere: 40 triangles around each pole (the sorted search), plus an unused vertex.
  Mesh m;
  const int nu = 40, nv = 9;
  m.vertices.push_back({0, 0, 1});
  for (int v = 1; v < nv; ++v)
    for (int u = 0; u < nu; ++u) {
      const double th = M_PI * v / nv, ph = 2 * M_PI * u / nu;
      m.vertices.push_back({std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)});
    }
  m.vertices.push_back({0, 0, -1});
  m.vertices.push_back({5, 5, 5});  // used by no face
  const auto at = [&](int v, int u) { return std::uint32_t(1 + (v - 1) * nu + (u % nu)); };
  const auto south = std::uint32_t(m.vertices.size() - 2);
  for (int u = 0; u < nu; ++u) {
    m.faces.push_back({0, at(1, u), at(1, u + 1)});
    m.faces.push_back({at(nv - 1, u), south, at(nv - 1, u + 1)});
  }
  for (int v = 1; v + 1 < nv; ++v)
    for (int u = 0; u < nu; ++u) {
      m.faces.push_back({at(v, u), at(v + 1, u), at(v + 1, u + 1)});
      m.faces.push_back({at(v, u), at(v + 1, u + 1), at(v, u + 1)});
    }
  checkBothRoutes("uvsphere", m, {}, true);
  checkBothRoutes("uvsphere_shuffled", shuffled(m, 3), {}, true);
}

TEST(PlyDirectReader, DeclinesWhatIsNotAClosedOrientedManifold) {
  const Mesh base = torus(8, 5, false);
  {
    Mesh m = base;  // a hole
    m.faces.erase(m.faces.begin() + 3);
    checkBothRoutes("open", m, {}, false);
  }
  {
    Mesh m = base;  // one face wound against its neighbours
    std::reverse(m.faces[4].begin(), m.faces[4].end());
    checkBothRoutes("flipped", m, {}, false);
  }
  {
    Mesh m = base;  // a face twice
    m.faces.push_back(m.faces[2]);
    checkBothRoutes("duplicate", m, {}, false);
  }
  {
    Mesh m = base;  // a repeated corner: OpenMesh refuses the face
    m.faces.push_back({0, 1, 1});
    checkBothRoutes("repeated_corner", m, {}, false);
  }
  {
    Mesh m = base;  // a two-corner face
    m.faces.push_back({0, 1});
    checkBothRoutes("two_corners", m, {}, false);
  }
  {
    // Two tetrahedra sharing one vertex: every edge is paired but vertex 0 has two fans.
    Mesh m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
    m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}};
    checkBothRoutes("pinched", m, {}, false);
  }
  {
    Mesh m = base;  // NaN and infinite coordinates
    m.vertices[3].x = std::numeric_limits<double>::quiet_NaN();
    m.vertices[5].y = std::numeric_limits<double>::infinity();
    checkBothRoutes("nonfinite", m, {}, false);
    checkBothRoutes("nonfinite_float", m, {.doubles = false}, false);
  }
  {
    Mesh m = base;  // a double beyond float range: OpenMesh's float point is infinite
    m.vertices[2].z = 1e300;
    checkBothRoutes("huge", m, {}, false);
  }
  {
    Mesh m = base;  // an index past the vertices: the same InputError either way
    m.faces[1][2] = std::uint32_t(m.vertices.size());
    checkBothRoutes("bad_index", m, {}, false);
    m.faces[1][2] = std::uint32_t(-1);
    checkBothRoutes("negative_index", m, {}, false);
  }
}

TEST(PlyDirectReader, TruncatedFilesFailTheSameWay) {
  const Mesh m = torus(6, 4, false);
  const std::string bytes = plyBytes(m.vertices, m.faces, {});
  for (const std::size_t cut : {std::size_t(1), std::size_t(5), std::size_t(13), bytes.size() / 2}) {
    SCOPED_TRACE(cut);
    const auto file = writeBytes("cut" + std::to_string(cut) + ".ply", bytes.substr(0, bytes.size() - cut));
    EXPECT_FALSE(readPlyDirect(file).has_value());
    const std::string fast = inputErrorOf([&] { readPolygonMesh(file, MeshReadRoute::Fastest); });
    const std::string slow = inputErrorOf([&] { readPolygonMesh(file, MeshReadRoute::OpenMesh); });
    EXPECT_FALSE(fast.empty());
    EXPECT_EQ(fast, slow);
  }
}

TEST(PlyDirectReader, LayoutsItDoesNotReadGoToOpenMesh) {
  const Mesh m = torus(6, 4, false);
  // Vertex normals: OpenMesh's route (the soup then has corner normals).
  std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex " +
                  std::to_string(m.vertices.size()) +
                  "\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float "
                  "ny\nproperty float nz\nelement face " +
                  std::to_string(m.faces.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& v : m.vertices) {
    for (std::size_t a = 0; a < 3; ++a) put(s, float(v[a]), false);
    for (std::size_t a = 0; a < 3; ++a) put(s, float(normalize(v)[a]), false);
  }
  for (const auto& f : m.faces) {
    put(s, std::uint8_t(3), false);
    for (const std::uint32_t i : f) put(s, std::int32_t(i), false);
  }
  const auto file = writeBytes("normals.ply", s);
  EXPECT_FALSE(readPlyDirect(file).has_value());
  const PolygonSoup soup = readPolygonMesh(file);
  EXPECT_EQ(soup.cornerNormals.size(), 3 * m.faces.size());
  // ASCII: OpenMesh's route.
  const auto ascii = writeText("ascii_direct.ply",
                               "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                               "property float y\nproperty float z\nelement face 4\n"
                               "property list uchar int vertex_indices\nend_header\n"
                               "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_FALSE(readPlyDirect(ascii).has_value());
  EXPECT_EQ(readPolygonMesh(ascii).polygonCount(), 4u);
}

TEST(PlyDirectReader, LoadedMeshIsTheSameAsThroughOpenMesh) {
  // End to end: loadMeshWithInfo on a direct-route file gives a closed mesh with the file's
  // double coordinates.
  const Mesh m = torus(16, 8, false);
  const auto file = writeBytes("loaded.ply", plyBytes(m.vertices, m.faces, {}));
  const MeshLoadResult r = loadMeshWithInfo(file);
  EXPECT_TRUE(r.mesh.closed);
  EXPECT_EQ(r.info.format, "PLY");
  EXPECT_EQ(r.mesh.triangleCount(), m.faces.size());
  ASSERT_EQ(r.mesh.positions.size(), m.vertices.size());
  for (std::size_t i = 0; i < m.vertices.size(); ++i) EXPECT_EQ(r.mesh.positions[i], m.vertices[i]);
  EXPECT_TRUE(r.info.warnings.empty());
}

TEST(IsClosedOrientedManifold, TetrahedronAndItsDefects) {
  PolygonSoup s;
  s.positions.resize(4);
  const auto set = [&](const std::vector<std::vector<std::uint32_t>>& faces) {
    s.polygonStart = {0};
    s.cornerVertex.clear();
    for (const auto& f : faces) {
      s.cornerVertex.insert(s.cornerVertex.end(), f.begin(), f.end());
      s.polygonStart.push_back(std::uint32_t(s.cornerVertex.size()));
    }
  };
  set({{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  EXPECT_TRUE(isClosedOrientedManifold(s));
  set({{0, 2, 1}, {0, 1, 3}, {0, 3, 2}});
  EXPECT_FALSE(isClosedOrientedManifold(s));
  set({{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 3, 2}});
  EXPECT_FALSE(isClosedOrientedManifold(s));
  set({{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {1, 2, 3}});
  EXPECT_FALSE(isClosedOrientedManifold(s));
}

}  // namespace
}  // namespace voxsurf::detail
