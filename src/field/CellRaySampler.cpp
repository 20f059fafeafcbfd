#include "field/CellRaySampler.h"

namespace voxsurf {

namespace {
// Cubic coefficients in s of the trilinear interpolant of corner values c[dk][dj][di] along
// u = pu + qu s, v = pv + qv s, w = pw + qw s.
void cubic(const double c[2][2][2], const double p[3], const double q[3], double out[4]) {
  const double a0 = c[0][0][0];
  const double a1 = c[0][0][1] - c[0][0][0];
  const double a2 = c[0][1][0] - c[0][0][0];
  const double a3 = c[1][0][0] - c[0][0][0];
  const double a4 = c[0][1][1] - c[0][0][1] - c[0][1][0] + c[0][0][0];
  const double a5 = c[1][0][1] - c[0][0][1] - c[1][0][0] + c[0][0][0];
  const double a6 = c[1][1][0] - c[0][1][0] - c[1][0][0] + c[0][0][0];
  const double a7 =
      c[1][1][1] - c[0][1][1] - c[1][0][1] - c[1][1][0] + c[0][0][1] + c[0][1][0] + c[1][0][0] - c[0][0][0];
  const double pu = p[0], pv = p[1], pw = p[2], qu = q[0], qv = q[1], qw = q[2];
  // f = a0 + a1 u + a2 v + a3 w + a4 uv + a5 uw + a6 vw + a7 uvw
  const double uv0 = pu * pv, uv1 = pu * qv + qu * pv, uv2 = qu * qv;
  const double uw0 = pu * pw, uw1 = pu * qw + qu * pw, uw2 = qu * qw;
  const double vw0 = pv * pw, vw1 = pv * qw + qv * pw, vw2 = qv * qw;
  out[0] = a0 + a1 * pu + a2 * pv + a3 * pw + a4 * uv0 + a5 * uw0 + a6 * vw0 + a7 * uv0 * pw;
  out[1] = a1 * qu + a2 * qv + a3 * qw + a4 * uv1 + a5 * uw1 + a6 * vw1 + a7 * (uv0 * qw + uv1 * pw);
  out[2] = a4 * uv2 + a5 * uw2 + a6 * vw2 + a7 * (uv1 * qw + uv2 * pw);
  out[3] = a7 * uv2 * qw;
}
}  // namespace

CellRaySampler::CellRaySampler(const Lattice& L, const CellIndex& c, const CellData& data, const Vec3& origin,
                               const Vec3& dir, double t0, bool withGradient)
    : m_t0(t0) {
  double p[3], q[3];
  const Vec3 entry = origin + dir * t0;
  for (int a = 0; a < 3; ++a) {
    const std::size_t s = std::size_t(a);
    const double lo = L.coord(a, c[s]);
    const double inv = 1.0 / (L.coord(a, c[s] + 1) - lo);
    p[a] = (entry[s] - lo) * inv;
    q[a] = dir[s] * inv;
  }
  double corner[2][2][2];
  for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di) corner[dk][dj][di] = data.value[di + 2 * dj + 4 * dk];
  cubic(corner, p, q, m_v);
  if (!withGradient) return;
  for (std::size_t a = 0; a < 3; ++a) {
    for (int dk = 0; dk < 2; ++dk)
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) corner[dk][dj][di] = data.gradient[di + 2 * dj + 4 * dk][a];
    cubic(corner, p, q, m_g[a]);
  }
}

}  // namespace voxsurf
