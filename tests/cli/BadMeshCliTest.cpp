// Issue 9, "bad input never hurts", end to end: malformed mesh files through the real voxsurf
// binary. Each must give exit code 2 (bad input) with one line on stderr that is voxsurf's,
// names the file and says what is wrong, within a deadline, and write nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli/CliRunner.h"
#include "support/TestSupport.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::listTree;

std::string summary(const CliRun& r) {
  return "exit code " + std::to_string(r.exitCode) + "\n--- stdout:\n" + r.out + "--- stderr:\n" + r.err;
}

class BadMesh : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = test::testDir() / "work";
    fs::create_directories(m_dir);
  }

  /// Writes `mesh` as `name` and a scene rendering it (mesh on line 1), runs voxsurf with a
  /// deadline (a hang is killed and fails) and returns the run.
  CliRun render(const std::string& name, const std::string& mesh) const {
    test::writeFile(m_dir / name, mesh);
    test::writeFile(m_dir / "scene.yaml", "meshes: [{file: " + name +
                                              "}]\n"
                                              "camera: {position: [0.3, -3, 1], look_at: [0.3, 0.3, 0]}\n"
                                              "image: {width: 16, height: 16}\n"
                                              "output: {exr: out.exr}\n");
    return test::runVoxsurf(m_dir, {"render", "scene.yaml"}, 60);
  }

  /// Expects exit 2, exactly one stderr line, voxsurf's, holding every part, and no output file.
  void expectBadInput(const std::string& name, const std::string& mesh,
                      const std::vector<std::string>& parts) const {
    const CliRun r = render(name, mesh);
    EXPECT_EQ(r.exitCode, 2) << summary(r);
    const std::string prefix = "voxsurf: scene.yaml:1:17: meshes[0].file: mesh file '" + name + "': ";
    EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << summary(r);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "not one line:\n" << r.err.substr(0, 3000);
    for (const std::string& p : parts)
      EXPECT_NE(r.err.find(p), std::string::npos) << "'" << p << "' not in " << r.err;
    EXPECT_EQ(listTree(m_dir), (std::set<std::string>{name, "scene.yaml"}));
    fs::remove(m_dir / name);
  }

  fs::path m_dir;
};

TEST_F(BadMesh, ObjCornerIndexThatIsNotANumberIsBadInputNotHeapCorruption) {
  // Was: SIGABRT "double free or corruption" (ImporterT::set_normal on vertex -1).
  expectBadInput("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 X2//1 3//1\n",
                 {"line 5: face corner 'X2//1': 'X2' is not a vertex index"});
}

TEST_F(BadMesh, ObjVertexWithNanIsBadInputNotShiftedGeometry) {
  // Was: exit 0 with the face on the wrong vertices (OpenMesh drops the line).
  expectBadInput("nan.obj", "v 0 0 0\nv nan 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nf 1 3 4\n",
                 {"line 2: vertex 'v nan 0 0' has 'nan'"});
}

TEST_F(BadMesh, PlyHeaderCutBeforeEndHeaderIsBadInputNotAHang) {
  // Was: 100% CPU forever, printing "Unsupported entry type".
  expectBadInput(
      "cut.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty fl",
      {"line 6: the header line ends before its property name; the file ends there, before 'end_header'"});
}

TEST_F(BadMesh, HugeElementCountsAreBadInputNamingTheFile) {
  // Was: "voxsurf: error: std::bad_alloc", exit 1, no file named.
  expectBadInput("big.ply",
                 "ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
                 "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                 "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                 {"the header declares 2000000000 'vertex'"});
  expectBadInput("big.off", "OFF\n2000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                 {"the header declares 2000000000 vertices and 1 faces"});
}

TEST_F(BadMesh, OffWithFewerFacesThanItsHeaderDeclaresIsBadInput) {
  // Was: accepted, the one face repeated 600 times.
  expectBadInput("short.off", "OFF\n3 600 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" + std::string(5000, '\n'),
                 {"the file ends after 1 of the 600 faces its header declares"});
}

TEST_F(BadMesh, WhatOpenMeshSaysNeverPrecedesVoxsurfsMessage) {
  // An error: OpenMesh's reason is part of voxsurf's one line.
  expectBadInput(
      "flat.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0\n1 0\n0 1\n3 0 1 2\n",
      {"OpenMesh said: '[PLYReader] : Only vertex dimension 3 is supported.'"});
  // A successful render: OpenMesh's warning is a voxsurf warning; every line is voxsurf's.
  const CliRun r = render("chatty.obj", "usemtl nowhere\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  ASSERT_EQ(r.exitCode, 0) << summary(r);
  EXPECT_EQ(
      r.err.rfind("voxsurf: warning: chatty.obj: mesh file 'chatty.obj': OpenMesh said: 'Warning! Material "
                  "'nowhere' not defined in material file.'\n",
                  0),
      0u)
      << r.err;
  std::istringstream lines(r.err);
  for (std::string line; std::getline(lines, line);)
    EXPECT_TRUE(line.rfind("voxsurf: ", 0) == 0 || line.rfind("  ", 0) == 0) << "not voxsurf's: " << line;
}

}  // namespace
}  // namespace voxsurf
