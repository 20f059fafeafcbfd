#include "render/ChessboardReach.h"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace voxsurf {

// The distance to the nearest blocking cell, capped at maxReach + 1: along x in each row, then
// per column g'(i) = min_j max(|i - j|, g(j)) along y and then along z, which is the exact
// L-infinity distance (the max of the three offsets, minimised over the blocking cells). The
// search around i stops once |i - j| reaches the best found, so a pass costs O(distance) per
// cell. The reach is that distance less one.
std::vector<std::uint8_t> chessboardReach(const int count[3], const std::vector<std::uint8_t>& blocking,
                                          int maxReach) {
  const int far = maxReach + 1;
  const std::size_t nx = std::size_t(count[0]), ny = std::size_t(count[1]), nz = std::size_t(count[2]);
  std::vector<std::uint8_t> dist(nx * ny * nz);
  // Along x: two sweeps per row.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, ny * nz), [&](const auto& rows) {
    for (std::size_t row = rows.begin(); row != rows.end(); ++row) {
      std::uint8_t* d = dist.data() + row * nx;
      const std::uint8_t* b = blocking.data() + row * nx;
      int run = far;
      for (std::size_t x = 0; x < nx; ++x) {
        run = b[x] == 0 ? std::min(run + 1, far) : 0;
        d[x] = std::uint8_t(run);
      }
      run = far;
      for (std::size_t x = nx; x-- > 0;) {
        run = d[x] == 0 ? 0 : std::min(run + 1, far);
        d[x] = std::uint8_t(std::min<int>(d[x], run));
      }
    }
  });
  // Along y, then z: g'(i) = min_j max(|i - j|, g(j)), per line of `n` cells `stride` apart.
  const auto pass = [&](std::size_t n, std::size_t stride, std::size_t lines, const auto& lineStart) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, lines), [&](const auto& r) {
      std::vector<std::uint8_t> g(n);
      for (std::size_t line = r.begin(); line != r.end(); ++line) {
        std::uint8_t* d = dist.data() + lineStart(line);
        for (std::size_t i = 0; i < n; ++i) g[i] = d[i * stride];
        for (std::size_t i = 0; i < n; ++i) {
          int best = g[i];
          for (int k = 1; k < best; ++k) {
            if (i >= std::size_t(k)) best = std::min(best, std::max(k, int(g[i - std::size_t(k)])));
            if (i + std::size_t(k) < n) best = std::min(best, std::max(k, int(g[i + std::size_t(k)])));
          }
          d[i * stride] = std::uint8_t(best);
        }
      }
    });
  };
  pass(ny, nx, nx * nz, [&](std::size_t line) { return (line / nx) * nx * ny + line % nx; });
  pass(nz, nx * ny, nx * ny, [&](std::size_t line) { return line; });
  for (std::uint8_t& d : dist) d = std::uint8_t(d > 0 ? std::min(d - 1, maxReach) : 0);
  return dist;
}

}  // namespace voxsurf
