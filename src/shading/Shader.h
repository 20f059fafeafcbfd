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

#include "base/Color.h"
#include "base/Vec3.h"
#include "shading/Lighting.h"
#include "shading/Material.h"

namespace voxsurf {

class Shader {
 public:
  explicit Shader(const Lighting& lighting) : m_lighting(lighting) {}

  /// sum_j [Kd (N . L_j) I_j + Ks (R_j . V)^n I_j] with N, V unit (N already facing V).
  Rgb lightSum(const Vec3f& n, const Vec3f& v, float kd, float ks, float shininess) const;
  /// The two-sided, sign-free form used for volume samples: |N . L| and R = 2 (N . L) N - L.
  Rgb lightSumTwoSided(const Vec3f& n, const Vec3f& v, float kd, float ks, float shininess) const;
  /// 1 / (k1 + k2 t), at most 1e30: with k1 = 0 a point at t ~ 1e-39 from the eye would
  /// otherwise get an infinite factor (and 0 * inf = NaN in an unlit channel).
  float depthCue(double t) const {
    const double d = m_lighting.depthCueK1 + m_lighting.depthCueK2 * (t > 0 ? t : 0.0);
    return d > 0 ? float(std::min(1.0 / d, 1e30)) : 1.0f;
  }

  /// Eq. (1): C = c Ke + c / (k1 + k2 t) * lightSum. `gradient` need not be normalised; a zero
  /// or non-finite gradient (flat data, no direction) gives emission only, C = c Ke.
  Rgb shadeVolume(const Rgb& c, const Vec3f& gradient, const Vec3f& viewDir, double t,
                  const VolumeShading& vs) const;
  /// Eq. (4) with the surface colour c (material, face or colour-mapped).
  Rgb shadeSurface(const Rgb& c, const Vec3f& normal, const Vec3f& viewDir, double t,
                   const Material& m) const;
  /// Eq. (5): alpha = 1 - Kt, Kt = Kt0 - (Kt0 - Kt1) (1 - |N . V|)^p; 1 for opaque materials.
  static float surfaceAlpha(const Material& m, const Vec3f& normal, const Vec3f& viewDir);

 private:
  Lighting m_lighting;
};

}  // namespace voxsurf
