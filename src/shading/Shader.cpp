#include "shading/Shader.h"

#include <algorithm>
#include <cmath>

namespace voxsurf {

namespace {
// x^n for x in [0, 1]: by repeated squaring when n is a whole number up to 256 (the usual Phong
// exponents; about 8 multiplies instead of powf's log and exp, equal to within a few ulp), else
// std::pow. 0^0 = 1, as std::pow gives it.
inline float specularPower(float x, float n) {
  if (n >= 0 && n <= 256 && n == float(int(n))) {
    unsigned e = unsigned(n);
    float result = 1.0f, base = x;
    while (e) {
      if (e & 1u) result *= base;
      base *= base;
      e >>= 1u;
    }
    return result;
  }
  return std::pow(x, n);
}
}  // namespace

Rgb Shader::lightSum(const Vec3f& n, const Vec3f& v, float kd, float ks, float shininess) const {
  Rgb sum;
  auto addLight = [&](const Vec3f& l, const Rgb& intensity) {
    const float nl = dot(n, l);
    if (nl <= 0) return;
    const Vec3f r = n * (2.0f * nl) - l;  // reflection of L about N
    const float rv = std::max(0.0f, dot(r, v));
    const float spec = ks > 0 ? ks * specularPower(rv, shininess) : 0.0f;
    sum += intensity * (kd * nl + spec);
  };
  for (const auto& light : m_lighting.lights) addLight(Vec3f(light.toLight), light.intensity);
  if (m_lighting.headlight) addLight(v, m_lighting.headlightIntensity);
  return sum;
}

Rgb Shader::lightSumTwoSided(const Vec3f& n, const Vec3f& v, float kd, float ks, float shininess) const {
  Rgb sum;
  auto addLight = [&](const Vec3f& l, const Rgb& intensity) {
    const float nl = dot(n, l);
    const Vec3f r = n * (2.0f * nl) - l;  // reflection of L about the line of N: even in N
    const float rv = std::max(0.0f, dot(r, v));
    const float spec = ks > 0 ? ks * specularPower(rv, shininess) : 0.0f;
    sum += intensity * (kd * std::abs(nl) + spec);
  };
  for (const auto& light : m_lighting.lights) addLight(Vec3f(light.toLight), light.intensity);
  if (m_lighting.headlight) addLight(v, m_lighting.headlightIntensity);
  return sum;
}

Rgb Shader::shadeVolume(const Rgb& c, const Vec3f& gradient, const Vec3f& viewDir, double t,
                        const VolumeShading& vs) const {
  if (!vs.enabled) return c;
  Rgb C = c * vs.emission;
  // Normalised in double: in float, |g|^2 of a gradient near 1e-22 is a denormal with few bits
  // (a "unit" normal of length 1.2, whose specular power overflows) and 1/|g| can overflow.
  // No direction (zero, or a non-finite component): emission only, the documented fallback.
  const Vec3 g(gradient);
  const double len = length(g);
  if (len > 0 && std::isfinite(len)) {
    const Vec3f n(g / len);
    C += c * lightSumTwoSided(n, viewDir, vs.diffuse, vs.specular, vs.shininess) * depthCue(t);
  }
  return C;
}

Rgb Shader::shadeSurface(const Rgb& c, const Vec3f& normal, const Vec3f& viewDir, double t,
                         const Material& m) const {
  Vec3f n = normal;
  if (dot(n, viewDir) < 0) n = -n;
  return c * m.ambient + c * lightSum(n, viewDir, m.diffuse, m.specular, m.shininess) * depthCue(t);
}

float Shader::surfaceAlpha(const Material& m, const Vec3f& normal, const Vec3f& viewDir) {
  if (!m.translucent) return 1.0f;
  const float nv = std::min(1.0f, std::abs(dot(normal, viewDir)));
  const float kt = m.kt0 - (m.kt0 - m.kt1) * std::pow(1.0f - nv, m.ktPower);
  return std::clamp(1.0f - kt, 0.0f, 1.0f);
}

}  // namespace voxsurf
