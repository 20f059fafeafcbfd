#include "volumeio/CellToNodes.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace voxsurf::detail {

std::vector<float> cellValuesToNodes(const std::array<int, 3>& nodes, const std::vector<float>& cells) {
  const int nx = nodes[0], ny = nodes[1], nz = nodes[2];
  const int cx = nx - 1, cy = ny - 1, cz = nz - 1;
  std::vector<float> out(std::size_t(nx) * std::size_t(ny) * std::size_t(nz));
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        double sum = 0;
        int n = 0;
        for (int c = std::max(k - 1, 0); c <= std::min(k, cz - 1); ++c)
          for (int b = std::max(j - 1, 0); b <= std::min(j, cy - 1); ++b)
            for (int a = std::max(i - 1, 0); a <= std::min(i, cx - 1); ++a) {
              const float v = cells[std::size_t(a) +
                                    std::size_t(cx) * (std::size_t(b) + std::size_t(cy) * std::size_t(c))];
              if (std::isnan(v)) continue;
              sum += double(v);
              ++n;
            }
        out[std::size_t(i) + std::size_t(nx) * (std::size_t(j) + std::size_t(ny) * std::size_t(k))] =
            n > 0 ? float(sum / n) : std::numeric_limits<float>::quiet_NaN();
      }
  return out;
}

ScalarField nodeField(RectilinearArray&& array) {
  if (array.cells) {
    const std::array<int, 3> nodes{array.lattice.nodeCount(0), array.lattice.nodeCount(1),
                                   array.lattice.nodeCount(2)};
    array.values = cellValuesToNodes(nodes, array.values);
  }
  return ScalarField(std::move(array.lattice), std::move(array.values), std::move(array.name));
}

}  // namespace voxsurf::detail
