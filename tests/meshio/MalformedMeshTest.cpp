// Issue 9, "bad input never hurts": malformed mesh files that made OpenMesh corrupt the heap,
// hang, allocate from an unchecked header count, silently shift indices or print before
// voxsurf's message. Each is loaded through the real reader (loadMeshWithInfo) in a child
// process (ReadInChild.h), so a crash or a hang fails only its test.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "meshio/MeshFixtures.h"
#include "meshio/MeshLoader.h"
#include "meshio/ReadInChild.h"

namespace voxsurf {
namespace {

using namespace voxsurf::test;
using Outcome = ChildRead::Outcome;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

ChildRead load(const std::filesystem::path& file) {
  return readInChild([&] { loadMeshWithInfo(file); });
}

/// Expects an InputError whose message holds every part, quickly, with nothing on the console.
void expectInputError(const std::filesystem::path& file, const std::vector<std::string>& parts) {
  const ChildRead r = load(file);
  ASSERT_EQ(r.outcome, Outcome::InputError) << file.filename() << ": " << describe(r);
  EXPECT_TRUE(contains(r.message, "mesh file '" + file.string() + "'")) << r.message;
  for (const std::string& p : parts)
    EXPECT_TRUE(contains(r.message, p)) << "'" << p << "' not in: " << r.message;
  EXPECT_EQ(r.consoleText, "") << "OpenMesh printed to the console";
}

const char* const kTriangleWithNormal = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n";

// --- OBJ ---------------------------------------------------------------------------------------

TEST(MalformedMesh, ObjNonNumericCornerIndexWithNormalsIsAnInputErrorNotHeapCorruption) {
  // OpenMesh read 'X2' as 0, i.e. vertex -1, and ImporterT::set_normal wrote before the normal
  // array: "double free or corruption".
  expectInputError(writeText("m.obj", std::string(kTriangleWithNormal) + "f 1//1 X2//1 3//1\n"),
                   {"line 5: face corner 'X2//1': 'X2' is not a vertex index"});
}

TEST(MalformedMesh, ObjCornerIndexPastTheVerticesWithNormalsIsAnInputError) {
  // OpenMesh handed vertex 3 of 3 to set_normal: a write past the normal array.
  expectInputError(writeText("past.obj", std::string(kTriangleWithNormal) + "f 1//1 2//1 4//1\n"),
                   {"line 5: face corner '4//1': vertex index 4 is past the file's 3 'v' line(s)"});
}

TEST(MalformedMesh, ObjNormalIndexPastTheNormalsIsAnInputError) {
  expectInputError(writeText("past_vn.obj", std::string(kTriangleWithNormal) + "f 1//1 2//2 3//1\n"),
                   {"line 5: face corner '2//2': normal index 2 is past the file's 1 'vn' line(s)"});
}

TEST(MalformedMesh, ObjZeroAndTooNegativeIndicesAreInputErrors) {
  expectInputError(writeText("zero.obj", std::string(kTriangleWithNormal) + "f 0 1 2\n"),
                   {"line 5: face corner '0': vertex index 0 is invalid"});
  expectInputError(writeText("negative.obj", std::string(kTriangleWithNormal) + "f -1 -2 -4\n"),
                   {"line 5: face corner '-4': relative vertex index -4 reaches before the first 'v' line"});
  expectInputError(writeText("empty_vertex.obj", std::string(kTriangleWithNormal) + "f 1 2 /1\n"),
                   {"line 5: face corner '/1': no vertex index"});
}

TEST(MalformedMesh, ObjFaceCornersPastACommentAreCheckedAsOpenMeshReadsThem) {
  // Found by the mesh fuzzer (seed 4242): OpenMesh does not stop at a '#' on a face line. Its
  // corner '/2/0' has no vertex, so the texture coordinate 2 went to the last vertex of an
  // empty list: an assertion in Debian's build, a write out of bounds without one.
  expectInputError(writeText("hash.obj", std::string(kTriangleWithNormal) + "f # /2/0 /6 1/3\n"),
                   {"line 5: face corner '/2/0': no vertex index (after the '#'"});
  expectInputError(
      writeText("hash_past.obj", std::string(kTriangleWithNormal) + "f # 1 2 9\n"),
      {"line 5: face corner '9': vertex index 9 is past the file's 3 'v' line(s) (after the '#'"});
  expectInputError(writeText("hash_slash.obj", std::string(kTriangleWithNormal) + "f 1 2 3 # v1/v2\n"),
                   {"line 5: face corner 'v1/v2': 'v1' is not a vertex index"});
  // A comment's words, which OpenMesh skips, are no corners: the face loads.
  for (const char* tail : {"# a comment", "#", "# - x", "#x y"}) {
    SCOPED_TRACE(tail);
    const auto file = writeText("comment.obj", std::string(kTriangleWithNormal) + "f 1 2 3 " + tail + "\n");
    const ChildRead r = load(file);
    ASSERT_EQ(r.outcome, Outcome::Loaded) << describe(r);
    EXPECT_EQ(loadMeshWithInfo(file).mesh.triangles.size(), 1u);
  }
}

TEST(MalformedMesh, ObjVertexLineOpenMeshWouldSkipIsAnInputErrorNotAnIndexShift) {
  // OpenMesh skips the unreadable line 2, so "f 1 3 4" silently became the triangle of file
  // vertices 1, 4 and 5 with exit code 0.
  for (const std::string bad : {"nan", "inf", "-inf", "1e39", "1,5", "0x1"}) {
    const std::string text = "v 0 0 0\nv " + bad + " 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nf 1 3 4\n";
    expectInputError(writeText("shift.obj", text), {"line 2: vertex 'v " + bad + " 0 0' has '" + bad + "'"});
  }
  expectInputError(writeText("short_vertex.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\n"),
                   {"line 1: vertex 'v 0 0' has 2 value(s) where three finite numbers"});
}

TEST(MalformedMesh, ObjNormalLineOpenMeshWouldSkipIsAnInputError) {
  expectInputError(
      writeText("nan_normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn nan 0 1\nvn 0 0 1\nf 1//1 2//1 3//2\n"),
      {"line 4: normal 'vn nan 0 1' has 'nan'"});
}

// --- PLY ---------------------------------------------------------------------------------------

const char* const kPlyHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

TEST(MalformedMesh, PlyHeaderCutBeforeEndHeaderIsAnInputErrorNotAHang) {
  // OpenMesh's header loop ends only at end_header: at the end of the file it printed
  // "Unsupported entry type" forever at 100% CPU.
  const std::string header = kPlyHeader;
  for (const std::size_t cut : {header.find("property float y") + 11, header.find("element face"),
                                header.find("end_header") + 3, header.find("format") + 3}) {
    const std::string text = header.substr(0, cut);
    const ChildRead r = load(writeText("cut.ply", text));
    ASSERT_EQ(r.outcome, Outcome::InputError) << "cut at " << cut << ": " << describe(r);
    EXPECT_TRUE(contains(r.message, "end_header")) << r.message;
    EXPECT_EQ(r.consoleText, "");
  }
}

TEST(MalformedMesh, PlyElementCountsBeyondTheFileSizeAreInputErrors) {
  // OpenMesh reserved memory for 2e9 vertices first: std::bad_alloc, exit 1, no file named.
  std::string text = kPlyHeader;
  text.replace(text.find("vertex 3"), 8, "vertex 2000000000");
  expectInputError(writeText("big.ply", text + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                   {"declares 2000000000 'vertex'", "the file is truncated or its counts are wrong"});
  for (const std::string count : {"5000000000", "-1", "12abc"}) {  // OpenMesh's `>> unsigned` loops or wraps
    std::string t = kPlyHeader;
    t.replace(t.find("vertex 3"), 8, "vertex " + count);
    expectInputError(writeText("count.ply", t + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                     {"line 3: element count '" + count + "' is not a whole number in 0..4294967295"});
  }
}

TEST(MalformedMesh, PlyWithFewerElementsThanDeclaredIsAnInputError) {
  std::string ascii = kPlyHeader;
  ascii.replace(ascii.find("face 1"), 6, "face 600");
  expectInputError(writeText("short.ply", ascii + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n3 1 2 0\n" +
                                              std::string(600 * 2, ' ')),
                   {"the file ends in element 'face' 3 (of 600)"});
  std::string binary = binaryPly({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 1}});
  binary.replace(binary.find("face 2"), 6, "face 9");
  binary += std::string("\x03\0\0\0\0", 5);  // face 2: three corners, then the file ends
  expectInputError(writeBytes("short_binary.ply", binary), {"the file ends in element 'face' 2 (of 9)"});
}

TEST(MalformedMesh, PlyFaceIndexPastTheVerticesIsAnInputError) {
  expectInputError(writeText("index.ply", std::string(kPlyHeader) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
                   {"line 13: element 'face' 0 (of 1), property 'vertex_indices': vertex index 3 is not one "
                    "of the file's vertices 0..2"});
  expectInputError(writeBytes("index_binary.ply", binaryPly({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, -1}})),
                   {"element 'face' 0 (of 1) (byte ", "vertex index -1 is not one of the file's vertices"});
}

TEST(MalformedMesh, PlyHeaderOpenMeshWouldMisreadIsAnInputError) {
  // A property before any element indexed OpenMesh's empty element list.
  expectInputError(writeText("orphan.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n"),
                   {"line 3: a property before any 'element' line"});
  // ASCII "nan" fails OpenMesh's `>> float` and garbles every later value.
  expectInputError(writeText("nan.ply", std::string(kPlyHeader) + "0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"),
                   {"line 11: element 'vertex' 1 (of 3), property 'x': 'nan' is not a finite number"});
  // OpenMesh seeks to the binary data 12 bytes past the token before end_header; after a
  // comment line that is one byte too far.
  std::string binary = binaryPly({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
  binary.insert(binary.find("end_header"), "comment made by hand\n");
  expectInputError(writeBytes("comment.ply", binary), {"binary data 1 byte(s) off"});
}

// --- OFF ---------------------------------------------------------------------------------------

TEST(MalformedMesh, OffCountsBeyondTheFileSizeAreInputErrors) {
  expectInputError(writeText("big.off", "OFF\n2000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                   {"the header declares 2000000000 vertices and 1 faces"});
  std::string binary = "OFF BINARY\n";
  for (const std::uint32_t v : {3u, 2000000000u, 0u}) appendLittleEndian(binary, v);
  expectInputError(writeBytes("big_binary.off", binary + std::string(60, '\0')),
                   {"the header declares 3 vertices and 2000000000 faces"});
}

TEST(MalformedMesh, OffWithFewerFacesThanDeclaredIsAnInputError) {
  // OpenMesh read 600 faces from a file with one: its failed `>>` repeated the last face.
  expectInputError(
      writeText("short.off", "OFF\n3 600 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" + std::string(5000, ' ')),
      {"the file ends after 1 of the 600 faces its header declares"});
  expectInputError(writeText("short_vertices.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n"),
                   {"the header declares 4 vertices and 1 faces"});
}

TEST(MalformedMesh, OffIndexCommentOrNanIsAnInputError) {
  expectInputError(writeText("index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
                   {"line 6: face 0: vertex index '3' is not one of the file's vertices 0..2"});
  expectInputError(writeText("comment.off", "OFF\n# made by hand\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                   {"line 2: OpenMesh's OFF reader does not skip '#' comments"});
  expectInputError(writeText("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"),
                   {"line 4: vertex 1 has 'nan' where a finite number is needed"});
  std::string binary = "OFF BINARY\n";
  for (const std::uint32_t v : {3u, 1u, 0u}) appendLittleEndian(binary, v);
  for (int k = 0; k < 9; ++k) appendLittleEndian(binary, float(k == 3 || k == 7));
  for (const std::uint32_t v : {3u, 0u, 1u, 7u}) appendLittleEndian(binary, v);
  expectInputError(writeBytes("index_binary.off", binary),
                   {"vertex index 7 is not one of the file's vertices 0..2"});
}

// --- OM ----------------------------------------------------------------------------------------

TEST(MalformedMesh, OmHeaderCountsBeyondTheFileSizeAreInputErrors) {
  const auto path = writeOmCube("cube.om");
  std::string bytes = readFile(path);
  for (const std::size_t at : {4u, 8u, 12u}) {  // n_vertices, n_faces, n_edges
    std::string patched = bytes;
    const std::uint32_t huge = 2000000000u;
    std::memcpy(&patched[at], &huge, 4);
    expectInputError(writeBytes("huge.om", patched), {"the OM header declares 2000000000"});
  }
}

// --- OpenMesh's console output -------------------------------------------------------------------

TEST(MalformedMesh, OpenMeshsChatterBecomesAWarningNotConsoleOutput) {
  const std::string text = cubeObj().insert(0, "usemtl nowhere\n");
  const ChildRead r = load(writeText("chatty.obj", text));
  ASSERT_EQ(r.outcome, Outcome::Loaded) << describe(r);
  EXPECT_EQ(r.consoleText, "") << "OpenMesh printed to the console";
  const MeshLoadResult loaded = loadMeshWithInfo(writeText("chatty.obj", text));
  bool found = false;
  for (const std::string& w : loaded.info.warnings)
    found =
        found || contains(w, "OpenMesh said: 'Warning! Material 'nowhere' not defined in material file.'");
  EXPECT_TRUE(found) << ::testing::PrintToString(loaded.info.warnings);
}

TEST(MalformedMesh, WhatOpenMeshSaidIsFoldedIntoTheError) {
  expectInputError(
      writeText("flat.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                "0 0\n1 0\n0 1\n3 0 1 2\n"),
      {"could not read it as PLY", "OpenMesh said: '[PLYReader] : Only vertex dimension 3 is supported.'"});
}

}  // namespace
}  // namespace voxsurf
