#include "field/ScalarField.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "base/Error.h"

namespace voxsurf {

ScalarField::ScalarField(Lattice lattice, std::vector<float> values, std::string name)
    : m_lattice(std::move(lattice)), m_values(std::move(values)), m_name(std::move(name)) {
  if (m_values.size() != m_lattice.totalNodes()) {
    std::ostringstream os;
    os << "field '" << m_name << "' has " << m_values.size() << " values but its lattice has "
       << m_lattice.nodeCount(0) << " x " << m_lattice.nodeCount(1) << " x " << m_lattice.nodeCount(2)
       << " = " << m_lattice.totalNodes() << " nodes";
    throw InputError(os.str());
  }
  bool any = false;
  for (float& v : m_values) {
    if (!std::isfinite(v)) {
      v = std::numeric_limits<float>::quiet_NaN();
      ++m_nonFinite;
      continue;
    }
    if (!any) {
      m_min = m_max = v;
      any = true;
    }
    m_min = std::min(m_min, v);
    m_max = std::max(m_max, v);
  }
}

// Non-uniform central differences: for nodes x_{i-1} < x_i < x_{i+1} with spacings h0, h1 the
// second-order estimate is  f' = (h0^2 f_{i+1} - h1^2 f_{i-1} + (h1^2 - h0^2) f_i) / (h0 h1 (h0 + h1)),
// exact for quadratics. One-sided first-order differences at the border and next to NaN nodes.
// Weights are precomputed per axis and index; the loop walks memory with fixed strides.
void ScalarField::computeGradients() const {
  const int n[3] = {m_lattice.nodeCount(0), m_lattice.nodeCount(1), m_lattice.nodeCount(2)};
  // Central: h0^2, h1^2 and the denominator (one division, as in the formula above, so exact
  // cases stay exact); one-sided: 1/h.
  struct Weights3 {
    double h0sq, h1sq, den, invLo, invHi;
  };
  std::vector<Weights3> w[3];
  for (int a = 0; a < 3; ++a) {
    w[a].resize(std::size_t(n[a]));
    for (int i = 0; i < n[a]; ++i) {
      Weights3& c = w[a][std::size_t(i)];
      const double h0 = i > 0 ? m_lattice.coord(a, i) - m_lattice.coord(a, i - 1) : 0;
      const double h1 = i + 1 < n[a] ? m_lattice.coord(a, i + 1) - m_lattice.coord(a, i) : 0;
      c.invLo = h0 > 0 ? 1.0 / h0 : 0;
      c.invHi = h1 > 0 ? 1.0 / h1 : 0;
      c.h0sq = h0 * h0;
      c.h1sq = h1 * h1;
      c.den = h0 * h1 * (h0 + h1);
    }
  }
  const std::ptrdiff_t stride[3] = {1, std::ptrdiff_t(n[0]), std::ptrdiff_t(n[0]) * std::ptrdiff_t(n[1])};
  std::vector<Vec3f>& grads = m_gradients.data;
  grads.assign(m_values.size(), Vec3f{});
  const float* v = m_values.data();
  // Slabs of k in parallel: each node's gradient depends only on the values.
  tbb::parallel_for(tbb::blocked_range<int>(0, n[2]), [&](const tbb::blocked_range<int>& ks) {
    for (int k = ks.begin(); k < ks.end(); ++k)
      for (int j = 0; j < n[1]; ++j) {
        std::size_t id = m_lattice.nodeId(0, j, k);
        for (int i = 0; i < n[0]; ++i, ++id) {
          const double f = v[id];
          if (std::isnan(f)) continue;
          const int idx[3] = {i, j, k};
          Vec3f g;
          for (int a = 0; a < 3; ++a) {
            const Weights3& c = w[a][std::size_t(idx[a])];
            const bool hasLo = idx[a] > 0 && !std::isnan(v[std::ptrdiff_t(id) - stride[a]]);
            const bool hasHi = idx[a] + 1 < n[a] && !std::isnan(v[std::ptrdiff_t(id) + stride[a]]);
            double d = 0;
            if (hasLo && hasHi)
              d = (c.h0sq * v[std::ptrdiff_t(id) + stride[a]] - c.h1sq * v[std::ptrdiff_t(id) - stride[a]] +
                   (c.h1sq - c.h0sq) * f) /
                  c.den;
            else if (hasHi)
              d = (v[std::ptrdiff_t(id) + stride[a]] - f) * c.invHi;
            else if (hasLo)
              d = (f - v[std::ptrdiff_t(id) - stride[a]]) * c.invLo;
            g[std::size_t(a)] = float(d);
          }
          grads[id] = g;
        }
      }
  });
}

namespace {
struct Weights {
  double w[3];  // fractional position along each axis in [0,1]
};
inline Weights cellWeights(const Lattice& L, const CellIndex& c, const Vec3& p) {
  Weights W;
  for (int a = 0; a < 3; ++a) {
    const double lo = L.coord(a, c[a]), hi = L.coord(a, c[a] + 1);
    const double u = (p[std::size_t(a)] - lo) / (hi - lo);
    W.w[a] = std::clamp(u, 0.0, 1.0);
  }
  return W;
}
}  // namespace

float ScalarField::sampleValue(const CellIndex& c, const Vec3& p) const {
  const Weights W = cellWeights(m_lattice, c, p);
  const double u = W.w[0], v = W.w[1], w = W.w[2];
  const int i = c[0], j = c[1], k = c[2];
  const double c00 = value(i, j, k) * (1 - u) + value(i + 1, j, k) * u;
  const double c10 = value(i, j + 1, k) * (1 - u) + value(i + 1, j + 1, k) * u;
  const double c01 = value(i, j, k + 1) * (1 - u) + value(i + 1, j, k + 1) * u;
  const double c11 = value(i, j + 1, k + 1) * (1 - u) + value(i + 1, j + 1, k + 1) * u;
  return float((c00 * (1 - v) + c10 * v) * (1 - w) + (c01 * (1 - v) + c11 * v) * w);
}

FieldSample ScalarField::sample(const CellIndex& c, const Vec3& p) const {
  const Weights W = cellWeights(m_lattice, c, p);
  const double u = W.w[0], v = W.w[1], w = W.w[2];
  FieldSample s;
  const std::vector<Vec3f>& grads = gradients();
  double val = 0;
  Vec3 grad;
  for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di) {
        const double wt = (di ? u : 1 - u) * (dj ? v : 1 - v) * (dk ? w : 1 - w);
        const std::size_t id = m_lattice.nodeId(c[0] + di, c[1] + dj, c[2] + dk);
        val += wt * m_values[id];
        grad += Vec3(grads[id]) * wt;
      }
  s.value = float(val);
  s.gradient = Vec3f(grad);
  return s;
}

bool ScalarField::loadCell(const CellIndex& c, CellData& out, VolumeAccessor*) const {
  const std::vector<Vec3f>& grads = gradients();
  bool finite = true;
  for (int n = 0; n < 8; ++n) {
    const std::size_t id = m_lattice.nodeId(c[0] + (n & 1), c[1] + ((n >> 1) & 1), c[2] + ((n >> 2) & 1));
    out.value[n] = m_values[id];
    out.gradient[n] = grads[id];
    finite = finite && !std::isnan(out.value[n]);
  }
  return finite;  // a no-data corner makes the whole cell transparent (the NaN policy)
}

bool ScalarField::loadCellValues(const CellIndex& c, float value[8], VolumeAccessor*) const {
  const std::size_t nx = std::size_t(m_lattice.nodeCount(0));
  const std::size_t nxy = nx * std::size_t(m_lattice.nodeCount(1));
  const std::size_t base = m_lattice.nodeId(c[0], c[1], c[2]);
  const std::size_t offset[8] = {0, 1, nx, nx + 1, nxy, nxy + 1, nxy + nx, nxy + nx + 1};
  bool finite = true;
  for (int n = 0; n < 8; ++n) {
    value[n] = m_values[base + offset[n]];
    finite = finite && !std::isnan(value[n]);
  }
  return finite;
}

BlockRange ScalarField::blockRange(const CellIndex& first, const CellIndex& end, bool withGradient,
                                   VolumeAccessor*) const {
  BlockRange r;
  const Vec3f* grads = withGradient ? gradients().data() : nullptr;
  for (int k = first[2]; k <= end[2]; ++k)
    for (int j = first[1]; j <= end[1]; ++j) {
      const std::size_t row = m_lattice.nodeId(0, j, k);
      for (int i = first[0]; i <= end[0]; ++i) {
        const float v = m_values[row + std::size_t(i)];
        if (std::isnan(v)) {
          r.allData = false;
          continue;
        }
        r.anyData = true;
        r.lo = std::min(r.lo, v);
        r.hi = std::max(r.hi, v);
        if (withGradient) r.maxGradient = std::max(r.maxGradient, length(grads[row + std::size_t(i)]));
      }
    }
  return r;
}

bool ScalarField::loadNodes(const CellIndex& first, const CellIndex& count, float* values, Vec3f* gradients,
                            VolumeAccessor*) const {
  const Vec3f* grads = gradients ? this->gradients().data() : nullptr;
  std::size_t out = 0;
  bool finite = true;
  for (int k = 0; k < count[2]; ++k)
    for (int j = 0; j < count[1]; ++j) {
      const std::size_t row = m_lattice.nodeId(first[0], first[1] + j, first[2] + k);
      for (int i = 0; i < count[0]; ++i, ++out) {
        values[out] = m_values[row + std::size_t(i)];
        finite = finite && !std::isnan(values[out]);
        if (grads) gradients[out] = grads[row + std::size_t(i)];
      }
    }
  return finite;
}

bool ScalarField::denseNodes(bool withGradient, DenseNodes& out) const {
  out.values = m_values.data();
  out.gradients = withGradient ? gradients().data() : nullptr;
  out.strideY = std::ptrdiff_t(m_lattice.nodeCount(0));
  out.strideZ = out.strideY * std::ptrdiff_t(m_lattice.nodeCount(1));
  return true;
}

float ScalarField::valueAt(const Vec3& p, VolumeAccessor*) const {
  CellIndex c;
  if (!locate(p, c)) return std::numeric_limits<float>::quiet_NaN();
  return sampleValue(c, p);
}

bool ScalarField::locate(const Vec3& p, CellIndex& c) const {
  for (int a = 0; a < 3; ++a) {
    const int i = m_lattice.locate(a, p[std::size_t(a)]);
    if (i < 0 || i >= m_lattice.cellCount(a)) return false;
    c[std::size_t(a)] = i;
  }
  return true;
}

}  // namespace voxsurf
