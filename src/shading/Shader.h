#pragma once
// Phong shading with depth cueing: eq. (1) for volume samples, eq. (4) for surface hits and
// eq. (5) for translucent surface opacity.
//
// Conventions (documented in docs/algorithm.md):
//  - Surfaces (eq. 4): N is flipped to face the viewer (two-sided surfaces); N . L and R . V
//    are clamped at 0.
//  - Volume samples (eq. 1): the gradient has no preferred sign, so lighting is two-sided and
//    CONTINUOUS in N: |N . L| for the diffuse term, R = 2 (N . L) N - L (even in N) for the
//    specular term. Flipping N towards the viewer instead makes the integrand jump where N . V
//    changes sign, and the volume integral then converges only at first order in the step.
//  - The specular term is multiplied by the colour as eq. (1)/(4) are written in the paper.
//  - t in 1 / (k1 + k2 t) is the world distance from the eye.
#include <algorithm>
#include <cmath>
#include <vector>

#include "base/Color.h"
#include "base/Vec3.h"
#include "shading/Lighting.h"
#include "shading/Material.h"

namespace voxsurf {

/// A Phong exponent n, classified once: x^n for x in [0, 1] by repeated squaring when n is a
/// whole number up to 256 (the usual exponents; about 8 multiplies instead of powf's log and
/// exp, equal to within a few ulp), else std::pow. 0^0 = 1, as std::pow gives it. Built once per
/// render for the volume's exponent: the test of n was ~25 instructions of every shaded sample.
struct SpecularExponent {
  float n = 0;
  bool whole = true;
  unsigned e = 0;
  explicit SpecularExponent(float exponent)
      : n(exponent),
        whole(exponent >= 0 && exponent <= 256 && exponent == float(int(exponent))),
        e(whole ? unsigned(exponent) : 0u) {}
  [[gnu::always_inline]] float power(float x) const {
    if (!whole) return std::pow(x, n);
    float result = 1.0f, base = x;
    for (unsigned k = e; k; k >>= 1u) {
      if (k & 1u) result *= base;
      base *= base;
    }
    return result;
  }
};

class Shader {
 public:
  explicit Shader(const Lighting& lighting) : m_lighting(lighting) {
    for (const DirectionalLight& l : m_lighting.lights)
      m_floatLights.push_back({Vec3f(l.toLight), l.intensity});
    m_cueConstant = m_lighting.depthCueK2 == 0;
    m_cue = depthCueAt(0.0);
  }

  /// x^n for x in [0, 1] (SpecularExponent).
  static float specularPower(float x, float n) { return SpecularExponent(n).power(x); }

  /// sum_j [Kd (N . L_j) I_j + Ks (R_j . V)^n I_j] with N, V unit (N already facing V).
  Rgb lightSum(const Vec3f& n, const Vec3f& v, float kd, float ks, float shininess) const;
  /// The two-sided, sign-free form used for volume samples: |N . L| and R = 2 (N . L) N - L.
  /// Inline, as shadeVolume: once per shaded volume sample (out of line, the two calls and the
  /// light loop's set-up were ~240 instructions a sample, a third of a shaded fog render).
  [[gnu::always_inline]] Rgb lightSumTwoSided(const Vec3f& n, const Vec3f& v, float kd, float ks,
                                              const SpecularExponent& shininess) const {
    Rgb sum;
    const auto addLight = [&](const Vec3f& l, const Rgb& intensity) __attribute__((always_inline)) {
      const float nl = dot(n, l);
      const Vec3f r = n * (2.0f * nl) - l;  // reflection of L about the line of N: even in N
      const float rv = std::max(0.0f, dot(r, v));
      const float spec = ks > 0 ? ks * shininess.power(rv) : 0.0f;
      sum += intensity * (kd * std::abs(nl) + spec);
    };
    for (const FloatLight& light : m_floatLights) addLight(light.toLight, light.intensity);
    if (m_lighting.headlight) addLight(v, m_lighting.headlightIntensity);
    return sum;
  }
  /// 1 / (k1 + k2 t), at most 1e30: with k1 = 0 a point at t ~ 1e-39 from the eye would
  /// otherwise get an infinite factor (and 0 * inf = NaN in an unlit channel).
  /// Without a distance term (k2 = 0, the default) the factor is the same everywhere, and is
  /// computed once: a division a volume sample saved.
  float depthCue(double t) const { return m_cueConstant ? m_cue : depthCueAt(t); }

  /// Eq. (1): C = c Ke + c / (k1 + k2 t) * lightSum. `gradient` need not be normalised; a zero
  /// or non-finite gradient (flat data, no direction) gives emission only, C = c Ke.
  /// `shininess` is SpecularExponent(vs.shininess), made once by the caller.
  [[gnu::always_inline]] Rgb shadeVolume(const Rgb& c, const Vec3f& gradient, const Vec3f& viewDir, double t,
                                         const VolumeShading& vs, const SpecularExponent& shininess) const {
    if (!vs.enabled) return c;
    Rgb C = c * vs.emission;
    // Normalised in double: in float, |g|^2 of a gradient near 1e-22 is a denormal with few
    // bits (a "unit" normal of length 1.2, whose specular power overflows) and 1/|g| can
    // overflow. No direction (zero, or a non-finite component): emission only, the documented
    // fallback.
    // One division and three products rather than three divisions (the divider, not the
    // arithmetic, bounded a shaded sample): n differs from g / len by at most an ulp of the
    // double, before it is rounded to float.
    const Vec3 g(gradient);
    const double len = length(g);
    if (len > 0 && std::isfinite(len)) {
      const Vec3f n(g * (1.0 / len));
      C += c * lightSumTwoSided(n, viewDir, vs.diffuse, vs.specular, shininess) * depthCue(t);
    }
    return C;
  }
  Rgb shadeVolume(const Rgb& c, const Vec3f& gradient, const Vec3f& viewDir, double t,
                  const VolumeShading& vs) const {
    return shadeVolume(c, gradient, viewDir, t, vs, SpecularExponent(vs.shininess));
  }
  /// Eq. (4) with the surface colour c (material, face or colour-mapped).
  Rgb shadeSurface(const Rgb& c, const Vec3f& normal, const Vec3f& viewDir, double t,
                   const Material& m) const;
  /// Eq. (5): alpha = 1 - Kt, Kt = Kt0 - (Kt0 - Kt1) (1 - |N . V|)^p; 1 for opaque materials.
  static float surfaceAlpha(const Material& m, const Vec3f& normal, const Vec3f& viewDir);

 private:
  float depthCueAt(double t) const {
    const double d = m_lighting.depthCueK1 + m_lighting.depthCueK2 * (t > 0 ? t : 0.0);
    return d > 0 ? float(std::min(1.0 / d, 1e30)) : 1.0f;
  }
  struct FloatLight {
    Vec3f toLight;  ///< DirectionalLight::toLight, converted once rather than per sample
    Rgb intensity;
  };
  Lighting m_lighting;
  std::vector<FloatLight> m_floatLights;
  bool m_cueConstant = true;  ///< k2 == 0: depthCue(t) is m_cue for every t
  float m_cue = 1;
};

}  // namespace voxsurf
