#pragma once
// Tiny input files written by the scene tests, with exactly known contents.
#include <filesystem>
#include <string>

#include "support/TestSupport.h"

namespace voxsurf::test {

/// 2x2x2 ASCII legacy VTK rectilinear grid: x in {0, 1}, y in {0, 2}, z in {0, 0.5}; node
/// (i,j,k) holds i + 2j + 4k (x fastest), so values 0..7.
inline void writeTinyVtk(const std::filesystem::path& file, const std::string& arrayName = "density") {
  writeFile(file,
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
  writeFile(file,
            "# unit tetrahedron\n"
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
            "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
}

/// One open triangle: a sheet.
inline void writeTriangleObj(const std::filesystem::path& file) {
  writeFile(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
}

}  // namespace voxsurf::test
