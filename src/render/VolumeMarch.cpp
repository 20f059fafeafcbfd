// RayIntegrator's Lattice sampler (see RayIntegrator.h): midpoint-rule pieces between lattice
// points and the cuts the walk asks for, each sampled with the trilinear field of the cell that
// holds its midpoint. The corner data of a cell is loaded only when a midpoint falls in it.
#include <algorithm>
#include <cmath>

#include "field/VolumeSampling.h"
#include "render/RayState.h"

namespace voxsurf {

bool RayIntegrator::thinCell(const CellIndex& vc) const {
  return m_thin[0][std::size_t(vc[0])] | m_thin[1][std::size_t(vc[1])] | m_thin[2][std::size_t(vc[2])];
}

void RayIntegrator::closeAt(RayState& s, double t) const {
  if (s.solidsInside > 0 && !m_settings.showVolumeInside) {
    s.pend = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  if (!(t > s.pend)) return;  // also when pend is NaN: no open piece
  samplePiece(s, s.pend, t);
  s.pend = t;
}

void RayIntegrator::march(RayState& s, double a, double b, bool close) const {
  if (s.done) return;
  if (s.solidsInside > 0 && !m_settings.showVolumeInside) {
    s.pend = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  if (std::isnan(s.pend)) {
    a = std::max(a, s.tStart);
    if (!(b > a)) return;
    s.pend = a;
  }
  // With a piece open, `a` does not matter: a hit the history held back to merge it with
  // duplicates across a cell face arrives with b < a, and its partial piece [pend, b] must
  // still be closed (dropping it costs the second order).
  if (!(b > s.pend)) return;
  if (s.zero) {  // an Empty brick or no volume data: every piece here contributes nothing
    s.pend = std::max(s.pend, b);
    return;
  }
  const double step = m_step;
  double k = std::floor((s.pend - s.tStart) / step);
  while (!s.done) {
    double p1 = s.tStart + (k + 1) * step;
    if (p1 <= s.pend) {  // rounding at a lattice point
      k += 1;
      continue;
    }
    if (p1 > b) break;
    samplePiece(s, s.pend, p1);
    s.pend = p1;
    k += 1;
  }
  if (close && !s.done && b > s.pend) {
    samplePiece(s, s.pend, b);
    s.pend = b;
  }
}

void RayIntegrator::loadMarchCell(RayState& s, MarchCell& c) const {
  c.loaded = true;
  c.active = false;
  const Volume& volume = *m_scene.volume;
  if (m_settings.skipEmpty && !m_scene.activeCells.active(c.vc, volume.lattice())) return;
  VolumeAccessor* acc = s.scratch->accessor.get();
  const bool ok = m_needGradient ? volume.loadCell(c.vc, c.data, acc) : volume.loadCellValues(c.vc, c.data.value, acc);
  if (!ok) return;  // no data here
  if (m_settings.skipEmpty) {
    // Exact per-cell skip from the corners, as ActiveCells precomputes it.
    float lo = c.data.value[0], hi = c.data.value[0], gmax = 0;
    for (int n = 1; n < 8; ++n) {
      lo = std::min(lo, c.data.value[n]);
      hi = std::max(hi, c.data.value[n]);
    }
    if (m_scene.transferFunction.hasIsoContours())
      for (int n = 0; n < 8; ++n) gmax = std::max(gmax, length(c.data.gradient[n]));
    if (!m_scene.transferFunction.mayBeVisible(lo, hi, gmax)) return;
  }
  const Lattice& L = volume.lattice();
  for (int a = 0; a < 3; ++a) {
    const int i = c.vc[std::size_t(a)];
    c.lo[a] = L.coord(a, i);
    c.invWidth[a] = 1.0 / (L.coord(a, i + 1) - c.lo[a]);
  }
  c.active = true;
}

void RayIntegrator::samplePiece(RayState& s, double p0, double p1) const {
  const double len = p1 - p0;
  if (!(len > 0)) return;
  const double mid = 0.5 * (p0 + p1);
  MarchCell* c = s.cur.covers(mid) ? &s.cur : s.prev.covers(mid) ? &s.prev : nullptr;
  if (c && !c->volumeCell) return;  // outside the data, or an Empty brick
  const Vec3 p = s.origin + s.dir * mid;
  float value;
  Vec3f grad{};
  if (c) {
    if (!c->loaded) loadMarchCell(s, *c);
    if (!c->active) return;  // skipped exactly: no value in the cell has opacity
    ++s.scratch->samples;
    double u[3];
    for (int a = 0; a < 3; ++a) u[a] = std::clamp((p[std::size_t(a)] - c->lo[a]) * c->invWidth[a], 0.0, 1.0);
    const float* v = c->data.value;
    const double x00 = v[0] + (v[1] - v[0]) * u[0], x10 = v[2] + (v[3] - v[2]) * u[0];
    const double x01 = v[4] + (v[5] - v[4]) * u[0], x11 = v[6] + (v[7] - v[6]) * u[0];
    const double y0 = x00 + (x10 - x00) * u[1], y1 = x01 + (x11 - x01) * u[1];
    value = float(y0 + (y1 - y0) * u[2]);
    if (m_needGradient) {
      const float fu = float(u[0]), fv = float(u[1]), fw = float(u[2]);
      const Vec3f* g = c->data.gradient;
      const Vec3f g00 = g[0] + (g[1] - g[0]) * fu, g10 = g[2] + (g[3] - g[2]) * fu;
      const Vec3f g01 = g[4] + (g[5] - g[4]) * fu, g11 = g[6] + (g[7] - g[6]) * fu;
      const Vec3f h0 = g00 + (g10 - g00) * fv, h1 = g01 + (g11 - g01) * fv;
      grad = h0 + (h1 - h0) * fw;
    }
  } else {
    // A corner-clipped cell behind the previous one: sampled directly.
    ++s.scratch->samples;
    if (!sampleVolumeAt(*m_scene.volume, p, m_needGradient, value, grad, s.scratch->accessor.get())) return;
  }
  const TransferFunction& tf = m_scene.transferFunction;
  const TfSample ts = m_needGradient ? tf.evaluate(value, length(grad)) : tf.lookup(value);
  if (!(ts.sigma > 0)) return;
  const double alpha = std::isinf(ts.sigma) ? 1.0 : -std::expm1(-ts.sigma * len);
  const Rgb color = m_shader.shadeVolume(ts.color, grad, s.viewDir, mid, m_scene.volumeShading);
  s.composite(color, alpha, mid);
  if (s.transmittance <= 1.0 - double(m_settings.terminationOpacity) || s.transmittance <= 0.0) s.done = true;
}

}  // namespace voxsurf
