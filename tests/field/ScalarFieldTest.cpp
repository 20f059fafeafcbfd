// ScalarField: trilinear values and gradients on real non-uniform coordinates, node gradients by
// non-uniform central differences, the NaN policy. Fixtures use dyadic coordinates and
// coefficients so node values and difference quotients are exact in float / double.
#include "field/ScalarField.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "base/Error.h"

namespace voxsurf {
namespace {

using Fn = std::function<double(double, double, double)>;

const std::vector<double> kX{0.0, 0.5, 1.25, 2.0, 3.5, 3.625};
const std::vector<double> kY{-1.0, 0.0, 0.25, 1.0, 1.5};
const std::vector<double> kZ{2.0, 2.5, 4.0, 4.125};

ScalarField makeField(const Lattice& L, const Fn& f) {
  std::vector<float> v(L.totalNodes());
  for (int k = 0; k < L.nodeCount(2); ++k)
    for (int j = 0; j < L.nodeCount(1); ++j)
      for (int i = 0; i < L.nodeCount(0); ++i) {
        const double x = f(L.coord(0, i), L.coord(1, j), L.coord(2, k));
        v[L.nodeId(i, j, k)] = float(x);
      }
  return ScalarField(L, std::move(v));
}

// A general trilinear function with dyadic coefficients: exact in float at the nodes.
double trilinear(double x, double y, double z) {
  return 1.5 + 0.5 * x - 0.25 * y + 2.0 * z + 0.125 * x * y - 0.75 * x * z + 0.375 * y * z +
         0.0625 * x * y * z;
}
Vec3 trilinearGrad(double x, double y, double z) {
  return {0.5 + 0.125 * y - 0.75 * z + 0.0625 * y * z, -0.25 + 0.125 * x + 0.375 * z + 0.0625 * x * z,
          2.0 - 0.75 * x + 0.375 * y + 0.0625 * x * y};
}

Vec3 randomPointIn(const Lattice& L, const CellIndex& c, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  Vec3 p;
  for (int a = 0; a < 3; ++a) {
    const double lo = L.coord(a, c[std::size_t(a)]), hi = L.coord(a, c[std::size_t(a)] + 1);
    const double r = u(rng);
    // Faces and edges of the cell now and then.
    p[std::size_t(a)] = r < 0.1 ? lo : (r < 0.2 ? hi : lo + (hi - lo) * u(rng));
  }
  return p;
}

TEST(ScalarField, ValueCountMismatchThrows) {
  const Lattice L(kX, kY, kZ);
  EXPECT_THROW(ScalarField(L, std::vector<float>(L.totalNodes() - 1)), InputError);
  EXPECT_THROW(ScalarField(L, std::vector<float>(L.totalNodes() + 1)), InputError);
  EXPECT_THROW(ScalarField(L, std::vector<float>{}), InputError);
  EXPECT_NO_THROW(ScalarField(L, std::vector<float>(L.totalNodes())));
}

TEST(ScalarField, TrilinearSampleIsExactAtEveryNodeOfEveryCell) {
  const Lattice L(kX, kY, kZ);
  const ScalarField F = makeField(L, trilinear);
  long checked = 0;
  for (int k = 0; k < L.cellCount(2); ++k)
    for (int j = 0; j < L.cellCount(1); ++j)
      for (int i = 0; i < L.cellCount(0); ++i)
        for (int corner = 0; corner < 8; ++corner) {
          const int ni = i + (corner & 1), nj = j + ((corner >> 1) & 1), nk = k + ((corner >> 2) & 1);
          const Vec3 p{L.coord(0, ni), L.coord(1, nj), L.coord(2, nk)};
          const float expect = float(trilinear(p.x, p.y, p.z));
          ASSERT_EQ(F.value(ni, nj, nk), expect);
          EXPECT_EQ(F.sampleValue({i, j, k}, p), expect) << i << " " << j << " " << k << " corner " << corner;
          EXPECT_EQ(F.sample({i, j, k}, p).value, expect);
          ++checked;
        }
  std::printf("[ ScalarField ] %ld cell corners exact\n", checked);
}

TEST(ScalarField, TrilinearFunctionIsReproducedAtRandomPointsWithItsExactGradient) {
  const Lattice L(kX, kY, kZ);
  const ScalarField F = makeField(L, trilinear);
  std::mt19937_64 rng(5);
  double worstV = 0, worstG = 0;
  long n = 0;
  for (int k = 0; k < L.cellCount(2); ++k)
    for (int j = 0; j < L.cellCount(1); ++j)
      for (int i = 0; i < L.cellCount(0); ++i)
        for (int r = 0; r < 200; ++r, ++n) {
          const CellIndex c{i, j, k};
          const Vec3 p = randomPointIn(L, c, rng);
          const double exact = trilinear(p.x, p.y, p.z);
          // |f| <= ~30 here: float rounding of the result plus a few double roundings.
          const double tolV = 4 * FLT_EPSILON * 32;
          const float sv = F.sampleValue(c, p);
          const FieldSample s = F.sample(c, p);
          EXPECT_NEAR(sv, exact, tolV);
          EXPECT_NEAR(s.value, exact, tolV);
          worstV = std::max(worstV, std::abs(double(sv) - exact));
          // Node gradients of a trilinear function are exact (it is linear along each axis), and
          // the trilinear blend of the exact gradient reproduces it.
          const Vec3 g = trilinearGrad(p.x, p.y, p.z);
          for (std::size_t a = 0; a < 3; ++a) {
            EXPECT_NEAR(s.gradient[a], g[a], 4 * FLT_EPSILON * 8) << "axis " << a;
            worstG = std::max(worstG, std::abs(double(s.gradient[a]) - g[a]));
          }
        }
  std::printf("[ ScalarField ] %ld random samples: worst value error %.3g, gradient error %.3g\n", n, worstV,
              worstG);
}

TEST(ScalarField, NodeGradientOfALinearFieldIsExactEverywhereIncludingBorders) {
  const Lattice L(kX, kY, kZ);
  const double a = 0.75, b = -2.5, c = 1.125;
  const ScalarField F =
      makeField(L, [&](double x, double y, double z) { return a * x + b * y + c * z + 3.0; });
  for (int k = 0; k < L.nodeCount(2); ++k)
    for (int j = 0; j < L.nodeCount(1); ++j)
      for (int i = 0; i < L.nodeCount(0); ++i) {
        const Vec3f g = F.nodeGradient(i, j, k);
        EXPECT_EQ(g.x, float(a)) << i << " " << j << " " << k;
        EXPECT_EQ(g.y, float(b)) << i << " " << j << " " << k;
        EXPECT_EQ(g.z, float(c)) << i << " " << j << " " << k;
      }
  // Sampled gradient at random points, on faces and at the borders: (a, b, c).
  std::mt19937_64 rng(11);
  for (int kk = 0; kk < L.cellCount(2); ++kk)
    for (int jj = 0; jj < L.cellCount(1); ++jj)
      for (int ii = 0; ii < L.cellCount(0); ++ii)
        for (int r = 0; r < 50; ++r) {
          const Vec3 p = randomPointIn(L, {ii, jj, kk}, rng);
          const FieldSample s = F.sample({ii, jj, kk}, p);
          EXPECT_NEAR(s.gradient.x, a, 2 * FLT_EPSILON * std::abs(a));
          EXPECT_NEAR(s.gradient.y, b, 2 * FLT_EPSILON * std::abs(b));
          EXPECT_NEAR(s.gradient.z, c, 2 * FLT_EPSILON * std::abs(c));
        }
}

// Quadratic field: the non-uniform central difference is second order, exact for quadratics;
// the one-sided border difference is first order with error exactly h (f = x^2: (x1^2 - x0^2)/h
// = 2 x0 + h).
TEST(ScalarField, QuadraticFieldInteriorGradientExactBorderErrorIsOrderH) {
  double prevErr = 0;
  for (int level = 0; level < 4; ++level) {
    // Non-uniform spacing alternating h and 2h, refined by halving.
    const double h = 0.25 / double(1 << level);
    std::vector<double> xs{-1.0};
    for (int i = 0; xs.back() < 1.0; ++i) xs.push_back(xs.back() + (i % 2 ? 2 * h : h));
    const Lattice L(xs, {0.0, 0.5, 1.5, 1.75}, {0.0, 1.0});
    const ScalarField F = makeField(L, [](double x, double y, double) { return x * x + 3 * y * y; });
    const int nx = L.nodeCount(0), ny = L.nodeCount(1);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double x = L.coord(0, i), y = L.coord(1, j);
        const Vec3f g = F.nodeGradient(i, j, 0);
        if (i > 0 && i < nx - 1) {
          EXPECT_EQ(g.x, float(2 * x)) << "interior x node " << i;
        }
        if (j > 0 && j < ny - 1) {
          EXPECT_EQ(g.y, float(6 * y)) << "interior y node " << j;
        }
        EXPECT_EQ(g.z, 0.0f);
      }
    // Borders: forward difference at the first node, backward at the last, error = +h0 / -h1
    // times the second derivative / 2.
    const double h0 = L.coord(0, 1) - L.coord(0, 0), h1 = L.coord(0, nx - 1) - L.coord(0, nx - 2);
    const double errLo = double(F.nodeGradient(0, 1, 0).x) - 2 * L.coord(0, 0);
    const double errHi = double(F.nodeGradient(nx - 1, 1, 0).x) - 2 * L.coord(0, nx - 1);
    EXPECT_EQ(errLo, h0);
    EXPECT_EQ(errHi, -h1);
    const double hy0 = 0.5, hy1 = 0.25;
    EXPECT_EQ(double(F.nodeGradient(2, 0, 0).y) - 0.0, 3 * hy0);  // 3 (y1^2 - y0^2) / hy0
    EXPECT_EQ(double(F.nodeGradient(2, ny - 1, 0).y) - 6 * 1.75, -3 * hy1);
    std::printf(
        "[ ScalarField ] quadratic, h = %.5g: border error %.5g (ratio to previous %.3g), interior exact\n",
        h, errLo, level ? prevErr / errLo : 0.0);
    if (level) {
      EXPECT_DOUBLE_EQ(prevErr / errLo, 2.0);
    }  // O(h): halves with h
    prevErr = errLo;
  }
}

TEST(ScalarField, NonFiniteNodesBecomeNaNAndKeepNeighbourGradientsFinite) {
  const Lattice L(kX, kY, kZ);
  const double a = 0.75, b = -2.5, c = 1.125;
  auto lin = [&](double x, double y, double z) { return a * x + b * y + c * z; };
  std::vector<float> v(L.totalNodes());
  for (int k = 0; k < L.nodeCount(2); ++k)
    for (int j = 0; j < L.nodeCount(1); ++j)
      for (int i = 0; i < L.nodeCount(0); ++i)
        v[L.nodeId(i, j, k)] = float(lin(L.coord(0, i), L.coord(1, j), L.coord(2, k)));
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  // Interior NaN, +Inf on a face, -Inf at a corner, and a node whose both x-neighbours are NaN.
  v[L.nodeId(2, 2, 1)] = nan;
  v[L.nodeId(0, 3, 2)] = inf;
  v[L.nodeId(5, 4, 3)] = -inf;
  v[L.nodeId(3, 1, 1)] = nan;
  v[L.nodeId(5, 1, 1)] = nan;  // node (4,1,1) has NaN on both x sides
  const ScalarField F(L, v);
  EXPECT_EQ(F.nonFiniteCount(), 5u);
  EXPECT_TRUE(std::isnan(F.value(0, 3, 2)));
  EXPECT_TRUE(std::isnan(F.value(5, 4, 3)));
  long nanNodes = 0;
  for (float x : F.values()) nanNodes += std::isnan(x);
  EXPECT_EQ(nanNodes, 5);
  // min / max over finite nodes only.
  double mn = 1e300, mx = -1e300;
  for (float x : F.values())
    if (std::isfinite(x)) {
      mn = std::min(mn, double(x));
      mx = std::max(mx, double(x));
    }
  EXPECT_EQ(F.minValue(), float(mn));
  EXPECT_EQ(F.maxValue(), float(mx));

  auto touchesNaN = [&](int i, int j, int k) {
    for (int d = 0; d < 8; ++d)
      if (std::isnan(F.value(i + (d & 1), j + ((d >> 1) & 1), k + ((d >> 2) & 1)))) return true;
    return false;
  };
  std::mt19937_64 rng(3);
  long nanCells = 0, finiteCells = 0;
  for (int k = 0; k < L.cellCount(2); ++k)
    for (int j = 0; j < L.cellCount(1); ++j)
      for (int i = 0; i < L.cellCount(0); ++i) {
        const CellIndex cc{i, j, k};
        const bool bad = touchesNaN(i, j, k);
        (bad ? nanCells : finiteCells)++;
        for (int r = 0; r < 20; ++r) {
          const Vec3 p = randomPointIn(L, cc, rng);
          const float sv = F.sampleValue(cc, p);
          const FieldSample s = F.sample(cc, p);
          if (bad) {
            EXPECT_TRUE(std::isnan(sv)) << "cell " << i << " " << j << " " << k;
            EXPECT_TRUE(std::isnan(s.value));
          } else {
            EXPECT_NEAR(sv, lin(p.x, p.y, p.z), 4 * FLT_EPSILON * 16);
            EXPECT_TRUE(isFinite(s.gradient));
          }
          EXPECT_TRUE(isFinite(s.gradient)) << "gradient blend must stay finite";
        }
        // Even where the NaN corner has weight 0 (sampling exactly at the opposite corner).
        if (bad) {
          for (int d = 0; d < 8; ++d) {
            const Vec3 corner{L.coord(0, i + (d & 1)), L.coord(1, j + ((d >> 1) & 1)),
                              L.coord(2, k + ((d >> 2) & 1))};
            EXPECT_TRUE(std::isnan(F.sampleValue(cc, corner)));
          }
        }
      }
  EXPECT_GT(nanCells, 0);
  EXPECT_GT(finiteCells, 0);
  // Node gradients: finite everywhere. On a finite node the difference along an axis uses the
  // finite neighbours only (central, or one-sided next to a NaN or the border), which for a
  // linear field is still exact; with no finite neighbour along the axis it is 0.
  const double coef[3] = {a, b, c};
  long oneSided = 0, zeroed = 0;
  for (int k = 0; k < L.nodeCount(2); ++k)
    for (int j = 0; j < L.nodeCount(1); ++j)
      for (int i = 0; i < L.nodeCount(0); ++i) {
        const Vec3f g = F.nodeGradient(i, j, k);
        ASSERT_TRUE(isFinite(g)) << i << " " << j << " " << k;
        if (std::isnan(F.value(i, j, k))) {
          EXPECT_EQ(g, Vec3f{}) << "NaN node gradient";
          continue;
        }
        for (int ax = 0; ax < 3; ++ax) {
          int q[3] = {i, j, k};
          auto finiteAt = [&](int d) {
            q[ax] += d;
            const bool ok = q[ax] >= 0 && q[ax] < L.nodeCount(ax) && !std::isnan(F.value(q[0], q[1], q[2]));
            q[ax] -= d;
            return ok;
          };
          const bool lo = finiteAt(-1), hi = finiteAt(+1);
          const int interior = (q[ax] > 0 && q[ax] < L.nodeCount(ax) - 1);
          if (interior && !(lo && hi)) ++oneSided;
          if (!lo && !hi) ++zeroed;
          EXPECT_EQ(g[std::size_t(ax)], (lo || hi) ? float(coef[ax]) : 0.0f)
              << "node " << i << " " << j << " " << k << " axis " << ax;
        }
      }
  EXPECT_GT(oneSided, 5);  // the fixture really exercises NaN-neighbour differences
  // Border nodes whose only neighbour is NaN, and (4,1,1) with NaN on both x sides:
  // x (4,1,1); y (3,0,1) (5,0,1) (0,4,2); z (2,2,0) (3,1,0) (5,1,0) (0,3,3).
  EXPECT_EQ(zeroed, 8);
  EXPECT_EQ(F.nodeGradient(4, 1, 1).x, 0.0f);
  EXPECT_EQ(F.nodeGradient(3, 0, 1).y, 0.0f);
  EXPECT_EQ(F.nodeGradient(2, 2, 0).z, 0.0f);
  // Direct neighbours of the interior NaN node have an exact gradient (spelled out).
  EXPECT_EQ(F.nodeGradient(1, 2, 1).x, float(a));
  EXPECT_EQ(F.nodeGradient(3, 2, 1).x, float(a));
  EXPECT_EQ(F.nodeGradient(2, 1, 1).y, float(b));
  EXPECT_EQ(F.nodeGradient(2, 2, 2).z, float(c));
}

TEST(ScalarField, LocateFindsTheHalfOpenCellAndRejectsOutside) {
  const Lattice L(kX, kY, kZ);
  const ScalarField F = makeField(L, trilinear);
  CellIndex c{};
  ASSERT_TRUE(F.locate({0.5, 0.0, 2.0}, c));
  EXPECT_EQ(c, (CellIndex{1, 1, 0}));
  ASSERT_TRUE(F.locate({3.625, 1.5, 4.125}, c));  // last nodes: last cells
  EXPECT_EQ(c, (CellIndex{4, 3, 2}));
  EXPECT_FALSE(F.locate({-0.001, 0.0, 2.0}, c));
  EXPECT_FALSE(F.locate({0.1, 1.6, 2.0}, c));
  EXPECT_FALSE(F.locate({0.1, 0.0, std::numeric_limits<double>::quiet_NaN()}, c));
}

}  // namespace
}  // namespace voxsurf
