#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "base/Error.h"
#include "meshio/MeshFixtures.h"
#include "meshio/MeshLoader.h"

namespace voxsurf {
namespace {

using namespace voxsurf::test;

bool anyWarningContains(const MeshLoadInfo& info, const std::string& part) {
  for (const auto& w : info.warnings) {
    if (contains(w, part)) return true;
  }
  return false;
}

std::string errorOf(const std::filesystem::path& file, const MeshLoadOptions& options = {}) {
  return inputErrorOf([&] { loadMesh(file, options); });
}

/// Every corner normal finite and of unit length, every position finite.
void expectWellFormed(const TriangleMesh& m) {
  ASSERT_EQ(m.cornerNormals.size(), m.triangles.size());
  for (const Vec3& p : m.positions) EXPECT_TRUE(isFinite(p));
  for (const auto& tri : m.triangles) {
    for (const std::uint32_t v : tri) EXPECT_LT(v, m.positions.size());
  }
  for (const auto& corners : m.cornerNormals) {
    for (const Vec3f& n : corners) {
      EXPECT_TRUE(isFinite(n));
      EXPECT_NEAR(length(n), 1.0f, 1e-6f);
    }
  }
}

double degreesBetween(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(dot(normalize(a), normalize(b)), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

// --- closedness -------------------------------------------------------------------------

TEST(MeshLoader, ObjCubeOfQuadsIsTwelveClosedTriangles) {
  const MeshLoadResult r = loadMeshWithInfo(writeText("cube.obj", cubeObj()));
  const TriangleMesh& m = r.mesh;
  EXPECT_EQ(m.triangleCount(), 12u);
  EXPECT_EQ(m.positions.size(), 8u);
  EXPECT_TRUE(m.closed);
  EXPECT_TRUE(isClosedTriangleMesh(m));
  EXPECT_DOUBLE_EQ(signedVolume(m), 1.0);
  EXPECT_DOUBLE_EQ(surfaceArea(m), 6.0);
  EXPECT_TRUE(m.faceColors.empty());
  EXPECT_TRUE(r.info.warnings.empty());
  EXPECT_EQ(r.info.format, "OBJ");
  EXPECT_EQ(r.info.polygons, 6u);
  EXPECT_FALSE(r.info.flippedInsideOut);
  EXPECT_TRUE(contains(m.name, "cube.obj"));
  expectWellFormed(m);
}

TEST(MeshLoader, CubeMissingAFaceIsOpen) {
  const MeshLoadResult r = loadMeshWithInfo(writeText("cube_open.obj", cubeObj(/*skipFace=*/3)));
  EXPECT_EQ(r.mesh.triangleCount(), 10u);
  EXPECT_FALSE(r.mesh.closed);
  EXPECT_EQ(r.info.boundaryEdges, 4u);
  EXPECT_FALSE(isClosedTriangleMesh(r.mesh));
  EXPECT_TRUE(r.info.warnings.empty()) << "an open sheet is legitimate, not a warning";
}

TEST(MeshLoader, CubeWithOneFaceWoundBackwardsIsOpenWithAWarning) {
  // OpenMesh cannot link the last face ("complex edge") and keeps it detached.
  const MeshLoadResult r =
      loadMeshWithInfo(writeText("cube_one_flipped.obj", cubeObj(-1, /*reverseFace=*/5)));
  EXPECT_FALSE(r.mesh.closed);
  EXPECT_EQ(r.info.nonManifoldFaces, 1u);
  EXPECT_EQ(r.info.boundaryEdges, 8u);  // the hole it left plus its own four edges
  EXPECT_EQ(r.mesh.triangleCount(), 12u);
  EXPECT_TRUE(anyWarningContains(r.info, "non-manifold"))
      << (r.info.warnings.empty() ? "" : r.info.warnings[0]);
  EXPECT_TRUE(anyWarningContains(r.info, "cube_one_flipped.obj"));
}

TEST(MeshLoader, InsideOutClosedCubeIsReversed) {
  const auto file = writeText("cube_inside_out.obj", cubeObj(-1, -1, /*reverseAll=*/true));
  const MeshLoadResult r = loadMeshWithInfo(file);
  EXPECT_TRUE(r.mesh.closed);
  EXPECT_TRUE(r.info.flippedInsideOut);
  EXPECT_DOUBLE_EQ(signedVolume(r.mesh), 1.0);
  EXPECT_TRUE(anyWarningContains(r.info, "inside-out"));
  for (std::size_t t = 0; t < r.mesh.triangleCount(); ++t) {
    EXPECT_EQ(Vec3(r.mesh.cornerNormals[t][0]), normalize(faceNormal(r.mesh, t)))
        << "normals follow the corrected winding";
  }
  MeshLoadOptions keep;
  keep.orientClosedOutward = false;
  const MeshLoadResult kept = loadMeshWithInfo(file, keep);
  EXPECT_DOUBLE_EQ(signedVolume(kept.mesh), -1.0);
  EXPECT_FALSE(kept.info.flippedInsideOut);
}

TEST(MeshLoader, BinaryStlCubeIsClosed) {
  const MeshLoadResult r = loadMeshWithInfo(writeBytes("cube_binary.stl", binaryStl(cubeTriangles())));
  EXPECT_EQ(r.mesh.positions.size(), 8u);
  EXPECT_EQ(r.mesh.triangleCount(), 12u);
  EXPECT_TRUE(r.mesh.closed);
  EXPECT_TRUE(isClosedTriangleMesh(r.mesh));
  EXPECT_DOUBLE_EQ(signedVolume(r.mesh), 1.0);
  EXPECT_TRUE(r.info.warnings.empty());
}

TEST(MeshLoader, AsciiStlCubeIsClosed) {
  const MeshLoadResult r = loadMeshWithInfo(writeText("cube_ascii.stl", asciiStl(cubeTriangles())));
  EXPECT_EQ(r.mesh.triangleCount(), 12u);
  EXPECT_TRUE(r.mesh.closed);
  EXPECT_TRUE(isClosedTriangleMesh(r.mesh));
}

TEST(MeshLoader, StlSliverFacetIsSkippedAndTheCubeStaysClosed) {
  auto facets = cubeTriangles();
  facets.push_back({Vec3{1, 1, 1}, Vec3{1, 1, 1}, Vec3{0, 0, 0}});
  const MeshLoadResult r = loadMeshWithInfo(writeBytes("cube_sliver.stl", binaryStl(facets)));
  EXPECT_EQ(r.info.readerSkippedFaces, 1u);
  EXPECT_TRUE(r.mesh.closed) << "a zero-area facet cannot open a surface";
  EXPECT_TRUE(anyWarningContains(r.info, "fewer than 3 distinct vertices"));
}

/// The cube as ASCII OFF (0-based quads) plus `extraFaces` face lines.
std::string cubeOff(const std::vector<std::string>& extraFaces = {}) {
  std::string text = "OFF\n8 " + std::to_string(6 + extraFaces.size()) + " 0\n";
  for (int i = 0; i < 8; ++i)
    text += std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string((i >> 2) & 1) +
            "\n";
  for (const auto& q : kCubeQuads)
    text += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
            std::to_string(q[3]) + "\n";
  for (const std::string& f : extraFaces) text += f + "\n";
  return text;
}

TEST(MeshLoader, RefusedFaceOpensTheMesh) {
  const MeshLoadResult r = loadMeshWithInfo(writeText("cube_bad_index.off", cubeOff({"3 0 1 1"})));
  EXPECT_EQ(r.info.rejectedFaces, 1u);
  EXPECT_EQ(r.info.boundaryEdges, 0u);
  EXPECT_FALSE(r.mesh.closed) << "a face the file meant to have is missing";
  EXPECT_TRUE(anyWarningContains(r.info, "refused"));
}

// --- triangulation ----------------------------------------------------------------------

TEST(MeshLoader, ConcaveLPolygonTriangulatesInsideItself) {
  // Area 3, listed from (2,1) where a fan would cover the missing square (1..2, 1..2).
  const std::vector<Vec3> v = {{2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}, {0, 0, 0}, {2, 0, 0}};
  const MeshLoadResult r = loadMeshWithInfo(writeText("concave_l.obj", objText(v, {{0, 1, 2, 3, 4, 5}})));
  const TriangleMesh& m = r.mesh;
  ASSERT_EQ(m.triangleCount(), 4u);
  EXPECT_DOUBLE_EQ(surfaceArea(m), 3.0);
  for (std::size_t t = 0; t < 4; ++t) {
    EXPECT_EQ(normalize(faceNormal(m, t)), Vec3(0, 0, 1));
    const auto& tri = m.triangles[t];
    const Vec3 c = (m.positions[tri[0]] + m.positions[tri[1]] + m.positions[tri[2]]) / 3.0;
    EXPECT_FALSE(c.x > 1 && c.y > 1) << "triangle " << t << " lies in the missing square";
    for (const Vec3f& n : m.cornerNormals[t]) EXPECT_EQ(n, Vec3f(0, 0, 1));
  }
  EXPECT_FALSE(m.closed);
  EXPECT_EQ(r.info.degenerateTriangles, 0u);
}

TEST(MeshLoader, DegenerateFacesAreDroppedAndCountedWithoutNaN) {
  const std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {3, 0, 0}, {0, 1, 0}};
  const std::string text = objText(v, {{0, 1, 2},     // fine
                                       {3, 4, 0},     // collinear: zero area
                                       {1, 4, 5, 2},  // corner 5 repeats corner 2's position
                                       {0, 1, 1}});   // repeated index: the reader skips it
  const MeshLoadResult r = loadMeshWithInfo(writeText("degenerate.obj", text));
  EXPECT_EQ(r.info.zeroAreaPolygons, 1u);
  EXPECT_EQ(r.info.readerSkippedFaces, 1u);
  EXPECT_EQ(r.info.degenerateTriangles, 1u);
  EXPECT_EQ(r.mesh.triangleCount(), 2u);
  EXPECT_TRUE(anyWarningContains(r.info, "zero-area polygon"));
  expectWellFormed(r.mesh);
}

// A self-intersecting quad whose two lobes cancel (a bowtie) has zero area: dropped, and the
// warning names that reason as well as collinear corners.
TEST(MeshLoader, ABowtieQuadIsDroppedAsZeroAreaAndTheWarningSaysWhy) {
  const std::vector<Vec3> v = {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const MeshLoadResult r = loadMeshWithInfo(writeText("bowtie.obj", objText(v, {{0, 1, 2, 3}, {0, 2, 4}})));
  EXPECT_EQ(r.info.zeroAreaPolygons, 1u);
  EXPECT_EQ(r.mesh.triangleCount(), 1u);
  EXPECT_TRUE(anyWarningContains(r.info, "a self-intersecting polygon whose lobes cancel"));
}

TEST(MeshLoader, NonFiniteVertexDropsItsFacesAndOpensTheMesh) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::string bytes =
      binaryPly({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {nan, 1, 0}, {5, 5, 5}}, {{0, 1, 2}, {1, 3, 2}});
  const MeshLoadResult r = loadMeshWithInfo(writeBytes("nan_vertex.ply", bytes));
  EXPECT_EQ(r.info.nonFinitePolygons, 1u);
  ASSERT_EQ(r.mesh.triangleCount(), 1u);
  EXPECT_EQ(r.mesh.positions.size(), 3u) << "the NaN vertex and the unused (5,5,5) are not kept";
  EXPECT_EQ(r.mesh.positions[2], Vec3(0, 1, 0));
  EXPECT_FALSE(r.mesh.closed);
  EXPECT_TRUE(anyWarningContains(r.info, "NaN"));
  expectWellFormed(r.mesh);
}

TEST(MeshLoader, NonFiniteVertexOpensAnOtherwiseClosedCube) {
  // OpenMesh sees a closed cube; dropping the three quads at the NaN corner leaves a hole.
  std::vector<std::array<float, 3>> vertices;
  for (int i = 0; i < 8; ++i)
    vertices.push_back({float(cubeVertex(i).x), float(cubeVertex(i).y), float(cubeVertex(i).z)});
  vertices[7][0] = std::numeric_limits<float>::quiet_NaN();
  std::vector<std::vector<int>> quads;
  for (const auto& q : kCubeQuads) quads.push_back({q[0], q[1], q[2], q[3]});
  const MeshLoadResult r = loadMeshWithInfo(writeBytes("cube_nan_corner.ply", binaryPly(vertices, quads)));
  EXPECT_EQ(r.info.boundaryEdges, 0u);
  EXPECT_EQ(r.info.nonFinitePolygons, 3u);
  EXPECT_EQ(r.mesh.triangleCount(), 6u);
  EXPECT_EQ(r.mesh.positions.size(), 7u);
  EXPECT_FALSE(r.mesh.closed);
  expectWellFormed(r.mesh);
}

// --- normals ----------------------------------------------------------------------------

TEST(MeshLoader, CubeCornersAreFlat) {
  const TriangleMesh m = loadMesh(writeText("cube_flat.obj", cubeObj()));
  ASSERT_EQ(m.triangleCount(), 12u);
  for (std::size_t t = 0; t < 12; ++t) {
    const Vec3f expected(kCubeQuadNormals[t / 2]);
    for (const Vec3f& n : m.cornerNormals[t]) EXPECT_EQ(n, expected) << "triangle " << t;
  }
}

TEST(MeshLoader, CreaseAngleDecidesWhetherAHingeIsSmoothed) {
  // Two unit quads meeting along the y axis; the second is tilted up by `hinge` degrees.
  auto hingeFile = [](double hinge) {
    const double c = std::cos(hinge * std::numbers::pi / 180), s = std::sin(hinge * std::numbers::pi / 180);
    const std::vector<Vec3> v = {{-1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {-1, 1, 0}, {c, 0, s}, {c, 1, s}};
    return writeText("hinge_" + std::to_string(int(hinge)) + ".obj",
                     objText(v, {{0, 1, 2, 3}, {1, 4, 5, 2}}));
  };
  const double tenDegrees = 10 * std::numbers::pi / 180;
  const Vec3 bisector{-std::sin(tenDegrees), 0, std::cos(tenDegrees)};
  auto hingeNormals = [](const TriangleMesh& m) {
    std::vector<Vec3f> out;  // corner normals at the hinge vertices (x = 0)
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
      for (std::size_t k = 0; k < 3; ++k) {
        if (m.positions[m.triangles[t][k]].x == 0.0) out.push_back(m.cornerNormals[t][k]);
      }
    }
    return out;
  };

  const TriangleMesh smooth = loadMesh(hingeFile(20));  // 20 < default 30
  const auto atHinge = hingeNormals(smooth);
  ASSERT_FALSE(atHinge.empty());
  for (const Vec3f& n : atHinge) EXPECT_NEAR(length(Vec3(n) - bisector), 0.0, 2e-7);

  MeshLoadOptions tight;
  tight.creaseAngleDegrees = 15;
  const TriangleMesh creased = loadMesh(hingeFile(20), tight);
  for (std::size_t t = 0; t < creased.triangleCount(); ++t) {
    for (const Vec3f& n : creased.cornerNormals[t])
      EXPECT_NEAR(length(Vec3(n) - normalize(faceNormal(creased, t))), 0.0, 1e-7);
  }

  const TriangleMesh sharp = loadMesh(hingeFile(40));  // 40 > default 30
  for (std::size_t t = 0; t < sharp.triangleCount(); ++t) {
    for (const Vec3f& n : sharp.cornerNormals[t])
      EXPECT_NEAR(length(Vec3(n) - normalize(faceNormal(sharp, t))), 0.0, 1e-7);
  }
}

TEST(MeshLoader, FullySmoothOctahedronAveragesToTheVertexDirection) {
  const std::vector<Vec3> v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<std::vector<int>> faces;
  for (int sx : {0, 1}) {
    for (int sy : {2, 3}) {
      for (int sz : {4, 5}) {
        const bool odd = (sx + sy + sz) % 2 == 1;  // an odd number of negative axes
        faces.push_back(odd ? std::vector<int>{sx, sz, sy} : std::vector<int>{sx, sy, sz});
      }
    }
  }
  const auto file = writeText("octahedron.obj", objText(v, faces));
  MeshLoadOptions smooth;
  smooth.creaseAngleDegrees = 180;
  const TriangleMesh m = loadMesh(file, smooth);
  ASSERT_EQ(m.triangleCount(), 8u);
  EXPECT_TRUE(m.closed);
  EXPECT_DOUBLE_EQ(signedVolume(m), 4.0 / 3.0);
  for (std::size_t t = 0; t < 8; ++t) {
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_EQ(Vec3(m.cornerNormals[t][k]), m.positions[m.triangles[t][k]]);
  }
  const TriangleMesh faceted = loadMesh(file);  // faces meet at 109.5 degrees: flat by default
  for (std::size_t t = 0; t < 8; ++t) {
    const Vec3 f = normalize(faceNormal(faceted, t));
    for (const Vec3f& n : faceted.cornerNormals[t]) EXPECT_NEAR(length(Vec3(n) - f), 0.0, 1e-7);
  }
}

TEST(MeshLoader, UvSphereIsSmooth) {
  const int lon = 32, lat = 16;  // 11.25 degree steps: every neighbour is within the 30 degree crease
  std::vector<Vec3> v = {{0, 0, 1}};
  for (int i = 1; i < lat; ++i) {
    for (int j = 0; j < lon; ++j) {
      const double theta = std::numbers::pi * i / lat, phi = 2 * std::numbers::pi * j / lon;
      v.push_back({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
    }
  }
  v.push_back({0, 0, -1});
  const int south = int(v.size()) - 1;
  auto ring = [&](int i, int j) { return 1 + (i - 1) * lon + (j % lon); };
  std::vector<std::vector<int>> faces;
  for (int j = 0; j < lon; ++j) {
    faces.push_back({0, ring(1, j), ring(1, j + 1)});
    for (int i = 1; i + 1 < lat; ++i)
      faces.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1)});
    faces.push_back({south, ring(lat - 1, j + 1), ring(lat - 1, j)});
  }
  const auto file = writeText("uv_sphere.obj", objText(v, faces));
  const TriangleMesh m = loadMesh(file);
  EXPECT_TRUE(m.closed);
  EXPECT_GT(signedVolume(m), 0.0);
  ASSERT_EQ(m.positions.size(), v.size());  // all used, so indices match the file's

  // Brute force: area * unit normal = Newell / 2, summed over every polygon at the vertex.
  std::vector<Vec3> expected(v.size());
  for (const auto& f : faces) {
    Vec3 newell{};
    for (std::size_t k = 0; k < f.size(); ++k)
      newell += cross(v[std::size_t(f[k])], v[std::size_t(f[(k + 1) % f.size()])]);
    for (const int i : f) expected[std::size_t(i)] += newell * 0.5;
  }
  double worstRadial = 0;
  for (std::size_t t = 0; t < m.triangleCount(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t vi = m.triangles[t][k];
      const Vec3 n(m.cornerNormals[t][k]);
      EXPECT_LT(degreesBetween(n, expected[vi]), 1e-4) << "vertex " << vi;
      worstRadial = std::max(worstRadial, degreesBetween(n, m.positions[vi]));
    }
  }
  // Area weighting leans ring vertices next to a pole towards the larger quads: 2.8 degrees
  // at 32 x 16; the poles themselves average symmetrically.
  EXPECT_LT(worstRadial, 3.0);
  EXPECT_LT(degreesBetween(Vec3(m.cornerNormals[0][0]), m.positions[m.triangles[0][0]]), 1e-4);

  MeshLoadOptions flat;
  flat.creaseAngleDegrees = 0;
  const TriangleMesh faceted = loadMesh(file, flat);
  for (std::size_t t = 0; t < faceted.triangleCount(); ++t) {
    const Vec3f n = faceted.cornerNormals[t][0];
    EXPECT_EQ(n, faceted.cornerNormals[t][1]);
    EXPECT_EQ(n, faceted.cornerNormals[t][2]);
  }
}

TEST(MeshLoader, FileNormalsAreNormalisedAndUnusableOnesAreComputed) {
  const std::string text =
      "ply\nformat ascii 1.0\n"
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "property float nx\nproperty float ny\nproperty float nz\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0 0 0 2\n1 0 0 0 3 4\n0 1 0 0 0 0\n3 0 1 2\n";
  const auto file = writeText("normals.ply", text);
  const MeshLoadResult r = loadMeshWithInfo(file);
  ASSERT_EQ(r.mesh.triangleCount(), 1u);
  const auto& n = r.mesh.cornerNormals[0];
  EXPECT_EQ(n[0], Vec3f(0, 0, 1));
  EXPECT_EQ(n[1], Vec3f(0, 0.6f, 0.8f));
  EXPECT_EQ(n[2], Vec3f(0, 0, 1)) << "a zero file normal falls back to the computed one";
  EXPECT_EQ(r.info.fileNormalCorners, 2u);

  MeshLoadOptions ignore;
  ignore.useFileNormals = false;
  const MeshLoadResult computed = loadMeshWithInfo(file, ignore);
  EXPECT_EQ(computed.mesh.cornerNormals[0][1], Vec3f(0, 0, 1));
  EXPECT_EQ(computed.info.fileNormalCorners, 0u);
}

// --- colours ----------------------------------------------------------------------------

TEST(MeshLoader, OffFaceColoursAreLinearisedForEveryTriangleOfAPolygon) {
  const std::string text =
      "COFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 2 0\n"
      "4 0 1 2 3 0 128 255\n"
      "3 3 2 4 64 10 200\n";
  const MeshLoadResult r = loadMeshWithInfo(writeText("colors.off", text));
  ASSERT_EQ(r.mesh.triangleCount(), 3u);
  ASSERT_EQ(r.mesh.faceColors.size(), 3u);
  EXPECT_TRUE(r.info.fileColors);
  // sRGB decode: 128 -> 0.21586050011389926, 64 -> 0.05126945837404324,
  // 10 -> 0.003035269835488375, 200 -> 0.5775804404296506.
  const Rgb quad{0.0f, 0.21586050011389926f, 1.0f};
  EXPECT_FLOAT_EQ(r.mesh.faceColors[0].g, quad.g);
  EXPECT_EQ(r.mesh.faceColors[0].r, 0.0f);
  EXPECT_EQ(r.mesh.faceColors[0].b, 1.0f);
  EXPECT_EQ(r.mesh.faceColors[1], r.mesh.faceColors[0]) << "both triangles of the quad share its colour";
  EXPECT_FLOAT_EQ(r.mesh.faceColors[2].r, 0.05126945837404324f);
  EXPECT_FLOAT_EQ(r.mesh.faceColors[2].g, 0.003035269835488375f);
  EXPECT_FLOAT_EQ(r.mesh.faceColors[2].b, 0.5775804404296506f);
}

// A float colour far outside [0, 1] (a mutated OFF) was handed on to OpenMesh, whose cast to
// unsigned char is undefined behaviour for it (UBSan aborted the sanitized suite); the channels
// clamp to [0, 1] like those of any other colour.
TEST(MeshLoader, OffFloatColoursOutsideTheUnitRangeClamp) {
  const std::string text = "COFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 5100.5 -3.5 1e30\n";
  const MeshLoadResult r = loadMeshWithInfo(writeText("wild-colors.off", text));
  ASSERT_EQ(r.mesh.triangleCount(), 1u);
  ASSERT_EQ(r.mesh.faceColors.size(), 1u);
  EXPECT_EQ(r.mesh.faceColors[0].r, 1.0f);
  EXPECT_EQ(r.mesh.faceColors[0].g, 0.0f);
  EXPECT_EQ(r.mesh.faceColors[0].b, 1.0f);
}

TEST(MeshLoader, PlyFaceColoursAreLinearised) {
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 100 50\n";
  const TriangleMesh m = loadMesh(writeText("colors.ply", text));
  ASSERT_EQ(m.faceColors.size(), 1u);
  EXPECT_EQ(m.faceColors[0].r, 1.0f);
  EXPECT_FLOAT_EQ(m.faceColors[0].g, 0.12743768043564743f);
  EXPECT_FLOAT_EQ(m.faceColors[0].b, 0.03189603307301153f);
}

TEST(MeshLoader, OmCubeFromOpenMeshsWriter) {
  const MeshLoadResult r = loadMeshWithInfo(writeOmCube("cube.om"));
  const TriangleMesh& m = r.mesh;
  EXPECT_EQ(r.info.format, "OM");
  ASSERT_EQ(m.triangleCount(), 12u);
  EXPECT_TRUE(m.closed);
  EXPECT_DOUBLE_EQ(signedVolume(m), 1.0);
  ASSERT_EQ(m.faceColors.size(), 12u);
  EXPECT_EQ(m.faceColors[0].r, 0.0f);  // face 0: (0, 255, 128)
  EXPECT_EQ(m.faceColors[0].g, 1.0f);
  EXPECT_FLOAT_EQ(m.faceColors[0].b, 0.21586050011389926f);
  EXPECT_EQ(m.faceColors[1], m.faceColors[0]);
  EXPECT_EQ(r.info.fileNormalCorners, 36u);
  for (std::size_t t = 0; t < 12; ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      const Vec3 expected = normalize(m.positions[m.triangles[t][k]] - Vec3{0.5, 0.5, 0.5});
      EXPECT_NEAR(length(Vec3(m.cornerNormals[t][k]) - expected), 0.0, 1e-6);
    }
  }
}

// --- errors and writer ------------------------------------------------------------------

TEST(MeshLoader, EmptyOrAllDegenerateMeshIsAnInputError) {
  const std::string empty = errorOf(writeText("empty.obj", "# nothing here\nv 0 0 0\n"));
  EXPECT_TRUE(contains(empty, "empty.obj")) << empty;
  EXPECT_TRUE(contains(empty, "contains no faces")) << empty;

  const std::string refused =
      errorOf(writeText("all_refused.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n"));
  EXPECT_TRUE(contains(refused, "1 face record(s) all refused")) << refused;

  const std::vector<Vec3> v = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  const std::string flat = errorOf(writeText("all_degenerate.obj", objText(v, {{0, 1, 2}})));
  EXPECT_TRUE(contains(flat, "no usable triangles")) << flat;
}

TEST(MeshLoader, UnsupportedExtensionListsTheSupportedOnes) {
  const std::string message = errorOf(writeText("model.fbx", "x"));
  EXPECT_TRUE(contains(message, "model.fbx")) << message;
  EXPECT_TRUE(contains(message, ".obj, .off, .ply, .stl, .om")) << message;
}

TEST(MeshLoader, CreaseAngleOutsideItsRangeIsAnInputError) {
  MeshLoadOptions o;
  o.creaseAngleDegrees = 181;
  const std::string message = errorOf(writeText("cube_crease.obj", cubeObj()), o);
  EXPECT_TRUE(contains(message, "crease angle")) << message;
  o.creaseAngleDegrees = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(contains(errorOf(writeText("cube_crease.obj", cubeObj()), o), "crease angle"));
}

TEST(MeshLoader, SaveMeshObjRoundTrips) {
  TriangleMesh m = cubeMesh();
  for (Vec3& p : m.positions) p = p * 2.5 + Vec3{-1.25, 0.5, 3};
  const auto file = tmpPath("saved_cube.obj");
  saveMeshObj(file, m);
  const TriangleMesh back = loadMesh(file);
  EXPECT_EQ(back.positions, m.positions);
  EXPECT_EQ(back.triangles, m.triangles);
  EXPECT_TRUE(back.closed);
  EXPECT_THROW(saveMeshObj(tmpPath("no_such_dir") / "x.obj", m), RenderError);
  m.triangles.push_back({0, 1, 8});
  EXPECT_THROW(saveMeshObj(tmpPath("bad_index.obj"), m), RenderError);
}

}  // namespace
}  // namespace voxsurf
