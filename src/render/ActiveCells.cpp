#include "render/ActiveCells.h"

#include <algorithm>
#include <cmath>

namespace voxsurf {

ActiveCells::ActiveCells(const ScalarField& field, const TransferFunction& tf) {
  const Lattice& L = field.lattice();
  m_active.assign(L.totalCells(), 0);
  for (int k = 0; k < L.cellCount(2); ++k)
    for (int j = 0; j < L.cellCount(1); ++j)
      for (int i = 0; i < L.cellCount(0); ++i) {
        float lo = INFINITY, hi = -INFINITY, gmax = 0;
        bool nan = false;
        for (int c = 0; c < 8; ++c) {
          const int ii = i + (c & 1), jj = j + ((c >> 1) & 1), kk = k + ((c >> 2) & 1);
          const float v = field.value(ii, jj, kk);
          if (std::isnan(v)) nan = true;
          lo = std::min(lo, v);
          hi = std::max(hi, v);
          gmax = std::max(gmax, length(field.nodeGradient(ii, jj, kk)));
        }
        // A cell touching a no-data node samples NaN everywhere: transparent by policy.
        if (nan) continue;
        m_active[L.cellId({i, j, k})] = tf.mayBeVisible(lo, hi, gmax) ? 1 : 0;
      }
}

std::size_t ActiveCells::activeCount() const {
  return m_active.empty() ? 0 : std::size_t(std::count(m_active.begin(), m_active.end(), std::uint8_t(1)));
}

}  // namespace voxsurf
