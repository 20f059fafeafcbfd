// Transfer function: table sampling, opacity per unit length, clamping, the opacity-1 entry,
// input validation and Levoy iso-contours. Expected values are computed here from the
// documented formulas (TransferFunction.h), not from the implementation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "base/Error.h"
#include "shading/StepOpacity.h"
#include "shading/TransferFunction.h"

namespace voxsurf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kInfF = std::numeric_limits<float>::infinity();
constexpr float kNaNF = std::numeric_limits<float>::quiet_NaN();

const Rgb kRed{1, 0, 0}, kGreen{0, 1, 0}, kBlue{0, 0, 1};

/// sigma for opacity `a` reached over `unit`, written from the definition a = 1 - exp(-sigma unit).
double sigmaOf(double a, double unit) { return -std::log(1.0 - a) / unit; }

bool finiteRgb(const Rgb& c) { return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b); }

void expectRgbNear(const Rgb& got, const Rgb& want, float rel = 1e-6f) {
  auto tol = [&](float w) { return rel * std::max(1.0f, std::abs(w)); };
  EXPECT_NEAR(got.r, want.r, tol(want.r));
  EXPECT_NEAR(got.g, want.g, tol(want.g));
  EXPECT_NEAR(got.b, want.b, tol(want.b));
}

TfControlPoint point(double value, Rgb color, float opacity) {
  TfControlPoint p;
  p.value = value;
  p.color = color;
  p.opacity = opacity;
  return p;
}

IsoContour iso(double value, Rgb color, float opacity, double thickness) {
  IsoContour c;
  c.value = value;
  c.color = color;
  c.opacity = opacity;
  c.thickness = thickness;
  return c;
}

/// Three points at 0, 1, 2 (red 0.25, green 0.75, blue 0.5), unit length 2, five table entries
/// at 0, 0.5, 1, 1.5, 2: every control point and every midway value is a table entry.
TransferFunctionDesc threePointDesc() {
  TransferFunctionDesc d;
  d.points = {point(0, kRed, 0.25f), point(1, kGreen, 0.75f), point(2, kBlue, 0.5f)};
  d.unitLength = 2.0;
  d.tableSize = 5;
  return d;
}

// ---------------------------------------------------------------------------------------------
// Table values

TEST(TransferFunction, ExactValuesAtControlPoints) {
  const TransferFunction tf(threePointDesc());
  const TfSample s0 = tf.lookup(0.0f), s1 = tf.lookup(1.0f), s2 = tf.lookup(2.0f);
  EXPECT_EQ(s0.color, kRed);
  EXPECT_EQ(s1.color, kGreen);
  EXPECT_EQ(s2.color, kBlue);
  EXPECT_DOUBLE_EQ(s0.sigma, sigmaOf(0.25, 2.0));
  EXPECT_DOUBLE_EQ(s1.sigma, sigmaOf(0.75, 2.0));
  EXPECT_DOUBLE_EQ(s2.sigma, sigmaOf(0.5, 2.0));
}

TEST(TransferFunction, MidwayColourIsLinearAndSigmaComesFromInterpolatedOpacity) {
  const TransferFunction tf(threePointDesc());
  const TfSample a = tf.lookup(0.5f);  // table entry 1, halfway between points 0 and 1
  expectRgbNear(a.color, Rgb{0.5f, 0.5f, 0});
  // Opacity is interpolated (0.25 + 0.75) / 2 = 0.5, then converted: not the mean of sigmas.
  EXPECT_DOUBLE_EQ(a.sigma, sigmaOf(0.5, 2.0));
  EXPECT_NE(a.sigma, 0.5 * (sigmaOf(0.25, 2.0) + sigmaOf(0.75, 2.0)));

  const TfSample b = tf.lookup(1.5f);  // table entry 3
  expectRgbNear(b.color, Rgb{0, 0.5f, 0.5f});
  EXPECT_DOUBLE_EQ(b.sigma, sigmaOf(0.625, 2.0));
}

TEST(TransferFunction, BetweenTableEntriesColourAndSigmaAreLinear) {
  const TransferFunction tf(threePointDesc());
  // 0.25 is halfway between entries 0 (v = 0) and 1 (v = 0.5).
  const TfSample s = tf.lookup(0.25f);
  expectRgbNear(s.color, Rgb{0.75f, 0.25f, 0});
  EXPECT_DOUBLE_EQ(s.sigma, 0.5 * (sigmaOf(0.25, 2.0) + sigmaOf(0.5, 2.0)));
  // A quarter of the way from entry 2 (v = 1) to entry 3 (v = 1.5).
  const TfSample q = tf.lookup(1.125f);
  expectRgbNear(q.color, Rgb{0, 0.875f, 0.125f});
  EXPECT_DOUBLE_EQ(q.sigma, 0.75 * sigmaOf(0.75, 2.0) + 0.25 * sigmaOf(0.625, 2.0));
}

TEST(TransferFunction, ValuesOutsideTheRangeClampToEndEntries) {
  const TransferFunction tf(threePointDesc());
  for (float v : {-0.001f, -1.0f, -1e30f, -kInfF}) {
    const TfSample s = tf.lookup(v);
    EXPECT_EQ(s.color, kRed) << v;
    EXPECT_DOUBLE_EQ(s.sigma, sigmaOf(0.25, 2.0)) << v;
  }
  for (float v : {2.001f, 3.0f, 1e30f, kInfF}) {
    const TfSample s = tf.lookup(v);
    EXPECT_EQ(s.color, kBlue) << v;
    EXPECT_DOUBLE_EQ(s.sigma, sigmaOf(0.5, 2.0)) << v;
  }
}

TEST(TransferFunction, NaNValueMapsToNothing) {
  TransferFunctionDesc d = threePointDesc();
  d.isoContours = {iso(1.0, kRed, 1.0f, 0.5)};
  const TransferFunction tf(d);
  EXPECT_EQ(tf.lookup(kNaNF).sigma, 0.0);
  EXPECT_EQ(tf.evaluate(kNaNF, 1.0f).sigma, 0.0);
  EXPECT_EQ(tf.evaluate(kNaNF, 0.0f).sigma, 0.0);
}

TEST(TransferFunction, SingleControlPointIsConstant) {
  TransferFunctionDesc d;
  d.points = {point(3.0, Rgb{0.2f, 0.4f, 0.6f}, 0.4f)};
  d.unitLength = 0.5;
  const TransferFunction tf(d);
  const double want = sigmaOf(double(0.4f), 0.5);
  for (float v : {3.0f, 2.5f, 3.5f, -100.0f, 100.0f, 1e30f, -1e30f, kInfF, -kInfF}) {
    const TfSample s = tf.lookup(v);
    EXPECT_EQ(s.color, (Rgb{0.2f, 0.4f, 0.6f})) << v;
    EXPECT_DOUBLE_EQ(s.sigma, want) << v;
  }
  EXPECT_TRUE(tf.anyOpacity());
}

TEST(TransferFunction, NoControlPointsIsTransparent) {
  const TransferFunction empty(TransferFunctionDesc{});
  const TransferFunction defaulted;
  for (const TransferFunction* tf : {&empty, &defaulted}) {
    EXPECT_FALSE(tf->anyOpacity());
    for (float v : {0.0f, 0.5f, -7.0f, 7.0f, kInfF, -kInfF, kNaNF}) {
      const TfSample s = tf->lookup(v);
      EXPECT_EQ(s.sigma, 0.0) << v;
      EXPECT_TRUE(finiteRgb(s.color)) << v;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Opacity per unit length (docs/hard-cases.md: opacity correction is what makes sampling converge)

TEST(TransferFunction, OpacityIsPerUnitLength) {
  TransferFunctionDesc d;
  d.points = {point(0, kRed, 0.3f), point(1, kRed, 0.3f)};
  d.unitLength = 0.5;
  const TransferFunction tf(d);
  const double a = double(0.3f);
  for (float v : {0.0f, 0.37f, 1.0f}) {
    const double sigma = tf.lookup(v).sigma;
    for (double L : {1e-4, 0.01, 0.25, 0.5, 1.0, 3.7}) {
      const double alpha = 1.0 - std::exp(-sigma * L);
      EXPECT_NEAR(alpha, 1.0 - std::pow(1.0 - a, L / 0.5), 1e-12) << "v=" << v << " L=" << L;
    }
    // Over exactly one unit length the scene's opacity is reached.
    EXPECT_NEAR(1.0 - std::exp(-sigma * 0.5), a, 1e-12);
  }
}

TEST(TransferFunction, OpacityCorrectedSegmentsComposeExactlyWhenSplit) {
  // A segment clipped by a polygon into a full step and a partial one must attenuate exactly as
  // the whole segment does: (1 - alpha(L1)) (1 - alpha(L2)) == 1 - alpha(L1 + L2).
  TransferFunctionDesc d;
  d.points = {point(0, kGreen, 0.6f), point(1, kGreen, 0.6f)};
  d.unitLength = 0.25;
  const TransferFunction tf(d);
  const double sigma = tf.lookup(0.5f).sigma;
  auto alpha = [&](double L) { return -std::expm1(-sigma * L); };
  for (double L1 : {0.25, 0.1, 0.0625}) {
    for (double L2 : {1e-6, 0.013, 0.2}) {
      EXPECT_NEAR((1 - alpha(L1)) * (1 - alpha(L2)), 1 - alpha(L1 + L2), 1e-12);
    }
  }
  // Front-to-back over-compositing of k equal steps of a constant medium gives c (1 - e^-tau)
  // independently of k.
  const double segLength = 0.8, tau = sigma * segLength;
  for (int k : {1, 3, 16, 257}) {
    double c = 0, T = 1;
    for (int i = 0; i < k; ++i) {
      const double ai = alpha(segLength / k);
      c += T * ai * 1.0;
      T *= 1 - ai;
    }
    EXPECT_NEAR(c, 1 - std::exp(-tau), 1e-12) << k;
  }
}

// ---------------------------------------------------------------------------------------------
// Opacity exactly 1, clamping

TEST(TransferFunction, SigmaFromOpacity) {
  EXPECT_EQ(TransferFunction::sigmaFromOpacity(1.0, 2.0), kInf);
  EXPECT_EQ(TransferFunction::sigmaFromOpacity(0.0, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(TransferFunction::sigmaFromOpacity(0.5, 2.0), sigmaOf(0.5, 2.0));
  EXPECT_EQ(TransferFunction::sigmaFromOpacity(1.0 + 1e-9, 1.0), kInf);
  EXPECT_EQ(TransferFunction::sigmaFromOpacity(7.0, 1.0), kInf);
  EXPECT_EQ(TransferFunction::sigmaFromOpacity(-1e-9, 1.0), 0.0);
  EXPECT_EQ(TransferFunction::sigmaFromOpacity(-3.0, 1.0), 0.0);
  EXPECT_EQ(TransferFunction::sigmaFromOpacity(std::nan(""), 1.0), 0.0);
}

TEST(TransferFunction, OpacityOneGivesInfiniteSigmaAndNeverNaN) {
  // Entries at 0, 1, 2; entry 1 is opaque, its neighbours are finite (0 and 0.5).
  TransferFunctionDesc d;
  d.points = {point(0, kRed, 0.0f), point(1, kGreen, 1.0f), point(2, kBlue, 0.5f)};
  d.tableSize = 3;
  const TransferFunction tf(d);

  const TfSample at = tf.lookup(1.0f);
  EXPECT_EQ(at.sigma, kInf);
  EXPECT_EQ(at.color, kGreen);
  EXPECT_EQ(1.0 - std::exp(-at.sigma * 1e-9), 1.0);  // opaque on any positive length

  // Between the opaque entry and a finite one sigma is the linear interpolation, +inf, never
  // inf * 0 = NaN; colour stays linear and finite.
  for (float v : {1e-7f, 0.25f, 0.5f, 0.999f, 1.001f, 1.5f, 1.9999f}) {
    const TfSample s = tf.lookup(v);
    EXPECT_FALSE(std::isnan(s.sigma)) << v;
    EXPECT_EQ(s.sigma, kInf) << v;
    EXPECT_TRUE(finiteRgb(s.color)) << v;
  }
  expectRgbNear(tf.lookup(0.25f).color, Rgb{0.75f, 0.25f, 0});
  expectRgbNear(tf.lookup(1.5f).color, Rgb{0, 0.5f, 0.5f});

  // Exactly at the finite neighbours the finite value is kept.
  EXPECT_EQ(tf.lookup(0.0f).sigma, 0.0);
  EXPECT_DOUBLE_EQ(tf.lookup(2.0f).sigma, sigmaOf(0.5, 1.0));
}

TEST(TransferFunction, OpaqueEndEntryBeyondTheRange) {
  TransferFunctionDesc d;
  d.points = {point(0, kRed, 0.2f), point(1, kBlue, 1.0f)};
  d.tableSize = 4;
  const TransferFunction tf(d);
  for (float v : {1.0f, 1.5f, 1e30f, kInfF}) {
    const TfSample s = tf.lookup(v);
    EXPECT_EQ(s.sigma, kInf) << v;
    EXPECT_EQ(s.color, kBlue) << v;
  }
  for (float v : {0.0f, -1.0f, -kInfF}) {
    const TfSample s = tf.lookup(v);
    EXPECT_DOUBLE_EQ(s.sigma, sigmaOf(double(0.2f), 1.0)) << v;
    EXPECT_EQ(s.color, kRed) << v;
  }
  // The first entry is opaque too: an opacity-1 start clamps to +inf below the range.
  TransferFunctionDesc e;
  e.points = {point(0, kRed, 1.0f), point(1, kBlue, 0.0f)};
  e.tableSize = 2;
  const TransferFunction tf2(e);
  for (float v : {0.0f, -1.0f, -kInfF}) EXPECT_EQ(tf2.lookup(v).sigma, kInf) << v;
  EXPECT_EQ(tf2.lookup(1.0f).sigma, 0.0);
  EXPECT_EQ(tf2.lookup(0.5f).sigma, kInf);
}

TEST(TransferFunction, OpacitySlightlyOutOfRangeIsClamped) {
  const float above = std::nextafter(1.0f, 2.0f), below = -std::numeric_limits<float>::denorm_min();
  TransferFunctionDesc d;
  d.points = {point(0, kRed, above), point(1, kGreen, 0.5f), point(2, kBlue, below)};
  d.tableSize = 5;
  const TransferFunction tf(d);
  EXPECT_EQ(tf.lookup(0.0f).sigma, kInf);
  EXPECT_EQ(tf.lookup(2.0f).sigma, 0.0);  // not negative, not NaN
  EXPECT_FALSE(std::signbit(tf.lookup(2.0f).sigma));
  for (float v = -0.5f; v <= 2.5f; v += 0.0625f) {
    const TfSample s = tf.lookup(v);
    EXPECT_FALSE(std::isnan(s.sigma)) << v;
    EXPECT_GE(s.sigma, 0.0) << v;
    EXPECT_TRUE(finiteRgb(s.color)) << v;
  }
  EXPECT_DOUBLE_EQ(tf.lookup(1.5f).sigma, sigmaOf(0.25, 1.0));
}

TEST(TransferFunction, ControlPointOpacityIsClampedBeforeInterpolation) {
  // TfControlPoint::opacity is "clamped to [0,1]": a point at 1.5 acts as a point at 1, so the
  // piecewise-linear opacity halfway to a 0.5 point is 0.75 (not clamp(1.0) = opaque), and a
  // point at -0.5 acts as 0.
  TransferFunctionDesc d;
  d.points = {point(0, kRed, 1.5f), point(1, kGreen, 0.5f), point(2, kBlue, -0.5f)};
  d.tableSize = 5;
  const TransferFunction tf(d);
  EXPECT_EQ(tf.lookup(0.0f).sigma, kInf);
  EXPECT_DOUBLE_EQ(tf.lookup(0.5f).sigma, sigmaOf(0.75, 1.0));
  EXPECT_DOUBLE_EQ(tf.lookup(1.5f).sigma, sigmaOf(0.25, 1.0));
  EXPECT_EQ(tf.lookup(2.0f).sigma, 0.0);
}

TEST(TransferFunction, NaNControlPointOpacityGivesNoNaN) {
  TransferFunctionDesc d;
  d.points = {point(0, kRed, kNaNF), point(1, kGreen, 0.5f)};
  d.tableSize = 3;
  const TransferFunction tf(d);
  for (float v : {0.0f, 0.25f, 0.5f, 1.0f}) EXPECT_FALSE(std::isnan(tf.lookup(v).sigma)) << v;
  EXPECT_DOUBLE_EQ(tf.lookup(1.0f).sigma, sigmaOf(0.5, 1.0));
}

// ---------------------------------------------------------------------------------------------
// Validation

TEST(TransferFunction, UnsortedOrDuplicatePointsThrow) {
  TransferFunctionDesc d;
  d.points = {point(0, kRed, 0.1f), point(2, kRed, 0.1f), point(1, kRed, 0.1f)};
  EXPECT_THROW(TransferFunction{d}, InputError);
  d.points = {point(0, kRed, 0.1f), point(0, kRed, 0.2f)};
  EXPECT_THROW(TransferFunction{d}, InputError);
  d.points = {point(0, kRed, 0.1f), point(std::nan(""), kRed, 0.2f)};
  EXPECT_THROW(TransferFunction{d}, InputError);
}

TEST(TransferFunction, NonPositiveUnitLengthThrows) {
  TransferFunctionDesc d = threePointDesc();
  for (double u : {0.0, -0.0, -1.0, std::nan(""), kInf}) {
    d.unitLength = u;
    EXPECT_THROW(TransferFunction{d}, InputError) << u;
  }
}

TEST(TransferFunction, TableSizeBelowTwoThrows) {
  TransferFunctionDesc d = threePointDesc();
  for (int n : {1, 0, -5}) {
    d.tableSize = n;
    EXPECT_THROW(TransferFunction{d}, InputError) << n;
  }
  d.tableSize = 2;
  EXPECT_NO_THROW(TransferFunction{d});
}

TEST(TransferFunction, NonPositiveIsoThicknessThrows) {
  TransferFunctionDesc d = threePointDesc();
  for (double r : {0.0, -1.0, std::nan("")}) {
    d.isoContours = {iso(1.0, kRed, 0.5f, r)};
    EXPECT_THROW(TransferFunction{d}, InputError) << r;
  }
}

TEST(TransferFunction, AnyOpacity) {
  TransferFunctionDesc d;
  d.points = {point(0, kRed, 0.0f), point(1, kRed, 0.0f)};
  EXPECT_FALSE(TransferFunction(d).anyOpacity());
  d.points[1].opacity = 0.01f;
  EXPECT_TRUE(TransferFunction(d).anyOpacity());
  d.points[1].opacity = 0.0f;
  d.isoContours = {iso(0.5, kRed, 0.0f, 1.0)};
  EXPECT_FALSE(TransferFunction(d).anyOpacity());
  d.isoContours = {iso(0.5, kRed, 0.2f, 1.0)};
  EXPECT_TRUE(TransferFunction(d).anyOpacity());
  EXPECT_TRUE(TransferFunction(d).hasIsoContours());
}

// The visible hull (the brick sampler's cell test): every value that gets sigma > 0 from the
// table, or alpha > 0 from the step's table, lies in it; it is within a table entry of the
// visible values; everything with iso contours, nothing without opacity.
TEST(TransferFunction, VisibleHullHoldsEveryValueWithOpacityAndLittleElse) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> uni(0, 1);
  struct Case {
    TransferFunctionDesc desc;
    double visibleLo, visibleHi;  // the values with opacity > 0, as the points give them
  };
  std::vector<Case> cases;
  const auto add = [&](std::vector<TfControlPoint> pts, int table, double lo, double hi) {
    TransferFunctionDesc d;
    d.points = std::move(pts);
    d.tableSize = table;
    d.unitLength = 0.5;
    cases.push_back({d, lo, hi});
  };
  add({point(0, kRed, 0), point(0.3, kRed, 0), point(1, kRed, 0.5f)}, 1024, 0.3, kInf);  // a threshold
  add({point(-2, kRed, 0), point(-1, kRed, 0.2f), point(3, kRed, 0)}, 37, -2, 3);        // a band
  add({point(0, kRed, 0.1f), point(1, kRed, 0.1f)}, 5, -kInf, kInf);                     // all of it
  add({point(10, kRed, 0), point(10.5, kRed, 1.0f), point(11, kRed, 0)}, 300, 10, 11);   // opacity 1
  add({point(1e6, kRed, 0), point(1e6 + 1, kRed, 0.3f)}, 64, 1e6, kInf);                 // far values
  for (int r = 0; r < 6; ++r) {  // random bands on random tables
    const double a = uni(rng) * 4 - 2, b = a + 0.01 + uni(rng) * 2, c = b + uni(rng), e = c + 0.01 + uni(rng);
    add({point(a, kRed, 0), point(b, kRed, 0), point(0.5 * (b + c), kRed, float(uni(rng))), point(c, kRed, 0),
         point(e, kRed, 0)},
        2 + int(uni(rng) * 2000), b, c);
  }
  for (const Case& c : cases) {
    const TransferFunction tf(c.desc);
    const TransferFunction::ValueHull hull = tf.visibleHull();
    const StepOpacity step(tf, 0.37);
    const double v0 = c.desc.points.front().value, v1 = c.desc.points.back().value;
    const double entry = (v1 - v0) / (c.desc.tableSize - 1);
    // Values densely over the range and past it, and a few ulps around every table entry.
    std::vector<float> values;
    for (int i = 0; i <= 20000; ++i)
      values.push_back(float(v0 - entry + (v1 - v0 + 2 * entry) * i / 20000.0));
    for (int i = 0; i < c.desc.tableSize; ++i) {
      float v = float(v0 + entry * i);
      for (int k = 0; k < 4; ++k) v = std::nextafter(v, -kInfF);
      for (int k = 0; k < 9; ++k, v = std::nextafter(v, kInfF)) values.push_back(v);
    }
    for (const float v : values) {
      if (tf.lookup(v).sigma > 0 || step.sample(v, 0.37).alpha > 0) {
        EXPECT_LE(hull.lo, v) << "table " << c.desc.tableSize << " value " << v;
        EXPECT_GE(hull.hi, v) << "table " << c.desc.tableSize << " value " << v;
      }
    }
    // Within an entry (and the margin) of the visible values: the hull skips what it can.
    const double slack = entry * 1.001 + 1e-5 * std::abs(c.visibleLo);
    if (std::isinf(c.visibleLo))
      EXPECT_EQ(hull.lo, -kInfF);
    else
      EXPECT_GE(double(hull.lo), c.visibleLo - slack);
    if (std::isinf(c.visibleHi))
      EXPECT_EQ(hull.hi, kInfF);
    else
      EXPECT_LE(double(hull.hi), c.visibleHi + entry * 1.001 + 1e-5 * std::abs(c.visibleHi));
  }
  TransferFunctionDesc none;
  none.points = {point(0, kRed, 0), point(1, kRed, 0)};
  const TransferFunction::ValueHull empty = TransferFunction(none).visibleHull();
  EXPECT_GT(empty.lo, empty.hi);
  none.isoContours = {iso(0.5, kRed, 0.2f, 1.0)};
  const TransferFunction::ValueHull all = TransferFunction(none).visibleHull();
  EXPECT_EQ(all.lo, -kInfF);
  EXPECT_EQ(all.hi, kInfF);
}

// ---------------------------------------------------------------------------------------------
// Levoy iso-contours

/// Transparent table (red), one iso-contour at f_v = 0.5 with alpha_v = 0.5, r = 0.25, unit 2.
TransferFunctionDesc isoDesc(float alphaV = 0.5f) {
  TransferFunctionDesc d;
  d.points = {point(0, kRed, 0.0f), point(1, kRed, 0.0f)};
  d.isoContours = {iso(0.5, kBlue, alphaV, 0.25)};
  d.unitLength = 2.0;
  d.tableSize = 3;
  return d;
}

/// Levoy 1988, written independently: alpha_v (1 - |f_v - f| / (r |grad|)) inside the shell.
double levoyAlpha(double alphaV, double fv, double r, double f, double grad) {
  if (grad == 0) return f == fv ? alphaV : 0.0;
  const double x = std::abs(fv - f) / (r * grad);
  return x <= 1 ? alphaV * (1 - x) : 0.0;
}

TEST(TransferFunctionIso, LinearFalloffInsideTheShell) {
  const TransferFunction tf(isoDesc());
  struct Case {
    float f, grad;
  };
  // r |grad| = 0.125 for grad 0.5; 0.5 for grad 2.
  for (const Case c : {Case{0.5625f, 0.5f}, Case{0.4375f, 0.5f}, Case{0.5f, 0.5f}, Case{0.6f, 2.0f},
                       Case{0.125f, 2.0f}, Case{0.53125f, 0.5f}}) {
    const double a = levoyAlpha(0.5, 0.5, 0.25, double(c.f), double(c.grad));
    ASSERT_GT(a, 0.0);
    const TfSample s = tf.evaluate(c.f, c.grad);
    EXPECT_DOUBLE_EQ(s.sigma, sigmaOf(a, 2.0)) << c.f << " " << c.grad;
    expectRgbNear(s.color, kBlue);
  }
  // Hand-computed: f = 0.5625, |grad| = 0.5: alpha = 0.5 (1 - 0.0625 / 0.125) = 0.25.
  EXPECT_DOUBLE_EQ(tf.evaluate(0.5625f, 0.5f).sigma, -std::log(0.75) / 2.0);
  // At f_v with a non-zero gradient: alpha_v.
  EXPECT_DOUBLE_EQ(tf.evaluate(0.5f, 0.5f).sigma, -std::log(0.5) / 2.0);
}

TEST(TransferFunctionIso, ZeroOutsideTheShell) {
  const TransferFunction tf(isoDesc());
  // Beyond r |grad| = 0.125 and exactly at the shell boundary (alpha = 0).
  for (float f : {0.625f, 0.375f, 0.7f, 0.0f, 1.0f}) {
    const TfSample s = tf.evaluate(f, 0.5f);
    EXPECT_EQ(s.sigma, 0.0) << f;
    EXPECT_EQ(s.color, kRed) << f;  // the table's colour
  }
  // The table lookup alone never sees the iso-contour.
  EXPECT_EQ(tf.lookup(0.5f).sigma, 0.0);
}

TEST(TransferFunctionIso, ZeroGradientOnlyExactlyAtIsoValue) {
  const TransferFunction tf(isoDesc());
  const TfSample at = tf.evaluate(0.5f, 0.0f);
  EXPECT_DOUBLE_EQ(at.sigma, sigmaOf(0.5, 2.0));
  expectRgbNear(at.color, kBlue);
  for (float f : {std::nextafter(0.5f, 1.0f), std::nextafter(0.5f, 0.0f), 0.51f}) {
    EXPECT_EQ(tf.evaluate(f, 0.0f).sigma, 0.0) << f;
  }
}

TEST(TransferFunctionIso, ColourIsSigmaWeightedMixWithTable) {
  TransferFunctionDesc d = isoDesc();
  d.points = {point(0, kRed, 0.5f), point(1, kRed, 0.5f)};
  const TransferFunction tf(d);
  const double sTable = sigmaOf(0.5, 2.0), sIso = sigmaOf(0.25, 2.0);
  const TfSample s = tf.evaluate(0.5625f, 0.5f);
  EXPECT_DOUBLE_EQ(s.sigma, sTable + sIso);
  // Combined opacity over one unit length: 1 - (1 - 0.5)(1 - 0.25).
  EXPECT_NEAR(1 - std::exp(-s.sigma * 2.0), 1 - 0.5 * 0.75, 1e-12);
  const double wr = sTable / (sTable + sIso), wb = sIso / (sTable + sIso);
  expectRgbNear(s.color, Rgb{float(wr), 0, float(wb)});

  // Two overlapping iso-contours and the table.
  d.isoContours.push_back(iso(0.6, kGreen, 0.8f, 1.0));
  const TransferFunction tf2(d);
  const double a2 = levoyAlpha(double(0.8f), 0.6, 1.0, double(0.5625f), 0.5);
  const double s2 = sigmaOf(a2, 2.0);
  const TfSample m = tf2.evaluate(0.5625f, 0.5f);
  const double sum = sTable + sIso + s2;
  EXPECT_NEAR(m.sigma, sum, 1e-12 * sum);
  expectRgbNear(m.color, Rgb{float(sTable / sum), float(s2 / sum), float(sIso / sum)});
}

TEST(TransferFunctionIso, OpaqueIsoContourIsInfiniteWithoutNaN) {
  const TransferFunction tf(isoDesc(1.0f));
  for (float g : {0.5f, 0.0f, 1e-30f, 1e30f}) {
    const TfSample s = tf.evaluate(0.5f, g);
    EXPECT_EQ(s.sigma, kInf) << g;
    EXPECT_EQ(s.color, kBlue) << g;
  }
  // Next to f_v the opacity is just below 1: finite, large, not NaN.
  const TfSample near = tf.evaluate(0.5001f, 0.5f);
  EXPECT_TRUE(std::isfinite(near.sigma));
  EXPECT_DOUBLE_EQ(near.sigma, sigmaOf(levoyAlpha(1.0, 0.5, 0.25, double(0.5001f), 0.5), 2.0));
  EXPECT_TRUE(finiteRgb(near.color));

  // Opaque iso over an opaque table entry: still +inf, colour is the mean of the opaque ones.
  TransferFunctionDesc d = isoDesc(1.0f);
  d.points = {point(0, kRed, 1.0f), point(1, kRed, 1.0f)};
  const TfSample both = TransferFunction(d).evaluate(0.5f, 0.5f);
  EXPECT_EQ(both.sigma, kInf);
  expectRgbNear(both.color, Rgb{0.5f, 0, 0.5f});
  // Opaque table with a finite iso contribution: +inf with the table colour.
  d.isoContours[0].opacity = 0.5f;
  const TfSample table = TransferFunction(d).evaluate(0.5f, 0.5f);
  EXPECT_EQ(table.sigma, kInf);
  EXPECT_EQ(table.color, kRed);
}

TEST(TransferFunctionIso, IsoOpacityIsClampedBeforeFalloff) {
  // alpha_v = 1.5 acts as 1: halfway through the shell alpha is 0.5, not 1.5 * 0.5 = 0.75.
  const TransferFunction tf(isoDesc(1.5f));
  EXPECT_EQ(tf.evaluate(0.5f, 0.5f).sigma, kInf);
  EXPECT_DOUBLE_EQ(tf.evaluate(0.5625f, 0.5f).sigma, sigmaOf(0.5, 2.0));
}

TEST(TransferFunctionIso, DenormalValuesGiveTheTableColourNotInfinity) {
  // The booth scene of issue 9: its dust field decays to float denormals (down to 1.4e-45), so
  // the table's sigma there is ~1e-46, and the extinction-weighted mix divided by it in float
  // (1 / 1e-46 overflows) gave RGB = inf with A = 0; an iso contour of opacity 0 is enough.
  TransferFunctionDesc d;
  d.points = {point(0, Rgb{0.9f, 0.8f, 0.7f}, 0.0f), point(1, Rgb{0.9f, 0.8f, 0.7f}, 0.3f)};
  for (const float isoOpacity : {0.0f, 0.5f}) {
    d.isoContours = {iso(0.4, kBlue, isoOpacity, 1.0)};
    const TransferFunction tf(d);
    for (const float v : {std::numeric_limits<float>::denorm_min(), 8.4e-45f, 1e-40f, 1e-38f, 1e-30f}) {
      for (const float g : {0.0f, 1e-30f, 1.0f}) {
        if (isoOpacity > 0 && g == 1.0f) continue;  // inside the shell: the iso colour mixes in
        const TfSample s = tf.evaluate(v, g);
        EXPECT_GT(s.sigma, 0.0) << v;
        EXPECT_TRUE(std::isfinite(s.sigma)) << v;
        ASSERT_TRUE(finiteRgb(s.color)) << "value " << v << " gradient " << g;
        expectRgbNear(s.color, Rgb{0.9f, 0.8f, 0.7f});
      }
    }
  }
  // Two contributions both tiny: still their sigma-weighted mix.
  d.points = {point(0, kRed, 0.0f), point(1, kRed, 0.3f)};
  d.isoContours = {iso(0.0, kBlue, 1e-30f, 1.0)};
  const TfSample mix = TransferFunction(d).evaluate(1e-44f, 1.0f);
  const double sTable = double(TransferFunction(d).lookup(1e-44f).sigma);
  const double sIso = -std::log1p(-double(1e-30f) * (1 - double(1e-44f)));  // unit length 1
  ASSERT_TRUE(finiteRgb(mix.color));
  expectRgbNear(mix.color, Rgb{float(sTable / (sTable + sIso)), 0, float(sIso / (sTable + sIso))}, 1e-5f);
}

}  // namespace
}  // namespace voxsurf
