#include "field/CellConstantField.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "base/Error.h"

namespace voxsurf {

CellConstantField::CellConstantField(Lattice lattice, std::vector<float> cells, std::string name)
    : m_lattice(std::move(lattice)), m_values(std::move(cells)), m_name(std::move(name)) {
  if (m_values.size() != m_lattice.totalCells()) {
    std::ostringstream os;
    os << "cell field '" << m_name << "' has " << m_values.size() << " values but its lattice has "
       << m_lattice.cellCount(0) << " x " << m_lattice.cellCount(1) << " x " << m_lattice.cellCount(2)
       << " = " << m_lattice.totalCells() << " cells";
    throw InputError(os.str());
  }
  for (float& v : m_values) {
    if (std::isfinite(v)) continue;
    v = std::numeric_limits<float>::quiet_NaN();
    ++m_nonFinite;
  }
  computeGradients();
}

// ScalarField::computeGradients' rule on the lattice of cell centres: for centres
// x_{i-1} < x_i < x_{i+1} with spacings h0, h1,
//   f' = (h0^2 f_{i+1} - h1^2 f_{i-1} + (h1^2 - h0^2) f_i) / (h0 h1 (h0 + h1)),
// exact for quadratics; one-sided differences at the border and next to NaN cells.
void CellConstantField::computeGradients() {
  const int n[3] = {m_lattice.cellCount(0), m_lattice.cellCount(1), m_lattice.cellCount(2)};
  std::vector<double> centre[3];
  for (int a = 0; a < 3; ++a) {
    centre[a].resize(std::size_t(n[a]));
    for (int i = 0; i < n[a]; ++i)
      centre[a][std::size_t(i)] = 0.5 * (m_lattice.coord(a, i) + m_lattice.coord(a, i + 1));
  }
  const std::ptrdiff_t stride[3] = {1, std::ptrdiff_t(n[0]), std::ptrdiff_t(n[0]) * std::ptrdiff_t(n[1])};
  m_gradients.assign(m_values.size(), Vec3f{});
  const float* v = m_values.data();
  tbb::parallel_for(tbb::blocked_range<int>(0, n[2]), [&](const tbb::blocked_range<int>& ks) {
    for (int k = ks.begin(); k < ks.end(); ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const std::ptrdiff_t id = std::ptrdiff_t(m_lattice.cellId({i, j, k}));
          const double f = v[id];
          if (std::isnan(f)) continue;
          const int idx[3] = {i, j, k};
          Vec3f g;
          for (int a = 0; a < 3; ++a) {
            const int ia = idx[a];
            const std::vector<double>& x = centre[a];
            const bool hasLo = ia > 0 && !std::isnan(v[id - stride[a]]);
            const bool hasHi = ia + 1 < n[a] && !std::isnan(v[id + stride[a]]);
            double d = 0;
            if (hasLo && hasHi) {
              const double h0 = x[std::size_t(ia)] - x[std::size_t(ia - 1)];
              const double h1 = x[std::size_t(ia + 1)] - x[std::size_t(ia)];
              d = (h0 * h0 * v[id + stride[a]] - h1 * h1 * v[id - stride[a]] + (h1 * h1 - h0 * h0) * f) /
                  (h0 * h1 * (h0 + h1));
            } else if (hasHi) {
              d = (v[id + stride[a]] - f) / (x[std::size_t(ia + 1)] - x[std::size_t(ia)]);
            } else if (hasLo) {
              d = (f - v[id - stride[a]]) / (x[std::size_t(ia)] - x[std::size_t(ia - 1)]);
            }
            g[std::size_t(a)] = float(d);
          }
          m_gradients[std::size_t(id)] = g;
        }
  });
}

bool CellConstantField::loadCell(const CellIndex& c, CellData& out, VolumeAccessor*) const {
  const std::size_t id = m_lattice.cellId(c);
  const float v = m_values[id];
  std::fill(out.value, out.value + 8, v);
  std::fill(out.gradient, out.gradient + 8, m_gradients[id]);
  return !std::isnan(v);
}

bool CellConstantField::loadCellValues(const CellIndex& c, float value[8], VolumeAccessor*) const {
  const float v = m_values[m_lattice.cellId(c)];
  std::fill(value, value + 8, v);
  return !std::isnan(v);
}

BlockRange CellConstantField::blockRange(const CellIndex& first, const CellIndex& end, bool withGradient,
                                         VolumeAccessor*) const {
  BlockRange r;
  for (int k = first[2]; k < end[2]; ++k)
    for (int j = first[1]; j < end[1]; ++j)
      for (int i = first[0]; i < end[0]; ++i) {
        const std::size_t id = m_lattice.cellId({i, j, k});
        const float v = m_values[id];
        if (std::isnan(v)) {
          r.allData = false;
          continue;
        }
        r.anyData = true;
        r.lo = std::min(r.lo, v);
        r.hi = std::max(r.hi, v);
        if (withGradient) r.maxGradient = std::max(r.maxGradient, length(m_gradients[id]));
      }
  return r;
}

float CellConstantField::valueAt(const Vec3& p, VolumeAccessor*) const {
  CellIndex c{};
  for (int a = 0; a < 3; ++a) {
    const int i = m_lattice.locate(a, p[std::size_t(a)]);
    if (i < 0 || i >= m_lattice.cellCount(a)) return std::numeric_limits<float>::quiet_NaN();
    c[std::size_t(a)] = i;
  }
  return value(c);
}

}  // namespace voxsurf
