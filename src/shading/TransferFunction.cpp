#include "shading/TransferFunction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "base/Error.h"
#include "shading/ColorMap.h"

namespace voxsurf {

namespace {
// Scene opacities are clamped to [0, 1] (NaN -> 0) before they are interpolated, so an
// out-of-range control point or alpha_v cannot widen the opaque region or poison a neighbour.
double clampOpacity(double opacity) { return std::clamp(std::isnan(opacity) ? 0.0 : opacity, 0.0, 1.0); }
}  // namespace

double TransferFunction::sigmaFromOpacity(double opacity, double unitLength) {
  const double a = clampOpacity(opacity);
  if (a >= 1.0) return std::numeric_limits<double>::infinity();
  return -std::log1p(-a) / unitLength;
}

TransferFunction::TransferFunction(const TransferFunctionDesc& desc)
    : m_iso(desc.isoContours), m_unitLength(desc.unitLength) {
  if (!(desc.unitLength > 0) || !std::isfinite(desc.unitLength))
    throw InputError("transfer function unit_length must be a finite number > 0");
  if (desc.tableSize < 2) throw InputError("transfer function table_size must be >= 2");
  for (std::size_t i = 1; i < desc.points.size(); ++i)
    if (!(desc.points[i].value > desc.points[i - 1].value)) {
      std::ostringstream os;
      os << "transfer function points must have strictly increasing values; point " << i << " ("
         << desc.points[i].value << ") follows " << desc.points[i - 1].value;
      throw InputError(os.str());
    }
  for (const auto& iso : m_iso)
    if (!(iso.thickness > 0)) throw InputError("iso contour thickness must be > 0");
  const auto& P = desc.points;
  const ColorMap* map = nullptr;
  if (desc.colormap) {
    map = findColorMap(desc.colormap->name);
    if (!map) throw InputError("unknown colour map '" + desc.colormap->name + "'");
    if (!(desc.colormap->lo < desc.colormap->hi) || !std::isfinite(desc.colormap->hi - desc.colormap->lo))
      throw InputError("colour map range must be finite with lo < hi");
  }
  if (map) {
    buildMappedTable(desc, *map);
  } else if (P.empty()) {
    m_color = {Rgb{}, Rgb{}};
    m_sigma = {0, 0};
  } else {
    m_v0 = P.front().value;
    m_v1 = P.size() > 1 ? P.back().value : P.front().value;
    const int n = P.size() > 1 ? desc.tableSize : 2;
    m_color.resize(std::size_t(n));
    m_sigma.resize(std::size_t(n));
    std::size_t seg = 0;
    for (int i = 0; i < n; ++i) {
      const double v = P.size() > 1 ? m_v0 + (m_v1 - m_v0) * double(i) / double(n - 1) : m_v0;
      while (seg + 2 < P.size() && v > P[seg + 1].value) ++seg;
      const auto& a = P[seg];
      const auto& b = P.size() > 1 ? P[seg + 1] : P[seg];
      const double u = (P.size() > 1) ? std::clamp((v - a.value) / (b.value - a.value), 0.0, 1.0) : 0.0;
      m_color[std::size_t(i)] = a.color * float(1 - u) + b.color * float(u);
      const double op = clampOpacity(a.opacity) * (1 - u) + clampOpacity(b.opacity) * u;
      m_sigma[std::size_t(i)] = sigmaFromOpacity(op, desc.unitLength);
    }
    m_scale = m_v1 > m_v0 ? double(n - 1) / (m_v1 - m_v0) : 0.0;
  }
  for (double s : m_sigma) m_anyOpacity = m_anyOpacity || s > 0;
  m_positivePrefix.assign(m_sigma.size() + 1, 0);
  for (std::size_t i = 0; i < m_sigma.size(); ++i)
    m_positivePrefix[i + 1] = m_positivePrefix[i] + (m_sigma[i] > 0);
  for (const auto& iso : m_iso) m_anyOpacity = m_anyOpacity || iso.opacity > 0;
  m_lastEntry = double(m_sigma.size() - 1);
  m_lastSegment = m_sigma.size() - 2;
  m_anyInfinite = std::any_of(m_sigma.begin(), m_sigma.end(), [](double s) { return std::isinf(s); });
}

void TransferFunction::buildMappedTable(const TransferFunctionDesc& desc, const ColorMap& map) {
  // The table spans the colour-map range and the opacity points; colour from the map, opacity
  // piecewise linear through the points (constant beyond them, 0 without points).
  const auto& P = desc.points;
  const TfColorMap& cm = *desc.colormap;
  m_v0 = P.empty() ? cm.lo : std::min(cm.lo, P.front().value);
  m_v1 = P.empty() ? cm.hi : std::max(cm.hi, P.back().value);
  const int n = desc.tableSize;
  m_color.resize(std::size_t(n));
  m_sigma.resize(std::size_t(n));
  std::size_t seg = 0;
  for (int i = 0; i < n; ++i) {
    const double v = m_v0 + (m_v1 - m_v0) * double(i) / double(n - 1);
    m_color[std::size_t(i)] = map.at((v - cm.lo) / (cm.hi - cm.lo));
    double op = 0;
    if (P.size() == 1) op = clampOpacity(P[0].opacity);
    if (P.size() > 1) {
      while (seg + 2 < P.size() && v > P[seg + 1].value) ++seg;
      const double u = std::clamp((v - P[seg].value) / (P[seg + 1].value - P[seg].value), 0.0, 1.0);
      op = clampOpacity(P[seg].opacity) * (1 - u) + clampOpacity(P[seg + 1].opacity) * u;
    }
    m_sigma[std::size_t(i)] = sigmaFromOpacity(op, desc.unitLength);
  }
  m_scale = double(n - 1) / (m_v1 - m_v0);
}

bool TransferFunction::mayBeVisible(float lo, float hi, float maxGradient) const {
  if (std::isnan(lo) || std::isnan(hi)) return false;
  // Table: entries that lookup() can blend for values in [lo, hi].
  const double last = double(m_sigma.size() - 1);
  const double x0 = m_scale > 0 ? std::clamp((double(lo) - m_v0) * m_scale, 0.0, last) : 0.0;
  const double x1 = m_scale > 0 ? std::clamp((double(hi) - m_v0) * m_scale, 0.0, last) : 0.0;
  const std::size_t i0 = std::size_t(std::floor(x0));
  const std::size_t i1 = std::min(std::size_t(std::ceil(x1)), m_sigma.size() - 1);
  if (m_positivePrefix[i1 + 1] - m_positivePrefix[i0] > 0) return true;
  // Iso-contour shells of half-width r |grad f| <= r maxGradient (with a rounding margin).
  for (const auto& iso : m_iso) {
    if (!(iso.opacity > 0)) continue;
    const double dist =
        iso.value < lo ? double(lo) - iso.value : (iso.value > hi ? iso.value - double(hi) : 0.0);
    const double reach = iso.thickness * double(maxGradient) * (1 + 1e-5) + 1e-12 * std::abs(iso.value);
    if (dist <= reach) return true;
  }
  return false;
}

TransferFunction::ValueHull TransferFunction::visibleHull() const {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  if (!m_iso.empty()) return {-kInf, kInf};
  const std::size_t n = m_sigma.size();
  std::size_t first = 0, last = n;
  while (first < n && !(m_sigma[first] > 0)) ++first;
  if (first == n) return {kInf, -kInf};
  while (!(m_sigma[last - 1] > 0)) --last;
  --last;
  if (!(m_scale > 0)) return {-kInf, kInf};  // a constant table (lookup's x = 0), sigma[0] > 0
  // lookup() blends entries i and i + 1 at x = (value - v0) scale, so sigma > 0 needs x in
  // (first - 1, last + 1); below entry 0 and above the last entry the ends hold. The margin,
  // 1e-5 of an entry and 1e-6 relative, covers the rounding of x and of a float blend of the
  // corners (a few ulps beyond their range).
  const auto widen = [&](double v, double sign) { return v + sign * (1e-5 / m_scale + 1e-6 * std::abs(v)); };
  const float lo =
      first == 0 ? -kInf : std::nextafter(float(widen(m_v0 + (double(first) - 1) / m_scale, -1)), -kInf);
  const float hi =
      last == n - 1 ? kInf : std::nextafter(float(widen(m_v0 + (double(last) + 1) / m_scale, +1)), kInf);
  return {lo, hi};
}

double TransferFunction::isoAlpha(const IsoContour& iso, float value, float gradientMagnitude) {
  // Levoy 1988: alpha = alpha_v (1 - |f_v - f| / (r |grad f|)) within the shell, alpha_v
  // where the gradient vanishes and f = f_v, 0 elsewhere. A NaN gradient counts as zero.
  const double diff = std::abs(iso.value - double(value));
  if (gradientMagnitude > 0) {
    const double w = iso.thickness * double(gradientMagnitude);
    return diff <= w ? clampOpacity(iso.opacity) * (1.0 - diff / w) : 0.0;
  }
  return diff == 0 ? clampOpacity(iso.opacity) : 0.0;
}

TfSample TransferFunction::evaluate(float value, float gradientMagnitude) const {
  const TfSample table = lookup(value);
  if (m_iso.empty() || std::isnan(value)) return table;
  // Mix contributions by extinction. If any is infinite (alpha 1), the result is opaque with
  // the mean colour of the infinite contributors. Otherwise the weights are taken relative to
  // the largest extinction: sigma can be as small as 1e-46 (a denormal field value times the
  // table's slope), and dividing by it in float overflowed to an infinite colour.
  double largest = table.sigma, total = 0;
  Rgb opaque;
  int opaqueCount = std::isinf(table.sigma) ? 1 : 0;
  if (opaqueCount) opaque = table.color;
  for (const auto& iso : m_iso) {
    const double a = isoAlpha(iso, value, gradientMagnitude);
    if (!(a > 0)) continue;
    const double si = sigmaFromOpacity(a, m_unitLength);
    largest = std::max(largest, si);
    if (std::isinf(si)) {
      opaque += iso.color;
      ++opaqueCount;
    }
  }
  TfSample s;
  if (opaqueCount > 0) {
    s.sigma = std::numeric_limits<double>::infinity();
    s.color = opaque * (1.0f / float(opaqueCount));
    return s;
  }
  if (!(largest > 0)) return table;  // nothing visible: sigma 0 and the table's colour
  double r = 0, g = 0, b = 0, weights = 0;
  auto add = [&](double si, const Rgb& c) {
    const double w = si / largest;  // in [0, 1], 1 for the largest
    r += w * c.r;
    g += w * c.g;
    b += w * c.b;
    weights += w;
    total += si;
  };
  if (table.sigma > 0) add(table.sigma, table.color);
  for (const auto& iso : m_iso) {
    const double a = isoAlpha(iso, value, gradientMagnitude);
    if (a > 0) add(sigmaFromOpacity(a, m_unitLength), iso.color);
  }
  s.sigma = total;
  s.color = Rgb{float(r / weights), float(g / weights), float(b / weights)};  // weights >= 1
  return s;
}

}  // namespace voxsurf
