#pragma once
// The trilinear field along one ray inside one cell, as cubic polynomials in the local ray
// parameter s = t - t0 (t0 the cell entry): value(s) = a0 + a1 s + a2 s^2 + a3 s^3, and the
// same for each gradient component. Built once per cell visit, evaluated per sample with
// Horner's rule; mathematically identical to ScalarField::sample on the real (non-uniform)
// corner coordinates. The local parameter keeps the terms O(1) so nothing cancels, however far
// the eye is from the cell.
//
// A cell touching a no-data (NaN) node gives NaN coefficients, so every sample is NaN, which
// the integrator treats as transparent (ScalarField's policy).
#include "field/ScalarField.h"

namespace voxsurf {

class CellRaySampler {
 public:
  /// From a cell's corner data; origin/dir in the lattice's space. `withGradient` = false
  /// skips the 12 gradient coefficients.
  CellRaySampler(const Lattice& lattice, const CellIndex& c, const CellData& data, const Vec3& origin,
                 const Vec3& dir, double t0, bool withGradient);
  /// Convenience for a rectilinear field (tests).
  CellRaySampler(const ScalarField& field, const CellIndex& c, const Vec3& origin, const Vec3& dir, double t0,
                 bool withGradient)
      : CellRaySampler(field.lattice(), c, load(field, c), origin, dir, t0, withGradient) {}

  float value(double t) const {
    const double s = t - m_t0;
    return float(((m_v[3] * s + m_v[2]) * s + m_v[1]) * s + m_v[0]);
  }
  Vec3f gradient(double t) const {
    const double s = t - m_t0;
    Vec3f g;
    for (std::size_t a = 0; a < 3; ++a) {
      const double* c = m_g[a];
      g[a] = float(((c[3] * s + c[2]) * s + c[1]) * s + c[0]);
    }
    return g;
  }

 private:
  static CellData load(const ScalarField& f, const CellIndex& c) {
    CellData d;
    f.loadCell(c, d, nullptr);
    return d;
  }
  double m_t0;
  double m_v[4];
  double m_g[3][4] = {};
};

}  // namespace voxsurf
