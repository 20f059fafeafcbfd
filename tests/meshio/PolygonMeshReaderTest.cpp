#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "base/Error.h"
#include "meshio/MeshFixtures.h"
#include "meshio/PolygonMeshReader.h"

namespace voxsurf::detail {
namespace {

using namespace voxsurf::test;

std::string errorOf(const std::filesystem::path& file) {
  return inputErrorOf([&] { readPolygonMesh(file); });
}

std::vector<std::uint32_t> corners(const PolygonSoup& s, std::size_t p) {
  return {s.cornerVertex.begin() + s.polygonStart[p], s.cornerVertex.begin() + s.polygonStart[p + 1]};
}

TEST(PolygonMeshReader, ObjQuadsKeepTheirCornerOrder) {
  const PolygonSoup s = readPolygonMesh(writeText("reader_cube.obj", cubeObj()));
  EXPECT_EQ(s.format, "OBJ");
  ASSERT_EQ(s.positions.size(), 8u);
  ASSERT_EQ(s.polygonCount(), 6u);
  for (std::size_t f = 0; f < 6; ++f) {
    const auto& q = kCubeQuads[f];
    EXPECT_EQ(corners(s, f), (std::vector<std::uint32_t>{std::uint32_t(q[0]), std::uint32_t(q[1]),
                                                         std::uint32_t(q[2]), std::uint32_t(q[3])}));
  }
  EXPECT_EQ(s.positions[7], Vec3(1, 1, 1));
  EXPECT_EQ(s.faceRecords, 6u);
  EXPECT_EQ(s.boundaryEdges, 0u);
  EXPECT_EQ(s.readerSkippedFaces + s.rejectedFaces + s.nonManifoldFaces, 0u);
  EXPECT_TRUE(s.cornerNormals.empty());
  EXPECT_TRUE(s.polygonColorsSrgb.empty());
}

TEST(PolygonMeshReader, ObjNormalsArePerCornerNotPerVertex) {
  // Each cube face points all four corners at its own vn, so one vertex carries three normals.
  std::string text;
  for (int i = 0; i < 8; ++i)
    text += "v " + std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " +
            std::to_string((i >> 2) & 1) + "\n";
  for (const Vec3& n : kCubeQuadNormals)
    text += "vn " + std::to_string(n.x) + " " + std::to_string(n.y) + " " + std::to_string(n.z) + "\n";
  for (int f = 0; f < 6; ++f) {
    text += "f";
    for (const int v : kCubeQuads[std::size_t(f)])
      text += " " + std::to_string(v + 1) + "//" + std::to_string(f + 1);
    text += "\n";
  }
  const PolygonSoup s = readPolygonMesh(writeText("reader_cube_vn.obj", text));
  ASSERT_EQ(s.polygonCount(), 6u);
  ASSERT_EQ(s.cornerNormals.size(), 24u);
  for (std::size_t f = 0; f < 6; ++f) {
    for (std::uint32_t c = s.polygonStart[f]; c < s.polygonStart[f + 1]; ++c)
      EXPECT_EQ(s.cornerNormals[c], kCubeQuadNormals[f]) << "face " << f;
  }
}

TEST(PolygonMeshReader, ObjRepeatedIndicesAreCounted) {
  const std::string text = cubeObj() + "f 1 2 2\n";  // collapses to 2 distinct vertices: the reader skips it
  const PolygonSoup s = readPolygonMesh(writeText("reader_bad_indices.obj", text));
  EXPECT_EQ(s.faceRecords, 7u);
  EXPECT_EQ(s.polygonCount(), 6u);
  EXPECT_EQ(s.readerSkippedFaces, 1u);
  EXPECT_EQ(s.rejectedFaces, 0u);
  EXPECT_EQ(s.boundaryEdges, 0u);
}

TEST(PolygonMeshReader, ObjIndexPastTheVerticesIsAnInputErrorWithItsLine) {
  // OpenMesh would refuse the face; a face the file asks for but cannot have is an error.
  const std::string message = errorOf(writeText("reader_past_vertices.obj", cubeObj() + "f 1 2 99\n"));
  EXPECT_TRUE(contains(message, "reader_past_vertices.obj': line 15: face corner '99'")) << message;
  EXPECT_TRUE(contains(message, "vertex index 99 is past the file's 8 'v' line(s)")) << message;
}

TEST(PolygonMeshReader, ObjTrailingCommentsAndCrLfAreAccepted) {
  const std::string text =
      "v 0 0 0 # origin\r\nv 1 0 0\r\nv 0 1 0\r\nvn 0 0 1\r\nf 1//1 2//1 3//1 # the face\r\n";
  const PolygonSoup s = readPolygonMesh(writeText("reader_comments.obj", text));
  ASSERT_EQ(s.polygonCount(), 1u);
  EXPECT_EQ(corners(s, 0), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(s.cornerNormals[2], Vec3(0, 0, 1));
}

TEST(PolygonMeshReader, ThirdFaceOnAnEdgeIsDetachedAsNonManifold) {
  const std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  const PolygonSoup s =
      readPolygonMesh(writeText("reader_fin.obj", objText(v, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}})));
  EXPECT_EQ(s.polygonCount(), 3u);
  EXPECT_EQ(s.nonManifoldFaces, 1u);
  EXPECT_EQ(s.positions.size(), 8u) << "OpenMesh re-adds the third face on three new vertices";
  EXPECT_EQ(corners(s, 2), (std::vector<std::uint32_t>{5, 6, 7}));
  EXPECT_EQ(s.positions[7], Vec3(0, 0, 1));
}

TEST(PolygonMeshReader, ObjMaterialDiffuseColourBecomesTheFaceColour) {
  writeText("reader_materials.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n");
  const std::string text =
      "mtllib reader_materials.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
      "usemtl red\nf 1 2 3\nusemtl blue\nf 1 3 4\n";
  const PolygonSoup s = readPolygonMesh(writeText("reader_materials.obj", text));
  ASSERT_EQ(s.polygonColorsSrgb.size(), 2u);
  EXPECT_EQ(s.polygonColorsSrgb[0], (Rgb{1, 0, 0}));
  EXPECT_EQ(s.polygonColorsSrgb[1], (Rgb{0, 0, 1}));
}

TEST(PolygonMeshReader, BinaryStlCornersMergeIntoEightVertices) {
  const PolygonSoup s = readPolygonMesh(writeBytes("reader_cube_b.stl", binaryStl(cubeTriangles())));
  EXPECT_EQ(s.format, "STL");
  EXPECT_EQ(s.positions.size(), 8u);
  EXPECT_EQ(s.polygonCount(), 12u);
  EXPECT_EQ(s.faceRecords, 12u);
  EXPECT_EQ(s.boundaryEdges, 0u);
  EXPECT_TRUE(s.cornerNormals.empty()) << "STL facet normals are not vertex normals";
}

TEST(PolygonMeshReader, AsciiStlCornersMergeIntoEightVertices) {
  const PolygonSoup s = readPolygonMesh(writeText("reader_cube_a.stl", asciiStl(cubeTriangles())));
  EXPECT_EQ(s.positions.size(), 8u);
  EXPECT_EQ(s.polygonCount(), 12u);
  EXPECT_EQ(s.faceRecords, 12u);
  EXPECT_EQ(s.boundaryEdges, 0u);
}

TEST(PolygonMeshReader, StlFacetWithMergedCornersIsCountedAsSkipped) {
  auto facets = cubeTriangles();
  facets.push_back({Vec3{1, 1, 1}, Vec3{1, 1, 1}, Vec3{0, 0, 0}});
  const PolygonSoup s = readPolygonMesh(writeBytes("reader_cube_sliver.stl", binaryStl(facets)));
  EXPECT_EQ(s.faceRecords, 13u);
  EXPECT_EQ(s.polygonCount(), 12u);
  EXPECT_EQ(s.readerSkippedFaces, 1u);
  EXPECT_EQ(s.boundaryEdges, 0u);
}

TEST(PolygonMeshReader, CoffFaceColoursAreReadAsSrgbFractions) {
  const std::string text =
      "COFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
      "3 0 1 2 255 0 0\n"
      "3 0 2 3 0 128 255\n";
  const PolygonSoup s = readPolygonMesh(writeText("reader_colors.off", text));
  EXPECT_EQ(s.format, "OFF");
  ASSERT_EQ(s.polygonColorsSrgb.size(), 2u);
  EXPECT_EQ(s.polygonColorsSrgb[0], (Rgb{1, 0, 0}));
  EXPECT_EQ(s.polygonColorsSrgb[1], (Rgb{0, 128.0f / 255.0f, 1}));
  EXPECT_EQ(s.uncoloredPolygons, 0u);
}

TEST(PolygonMeshReader, RefusedColouredOffFaceDoesNotWritePastTheColours) {
  // OpenMesh's OFF reader colours the invalid handle of a refused face (here: a repeated
  // vertex); unguarded, that writes outside the colour property (an assertion or heap corruption).
  const std::string text =
      "COFF\n4 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
      "3 0 1 2 255 0 0\n"
      "3 0 2 2 1 2 3\n"
      "3 0 2 3 0 0 255\n";
  const PolygonSoup s = readPolygonMesh(writeText("reader_refused_colored.off", text));
  EXPECT_EQ(s.polygonCount(), 2u);
  EXPECT_EQ(s.rejectedFaces, 1u);
  EXPECT_EQ(s.faceRecords, 3u);
  ASSERT_EQ(s.polygonColorsSrgb.size(), 2u);
  EXPECT_EQ(s.polygonColorsSrgb[1], (Rgb{0, 0, 1}));
}

TEST(PolygonMeshReader, FacesWithoutColourInAColouredFileAreWhite) {
  const std::string text = "COFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 0 0 255\n3 0 2 3\n";
  const PolygonSoup s = readPolygonMesh(writeText("reader_partial_colors.off", text));
  ASSERT_EQ(s.polygonColorsSrgb.size(), 2u);
  EXPECT_EQ(s.polygonColorsSrgb[0], (Rgb{0, 0, 1}));
  EXPECT_EQ(s.polygonColorsSrgb[1], (Rgb{1, 1, 1}));
  EXPECT_EQ(s.uncoloredPolygons, 1u);
}

TEST(PolygonMeshReader, FaceColourUnderPlainOffHeaderIsAnError) {
  const std::string text = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 255 0 0\n3 0 2 3 0 128 255\n";
  const std::string message = errorOf(writeText("reader_colors_plain.off", text));
  EXPECT_TRUE(contains(message, "reader_colors_plain.off")) << message;
  EXPECT_TRUE(contains(message, "COFF")) << message;
  EXPECT_TRUE(contains(message, "3 value(s)")) << message;
}

TEST(PolygonMeshReader, AsciiPlyVertexNormalsAndFaceColours) {
  const std::string text =
      "ply\nformat ascii 1.0\n"
      "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "property float nx\nproperty float ny\nproperty float nz\n"
      "element face 2\nproperty list uchar int vertex_indices\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n"
      "0 0 0 0 0 2\n1 0 0 0 3 4\n1 1 0 0 0 0\n0 1 0 0 0 1\n"
      "3 0 1 2 10 20 30\n3 0 2 3 200 100 50\n";
  const PolygonSoup s = readPolygonMesh(writeText("reader_normals.ply", text));
  EXPECT_EQ(s.format, "PLY");
  ASSERT_EQ(s.polygonCount(), 2u);
  ASSERT_EQ(s.cornerNormals.size(), 6u);
  // Per vertex, raw (the loader normalises): both faces see vertex 0 and 2's normals.
  EXPECT_EQ(s.cornerNormals[0], Vec3(0, 0, 2));
  EXPECT_EQ(s.cornerNormals[1], Vec3(0, 3, 4));
  EXPECT_EQ(s.cornerNormals[2], Vec3(0, 0, 0));
  EXPECT_EQ(s.cornerNormals[3], Vec3(0, 0, 2));
  EXPECT_EQ(s.cornerNormals[4], Vec3(0, 0, 0));
  EXPECT_EQ(s.cornerNormals[5], Vec3(0, 0, 1));
  ASSERT_EQ(s.polygonColorsSrgb.size(), 2u);
  EXPECT_EQ(s.polygonColorsSrgb[0], (Rgb{10 / 255.0f, 20 / 255.0f, 30 / 255.0f}));
  EXPECT_EQ(s.polygonColorsSrgb[1], (Rgb{200 / 255.0f, 100 / 255.0f, 50 / 255.0f}));
  EXPECT_EQ(s.faceRecords, 2u);
}

TEST(PolygonMeshReader, BinaryPlyKeepsNonFiniteCoordinatesForTheLoaderToReject) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::string bytes = binaryPly({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {nan, 1, 0}}, {{0, 1, 2}, {1, 3, 2}});
  const PolygonSoup s = readPolygonMesh(writeBytes("reader_nan.ply", bytes));
  ASSERT_EQ(s.positions.size(), 4u);
  EXPECT_EQ(s.positions[1], Vec3(1, 0, 0));
  EXPECT_TRUE(std::isnan(s.positions[3].x));
  EXPECT_EQ(s.polygonCount(), 2u);
  EXPECT_EQ(s.faceRecords, 2u);
}

TEST(PolygonMeshReader, OmFileFromOpenMeshsWriterKeepsNormalsAndColours) {
  const PolygonSoup s = readPolygonMesh(writeOmCube("reader_cube.om"));
  EXPECT_EQ(s.format, "OM");
  ASSERT_EQ(s.polygonCount(), 6u);
  EXPECT_EQ(s.faceRecords, 6u);
  EXPECT_EQ(s.boundaryEdges, 0u);
  ASSERT_EQ(s.polygonColorsSrgb.size(), 6u);
  EXPECT_EQ(s.polygonColorsSrgb[5], (Rgb{200 / 255.0f, 55 / 255.0f, 128 / 255.0f}));
  ASSERT_EQ(s.cornerNormals.size(), 24u);
  for (std::size_t c = 0; c < 24; ++c) {
    const Vec3 expected = normalize(s.positions[s.cornerVertex[c]] - Vec3{0.5, 0.5, 0.5});
    EXPECT_NEAR(length(s.cornerNormals[c] - expected), 0.0, 1e-7) << "corner " << c;
  }
}

TEST(PolygonMeshReader, ExtensionIsCaseInsensitive) {
  const PolygonSoup s = readPolygonMesh(writeText("reader_upper.OBJ", cubeObj()));
  EXPECT_EQ(s.format, "OBJ");
  EXPECT_EQ(s.polygonCount(), 6u);
}

TEST(PolygonMeshReader, UnsupportedExtensionNamesTheFileAndTheFormats) {
  const std::string message = errorOf(writeText("reader_cube.3ds", "whatever"));
  EXPECT_TRUE(contains(message, "reader_cube.3ds")) << message;
  EXPECT_TRUE(contains(message, "'.3ds'")) << message;
  EXPECT_TRUE(contains(message, ".obj, .off, .ply, .stl, .om")) << message;
  EXPECT_TRUE(contains(errorOf(tmpPath("no_extension")), "(none)"));
}

TEST(PolygonMeshReader, MissingFileAndDirectoryAreInputErrors) {
  const std::string missing = errorOf(tmpPath("reader_does_not_exist.obj"));
  EXPECT_TRUE(contains(missing, "reader_does_not_exist.obj")) << missing;
  EXPECT_TRUE(contains(missing, "not found")) << missing;
  std::filesystem::create_directories(tmpPath("reader_dir.obj"));
  EXPECT_TRUE(contains(errorOf(tmpPath("reader_dir.obj")), "not a regular file"));
}

TEST(PolygonMeshReader, UnparsableFileIsAnInputErrorNamingTheFormat) {
  const std::string message = errorOf(writeText("reader_garbage.ply", "this is not a ply file\n"));
  EXPECT_TRUE(contains(message, "reader_garbage.ply")) << message;
  EXPECT_TRUE(contains(message, "could not read it as PLY")) << message;
}

}  // namespace
}  // namespace voxsurf::detail
