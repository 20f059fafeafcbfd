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
  const bool ok =
      m_needGradient ? volume.loadCell(c.vc, c.data, acc) : volume.loadCellValues(c.vc, c.data.value, acc);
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
  c.field.emplace(volume.lattice(), c.vc, c.data, s.origin, s.dir, c.t0, m_needGradient);
  c.active = true;
}

void RayIntegrator::samplePiece(RayState& s, double p0, double p1) const {
  const double len = p1 - p0;
  if (!(len > 0)) return;
  const double mid = 0.5 * (p0 + p1);
  MarchCell* c = s.cur->covers(mid) ? s.cur : s.prev->covers(mid) ? s.prev : nullptr;
  if (c && !c->volumeCell) return;  // outside the data, or an Empty brick
  float value;
  Vec3f grad{};
  if (c) {
    if (!c->loaded) loadMarchCell(s, *c);
    if (!c->active) return;  // skipped exactly: no value in the cell has opacity
    ++s.scratch->samples;
    value = c->field->value(mid);
    if (m_needGradient) grad = c->field->gradient(mid);
  } else {
    // A corner-clipped cell behind the previous one: sampled directly.
    ++s.scratch->samples;
    if (!sampleVolumeAt(*m_scene.volume, s.origin + s.dir * mid, m_needGradient, value, grad,
                        s.scratch->accessor.get()))
      return;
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
