#include "shading/Shader.h"

#include <algorithm>
#include <cmath>

namespace voxsurf {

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
