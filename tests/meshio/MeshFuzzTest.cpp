// Issue 9, "bad input never hurts", as a property: every truncation and many single- and
// multi-byte corruptions of a small valid file in each format either load a well-formed mesh
// or give an InputError, never a crash, a hang, another exception or console output. Each
// read runs in a child process (ReadInChild.h); the corruptions are deterministic.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "meshio/MeshFixtures.h"
#include "meshio/MeshLoader.h"
#include "meshio/ReadInChild.h"

namespace voxsurf {
namespace {

using namespace voxsurf::test;
using Outcome = ChildRead::Outcome;

/// Throws std::logic_error (reported as "another exception") unless `m` is usable as loaded.
void requireWellFormed(const TriangleMesh& m) {
  if (m.cornerNormals.size() != m.triangles.size()) throw std::logic_error("normals per triangle");
  if (!m.faceColors.empty() && m.faceColors.size() != m.triangles.size()) throw std::logic_error("colours");
  for (const Vec3& p : m.positions) {
    if (!isFinite(p)) throw std::logic_error("non-finite position kept");
  }
  for (const auto& t : m.triangles) {
    for (const std::uint32_t v : t) {
      if (v >= m.positions.size()) throw std::logic_error("triangle index past the positions");
    }
  }
  for (const auto& corners : m.cornerNormals) {
    for (const Vec3f& n : corners) {
      if (!isFinite(n) || std::abs(length(n) - 1.0f) > 1e-5f) throw std::logic_error("bad corner normal");
    }
  }
}

/// Loads every variant of `bytes` (written as `name`) and returns the ones that misbehaved.
std::string misbehaving(const std::string& name, const std::string& bytes) {
  std::vector<std::string> variants;
  const std::size_t step = std::max<std::size_t>(1, bytes.size() / 160);
  for (std::size_t n = 0; n < bytes.size(); n += step) variants.push_back(bytes.substr(0, n));
  const char values[] = {'\xff', '9', '-', ' ', 'x', '\n', '\0', '.', '/', '#'};
  for (std::size_t at = 0, k = 0; at < bytes.size(); at += step, ++k) {
    std::string v = bytes;
    v[at] = values[k % sizeof values];
    variants.push_back(v);
  }
  std::mt19937 rng(20240909u);
  for (int i = 0; i < 80; ++i) {
    std::string v = bytes;
    const int changes = 1 + int(rng() % 4);
    for (int c = 0; c < changes; ++c) v[rng() % v.size()] = char(rng() % 256);
    variants.push_back(v);
  }
  std::string report;
  std::size_t failures = 0;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const auto path = writeBytes(name, variants[i]);
    const ChildRead r = readInChild([&] { requireWellFormed(loadMeshWithInfo(path).mesh); }, 10);
    const bool ok =
        (r.outcome == Outcome::Loaded || r.outcome == Outcome::InputError) && r.consoleText.empty();
    if (ok) continue;
    if (++failures <= 5) report += "variant " + std::to_string(i) + ": " + describe(r) + "\n";
    writeBytes("failed-" + std::to_string(i) + "-" + name, variants[i]);  // kept for a look
  }
  if (failures > 5) report += "... " + std::to_string(failures) + " variants in all\n";
  return report;
}

std::string cubeObjWithNormals() {
  std::string text = "mtllib none.mtl\n";
  for (int i = 0; i < 8; ++i)
    text += "v " + std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " +
            std::to_string((i >> 2) & 1) + "\n";
  for (const Vec3& n : kCubeQuadNormals)
    text += "vn " + std::to_string(int(n.x)) + " " + std::to_string(int(n.y)) + " " +
            std::to_string(int(n.z)) + "\n";
  text += "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
  for (int f = 0; f < 6; ++f) {
    text += "f";
    int k = 0;
    for (const int v : kCubeQuads[std::size_t(f)])
      text += " " + std::to_string(v + 1) + "/" + std::to_string(++k) + "/" + std::to_string(f + 1);
    text += "\n";
  }
  return text;
}

std::string cubeCoff() {
  std::string text = "COFF\n8 6 0\n";
  for (int i = 0; i < 8; ++i)
    text += std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string((i >> 2) & 1) +
            "\n";
  for (int f = 0; f < 6; ++f) {
    const auto& q = kCubeQuads[std::size_t(f)];
    text += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
            std::to_string(q[3]) + " " + std::to_string(40 * f) + " 200 100\n";
  }
  return text;
}

std::string cubeAsciiPly() {
  std::string text =
      "ply\nformat ascii 1.0\ncomment cube\nelement vertex 8\nproperty float x\nproperty float y\n"
      "property float z\nproperty float nx\nproperty float ny\nproperty float nz\nelement face 6\n"
      "property list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\nproperty uchar "
      "blue\n"
      "end_header\n";
  for (int i = 0; i < 8; ++i) {
    const Vec3 p = cubeVertex(i);
    text += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + " 0 0 1\n";
  }
  for (int f = 0; f < 6; ++f) {
    const auto& q = kCubeQuads[std::size_t(f)];
    text += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
            std::to_string(q[3]) + " 10 20 30\n";
  }
  return text;
}

std::vector<std::array<float, 3>> cubeVertices() {
  std::vector<std::array<float, 3>> v;
  for (int i = 0; i < 8; ++i)
    v.push_back({float(cubeVertex(i).x), float(cubeVertex(i).y), float(cubeVertex(i).z)});
  return v;
}

std::vector<std::vector<int>> cubeQuads() {
  std::vector<std::vector<int>> quads;
  for (const auto& q : kCubeQuads) quads.push_back({q[0], q[1], q[2], q[3]});
  return quads;
}

std::string cubeBinaryOff() {
  std::string bytes = "OFF BINARY\n";
  for (const std::uint32_t v : {8u, 6u, 0u}) appendLittleEndian(bytes, v);
  for (const auto& p : cubeVertices()) {
    for (const float c : p) appendLittleEndian(bytes, c);
  }
  for (const auto& q : cubeQuads()) {
    appendLittleEndian(bytes, std::uint32_t(4));
    for (const int i : q) appendLittleEndian(bytes, std::uint32_t(i));
  }
  return bytes;
}

TEST(MeshFuzz, ObjTruncatedOrCorruptedNeverHurts) {
  EXPECT_EQ(misbehaving("fuzz.obj", cubeObjWithNormals()), "");
}
TEST(MeshFuzz, AsciiOffTruncatedOrCorruptedNeverHurts) { EXPECT_EQ(misbehaving("fuzz.off", cubeCoff()), ""); }
TEST(MeshFuzz, BinaryOffTruncatedOrCorruptedNeverHurts) {
  EXPECT_EQ(misbehaving("fuzz_binary.off", cubeBinaryOff()), "");
}
TEST(MeshFuzz, AsciiPlyTruncatedOrCorruptedNeverHurts) {
  EXPECT_EQ(misbehaving("fuzz.ply", cubeAsciiPly()), "");
}
TEST(MeshFuzz, BinaryPlyTruncatedOrCorruptedNeverHurts) {
  EXPECT_EQ(misbehaving("fuzz_binary.ply", binaryPly(cubeVertices(), cubeQuads())), "");
}
TEST(MeshFuzz, StlTruncatedOrCorruptedNeverHurts) {
  EXPECT_EQ(misbehaving("fuzz_binary.stl", binaryStl(cubeTriangles())), "");
  EXPECT_EQ(misbehaving("fuzz_ascii.stl", asciiStl(cubeTriangles())), "");
}
TEST(MeshFuzz, OmTruncatedOrCorruptedNeverHurts) {
  EXPECT_EQ(misbehaving("fuzz.om", readFile(writeOmCube("fuzz_source.om"))), "");
}

}  // namespace
}  // namespace voxsurf
