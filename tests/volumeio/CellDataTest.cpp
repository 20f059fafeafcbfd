// Cell-centred data, as finite-volume codes (OpenFOAM, Fluent and other exports) write it:
// legacy VTK CELL_DATA and .vtr CellData are read and averaged to the nodes (CellToNodes.h),
// checked against the closed form: a constant stays exact, a linear field is exact at interior
// nodes of a uniform grid and the mean of the adjacent cell centres elsewhere; NaN cells are
// left out of the mean. Point data wins when a file has both.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "volumeio/VtkRectilinear.h"
#include "volumeio/VtkTestFiles.h"
#include "volumeio/VtrReader.h"

namespace voxsurf {
namespace {

using test::testDir;
using test::writeFile;

// A uniform 5 x 4 x 3 node grid with spacing 0.5 from (1, 2, 3): 4 x 3 x 2 cells.
constexpr int kNx = 5, kNy = 4, kNz = 3;
constexpr double kH = 0.5, kX0 = 1, kY0 = 2, kZ0 = 3;

double linear(double x, double y, double z) { return 2 * x - y + 0.5 * z; }

std::string coords(int n, double from) {
  std::string s;
  for (int i = 0; i < n; ++i) s += std::to_string(from + kH * i) + " ";
  return s;
}

/// The cell-centre values of linear(), x fastest; `nanCell` (or -1) holds NaN.
std::string cellValues(int nanCell = -1) {
  std::string s;
  int id = 0;
  for (int k = 0; k < kNz - 1; ++k)
    for (int j = 0; j < kNy - 1; ++j)
      for (int i = 0; i < kNx - 1; ++i, ++id)
        s += id == nanCell
                 ? std::string("nan ")
                 : std::to_string(linear(kX0 + kH * (i + 0.5), kY0 + kH * (j + 0.5), kZ0 + kH * (k + 0.5))) +
                       " ";
  return s;
}

std::string legacy(const std::string& cellSection, const std::string& pointSection = "") {
  return "# vtk DataFile Version 3.0\ncells\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 5 4 3\n"
         "X_COORDINATES 5 double\n" +
         coords(kNx, kX0) + "\nY_COORDINATES 4 double\n" + coords(kNy, kY0) + "\nZ_COORDINATES 3 double\n" +
         coords(kNz, kZ0) + "\n" + cellSection + pointSection;
}

/// The node value the averaging must give: the mean of the adjacent cell centres.
double expectedNode(int i, int j, int k) {
  auto centre = [](int n, int idx, double from) {
    const int lo = std::max(idx - 1, 0), hi = std::min(idx, n - 2);
    return from + kH * (0.5 * (lo + hi) + 0.5);
  };
  return linear(centre(kNx, i, kX0), centre(kNy, j, kY0), centre(kNz, k, kZ0));
}

void expectAveraged(const ScalarField& f) {
  ASSERT_EQ(f.values().size(), std::size_t(kNx * kNy * kNz));
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i) {
        const double got = f.values()[std::size_t(i + kNx * (j + kNy * k))];
        EXPECT_NEAR(got, expectedNode(i, j, k), 1e-5) << i << " " << j << " " << k;
        const bool interior = i > 0 && i < kNx - 1 && j > 0 && j < kNy - 1 && k > 0 && k < kNz - 1;
        if (interior) {
          EXPECT_NEAR(got, linear(kX0 + kH * i, kY0 + kH * j, kZ0 + kH * k), 1e-5);
        }
      }
}

TEST(CellData, LegacyCellDataIsAveragedToTheNodes) {
  const auto file =
      writeFile(testDir() / "cells.vtk",
                legacy("CELL_DATA 24\nSCALARS p double 1\nLOOKUP_TABLE default\n" + cellValues() + "\n"));
  const ScalarField f = readVtkRectilinear(file);
  EXPECT_EQ(f.name(), "p");
  expectAveraged(f);
}

TEST(CellData, ConstantCellsGiveExactlyThatConstant) {
  std::string v;
  for (int c = 0; c < 24; ++c) v += "0.3 ";
  const ScalarField f = readVtkRectilinear(writeFile(
      testDir() / "const.vtk", legacy("CELL_DATA 24\nSCALARS p float\nLOOKUP_TABLE default\n" + v + "\n")));
  for (const float x : f.values()) EXPECT_EQ(x, 0.3f);
}

TEST(CellData, NanCellsAreLeftOutOfTheMean) {
  // Cell 0 is the only cell at node (0, 0, 0): that node has no data; its neighbours average
  // the other cells.
  const ScalarField f = readVtkRectilinear(
      writeFile(testDir() / "nan.vtk",
                legacy("CELL_DATA 24\nSCALARS p double\nLOOKUP_TABLE default\n" + cellValues(0) + "\n")));
  EXPECT_TRUE(std::isnan(f.values()[0]));
  // Node (1, 0, 0) touches cells 0 and 1: only cell 1 counts.
  EXPECT_NEAR(f.values()[1], linear(kX0 + kH * 1.5, kY0 + kH * 0.5, kZ0 + kH * 0.5), 1e-5);
}

TEST(CellData, PointDataWinsAndANamedCellArrayIsFound) {
  std::string points;
  for (int n = 0; n < kNx * kNy * kNz; ++n) points += "7 ";
  const std::string text =
      legacy("CELL_DATA 24\nSCALARS p double 1\nLOOKUP_TABLE default\n" + cellValues() + "\n",
             "POINT_DATA 60\nSCALARS q float 1\nLOOKUP_TABLE default\n" + points + "\n");
  const auto file = writeFile(testDir() / "both.vtk", text);
  EXPECT_EQ(readVtkRectilinear(file).name(), "q");
  const ScalarField named = readVtkRectilinear(file, "p");
  EXPECT_EQ(named.name(), "p");
  expectAveraged(named);
}

TEST(CellData, VtrCellDataIsAveragedToTheNodes) {
  const auto axis = [](int n, double from) {
    return "<DataArray type=\"Float64\" format=\"ascii\">" + coords(n, from) + "</DataArray>\n";
  };
  const std::string text =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"RectilinearGrid\" version=\"0.1\" "
      "byte_order=\"LittleEndian\">\n"
      "<RectilinearGrid WholeExtent=\"0 4 0 3 0 2\">\n<Piece Extent=\"0 4 0 3 0 2\">\n<PointData/>\n"
      "<CellData Scalars=\"p\">\n<DataArray type=\"Float64\" Name=\"p\" format=\"ascii\">" +
      cellValues() + "</DataArray>\n</CellData>\n<Coordinates>\n" + axis(kNx, kX0) + axis(kNy, kY0) +
      axis(kNz, kZ0) + "</Coordinates>\n</Piece>\n</RectilinearGrid>\n</VTKFile>\n";
  const ScalarField f = readVtr(writeFile(testDir() / "cells.vtr", text));
  EXPECT_EQ(f.name(), "p");
  expectAveraged(f);
  // A wrong count names the cells.
  std::string cut = text;
  cut.replace(cut.find(cellValues()), cellValues().size(), "1 2 3");
  test::expectInputError([&] { readVtr(writeFile(testDir() / "cut.vtr", cut)); },
                         {"CellData array 'p'", "4 x 3 x 2 = 24 cells"});
}

}  // namespace
}  // namespace voxsurf
