// volume.cell_data: cell-centred data (legacy VTK CELL_DATA) rendered as `constant` (one value
// per cell, integrated exactly per piece) and as `nodes` (averaged to the nodes, trilinear),
// each against a closed form computed here without the renderer: the chord of the ray in every
// cell box by the slab method, then alpha = 1 - exp(-sum sigma_i len_i) for `constant`, and
// the exact (2-point Gauss: the trilinear field is cubic along a line) integral of the
// averaged field for `nodes`. The transfer function's sigma is linear in the value between its
// two entries (TransferFunction.h), so the integral of sigma is that of the field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "field/CellConstantField.h"
#include "field/ScalarField.h"
#include "render/RayIntegrator.h"
#include "render/RenderScene.h"
#include "scene/VolumeFile.h"
#include "support/TestSupport.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;

// 4 x 3 x 2 cells on non-uniform coordinates.
const std::vector<double> kX{0.0, 0.3, 1.0, 1.2, 2.5};
const std::vector<double> kY{-1.0, -0.2, 0.1, 1.0};
const std::vector<double> kZ{0.5, 0.9, 2.0};
constexpr int kCx = 4, kCy = 3, kCz = 2;

// Tenths: exact in the ASCII file (std::to_string) as in float.
float cellValue(int i, int j, int k) { return float((7 * i + 5 * j + 11 * k) % 10) / 10.0f; }

std::string vtkWithCells() {
  auto axis = [](const char* name, const std::vector<double>& c) {
    std::string s = std::string(name) + " " + std::to_string(c.size()) + " double\n";
    for (double v : c) s += std::to_string(v) + " ";
    return s + "\n";
  };
  std::string s = "# vtk DataFile Version 3.0\ncells\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 5 4 3\n" +
                  axis("X_COORDINATES", kX) + axis("Y_COORDINATES", kY) + axis("Z_COORDINATES", kZ) +
                  "CELL_DATA 24\nSCALARS density float 1\nLOOKUP_TABLE default\n";
  for (int k = 0; k < kCz; ++k)
    for (int j = 0; j < kCy; ++j)
      for (int i = 0; i < kCx; ++i) s += std::to_string(cellValue(i, j, k)) + " ";
  return s + "\n";
}

// The node value `nodes` must give: the mean of the cells that share the node.
double nodeMean(int i, int j, int k) {
  double sum = 0;
  int n = 0;
  for (int c = std::max(k - 1, 0); c <= std::min(k, kCz - 1); ++c)
    for (int b = std::max(j - 1, 0); b <= std::min(j, kCy - 1); ++b)
      for (int a = std::max(i - 1, 0); a <= std::min(i, kCx - 1); ++a, ++n) sum += cellValue(a, b, c);
  return sum / n;
}

struct Segment {
  double t0, t1;
};

// The part of the ray o + t d (t >= 0) inside the box of cell (i, j, k), by slabs.
bool cellSegment(int i, int j, int k, const Vec3& o, const Vec3& d, Segment& s) {
  const double lo[3] = {kX[std::size_t(i)], kY[std::size_t(j)], kZ[std::size_t(k)]};
  const double hi[3] = {kX[std::size_t(i) + 1], kY[std::size_t(j) + 1], kZ[std::size_t(k) + 1]};
  double t0 = 0, t1 = 1e300;
  for (std::size_t a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  s = {t0, t1};
  return t1 > t0;
}

// Trilinear blend of the node means at p inside cell (i, j, k).
double trilinearOfMeans(int i, int j, int k, const Vec3& p) {
  const double u = (p.x - kX[std::size_t(i)]) / (kX[std::size_t(i) + 1] - kX[std::size_t(i)]);
  const double v = (p.y - kY[std::size_t(j)]) / (kY[std::size_t(j) + 1] - kY[std::size_t(j)]);
  const double w = (p.z - kZ[std::size_t(k)]) / (kZ[std::size_t(k) + 1] - kZ[std::size_t(k)]);
  double f = 0;
  for (int n = 0; n < 8; ++n) {
    const int di = n & 1, dj = (n >> 1) & 1, dk = (n >> 2) & 1;
    f += (di ? u : 1 - u) * (dj ? v : 1 - v) * (dk ? w : 1 - w) * nodeMean(i + di, j + dj, k + dk);
  }
  return f;
}

constexpr float kOpacity0 = 0.1f, kOpacity1 = 0.7f;
const Rgb kColor{0.3f, 0.6f, 0.9f};

double sigmaOf(double value) {
  const double s0 = -std::log(1.0 - double(kOpacity0)), s1 = -std::log(1.0 - double(kOpacity1));
  return s0 + (s1 - s0) * value;
}

struct Fixture {
  std::shared_ptr<const Volume> volume;
  SurfaceSet surfaces;
  SurfaceAccel accel;
  RenderScene scene;
  RenderSettings settings;

  explicit Fixture(CellDataMode mode) {
    const fs::path file = test::writeFile(test::testDir() / "cells.vtk", vtkWithCells());
    volume = loadVolumeFile(file, "", "", {mode, true});
    TransferFunctionDesc d;
    d.points = {{0.0, kColor, kOpacity0}, {1.0, kColor, kOpacity1}};
    d.tableSize = 2;
    scene.transferFunction = TransferFunction(d);
    scene.volumeShading.enabled = false;
    scene.volume = volume.get();
    scene.surfaces = &surfaces;
    accel = SurfaceAccel::build(&volume->lattice(), surfaces, IndexBuilder::Exact);
    scene.accel = &accel;
    settings.terminationOpacity = 1.0f;
  }
  RayResult trace(const Vec3& o, const Vec3& d) const {
    RayIntegrator integ(scene, settings);
    RayScratch scratch;
    return integ.trace(o, d, 0, scratch);
  }
};

// Axis rays through cell interiors (not on faces) and random oblique rays from outside.
std::vector<std::pair<Vec3, Vec3>> testRays() {
  std::vector<std::pair<Vec3, Vec3>> rays;
  for (double y : {-0.7, 0.0, 0.55})
    for (double z : {0.6, 1.4}) {
      rays.push_back({{-3, y, z}, {1, 0, 0}});
      rays.push_back({{5, y, z}, {-1, 0, 0}});
    }
  for (double x : {0.1, 0.65, 2.0})
    for (double z : {0.7, 1.9}) rays.push_back({{x, -4, z}, {0, 1, 0}});
  for (double x : {0.2, 1.1})
    for (double y : {-0.5, 0.8}) rays.push_back({{x, y, 6}, {0, 0, -1}});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 300; ++n) {
    const Vec3 target{1.25 + 1.2 * u(rng), 0.5 * u(rng), 1.25 + 0.7 * u(rng)};
    const Vec3 from = target + normalize(Vec3{u(rng), u(rng), u(rng)}) * 6.0;
    rays.push_back({from, normalize(target - from)});
  }
  return rays;
}

TEST(CellDataMode, ConstantIsTheCellValueEverywhereInTheCell) {
  const Fixture f(CellDataMode::Constant);
  const auto* field = dynamic_cast<const CellConstantField*>(f.volume.get());
  ASSERT_NE(field, nullptr);
  EXPECT_TRUE(field->piecewiseConstant());
  EXPECT_EQ(field->lattice().coords(0), kX);
  EXPECT_FLOAT_EQ(field->valueAt({0.29, -0.9, 0.51}, nullptr), cellValue(0, 0, 0));
  EXPECT_FLOAT_EQ(field->valueAt({0.31, 0.95, 1.99}, nullptr), cellValue(1, 2, 1));
  EXPECT_FLOAT_EQ(field->valueAt({2.4, 0.0, 1.0}, nullptr), cellValue(3, 1, 1));
  EXPECT_TRUE(std::isnan(field->valueAt({2.6, 0.0, 1.0}, nullptr)));
}

// The default sampling (the step lattice, the brick sampler) would blend across cell faces:
// the piecewise-constant hook must cut at every face and keep the brick path away.
TEST(CellDataMode, ConstantMatchesTheExactSumOverCells) {
  for (const Sampling sampling : {Sampling::Lattice, Sampling::CellPieces}) {
    Fixture f(CellDataMode::Constant);
    f.settings.sampling = sampling;
    f.settings.step = 0.37;  // coarser than most cells: only the face cuts make this exact
    for (const auto& [o, d] : testRays()) {
      double opticalDepth = 0;
      for (int k = 0; k < kCz; ++k)
        for (int j = 0; j < kCy; ++j)
          for (int i = 0; i < kCx; ++i) {
            Segment s{};
            if (cellSegment(i, j, k, o, d, s)) opticalDepth += sigmaOf(cellValue(i, j, k)) * (s.t1 - s.t0);
          }
      const double alpha = 1.0 - std::exp(-opticalDepth);
      const RayResult r = f.trace(o, d);
      SCOPED_TRACE("ray from " + std::to_string(o.x) + " " + std::to_string(o.y) + " " + std::to_string(o.z));
      EXPECT_NEAR(r.color.a, alpha, 2e-6);
      EXPECT_NEAR(r.color.r, kColor.r * alpha, 2e-6);
      EXPECT_NEAR(r.color.b, kColor.b * alpha, 2e-6);
    }
  }
}

TEST(CellDataMode, NodesIsTheTrilinearFieldOfTheCellMeans) {
  const Fixture f(CellDataMode::Nodes);
  const auto* field = dynamic_cast<const ScalarField*>(f.volume.get());
  ASSERT_NE(field, nullptr);
  EXPECT_FALSE(field->piecewiseConstant());
  for (int k = 0; k <= kCz; ++k)
    for (int j = 0; j <= kCy; ++j)
      for (int i = 0; i <= kCx; ++i) EXPECT_FLOAT_EQ(field->value(i, j, k), float(nodeMean(i, j, k)));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < 200; ++n) {
    const Vec3 p{kX.front() + (kX.back() - kX.front()) * u(rng),
                 kY.front() + (kY.back() - kY.front()) * u(rng),
                 kZ.front() + (kZ.back() - kZ.front()) * u(rng)};
    CellIndex c{};
    ASSERT_TRUE(field->locate(p, c));
    EXPECT_NEAR(field->valueAt(p, nullptr), trilinearOfMeans(c[0], c[1], c[2], p), 2e-6);
  }
}

// The midpoint rule's error with step h is at most L h^2 max|sigma''| / 24 over a ray's chord;
// with h = 1e-3 that is below 1e-6 here, so 1e-5 is a bound, not a fudge.
TEST(CellDataMode, NodesMatchesTheIntegralOfTheAveragedField) {
  Fixture f(CellDataMode::Nodes);
  f.settings.step = 1e-3;
  const double g = 1.0 / std::sqrt(3.0);  // 2-point Gauss-Legendre nodes on [-1, 1]
  const auto rays = testRays();
  for (std::size_t n = 0; n < rays.size(); n += 3) {
    const auto& [o, d] = rays[n];
    double opticalDepth = 0;
    for (int k = 0; k < kCz; ++k)
      for (int j = 0; j < kCy; ++j)
        for (int i = 0; i < kCx; ++i) {
          Segment s{};
          if (!cellSegment(i, j, k, o, d, s)) continue;
          const double mid = 0.5 * (s.t0 + s.t1), half = 0.5 * (s.t1 - s.t0);
          for (const double x : {-g, g})
            opticalDepth += half * sigmaOf(trilinearOfMeans(i, j, k, o + d * (mid + half * x)));
        }
    const double alpha = 1.0 - std::exp(-opticalDepth);
    EXPECT_NEAR(f.trace(o, d).color.a, alpha, 1e-5);
  }
}

// One gradient per cell: non-uniform central differences of the cell centres, exact for a
// quadratic; one-sided (exact for a linear field) at the border; zero along a one-cell axis.
TEST(CellDataMode, ConstantGradientsAreCentralDifferencesOfTheCellCentres) {
  const std::vector<double> x{0.0, 0.5, 0.7, 1.6, 2.0, 3.5};
  auto centre = [&](int i) { return 0.5 * (x[std::size_t(i)] + x[std::size_t(i) + 1]); };
  std::vector<float> cells;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 5; ++i) {
      const double cx = centre(i), cy = j == 0 ? 0.5 : 2.0;  // y centres of [0,1], [1,3]
      cells.push_back(float(cx * cx + 3 * cy));
    }
  const CellConstantField field(Lattice(x, {0.0, 1.0, 3.0}, {0.0, 1.0}), cells);
  for (int i = 1; i < 4; ++i) {
    EXPECT_NEAR(field.gradient({i, 0, 0}).x, 2 * centre(i), 1e-5) << i;
    EXPECT_NEAR(field.gradient({i, 0, 0}).y, 3.0, 1e-5);
    EXPECT_EQ(field.gradient({i, 0, 0}).z, 0.0f);
  }
  const double slope0 = (centre(1) * centre(1) - centre(0) * centre(0)) / (centre(1) - centre(0));
  EXPECT_NEAR(field.gradient({0, 1, 0}).x, slope0, 1e-5);
  CellData d;
  ASSERT_TRUE(field.loadCell({2, 1, 0}, d, nullptr));
  for (int n = 0; n < 8; ++n) {
    EXPECT_EQ(d.value[n], cells[7]);
    EXPECT_EQ(d.gradient[n].x, field.gradient({2, 1, 0}).x);
  }
  // A NaN cell has no data, and its neighbours take one-sided differences.
  cells[2] = std::nanf("");
  const CellConstantField holed(Lattice(x, {0.0, 1.0, 3.0}, {0.0, 1.0}), cells);
  EXPECT_FALSE(holed.loadCell({2, 0, 0}, d, nullptr));
  EXPECT_NEAR(holed.gradient({1, 0, 0}).x, (cells[1] - cells[0]) / (centre(1) - centre(0)), 1e-5);
}

TEST(CellDataMode, GivenForPointDataOrAVdbItIsRefused) {
  const fs::path dir = test::testDir();
  std::string points = vtkWithCells();
  points.replace(points.find("CELL_DATA 24"), 12, "POINT_DATA 60");
  for (int n = 0; n < 36; ++n) points += "0.5 ";
  const fs::path file = test::writeFile(dir / "points.vtk", points + "\n");
  for (const CellDataMode mode : {CellDataMode::Nodes, CellDataMode::Constant}) {
    try {
      (void)loadVolumeFile(file, "", "", {mode, true});
      ADD_FAILURE() << "accepted";
    } catch (const CellDataMismatch& e) {
      EXPECT_NE(std::string(e.what()).find("is point data (POINT_DATA)"), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)loadVolumeFile(dir / "missing.vdb", "", "", {mode, true}), CellDataMismatch);
  }
  // Not given: point data loads as always.
  EXPECT_NE(dynamic_cast<const ScalarField*>(loadVolumeFile(file, "", "").get()), nullptr);
}

}  // namespace
}  // namespace voxsurf
