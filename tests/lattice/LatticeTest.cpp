// Lattice: validation of node coordinates and the half-open locate() convention.
#include "lattice/Lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "base/Error.h"

namespace voxsurf {
namespace {

const std::vector<double> kOk{0.0, 1.0};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Lattice, AcceptsStrictlyIncreasingAxesAndReportsCounts) {
  const Lattice L({0.0, 0.5, 2.0, 2.25}, {-1.0, 1.0}, {3.0, 4.0, 10.0});
  EXPECT_EQ(L.nodeCount(0), 4);
  EXPECT_EQ(L.cellCount(0), 3);
  EXPECT_EQ(L.cellCount(1), 1);
  EXPECT_EQ(L.cellCount(2), 2);
  EXPECT_EQ(L.totalNodes(), 4u * 2u * 3u);
  EXPECT_EQ(L.totalCells(), 3u * 1u * 2u);
  const Box3 b = L.bounds();
  EXPECT_EQ(b.lo, (Vec3{0.0, -1.0, 3.0}));
  EXPECT_EQ(b.hi, (Vec3{2.25, 1.0, 10.0}));
  EXPECT_EQ(L.nodeId(1, 1, 2), 1u + 4u * (1u + 2u * 2u));
  EXPECT_EQ(L.cellId({2, 0, 1}), 2u + 3u * (0u + 1u * 1u));
}

TEST(Lattice, RejectsNonIncreasingCoordinatesOnEveryAxis) {
  const std::vector<std::vector<double>> bad{
      {0.0, 0.0},            // repeated
      {0.0, 1.0, 1.0, 2.0},  // repeated inside
      {1.0, 0.0},            // decreasing
      {0.0, 2.0, 1.0},       // decreasing later
      {-0.0, 0.0},           // -0 == +0: not strictly increasing
      {0.0, std::nextafter(0.0, -1.0)},
  };
  for (const auto& b : bad) {
    EXPECT_THROW(Lattice(b, kOk, kOk), InputError);
    EXPECT_THROW(Lattice(kOk, b, kOk), InputError);
    EXPECT_THROW(Lattice(kOk, kOk, b), InputError);
  }
  // One ulp apart is strictly increasing and must be accepted.
  EXPECT_NO_THROW(Lattice({1.0, std::nextafter(1.0, 2.0)}, kOk, kOk));
}

TEST(Lattice, RejectsNonFiniteCoordinates) {
  const std::vector<std::vector<double>> bad{{kNaN, 1.0},      {0.0, kNaN},  {0.0, kNaN, 2.0},
                                             {0.0, 1.0, kInf}, {-kInf, 0.0}, {kNaN, kNaN}};
  for (const auto& b : bad) {
    EXPECT_THROW(Lattice(b, kOk, kOk), InputError);
    EXPECT_THROW(Lattice(kOk, b, kOk), InputError);
    EXPECT_THROW(Lattice(kOk, kOk, b), InputError);
  }
}

TEST(Lattice, RejectsFewerThanTwoNodes) {
  for (const std::vector<double>& b : {std::vector<double>{}, std::vector<double>{0.0}}) {
    EXPECT_THROW(Lattice(b, kOk, kOk), InputError);
    EXPECT_THROW(Lattice(kOk, b, kOk), InputError);
    EXPECT_THROW(Lattice(kOk, kOk, b), InputError);
  }
}

TEST(Lattice, ErrorMessageNamesAxisAndCoordinate) {
  try {
    Lattice(kOk, {0.0, 1.0, 0.5}, kOk);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("axis y"), std::string::npos) << m;
    EXPECT_NE(m.find("coordinate 2"), std::string::npos) << m;
  }
}

TEST(Lattice, LocateIsHalfOpenWithLastNodeInLastCell) {
  const Lattice L({-1.0, 0.0, 0.25, 3.0}, kOk, kOk);
  // Nodes: each interior node belongs to the cell above it.
  EXPECT_EQ(L.locate(0, -1.0), 0);
  EXPECT_EQ(L.locate(0, 0.0), 1);
  EXPECT_EQ(L.locate(0, -0.0), 1);
  EXPECT_EQ(L.locate(0, 0.25), 2);
  // The last node belongs to the last cell.
  EXPECT_EQ(L.locate(0, 3.0), 2);
  // Just below nodes.
  EXPECT_EQ(L.locate(0, std::nextafter(0.0, -1.0)), 0);
  EXPECT_EQ(L.locate(0, std::nextafter(0.25, 0.0)), 1);
  EXPECT_EQ(L.locate(0, std::nextafter(3.0, 0.0)), 2);
  // Interiors.
  EXPECT_EQ(L.locate(0, -0.5), 0);
  EXPECT_EQ(L.locate(0, 0.1), 1);
  EXPECT_EQ(L.locate(0, 2.0), 2);
  // Outside.
  EXPECT_EQ(L.locate(0, std::nextafter(-1.0, -2.0)), -1);
  EXPECT_EQ(L.locate(0, -1e300), -1);
  EXPECT_EQ(L.locate(0, -kInf), -1);
  EXPECT_EQ(L.locate(0, std::nextafter(3.0, 4.0)), 3);
  EXPECT_EQ(L.locate(0, 1e300), 3);
  EXPECT_EQ(L.locate(0, kInf), 3);
  // NaN is never inside.
  EXPECT_EQ(L.locate(0, kNaN), -1);
}

TEST(Lattice, LocateAgreesWithLinearScanOnEveryAxis) {
  const Lattice L({0.0, 1.0}, {0.0, 1e-6, 2.0, 2.000001, 7.0}, {-5.0, -4.0, -3.5, 0.0, 1.0, 1.5});
  long checked = 0;
  for (int a = 0; a < 3; ++a) {
    const auto& c = L.coords(a);
    std::vector<double> probes;
    for (double x : c) {
      probes.push_back(x);
      probes.push_back(std::nextafter(x, -kInf));
      probes.push_back(std::nextafter(x, kInf));
    }
    for (std::size_t i = 0; i + 1 < c.size(); ++i) probes.push_back(0.5 * (c[i] + c[i + 1]));
    for (double p : probes) {
      int expect;
      if (p < c.front())
        expect = -1;
      else if (p > c.back())
        expect = L.cellCount(a);
      else if (p == c.back())
        expect = L.cellCount(a) - 1;
      else {
        expect = 0;
        while (!(c[std::size_t(expect)] <= p && p < c[std::size_t(expect) + 1])) ++expect;
      }
      EXPECT_EQ(L.locate(a, p), expect) << "axis " << a << " p " << p;
      ++checked;
    }
  }
  EXPECT_GT(checked, 40);
}

}  // namespace
}  // namespace voxsurf
