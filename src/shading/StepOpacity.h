#pragma once
// The transfer function's opacity for one piece length L, baked into its table, so a volume
// sample of length ~L costs a table read and a short polynomial instead of a call to exp.
//
// TransferFunction::lookup interpolates sigma linearly between table entries i and i+1, and a
// piece of length L then has alpha = 1 - exp(-sigma L). With x = sigma L = x_i + u dx_i
// (x_i = sigma_i L, dx_i = (sigma_{i+1} - sigma_i) L, u in [0, 1]) the transmittance factors as
//   exp(-x) = exp(-x_i) * exp(-u dx_i),
// the first factor stored per entry, the second a degree-6 Taylor polynomial, which is exact to
// within 6e-15 relative when |dx_i| <= 1/32 (the remainder is |y|^7 / 7!). A piece whose length
// differs from L by at most 1e-9 L (the rounding of lattice points t = tStart + k step far from
// the origin) gets the first-order factor 1 - x (len - L) / L, exact to within 3e-13 for any
// x below 700 (where the transmittance underflows anyway). Everything else (an entry with a
// larger step in sigma or an infinite one, a shorter piece at a cut) falls back to
// 1 - exp(-sigma len) on the same interpolated sigma. Small optical depths keep
// opticalDepthOpacity's Taylor branch, so alpha keeps its relative accuracy near 0.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "base/Color.h"
#include "shading/TransferFunction.h"

namespace voxsurf {

/// 1 - exp(-x) for x > 0 (+inf: 1). Below 1e-5 a Taylor polynomial keeps the relative accuracy
/// (error < x^4 / 24); above, exp's cancellation costs at most ~1e-16 absolute, far below a
/// float pixel's resolution.
[[gnu::always_inline]] inline double opticalDepthOpacity(double x) {
  if (x < 1e-5) return x * (1.0 - x * (0.5 - x * (1.0 / 6.0)));
  return 1.0 - std::exp(-x);
}

struct PieceLight {
  Rgb color;
  double alpha = 0;  ///< opacity of the piece; 0: it adds nothing
};

class StepOpacity {
 public:
  /// Transparent everywhere (a default TransferFunction's table).
  StepOpacity();
  /// For pieces of length `length` (world units, > 0) under `tf`.
  StepOpacity(const TransferFunction& tf, double length);

  /// Colour and opacity of a piece of length `len` whose field value is `value`: the same
  /// colour as tf.lookup(value), alpha = 1 - exp(-sigma len) (to the accuracy above).
  [[gnu::always_inline]] PieceLight sample(float value, double len) const {
    if (std::isnan(value)) return {};
    const double x = m_scale > 0 ? std::clamp((double(value) - m_v0) * m_scale, 0.0, m_lastEntry) : 0.0;
    // x is in [0, m_lastEntry] (table_size <= 65536): the int conversion is one instruction,
    // where a size_t one takes a branch and two more.
    const std::size_t i = std::size_t(std::min(int(x), int(m_lastSegment)));
    const double u = x - double(i);
    PieceLight out;
    const Entry& e = m_entries[i];
    const double r = (len - m_length) * m_invLength;
    if (e.fast && std::abs(r) <= 1e-9) {
      const double depth = e.depth + u * e.ddepth;  // sigma L
      if (!(depth > 0)) return {};
      if (depth < 1e-5) {
        out.alpha = opticalDepthOpacity(depth + depth * r);
      } else {
        const double y = u * e.ddepth;
        // exp(-y), the Taylor polynomial (|y| <= 1/32) in Estrin's form: its terms in pairs on
        // independent chains, about 5 dependent operations instead of Horner's 12 (the longest
        // chain of a sample), the same polynomial to within a few ulps.
        const double y2 = y * y, y4 = y2 * y2;
        const double p =
            ((1.0 - y) + y2 * (0.5 - y * (1.0 / 6))) + y4 * ((1.0 / 24 - y * (1.0 / 120)) + y2 * (1.0 / 720));
        out.alpha = 1.0 - e.transmit * p * (1.0 - depth * r);
      }
    } else {
      const double sigma = m_tf->sigmaAt(i, u);
      if (!(sigma > 0)) return {};
      out.alpha = opticalDepthOpacity(sigma * len);
    }
    out.color = m_tf->colorAt(i, u);
    return out;
  }

  double length() const { return m_length; }

 private:
  static const TransferFunction& noTransferFunction();
  struct Entry {
    double transmit = 1;  ///< exp(-sigma_i L)
    double depth = 0;     ///< sigma_i L
    double ddepth = 0;    ///< (sigma_{i+1} - sigma_i) L
    bool fast = false;    ///< finite, |ddepth| <= 1/32: the factored form holds
  };
  const TransferFunction* m_tf = nullptr;
  std::vector<Entry> m_entries;
  double m_length = 0, m_invLength = 0;
  double m_v0 = 0, m_scale = 0, m_lastEntry = 0;
  std::size_t m_lastSegment = 0;
};

}  // namespace voxsurf
