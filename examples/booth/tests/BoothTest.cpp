// The generated clean-booth data is what the paper's section 5 describes: a 45 x 37 x 37
// non-uniform rectilinear grid of dust concentration refined around the work table, and about
// 100 polygons of table, balancer, ceiling grid and lights, solids closed and the grid open.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "booth/BoothGeometry.h"
#include "booth/BoothGrid.h"
#include "booth/DustPlume.h"
#include "support/TestSupport.h"
#include "volumeio/VtkRectilinear.h"

#if __has_include("meshio/MeshLoader.h")
#include "meshio/MeshLoader.h"
#define VOXSURF_BOOTH_HAVE_LOADER 1
#endif

namespace voxsurf::booth {
namespace {

const BoothLayout& layout() { return defaultLayout(); }

struct Spacing {
  double smallest = 1e300, largest = 0;
  int smallestCell = -1;  ///< index of the smallest cell along the axis
};

Spacing spacingOf(const std::vector<double>& c) {
  Spacing s;
  for (std::size_t i = 0; i + 1 < c.size(); ++i) {
    const double h = c[i + 1] - c[i];
    if (h < s.smallest) {
      s.smallest = h;
      s.smallestCell = int(i);
    }
    s.largest = std::max(s.largest, h);
  }
  return s;
}

/// Signed volume by the divergence theorem: positive when every face winds CCW seen from outside.
double signedVolume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += dot(m.positions[t[0]], cross(m.positions[t[1]], m.positions[t[2]])) / 6.0;
  return v;
}

TEST(BoothGrid, Has45x37x37NodesCoveringTheBooth) {
  const Lattice lattice = makeBoothLattice(layout());
  EXPECT_EQ(lattice.nodeCount(0), 45);
  EXPECT_EQ(lattice.nodeCount(1), 37);
  EXPECT_EQ(lattice.nodeCount(2), 37);
  const double extent[3] = {layout().width, layout().depth, layout().height};
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_DOUBLE_EQ(lattice.coords(axis).front(), 0.0) << "axis " << axis;
    EXPECT_DOUBLE_EQ(lattice.coords(axis).back(), extent[axis]) << "axis " << axis;
    for (int i = 0; i + 1 < lattice.nodeCount(axis); ++i)
      EXPECT_LT(lattice.coord(axis, i), lattice.coord(axis, i + 1)) << "axis " << axis << " node " << i;
  }
}

TEST(BoothGrid, IsNonUniformAndFinestAtTheTable) {
  const Lattice lattice = makeBoothLattice(layout());
  const Vec3& c = layout().tableCentre;
  const double tolerance[3] = {layout().tableHalfX, layout().tableHalfY, 0.1};
  for (int axis = 0; axis < 3; ++axis) {
    const Spacing s = spacingOf(lattice.coords(axis));
    EXPECT_GT(s.largest / s.smallest, 2.0) << "axis " << axis;
    const double finestCentre =
        0.5 * (lattice.coord(axis, s.smallestCell) + lattice.coord(axis, s.smallestCell + 1));
    EXPECT_NEAR(finestCentre, c[std::size_t(axis)], tolerance[axis]) << "axis " << axis;
  }
}

TEST(BoothGrid, HasANodeOnTheTableTopSoColourMappingSeesOnlyAirAbove) {
  const Lattice lattice = makeBoothLattice(layout());
  const auto& z = lattice.coords(2);
  EXPECT_NE(std::find(z.begin(), z.end(), layout().tableCentre.z), z.end());
}

TEST(BoothGrid, SpacingChangesSmoothly) {
  const Lattice lattice = makeBoothLattice(layout());
  for (int axis = 0; axis < 3; ++axis) {
    const auto& x = lattice.coords(axis);
    for (std::size_t i = 1; i + 1 < x.size(); ++i) {
      const double ratio = (x[i + 1] - x[i]) / (x[i] - x[i - 1]);
      EXPECT_GT(ratio, 1.0 / 1.25) << "axis " << axis << " node " << i;
      EXPECT_LT(ratio, 1.25) << "axis " << axis << " node " << i;
    }
  }
}

TEST(DustPlume, ValuesAreInZeroOneWithTheMaximumAtTheWorkPoint) {
  const Lattice lattice = makeBoothLattice(layout());
  const std::vector<float> values = dustValues(lattice, layout());
  ASSERT_EQ(values.size(), lattice.totalNodes());
  std::size_t argmax = 0;
  for (std::size_t n = 0; n < values.size(); ++n) {
    ASSERT_TRUE(std::isfinite(values[n]));
    ASSERT_GE(values[n], 0.0f);
    ASSERT_LE(values[n], 1.0f);
    if (values[n] > values[argmax]) argmax = n;
  }
  EXPECT_FLOAT_EQ(values[argmax], 1.0f);
  const int nx = lattice.nodeCount(0), ny = lattice.nodeCount(1);
  const Vec3 peak{lattice.coord(0, int(argmax % nx)), lattice.coord(1, int(argmax / nx % ny)),
                  lattice.coord(2, int(argmax / nx / ny))};
  EXPECT_LT(length(peak - layout().workPoint), 0.1);
}

TEST(DustPlume, IsNearZeroFarFromTheTable) {
  const Lattice lattice = makeBoothLattice(layout());
  const std::vector<float> values = dustValues(lattice, layout());
  const int n[3] = {lattice.nodeCount(0) - 1, lattice.nodeCount(1) - 1, lattice.nodeCount(2) - 1};
  for (int i : {0, n[0]})
    for (int j : {0, n[1]})
      for (int k : {0, n[2]}) EXPECT_LT(values[lattice.nodeId(i, j, k)], 0.01f) << i << ' ' << j << ' ' << k;
  for (int k = 0; k < lattice.nodeCount(2); ++k) {
    if (lattice.coord(2, k) > 1.6) {
      EXPECT_LT(values[lattice.nodeId(n[0] / 2, n[1] / 2, k)], 0.01f);
    }
  }
}

TEST(DustPlume, SpreadsAlongTheTableTopAndDownItsEdges) {
  const BoothLayout& L = layout();
  const double peak = rawDustConcentration(L.workPoint, L);
  const Vec3& c = L.tableCentre;
  const double alongTop = rawDustConcentration({L.workPoint.x + 0.6, L.workPoint.y, c.z + 0.01}, L) / peak;
  const double sameDistanceUp = rawDustConcentration({L.workPoint.x, L.workPoint.y, c.z + 0.6}, L) / peak;
  const double nearTheLongEdge =
      rawDustConcentration({L.workPoint.x, c.y + 0.9 * L.tableHalfY, c.z + 0.01}, L) / peak;
  const double downTheEdge =
      rawDustConcentration({L.workPoint.x, c.y + L.tableHalfY + 0.02, c.z - 0.1}, L) / peak;
  const double underTheTable = rawDustConcentration({L.workPoint.x, c.y, c.z - 0.1}, L) / peak;
  EXPECT_GT(alongTop, 0.2);
  EXPECT_GT(nearTheLongEdge, 0.2);
  EXPECT_GT(alongTop, 5 * sameDistanceUp);  // the downflow flattens the plume onto the table
  EXPECT_GT(downTheEdge, 0.15);
  EXPECT_LT(underTheTable, 0.01);  // the table shields the air under it
}

TEST(BoothMeshes, HaveAboutAHundredPolygons) {
  std::size_t total = 0;
  for (const PolygonMesh& m : makeBoothMeshes(layout())) total += m.polygonCount();
  EXPECT_GE(total, 80u);
  EXPECT_LE(total, 130u);
}

TEST(BoothMeshes, SolidsAreClosedAndOutwardFacingAndTheCeilingGridIsOpen) {
  for (const PolygonMesh& m : makeBoothMeshes(layout())) {
    const TriangleMesh t = toTriangleMesh(m);
    if (m.name == "ceiling_grid") {
      EXPECT_FALSE(isClosedPolygonMesh(m));
      EXPECT_FALSE(isClosedTriangleMesh(t));
      for (std::size_t f = 0; f < t.triangleCount(); ++f)
        EXPECT_LT(faceNormal(t, f).z, 0.0);  // faces the booth
    } else {
      EXPECT_TRUE(isClosedPolygonMesh(m)) << m.name;
      EXPECT_TRUE(isClosedTriangleMesh(t)) << m.name;
      EXPECT_GT(signedVolume(t), 0.0) << m.name;
    }
  }
}

TEST(BoothMeshes, FacesArePlanarConvexAndAgreeWithTheirNormals) {
  for (const PolygonMesh& m : makeBoothMeshes(layout()))
    for (const PolygonFace& f : m.faces) {
      ASSERT_EQ(f.normals.size(), f.vertices.size());
      const Vec3& a = m.positions[f.vertices[0]];
      const Vec3 n = normalize(cross(m.positions[f.vertices[1]] - a, m.positions[f.vertices[2]] - a));
      for (std::size_t i = 0; i < f.vertices.size(); ++i) {
        const Vec3& p = m.positions[f.vertices[i]];
        const Vec3& q = m.positions[f.vertices[(i + 1) % f.vertices.size()]];
        const Vec3& r = m.positions[f.vertices[(i + 2) % f.vertices.size()]];
        EXPECT_NEAR(dot(p - a, n), 0.0, 1e-12) << m.name;
        EXPECT_GT(dot(cross(q - p, r - q), n), 0.0) << m.name;
        EXPECT_GT(dot(f.normals[i], n), 0.7) << m.name;
      }
    }
}

TEST(BoothMeshes, LieInsideTheBoothAndTheTableTopIsAtItsHeight) {
  const BoothLayout& L = layout();
  for (const PolygonMesh& m : makeBoothMeshes(L))
    for (const Vec3& p : m.positions) {
      EXPECT_GE(p.x, 0.0);
      EXPECT_LE(p.x, L.width);
      EXPECT_GE(p.y, 0.0);
      EXPECT_LE(p.y, L.depth);
      EXPECT_GE(p.z, 0.0);
      EXPECT_LE(p.z, L.height);
    }
  const PolygonMesh table = makeTable(L);
  double top = 0;
  for (const Vec3& p : table.positions) top = std::max(top, p.z);
  EXPECT_DOUBLE_EQ(top, L.tableCentre.z);
  // The balancer's tool hangs just above the work point.
  const PolygonMesh balancer = makeBalancer(L);
  double lowest = 1e300;
  for (const Vec3& p : balancer.positions) lowest = std::min(lowest, p.z);
  EXPECT_GT(lowest, L.workPoint.z);
  EXPECT_LT(lowest, L.workPoint.z + 0.2);
}

class BoothFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = test::testDir();  // a directory of this test's own: ctest runs tests in parallel processes
  }
  std::filesystem::path m_dir;
};

TEST_F(BoothFiles, VtkRoundTripKeepsTheGridAndTheValues) {
  const Lattice lattice = makeBoothLattice(layout());
  const ScalarField dust = makeDustField(lattice, layout());
  writeVtkRectilinear(m_dir / "booth.vtk", dust, VtkEncoding::Binary);
  const ScalarField back = readVtkRectilinear(m_dir / "booth.vtk");
  for (int axis = 0; axis < 3; ++axis) EXPECT_EQ(back.lattice().coords(axis), lattice.coords(axis));
  EXPECT_EQ(back.values(), dust.values());
}

#ifdef VOXSURF_BOOTH_HAVE_LOADER
TEST_F(BoothFiles, ObjFilesLoadWithTheirPolygonsAndClosedness) {
  for (const PolygonMesh& m : makeBoothMeshes(layout())) {
    const std::filesystem::path file = m_dir / (m.name + ".obj");
    writeObj(file, m);
    const TriangleMesh loaded = loadMesh(file);
    std::size_t triangles = 0;
    for (const PolygonFace& f : m.faces) triangles += f.vertices.size() - 2;
    EXPECT_EQ(loaded.triangleCount(), triangles) << m.name;
    EXPECT_EQ(loaded.closed, m.name != "ceiling_grid") << m.name;
  }
}
#endif

}  // namespace
}  // namespace voxsurf::booth
