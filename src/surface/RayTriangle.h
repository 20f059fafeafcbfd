#pragma once
// Watertight ray/triangle intersection (Woop, Benthin & Wald, JCGT 2013), in double.
// A ray through a shared edge or vertex hits at least one of the triangles sharing it (never
// none); duplicates are merged by HitHistory. The per-ray permutation and shear are hoisted
// into RayTriangleSetup.
// Contract: callers pass non-degenerate triangles. A zero-area triangle can still be hit
// after the shear's rounding (det ~ 1e-16, facing arbitrary), so SurfaceSet drops collinear
// and sliver triangles before they reach this test.
#include <cmath>
#include <utility>

#include "base/Vec3.h"

namespace voxsurf {

struct RayTriangleSetup {
  Vec3 origin;
  int kx = 0, ky = 1, kz = 2;
  double sx = 0, sy = 0, sz = 1;

  RayTriangleSetup(const Vec3& o, const Vec3& d) : origin(o) {
    const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
    kz = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
    kx = (kz + 1) % 3;
    ky = (kx + 1) % 3;
    if (d[std::size_t(kz)] < 0) std::swap(kx, ky);  // preserve winding
    sx = d[std::size_t(kx)] / d[std::size_t(kz)];
    sy = d[std::size_t(ky)] / d[std::size_t(kz)];
    sz = 1.0 / d[std::size_t(kz)];
  }
};

struct TriangleHit {
  double t = 0;
  double b0 = 0, b1 = 0, b2 = 0;  ///< barycentric weights of v0, v1, v2
  bool front = false;             ///< D . N < 0: the ray enters through the front face
};

/// Hit with t in [tMin, tMax]; false for misses, rays in the triangle's plane and degenerate
/// triangles (det == 0). Never produces NaN for finite input.
inline bool intersectWatertight(const RayTriangleSetup& r, const Vec3& v0, const Vec3& v1, const Vec3& v2,
                                double tMin, double tMax, TriangleHit& hit) {
  const Vec3 A = v0 - r.origin, B = v1 - r.origin, C = v2 - r.origin;
  const std::size_t kx = std::size_t(r.kx), ky = std::size_t(r.ky), kz = std::size_t(r.kz);
  const double Ax = A[kx] - r.sx * A[kz], Ay = A[ky] - r.sy * A[kz];
  const double Bx = B[kx] - r.sx * B[kz], By = B[ky] - r.sy * B[kz];
  const double Cx = C[kx] - r.sx * C[kz], Cy = C[ky] - r.sy * C[kz];
  const double U = Cx * By - Cy * Bx;
  const double V = Ax * Cy - Ay * Cx;
  const double W = Bx * Ay - By * Ax;
  if ((U < 0 || V < 0 || W < 0) && (U > 0 || V > 0 || W > 0)) return false;
  const double det = U + V + W;
  if (det == 0.0 || !std::isfinite(det)) return false;
  const double Az = r.sz * A[kz], Bz = r.sz * B[kz], Cz = r.sz * C[kz];
  const double T = U * Az + V * Bz + W * Cz;
  const double t = T / det;
  if (!(t >= tMin && t <= tMax)) return false;
  const double inv = 1.0 / det;
  hit.t = t;
  hit.b0 = U * inv;
  hit.b1 = V * inv;
  hit.b2 = W * inv;
  hit.front = det > 0;
  return true;
}

}  // namespace voxsurf
