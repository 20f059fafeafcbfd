#pragma once
// Tiny input files written by the scene tests, with exactly known contents.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "base/Error.h"

namespace voxsurf::test {

/// A fresh directory under VOXSURF_TEST_TMPDIR for one test.
inline std::filesystem::path sceneTestDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(VOXSURF_TEST_TMPDIR) / "scene" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void writeText(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << file;
}

/// 2x2x2 ASCII legacy VTK rectilinear grid: x in {0, 1}, y in {0, 2}, z in {0, 0.5}; node
/// (i,j,k) holds i + 2j + 4k (x fastest), so values 0..7.
inline void writeTinyVtk(const std::filesystem::path& file, const std::string& arrayName = "density") {
  writeText(file,
            "# vtk DataFile Version 3.0\n"
            "tiny 2x2x2 test grid\n"
            "ASCII\n"
            "DATASET RECTILINEAR_GRID\n"
            "DIMENSIONS 2 2 2\n"
            "X_COORDINATES 2 float\n0 1\n"
            "Y_COORDINATES 2 float\n0 2\n"
            "Z_COORDINATES 2 float\n0 0.5\n"
            "POINT_DATA 8\n"
            "SCALARS " +
                arrayName +
                " float 1\n"
                "LOOKUP_TABLE default\n"
                "0 1 2 3 4 5 6 7\n");
}

/// Closed tetrahedron (0,0,0) (1,0,0) (0,1,0) (0,0,1), faces counter-clockwise seen from outside.
inline void writeTetraObj(const std::filesystem::path& file) {
  writeText(file,
            "# unit tetrahedron\n"
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
            "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
}

/// One open triangle: a sheet.
inline void writeTriangleObj(const std::filesystem::path& file) {
  writeText(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
}

/// The InputError message `fn` throws; fails the test when it throws nothing or something else.
template <typename Fn>
std::string inputErrorOf(Fn&& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return {};
}

}  // namespace voxsurf::test

namespace voxsurf::test {

inline ::testing::AssertionResult containsText(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\n  message: " << text << "\n  lacks:   " << part;
}

inline ::testing::AssertionResult startsWithText(const std::string& text, const std::string& prefix) {
  if (text.rfind(prefix, 0) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\n  message:     " << text << "\n  should start: " << prefix;
}

}  // namespace voxsurf::test

#define EXPECT_CONTAINS(text, part) EXPECT_TRUE(::voxsurf::test::containsText((text), (part)))
#define EXPECT_STARTS_WITH(text, prefix) EXPECT_TRUE(::voxsurf::test::startsWithText((text), (prefix)))
