// expNegative against std::exp: ulp distance over the whole contract [0, 708], densely where the
// table and the reduction change (multiples of ln2 / 64) and at random points; the edges (0,
// 708 and beyond, +inf, NaN); monotonicity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "base/ExpNegative.h"

namespace voxsurf {
namespace {

// Distance in units in the last place between two positive finite doubles.
std::int64_t ulpDistance(double a, double b) {
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return ia > ib ? ia - ib : ib - ia;
}

constexpr std::int64_t kMaxUlp = 3;  // the header's promise

TEST(ExpNegative, WithinThreeUlpOfExpAtRandomPoints) {
  std::mt19937_64 rng(20261218);
  std::int64_t worst = 0;
  double worstX = 0;
  // Uniform in [0, 708] and log-uniform in [1e-12, 708]: both the large and the tiny arguments.
  std::uniform_real_distribution<double> uni(0.0, 708.0), logu(std::log(1e-12), std::log(708.0));
  for (int i = 0; i < 400000; ++i) {
    const double x = (i & 1) ? uni(rng) : std::exp(logu(rng));
    const std::int64_t d = ulpDistance(expNegative(x), std::exp(-x));
    if (d > worst) {
      worst = d;
      worstX = x;
    }
  }
  EXPECT_LE(worst, kMaxUlp) << "at x = " << worstX;
}

TEST(ExpNegative, WithinThreeUlpAroundTheReductionsSeams) {
  // Near k ln2 / 64 the rounding of x * 64 / ln2 switches table entries and exponents, and r
  // changes sign: the places a reduction goes wrong.
  const double seam = std::log(2.0) / 64.0;
  for (int k = 0; k <= int(708.0 / seam); k += 7) {
    const double c = k * seam;
    for (double x : {std::nextafter(c, 0.0), c, std::nextafter(c, 1e9), c + 0.5 * seam, c - 0.5 * seam,
                     c + 0.49999 * seam, c - 0.49999 * seam}) {
      if (!(x >= 0 && x < 708.0)) continue;
      ASSERT_LE(ulpDistance(expNegative(x), std::exp(-x)), kMaxUlp) << "x = " << x;
    }
  }
}

TEST(ExpNegative, EdgesOfTheContract) {
  EXPECT_EQ(expNegative(0.0), 1.0);
  EXPECT_EQ(expNegative(-0.0), 1.0);
  EXPECT_LE(ulpDistance(expNegative(707.999), std::exp(-707.999)), kMaxUlp);
  EXPECT_EQ(expNegative(708.0), 0.0);
  EXPECT_EQ(expNegative(1e300), 0.0);
  EXPECT_EQ(expNegative(std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_TRUE(std::isnan(expNegative(std::numeric_limits<double>::quiet_NaN())));
  // Outside the contract (negative x) it still answers exactly, through std::exp.
  EXPECT_EQ(expNegative(-2.5), std::exp(2.5));
  // Subnormal arguments: exp(-x) = 1 - x rounds to 1.
  EXPECT_EQ(expNegative(std::numeric_limits<double>::denorm_min()), 1.0);
}

TEST(ExpNegative, NonIncreasing) {
  // Opacities must not decrease with optical depth; check across seams at fine spacing.
  double prev = expNegative(0.0);
  for (double x = 1e-6; x < 50.0; x = x * 1.0001 + 1e-7) {
    const double e = expNegative(x);
    ASSERT_LE(e, prev) << "x = " << x;
    prev = e;
  }
}

}  // namespace
}  // namespace voxsurf
