// estimateSurfaceIndex against the index SurfaceIndex::build really builds: meshes whose
// triangles span hundreds of cells, about one cell and a small fraction of one, in node planes
// and off them, tilted, on uniform and wildly graded lattices.
#include "surface/IndexEstimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "surface/SurfaceIndex.h"
#include "TestMeshes.h"

namespace voxsurf {
namespace {

std::vector<double> uniformAxis(int cells, double lo, double hi) {
  std::vector<double> c;
  for (int i = 0; i <= cells; ++i) c.push_back(lo + (hi - lo) * i / cells);
  return c;
}

// Widths growing geometrically by `ratio` over the axis, lo to hi.
std::vector<double> gradedAxis(int cells, double lo, double hi, double ratio) {
  const double q = std::pow(ratio, 1.0 / (cells - 1));
  std::vector<double> w(std::size_t(cells), 1.0);
  for (std::size_t i = 1; i < w.size(); ++i) w[i] = w[i - 1] * q;
  double sum = 0;
  for (double x : w) sum += x;
  std::vector<double> c{lo};
  for (double x : w) c.push_back(c.back() + (hi - lo) * x / sum);
  c.back() = hi;
  return c;
}

struct Case {
  std::string name;
  TriangleMesh mesh;
  Lattice lattice;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  const Lattice unit64(uniformAxis(64, 0, 64), uniformAxis(64, 0, 64), uniformAxis(64, 0, 64));
  // 12 triangles each over hundreds of cells; faces in node planes (listed on both sides) and
  // between them.
  out.push_back({"cube in node planes", testmesh::box({10, 10, 10}, {50, 50, 50}), unit64});
  out.push_back({"cube between node planes", testmesh::box({10.5, 10.5, 10.5}, {50.5, 50.5, 50.5}), unit64});
  // Triangles of about a cell, and of a small fraction of one (many per cell).
  out.push_back({"icosphere, cell-sized triangles", testmesh::icosphere(4, {32.2, 31.7, 32.4}, 20), unit64});
  out.push_back({"icosphere, tiny triangles", testmesh::icosphere(6, {32.2, 31.7, 32.4}, 12), unit64});
  out.push_back({"uv sphere", testmesh::uvSphere(24, 12, {30, 33, 31}, 25), unit64});
  // A tilted sheet of 2 triangles across a 200^3 lattice.
  TriangleMesh sheet;
  sheet.positions = {{3, 5, 20}, {197, 9, 60}, {190, 196, 180}, {7, 190, 140}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  out.push_back({"tilted sheet", sheet,
                 Lattice(uniformAxis(200, 0, 200), uniformAxis(200, 0, 200), uniformAxis(200, 0, 200))});
  // Cell widths spanning a factor 100 on every axis.
  const Lattice graded(gradedAxis(60, 0, 64, 100), gradedAxis(50, 0, 64, 100), gradedAxis(70, 0, 64, 100));
  out.push_back({"icosphere on a graded lattice", testmesh::icosphere(4, {32.2, 31.7, 32.4}, 20), graded});
  out.push_back({"cube on a graded lattice", testmesh::box({10.5, 10.5, 10.5}, {50.5, 50.5, 50.5}), graded});
  return out;
}

IndexGrid gridOf(const Lattice& L) {
  IndexGrid g;
  g.lattice = L;
  return g;
}

TEST(IndexEstimate, WithinAFactorOfTheBuiltIndexOnEveryShape) {
  for (const Case& c : cases()) {
    SurfaceSet s;
    s.addObject(c.mesh, Material{}, true, c.name);
    const IndexGrid grid = gridOf(c.lattice);
    for (const IndexBuilder b : {IndexBuilder::Exact, IndexBuilder::MinMax}) {
      SCOPED_TRACE(c.name + ", " + toString(b));
      const SurfaceIndexStats built = SurfaceIndex::build(s, grid, b).stats();
      const SurfaceIndexEstimate est = estimateSurfaceIndex(s, grid, b);
      const double entries = est.entries / double(built.entries),
                   occupied = est.occupiedCells / double(built.occupiedCells),
                   bytes = est.bytes / double(built.bytes + built.occupancyBytes);
      std::printf("%-34s %-6s entries %9zu est %11.0f (%.2f)  occupied %9zu est %11.0f (%.2f)  bytes %.2f\n",
                  c.name.c_str(), toString(b), built.entries, est.entries, entries, built.occupiedCells,
                  est.occupiedCells, occupied, bytes);
      if (b == IndexBuilder::MinMax) {
        // Every cell of each triangle's range: the count is the build's own. The occupied
        // cells (the union of the ranges) are estimated from below.
        EXPECT_EQ(est.entries, double(built.entries));
        EXPECT_GT(occupied, 0.25);
        EXPECT_LT(occupied, 1.05);
        EXPECT_GT(bytes, 0.55);
        EXPECT_LT(bytes, 1.05);
      } else {
        EXPECT_GT(entries, 0.75);
        EXPECT_LT(entries, 1.3);
        EXPECT_GT(occupied, 0.9);
        EXPECT_LT(occupied, 1.1);
        EXPECT_GT(bytes, 0.75);
        EXPECT_LT(bytes, 1.3);
      }
      EXPECT_GE(est.peakBytes, est.bytes);
    }
  }
}

TEST(IndexEstimate, NoneListsEveryTriangleOnceAndAnEmptySetNothing) {
  SurfaceSet s;
  s.addObject(testmesh::icosphere(2, {32, 32, 32}, 10), Material{}, true, "ball");
  const IndexGrid grid = gridOf(Lattice(uniformAxis(8, 0, 64), uniformAxis(8, 0, 64), uniformAxis(8, 0, 64)));
  const SurfaceIndexStats built = SurfaceIndex::build(s, grid, IndexBuilder::None).stats();
  const SurfaceIndexEstimate est = estimateSurfaceIndex(s, grid, IndexBuilder::None);
  EXPECT_EQ(est.entries, double(built.entries));
  EXPECT_EQ(est.bytes, double(built.bytes));
  const SurfaceIndexEstimate none = estimateSurfaceIndex(SurfaceSet{}, grid, IndexBuilder::Exact);
  EXPECT_EQ(none.entries, 0);
  EXPECT_EQ(none.bytes, 0);
}

}  // namespace
}  // namespace voxsurf
