// StepOpacity: the transfer function's table with one piece length's opacity baked in must give
// what TransferFunction::lookup and 1 - exp(-sigma len) give, to the accuracy its header states,
// for every piece length (the step, the step up to lattice rounding, cut pieces), every kind of
// entry (transparent, steep, opacity 1) and values outside the table or NaN. The expected values
// are computed here, in long double, from lookup()'s sigma and colour.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "shading/StepOpacity.h"
#include "shading/TransferFunction.h"

namespace voxsurf {
namespace {

/// Transparent below 0.1, a gentle ramp, a steep one (table steps in sigma L well above 1/32 at
/// L = 1, so those entries take exp), and opacity 1 at the top (sigma = +inf).
TransferFunction mixedTransfer() {
  TransferFunctionDesc d;
  d.points = {TfControlPoint{0.0, {0.1f, 0.2f, 0.3f}, 0.0f}, TfControlPoint{0.1, {0.1f, 0.2f, 0.3f}, 0.0f},
              TfControlPoint{0.5, {0.9f, 0.5f, 0.1f}, 0.2f}, TfControlPoint{0.8, {0.2f, 0.9f, 0.4f}, 0.999f},
              TfControlPoint{0.9, {1.0f, 1.0f, 1.0f}, 1.0f}, TfControlPoint{1.0, {1.0f, 1.0f, 1.0f}, 1.0f}};
  d.unitLength = 0.05;
  d.tableSize = 256;
  return TransferFunction(d);
}

long double expectedAlpha(const TransferFunction& tf, float value, double len) {
  const TfSample ts = tf.lookup(value);
  if (!(ts.sigma > 0)) return 0;
  if (std::isinf(ts.sigma)) return 1;
  return -std::expm1(-static_cast<long double>(ts.sigma) * len);
}

void expectSample(const TransferFunction& tf, const StepOpacity& table, float value, double len) {
  const PieceLight got = table.sample(value, len);
  const long double want = expectedAlpha(tf, value, len);
  // 3e-13 relative to the transmittance (the factored form and the first-order length factor),
  // and the relative accuracy of alpha itself where the optical depth is small.
  const long double tol = 4e-13L * (1 - want) + 1e-15L * want + 1e-300L;
  ASSERT_LE(std::abs(static_cast<long double>(got.alpha) - want), tol)
      << "value " << value << " len " << len << " (step " << table.length() << ")";
  if (want > 0) {
    const Rgb c = tf.lookup(value).color;
    EXPECT_EQ(got.color.r, c.r);
    EXPECT_EQ(got.color.g, c.g);
    EXPECT_EQ(got.color.b, c.b);
  }
}

TEST(StepOpacity, MatchesExpOfTheInterpolatedSigmaAtEveryPieceLength) {
  const TransferFunction tf = mixedTransfer();
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> value(-0.1f, 1.1f);
  for (const double step : {1e-4, 0.01, 0.3, 1.0, 7.0}) {
    const StepOpacity table(tf, step);
    const double lengths[] = {step,
                              step * (1 + 3e-10),  // lattice rounding far from the origin
                              step * (1 - 8e-10),
                              step * (1 + 1e-6),  // past the first-order factor: exp
                              step * 0.37,        // a cut piece
                              step * 1e-9};
    for (int i = 0; i < 4000; ++i) {
      const float v = value(rng);
      for (const double len : lengths) expectSample(tf, table, v, len);
    }
  }
}

TEST(StepOpacity, SmallOpticalDepthsKeepTheirRelativeAccuracy) {
  // sigma L from 1e-14 to 1e-4: alpha ~ sigma L, where 1 - transmittance would lose its digits.
  TransferFunctionDesc d;
  d.points = {TfControlPoint{0.0, {1, 1, 1}, 0.0f}, TfControlPoint{1.0, {1, 1, 1}, 1e-6f}};
  d.unitLength = 1.0;
  d.tableSize = 64;
  const TransferFunction tf(d);
  for (const double step : {1e-8, 1.0, 100.0}) {
    const StepOpacity table(tf, step);
    for (float v = 1e-6f; v <= 1.0f; v *= 1.7f) {
      const long double want = expectedAlpha(tf, v, step);
      ASSERT_GT(want, 0);
      // Below an optical depth of 1e-5 (the Taylor branch): relative; above, 1 - T's rounding.
      const long double tol = want < 0.99e-5L ? 1e-14L * want : 1e-15L;
      EXPECT_LE(std::abs(static_cast<long double>(table.sample(v, step).alpha) - want), tol)
          << "value " << v << " step " << step;
    }
  }
}

TEST(StepOpacity, NothingForNaNTransparentValuesAndTheDefaultTable) {
  const TransferFunction tf = mixedTransfer();
  const StepOpacity table(tf, 0.5);
  EXPECT_EQ(table.sample(std::numeric_limits<float>::quiet_NaN(), 0.5).alpha, 0.0);
  EXPECT_EQ(table.sample(0.05f, 0.5).alpha, 0.0);  // below 0.1: opacity 0
  EXPECT_EQ(table.sample(-3.0f, 0.5).alpha, 0.0);  // clamps to the first entry
  EXPECT_EQ(table.sample(0.95f, 0.5).alpha, 1.0);  // opacity 1: sigma = +inf
  EXPECT_EQ(table.sample(5.0f, 0.5).alpha, 1.0);   // clamps to the last entry
  EXPECT_EQ(StepOpacity().sample(0.7f, 1.0).alpha, 0.0);
}

}  // namespace
}  // namespace voxsurf
