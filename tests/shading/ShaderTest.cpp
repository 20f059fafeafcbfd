// Shader: eq. (1) volume samples, eq. (4) surface hits, eq. (5) translucent opacity, depth cue,
// headlight. Expected values are computed here in double precision from the paper's formulas
// (docs/algorithm.md) with the conventions of Shader.h; the shader computes in float, hence 1e-6 relative.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "shading/Shader.h"

namespace voxsurf {
namespace {

struct D3 {
  double x, y, z;
};
double dotD(const D3& a, const D3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 unitD(const D3& a) {
  const double l = std::sqrt(dotD(a, a));
  return {a.x / l, a.y / l, a.z / l};
}
Vec3f toF(const D3& a) { return Vec3f(float(a.x), float(a.y), float(a.z)); }
Vec3 toV(const D3& a) { return Vec3(a.x, a.y, a.z); }

struct DRgb {
  double r, g, b;
};

void expectRgbRel(const Rgb& got, const DRgb& want, double rel = 1e-6) {
  auto tol = [&](double w) { return rel * std::max(std::abs(w), 1e-6); };
  EXPECT_NEAR(got.r, want.r, tol(want.r));
  EXPECT_NEAR(got.g, want.g, tol(want.g));
  EXPECT_NEAR(got.b, want.b, tol(want.b));
}

/// One light's term Kd (N.L) + Ks (R.V)^n with R = 2 (N.L) N - L, or 0 when N.L <= 0.
double phongTerm(const D3& n, const D3& l, const D3& v, double kd, double ks, double shininess) {
  const double nl = dotD(n, l);
  if (nl <= 0) return 0;
  const D3 r{2 * nl * n.x - l.x, 2 * nl * n.y - l.y, 2 * nl * n.z - l.z};
  const double rv = std::max(0.0, dotD(r, v));
  return kd * nl + ks * std::pow(rv, shininess);
}

// The fixture of the hand computation: N = (1, 2, 2)/3, L = (0, 0, 1), V = (0, 0.6, 0.8).
//   N.L = 2/3, R = (4/9, 8/9, -1/9), R.V = (4.8 - 0.8)/9 = 4/9.
const D3 kN{1.0 / 3, 2.0 / 3, 2.0 / 3};
const D3 kL{0, 0, 1};
const D3 kV{0, 0.6, 0.8};
const DRgb kC{0.8, 0.6, 0.4};
const DRgb kI{1.0, 0.5, 0.25};
constexpr double kK1 = 1.0, kK2 = 0.1, kT = 5.0;  // depth cue 1 / 1.5

Lighting oneLight(const D3& l = kL, const DRgb& i = kI) {
  Lighting lit;
  lit.lights.push_back(DirectionalLight{toV(l), Rgb{float(i.r), float(i.g), float(i.b)}});
  lit.depthCueK1 = kK1;
  lit.depthCueK2 = kK2;
  return lit;
}

VolumeShading volumeShading() {
  VolumeShading vs;
  vs.emission = 0.3f;
  vs.diffuse = 0.7f;
  vs.specular = 0.4f;
  vs.shininess = 3.5f;
  return vs;
}

Material material() {
  Material m;
  m.ambient = 0.15f;
  m.diffuse = 0.6f;
  m.specular = 0.5f;
  m.shininess = 2.0f;
  return m;
}

Rgb rgb(const DRgb& c) { return Rgb{float(c.r), float(c.g), float(c.b)}; }

/// C = c Ke + c / (k1 + k2 t) * sum_j I_j term_j, per channel.
DRgb eq1(const DRgb& c, double ke, double cue, const DRgb& lightSum) {
  return {c.r * ke + c.r * cue * lightSum.r, c.g * ke + c.g * cue * lightSum.g,
          c.b * ke + c.b * cue * lightSum.b};
}
DRgb scaled(const DRgb& i, double s) { return {i.r * s, i.g * s, i.b * s}; }

TEST(Shader, HandComputedTermsOfTheFixture) {
  // Guards the numbers the other tests lean on.
  EXPECT_NEAR(dotD(kN, kN), 1.0, 1e-15);
  EXPECT_NEAR(dotD(kV, kV), 1.0, 1e-15);
  EXPECT_NEAR(dotD(kN, kL), 2.0 / 3, 1e-15);
  const double term = phongTerm(kN, kL, kV, 0.7, 0.4, 3.5);
  EXPECT_NEAR(term, 0.7 * 2.0 / 3 + 0.4 * std::pow(4.0 / 9, 3.5), 1e-15);
}

TEST(Shader, VolumeEquation1) {
  const Shader sh(oneLight());
  const VolumeShading vs = volumeShading();
  // Eq. (1) with Ke 0.3, Kd 0.7, Ks 0.4, n 3.5, t 5, k1 1, k2 0.1:
  //   C = c 0.3 + c / 1.5 * I (0.7 * 2/3 + 0.4 (4/9)^3.5)
  const double term = 0.7 * (2.0 / 3) + 0.4 * std::pow(4.0 / 9, 3.5);
  const DRgb want = eq1(kC, 0.3, 1.0 / 1.5, scaled(kI, term));
  // The gradient need not be unit length.
  const Vec3f grad = toF(kN) * 7.5f;
  expectRgbRel(sh.shadeVolume(rgb(kC), grad, toF(kV), kT, vs), want);
  expectRgbRel(sh.shadeVolume(rgb(kC), toF(kN), toF(kV), kT, vs), want);
}

TEST(Shader, SurfaceEquation4) {
  const Shader sh(oneLight());
  const Material m = material();
  // Eq. (4) with Ka 0.15, Kd 0.6, Ks 0.5, n 2: C = c Ka + c / 1.5 * I (0.6 * 2/3 + 0.5 (4/9)^2)
  const double term = 0.6 * (2.0 / 3) + 0.5 * (16.0 / 81);
  const DRgb want = eq1(kC, 0.15, 1.0 / 1.5, scaled(kI, term));
  expectRgbRel(sh.shadeSurface(rgb(kC), toF(kN), toF(kV), kT, m), want);
}

TEST(Shader, LightSumOfSeveralLights) {
  // Three lights: the fixture light, one behind the surface (N.L < 0: nothing, not even
  // specular) and one with R.V < 0 (diffuse only).
  const D3 lBack = unitD({0.2, -1, -0.5});
  // Nearly tangent to the surface on V's side: L = unit(T + 0.1 N), T the unit tangent part of V.
  const double nv = dotD(kN, kV);
  const D3 tV = unitD({kV.x - nv * kN.x, kV.y - nv * kN.y, kV.z - nv * kN.z});
  const D3 lSide = unitD({tV.x + 0.1 * kN.x, tV.y + 0.1 * kN.y, tV.z + 0.1 * kN.z});
  ASSERT_LT(dotD(kN, lBack), 0);
  ASSERT_GT(dotD(kN, lSide), 0);
  Lighting lit = oneLight();
  lit.lights.push_back(DirectionalLight{toV(lBack), Rgb{5, 5, 5}});
  lit.lights.push_back(DirectionalLight{toV(lSide), Rgb{0.5f, 1, 2}});
  const Shader sh(lit);
  const double t0 = phongTerm(kN, kL, kV, 0.7, 0.4, 3.5);
  const double t2 = phongTerm(kN, lSide, kV, 0.7, 0.4, 3.5);
  const D3 rSide{2 * dotD(kN, lSide) * kN.x - lSide.x, 2 * dotD(kN, lSide) * kN.y - lSide.y,
                 2 * dotD(kN, lSide) * kN.z - lSide.z};
  ASSERT_LT(dotD(rSide, kV), 0);
  EXPECT_NEAR(t2, 0.7 * dotD(kN, lSide), 1e-15);
  const DRgb want{kI.r * t0 + 0.5 * t2, kI.g * t0 + 1 * t2, kI.b * t0 + 2 * t2};
  expectRgbRel(sh.lightSum(toF(kN), toF(kV), 0.7f, 0.4f, 3.5f), want);
}

TEST(Shader, NormalIsFlippedToFaceTheViewer) {
  const Shader sh(oneLight());
  const VolumeShading vs = volumeShading();
  const Material m = material();
  const Vec3f v = toF(kV);
  EXPECT_EQ(sh.shadeVolume(rgb(kC), -toF(kN) * 3.0f, v, kT, vs),
            sh.shadeVolume(rgb(kC), toF(kN) * 3.0f, v, kT, vs));
  EXPECT_EQ(sh.shadeSurface(rgb(kC), -toF(kN), v, kT, m), sh.shadeSurface(rgb(kC), toF(kN), v, kT, m));
  // And the result is the lit one, not emission only.
  const double term = 0.6 * (2.0 / 3) + 0.5 * (16.0 / 81);
  expectRgbRel(sh.shadeSurface(rgb(kC), -toF(kN), v, kT, m), eq1(kC, 0.15, 1.0 / 1.5, scaled(kI, term)));
}

TEST(Shader, LightBehindTheSurfaceContributesNothing) {
  // N = (0, 0, 1) faces V = (0, 0, 1); the light is at or below the horizon.
  const Vec3f n{0, 0, 1}, v{0, 0, 1};
  const Material m = material();
  for (const D3 l : {D3{1, 0, 0}, D3{0, 0, -1}, unitD({1, 0, -0.01}), unitD({-0.3, 0.2, -1})}) {
    const Shader sh(oneLight(l));
    EXPECT_EQ(sh.lightSum(n, v, 0.7f, 0.9f, 1.0f), Rgb{}) << l.x << " " << l.y << " " << l.z;
    expectRgbRel(sh.shadeSurface(rgb(kC), n, v, kT, m), scaled(DRgb{kC.r, kC.g, kC.b}, 0.15));
  }
  // A light just above the horizon contributes.
  const Shader up(oneLight(unitD({1, 0, 0.05})));
  EXPECT_GT(up.lightSum(n, v, 0.7f, 0.0f, 1.0f).r, 0.0f);
}

TEST(Shader, SpecularPeaksWhenReflectionEqualsView) {
  // N = (0, 0, 1), L = (0.6, 0, 0.8) -> R = (-0.6, 0, 0.8) = V: (R.V)^n = 1.
  const Vec3f n{0, 0, 1}, v{-0.6f, 0, 0.8f};
  const Shader sh(oneLight(D3{0.6, 0, 0.8}, DRgb{1, 1, 1}));
  const float ks = 0.5f, shininess = 4.0f;
  const Rgb peak = sh.lightSum(n, v, 0.0f, ks, shininess);
  expectRgbRel(peak, DRgb{0.5, 0.5, 0.5});
  // Any other view direction gives less; check it against the formula.
  for (double ang : {0.01, 0.1, -0.2, 0.5}) {
    const D3 vd{-std::sin(0.6435011087932844 + ang), 0, std::cos(0.6435011087932844 + ang)};
    const Rgb s = sh.lightSum(n, toF(vd), 0.0f, ks, shininess);
    EXPECT_LT(s.r, peak.r) << ang;
    const double want = phongTerm({0, 0, 1}, {0.6, 0, 0.8}, vd, 0.0, 0.5, 4.0);
    expectRgbRel(s, DRgb{want, want, want}, 1e-5);
  }
}

TEST(Shader, HeadlightAddsALightAlongTheView) {
  // N = (0, 0.6, 0.8), V = (0, 0, 1): N.V = 0.8, R = 2 (0.8) N - V = (0, 0.96, 0.28), R.V = 0.28.
  const Vec3f n{0, 0.6f, 0.8f}, v{0, 0, 1};
  Lighting lit;
  lit.headlight = true;
  lit.headlightIntensity = Rgb{0.5f, 1.0f, 2.0f};
  lit.depthCueK1 = 2.0;
  lit.depthCueK2 = 0.5;
  const Shader sh(lit);
  const double term = 0.6 * 0.8 + 0.5 * std::pow(0.28, 2.0);
  expectRgbRel(sh.lightSum(n, v, 0.6f, 0.5f, 2.0f), DRgb{0.5 * term, 1.0 * term, 2.0 * term});
  // Through eq. (4) at t = 4: 1 / (2 + 0.5 * 4) = 1/4.
  const DRgb want = eq1(kC, 0.15, 0.25, DRgb{0.5 * term, term, 2 * term});
  expectRgbRel(sh.shadeSurface(rgb(kC), n, v, 4.0, material()), want);

  // Headlight plus a directional light: the sum of both.
  Lighting both = oneLight();
  both.headlight = true;
  both.headlightIntensity = Rgb{0.5f, 1.0f, 2.0f};
  const Shader sh2(both);
  const double tl = phongTerm(kN, kL, kV, 0.7, 0.4, 3.5), th = phongTerm(kN, kV, kV, 0.7, 0.4, 3.5);
  expectRgbRel(sh2.lightSum(toF(kN), toF(kV), 0.7f, 0.4f, 3.5f),
               DRgb{kI.r * tl + 0.5 * th, kI.g * tl + 1.0 * th, kI.b * tl + 2.0 * th});

  // Without the headlight and without lights: emission only.
  lit.headlight = false;
  const Shader dark(lit);
  EXPECT_EQ(dark.lightSum(n, v, 0.6f, 0.5f, 2.0f), Rgb{});
}

TEST(Shader, DepthCue) {
  Lighting lit;
  lit.depthCueK1 = 1.0;
  lit.depthCueK2 = 0.1;
  const Shader sh(lit);
  EXPECT_FLOAT_EQ(sh.depthCue(0.0), 1.0f);
  EXPECT_FLOAT_EQ(sh.depthCue(5.0), float(1.0 / 1.5));
  EXPECT_FLOAT_EQ(sh.depthCue(40.0), 0.2f);
  lit.depthCueK1 = 2.0;
  lit.depthCueK2 = 0.5;
  const Shader sh2(lit);
  EXPECT_FLOAT_EQ(sh2.depthCue(4.0), 0.25f);
  EXPECT_FLOAT_EQ(sh2.depthCue(0.0), 0.5f);
  lit.depthCueK1 = 1.0;
  lit.depthCueK2 = 0.0;
  EXPECT_FLOAT_EQ(Shader(lit).depthCue(1e6), 1.0f);

  // The cue scales only the lit part, not emission: compare two distances.
  const Shader a(oneLight());
  const VolumeShading vs = volumeShading();
  const double term = 0.7 * (2.0 / 3) + 0.4 * std::pow(4.0 / 9, 3.5);
  for (double t : {0.0, 2.0, 30.0}) {
    const double cue = 1.0 / (kK1 + kK2 * t);
    expectRgbRel(a.shadeVolume(rgb(kC), toF(kN), toF(kV), t, vs), eq1(kC, 0.3, cue, scaled(kI, term)));
  }
}

TEST(Shader, ZeroGradientGivesEmissionOnly) {
  const Shader sh(oneLight());
  const VolumeShading vs = volumeShading();
  const DRgb want = scaled(kC, 0.3);
  expectRgbRel(sh.shadeVolume(rgb(kC), Vec3f{0, 0, 0}, toF(kV), kT, vs), want);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  expectRgbRel(sh.shadeVolume(rgb(kC), Vec3f{nan, 0, 0}, toF(kV), kT, vs), want);
  expectRgbRel(sh.shadeVolume(rgb(kC), Vec3f{inf, 0, 0}, toF(kV), kT, vs), want);
  // Shading disabled: the table colour as is.
  VolumeShading off = vs;
  off.enabled = false;
  EXPECT_EQ(sh.shadeVolume(rgb(kC), toF(kN), toF(kV), kT, off), rgb(kC));
}

TEST(Shader, TinyAndHugeGradientsShadeLikeTheirDirection) {
  // In float, |g|^2 of a gradient near 1e-22 is a denormal with few significant bits: the
  // "unit" normal came out ~7% long and a shininess of 1000 turned (R.V)^n into inf. Near 1e20,
  // |g|^2 overflowed and the sample lost its lighting. The direction is what matters.
  const Shader sh(oneLight());
  VolumeShading vs = volumeShading();
  vs.shininess = 1000.0f;
  const Vec3f view = toF(kL);  // R = L = V for N = L: the specular peak
  const Rgb unit = sh.shadeVolume(rgb(kC), toF(kL), view, kT, vs);
  for (const float scale : {1e-22f, 3e-23f, 1e-30f, 1e20f, 1e30f}) {
    const Rgb c = sh.shadeVolume(rgb(kC), toF(kL) * scale, view, kT, vs);
    ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b)) << scale;
    expectRgbRel(c, DRgb{unit.r, unit.g, unit.b}, 1e-5);
  }
}

TEST(Shader, DepthCueNearTheEyeStaysFinite) {
  // k1 = 0: 1 / (k2 t) for a point next to the eye would overflow float.
  Lighting lit = oneLight();
  lit.depthCueK1 = 0.0;
  lit.depthCueK2 = 1.0;
  const Shader sh(lit);
  for (const double t : {1e-300, 1e-40, 0.0}) {
    EXPECT_TRUE(std::isfinite(sh.depthCue(t))) << t;
    const Rgb c = sh.shadeSurface(rgb(kC), toF(kN), toF(kV), t, material());
    EXPECT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b)) << t;
  }
  EXPECT_FLOAT_EQ(sh.depthCue(4.0), 0.25f);
}

// ---------------------------------------------------------------------------------------------
// Eq. (5): alpha = 1 - Kt, Kt = Kt0 - (Kt0 - Kt1) (1 - N.V)^p

Material translucent(float kt0, float kt1, float p) {
  Material m;
  m.translucent = true;
  m.kt0 = kt0;
  m.kt1 = kt1;
  m.ktPower = p;
  return m;
}

double eq5Alpha(double kt0, double kt1, double p, double nv) {
  return 1.0 - (kt0 - (kt0 - kt1) * std::pow(1.0 - nv, p));
}

TEST(ShaderEq5, FaceOnIsOneMinusKt0) {
  const Material m = translucent(0.7f, 0.1f, 2.0f);
  const Vec3f v{0, 0, 1};
  EXPECT_NEAR(Shader::surfaceAlpha(m, Vec3f{0, 0, 1}, v), 1.0 - double(0.7f), 1e-7);
  EXPECT_NEAR(Shader::surfaceAlpha(m, Vec3f{0, 0, -1}, v), 1.0 - double(0.7f), 1e-7);  // two-sided
}

TEST(ShaderEq5, GrazingIsOneMinusKt1) {
  const Material m = translucent(0.7f, 0.1f, 2.0f);
  EXPECT_NEAR(Shader::surfaceAlpha(m, Vec3f{1, 0, 0}, Vec3f{0, 0, 1}), 1.0 - double(0.1f), 1e-7);
  EXPECT_NEAR(Shader::surfaceAlpha(m, Vec3f{0, -1, 0}, Vec3f{0, 0, 1}), 1.0 - double(0.1f), 1e-7);
}

TEST(ShaderEq5, IntermediateAngleUsesExponent) {
  // N.V = 0.6: p = 2 -> Kt = 0.7 - 0.6 * 0.16 = 0.604; p = 3 -> 0.7 - 0.6 * 0.064 = 0.6616.
  const Vec3f n{0, 0.8f, 0.6f}, v{0, 0, 1};
  EXPECT_NEAR(Shader::surfaceAlpha(translucent(0.7f, 0.1f, 2.0f), n, v), 1 - 0.604, 1e-6);
  EXPECT_NEAR(Shader::surfaceAlpha(translucent(0.7f, 0.1f, 3.0f), n, v), 1 - 0.6616, 1e-6);
  EXPECT_NEAR(Shader::surfaceAlpha(translucent(0.7f, 0.1f, 3.0f), -n, v), 1 - 0.6616, 1e-6);
  // General: a sweep of angles and exponents against the formula.
  for (double p : {0.5, 1.0, 2.0, 5.0}) {
    for (double ang : {0.1, 0.5, 1.0, 1.4}) {
      const D3 nd{0, std::sin(ang), std::cos(ang)};
      const Material m = translucent(0.9f, 0.2f, float(p));
      const double want = eq5Alpha(double(0.9f), double(0.2f), p, std::cos(ang));
      EXPECT_NEAR(Shader::surfaceAlpha(m, toF(nd), v), want, 1e-6 * std::max(1.0, want)) << p << " " << ang;
    }
  }
}

TEST(ShaderEq5, OpaqueMaterialIsExactlyOne) {
  Material m;
  m.translucent = false;
  m.kt0 = 0.7f;
  m.kt1 = 0.1f;
  for (const Vec3f n : {Vec3f{0, 0, 1}, Vec3f{1, 0, 0}, Vec3f{0, 0.8f, 0.6f}, Vec3f{0, 0, -1}})
    EXPECT_EQ(Shader::surfaceAlpha(m, n, Vec3f{0, 0, 1}), 1.0f);
}

}  // namespace
}  // namespace voxsurf

namespace voxsurf {
namespace {

// Regression (found by the step-ladder benchmark): flipping the volume gradient towards the
// viewer made eq. (1) jump where N . V changes sign, and the booth's lit iso-shells converged
// at first order only. Volume lighting is two-sided and continuous in N instead.
TEST(Shader, VolumeLightingIsTwoSidedAndContinuousInTheGradient) {
  Lighting lighting;
  lighting.lights = {{normalize(Vec3{0.3, -0.4, 1.0}), {1, 1, 1}}};
  const Shader sh(lighting);
  VolumeShading vs;
  vs.emission = 0.1f;
  vs.diffuse = 0.6f;
  vs.specular = 0.3f;
  vs.shininess = 8.0f;
  const Rgb c{1.0f, 0.5f, 0.25f};
  const Vec3f v{0, 0, 1};
  const Vec3f l(normalize(Vec3{0.3, -0.4, 1.0}));
  // Light behind the sample's gradient: diffuse is Kd |N . L| I (plus the sign-free specular).
  const Vec3f n(normalize(Vec3{0.2, 0.1, -1.0}));
  const float nl = dot(n, l);
  ASSERT_LT(nl, 0);
  const Vec3f r = n * (2 * nl) - l;
  const float spec = 0.3f * std::pow(std::max(0.0f, dot(r, v)), 8.0f);
  const Rgb got = sh.shadeVolume(c, n, v, 0.0, vs);
  EXPECT_NEAR(got.r, 1.0f * 0.1f + 1.0f * (0.6f * std::abs(nl) + spec), 1e-6);
  // Continuous across N . V = 0: gradients just either side of the silhouette shade alike.
  for (double eps : {1e-3, 1e-5}) {
    const Vec3f a(normalize(Vec3{1.0, 0.2, eps})), b(normalize(Vec3{1.0, 0.2, -eps}));
    const Rgb ga = sh.shadeVolume(c, a, v, 0.0, vs), gb = sh.shadeVolume(c, b, v, 0.0, vs);
    EXPECT_NEAR(ga.r, gb.r, 10 * eps) << eps;
    EXPECT_NEAR(ga.g, gb.g, 10 * eps) << eps;
  }
}

}  // namespace
}  // namespace voxsurf
