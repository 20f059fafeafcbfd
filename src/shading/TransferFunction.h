#pragma once
// Runtime transfer function: value -> colour and extinction.
//
// Opacity in the scene is "opacity reached over unitLength world units", a; it is stored as an
// extinction coefficient sigma = -ln(1 - a) / unitLength, so a segment of length L has
// alpha = 1 - exp(-sigma L) = 1 - (1 - a)^(L / unitLength): images converge as the step
// shrinks. a = 1 gives sigma = +inf (alpha exactly 1 on any positive length; callers never
// evaluate zero-length segments). Opacities are clamped to [0, 1].
//
// The table is sampled from the piecewise-linear control points at `tableSize` entries over
// [first value, last value]; between entries colour and sigma are interpolated linearly;
// values outside the range clamp to the end entries; NaN maps to nothing (sigma 0).
// Levoy iso-contours add sigma_iso = -ln(1 - alpha_levoy) / unitLength at each sample and the
// colour is the sigma-weighted mix (weights relative to the largest sigma, so tiny sigmas from
// denormal values never overflow; a zero or NaN gradient makes the shell the exact iso value).
// With a colour map (TransferFunctionDesc::colormap) the table spans the map's range and the
// points' range, its colours come from the map and its opacities from the points.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "base/Color.h"
#include "base/Vec3.h"
#include "shading/TransferFunctionDesc.h"

namespace voxsurf {

class ColorMap;

struct TfSample {
  Rgb color;
  double sigma = 0;  ///< extinction per world unit; may be +inf
};

class TransferFunction {
 public:
  TransferFunction() = default;
  /// Throws InputError on unsorted points, a non-positive unit length or a bad table size.
  explicit TransferFunction(const TransferFunctionDesc& desc);

  /// Table look-up only (colour and sigma from the value). Always inlined: once per volume
  /// sample, and GCC kept it out of line (5-10 % of a fog render in the call).
  [[gnu::always_inline]] TfSample lookup(float value) const {
    if (std::isnan(value)) return {};
    // m_scale == 0 (no or one control point): constant table; avoids +-inf * 0 = NaN.
    const double x = m_scale > 0 ? std::clamp((double(value) - m_v0) * m_scale, 0.0, m_lastEntry) : 0.0;
    // x is in [0, m_lastEntry] (table_size <= 65536): the int conversion is one instruction,
    // where a size_t one takes a branch and two more.
    const std::size_t i = std::size_t(std::min(int(x), int(m_lastSegment)));
    const double u = x - double(i);
    TfSample s;
    s.color = colorAt(i, u);
    s.sigma = sigmaAt(i, u);
    return s;
  }
  /// Between table entries i and i + 1 (i <= size - 2) at fraction u in [0, 1]: lookup()'s
  /// interpolation, for callers that locate the entry themselves (StepOpacity).
  [[gnu::always_inline]] Rgb colorAt(std::size_t i, double u) const {
    return m_color[i] * float(1 - u) + m_color[i + 1] * float(u);
  }
  [[gnu::always_inline]] double sigmaAt(std::size_t i, double u) const {
    const double s0 = m_sigma[i], s1 = m_sigma[i + 1];
    // Keep +inf exact at an opacity-1 entry instead of inf*0 = NaN.
    if (m_anyInfinite && (std::isinf(s0) || std::isinf(s1)))
      return u == 0 ? s0 : (u == 1 ? s1 : std::numeric_limits<double>::infinity());
    return s0 * (1 - u) + s1 * u;
  }
  /// Table plus iso-contours (needs the gradient magnitude at the sample).
  TfSample evaluate(float value, float gradientMagnitude) const;
  bool hasIsoContours() const { return !m_iso.empty(); }
  const std::vector<IsoContour>& isoContours() const { return m_iso; }
  /// True if some value can have sigma > 0 (else volume sampling can be skipped entirely).
  bool anyOpacity() const { return m_anyOpacity; }

  static double sigmaFromOpacity(double opacity, double unitLength);
  /// Levoy's iso-contour opacity of `iso` at a sample (0 outside its shell).
  static double isoAlpha(const IsoContour& iso, float value, float gradientMagnitude);

  /// Conservative: false only if every value in [lo, hi] with a gradient magnitude at most
  /// `maxGradient` has sigma == 0 (used for exact empty-space skipping).
  bool mayBeVisible(float lo, float hi, float maxGradient) const;

  /// Every value whose sigma may be > 0 lies in [lo, hi], whatever its gradient: the hull of
  /// the table's visible values, widened by a rounding margin (everything with iso contours;
  /// lo > hi when nothing is visible). Coarser than mayBeVisible (one interval, not the table's
  /// entries) and costs two comparisons: a cell whose corners' range misses it adds nothing.
  struct ValueHull {
    float lo, hi;
  };
  ValueHull visibleHull() const;

 private:
  friend class StepOpacity;  // reads the table and its constants
  void buildMappedTable(const TransferFunctionDesc& desc, const ColorMap& map);

  // Default-constructed: two transparent entries, so lookup() is valid and returns nothing.
  std::vector<Rgb> m_color{Rgb{}, Rgb{}};
  std::vector<double> m_sigma{0.0, 0.0};
  double m_v0 = 0, m_v1 = 1, m_scale = 0;
  std::vector<IsoContour> m_iso;
  double m_unitLength = 1;
  bool m_anyOpacity = false;
  std::vector<int> m_positivePrefix{0, 0, 0};  ///< m_positivePrefix[i] = #entries < i with sigma > 0
  // Per-sample constants of lookup(), set with the table in the constructor.
  double m_lastEntry = 1;         ///< m_sigma.size() - 1
  std::size_t m_lastSegment = 0;  ///< m_sigma.size() - 2
  bool m_anyInfinite = false;     ///< some entry has sigma = +inf (opacity 1)
};

}  // namespace voxsurf
