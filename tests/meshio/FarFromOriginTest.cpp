// Issue 9: meshes are double precision end to end. OpenMesh's OBJ, OFF, STL and PLY readers
// parse coordinates as float, which keeps a coordinate of 1e7 to 1 unit; a closed mesh in site
// or UTM coordinates rendered with an alpha error of 2.2e-3 at offset 1e5. Each format here
// holds a closed cube at 1e5 and 1e7 with coordinates that float cannot represent, and the
// loaded positions must be exactly the file's doubles.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "meshio/MeshFixtures.h"
#include "meshio/PolygonMeshReader.h"

namespace voxsurf::detail {
namespace {

using namespace voxsurf::test;

/// The cube [o, o + 1.25]^3 + (0.1, 0.2, 0.3) written with 17 significant digits, as text.
std::vector<std::array<std::string, 3>> cubeCorners(double o) {
  std::vector<std::array<std::string, 3>> c;
  for (int v = 0; v < 8; ++v) {
    std::array<std::string, 3> p;
    for (int a = 0; a < 3; ++a) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", o + 0.1 * (a + 1) + ((v >> a) & 1) * 1.25 + 1e-3 / 3);
      p[std::size_t(a)] = buf;
    }
    c.push_back(p);
  }
  return c;
}

// Quads of the cube over the corner numbering v = x + 2y + 4z, counter-clockwise from outside.
const int kQuads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};

std::string obj(const std::vector<std::array<std::string, 3>>& c) {
  std::string s;
  for (const auto& p : c) s += "v " + p[0] + " " + p[1] + " " + p[2] + "\n";
  for (const auto& q : kQuads)
    s += "f " + std::to_string(q[0] + 1) + " " + std::to_string(q[1] + 1) + " " + std::to_string(q[2] + 1) +
         " " + std::to_string(q[3] + 1) + "\n";
  return s;
}

std::string off(const std::vector<std::array<std::string, 3>>& c) {
  std::string s = "OFF\n8 6 0\n";
  for (const auto& p : c) s += p[0] + " " + p[1] + " " + p[2] + "\n";
  for (const auto& q : kQuads)
    s += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
         std::to_string(q[3]) + "\n";
  return s;
}

std::string plyAscii(const std::vector<std::array<std::string, 3>>& c) {
  std::string s =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty double x\nproperty double y\nproperty double z\n"
      "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& p : c) s += p[0] + " " + p[1] + " " + p[2] + "\n";
  for (const auto& q : kQuads)
    s += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
         std::to_string(q[3]) + "\n";
  return s;
}

std::string plyBinaryDouble(const std::vector<std::array<std::string, 3>>& c) {
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty double x\nproperty double y\n"
      "property double z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& p : c)
    for (const auto& t : p) {
      const double d = std::strtod(t.c_str(), nullptr);
      s.append(reinterpret_cast<const char*>(&d), 8);
    }
  for (const auto& q : kQuads) {
    s.push_back(char(4));
    for (const int v : q) s.append(reinterpret_cast<const char*>(&v), 4);
  }
  return s;
}

std::string stlAscii(const std::vector<std::array<std::string, 3>>& c) {
  std::string s = "solid far\n";
  for (const auto& q : kQuads)
    for (const auto& tri : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      s += " facet normal 0 0 0\n  outer loop\n";
      for (const int v : tri)
        s += "   vertex " + c[std::size_t(v)][0] + " " + c[std::size_t(v)][1] + " " + c[std::size_t(v)][2] +
             "\n";
      s += "  endloop\n endfacet\n";
    }
  return s + "endsolid far\n";
}

/// Every loaded position is one of the file's corners, exactly, and every corner is loaded.
void expectExactCorners(const PolygonSoup& s, const std::vector<std::array<std::string, 3>>& c) {
  ASSERT_EQ(s.positions.size(), c.size());
  for (const auto& p : c) {
    const Vec3 want(std::strtod(p[0].c_str(), nullptr), std::strtod(p[1].c_str(), nullptr),
                    std::strtod(p[2].c_str(), nullptr));
    bool found = false;
    for (const Vec3& got : s.positions) found = found || got == want;
    EXPECT_TRUE(found) << p[0] << " " << p[1] << " " << p[2] << " was not loaded exactly";
  }
  EXPECT_EQ(s.boundaryEdges, 0u) << "the far cube must stay closed";
}

class FarFromOrigin : public ::testing::TestWithParam<double> {};

TEST_P(FarFromOrigin, ObjOffPlyAndStlKeepTheFilesDoubles) {
  const double o = GetParam();
  const auto c = cubeCorners(o);
  // The corners really are not floats: a float reader would move them.
  ASSERT_NE(double(float(std::strtod(c[0][0].c_str(), nullptr))), std::strtod(c[0][0].c_str(), nullptr));
  const std::string tag = std::to_string(int(std::log10(o)));
  expectExactCorners(readPolygonMesh(writeText("far" + tag + ".obj", obj(c))), c);
  expectExactCorners(readPolygonMesh(writeText("far" + tag + ".off", off(c))), c);
  expectExactCorners(readPolygonMesh(writeText("far" + tag + ".ply", plyAscii(c))), c);
  expectExactCorners(readPolygonMesh(writeText("farb" + tag + ".ply", plyBinaryDouble(c))), c);
  expectExactCorners(readPolygonMesh(writeText("far" + tag + ".stl", stlAscii(c))), c);
}

INSTANTIATE_TEST_SUITE_P(Offsets, FarFromOrigin, ::testing::Values(1e5, 1e7));

}  // namespace
}  // namespace voxsurf::detail
