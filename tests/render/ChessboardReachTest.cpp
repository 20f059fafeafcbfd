// chessboardReach against brute force: per cell, every cell within the reach (inside the grid)
// is free, and one at reach + 1 blocks (or the cap holds, or the grid ends).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cstdlib>
#include <random>

#include "render/ChessboardReach.h"

namespace voxsurf::test {
namespace {

TEST(ChessboardReach, IsTheChessboardDistanceToTheNearestBlockingCellLessOne) {
  std::mt19937 rng(5);
  struct Case {
    int n[3];
    double density;  // of blocking cells
    int maxReach;
  };
  // Odd sizes, one-cell-thin grids, no blocker at all, a dense and a sparse field, small caps.
  const Case cases[] = {{{1, 1, 1}, 0.0, 32},     {{7, 1, 1}, 0.2, 32},     {{45, 3, 3}, 0.01, 32},
                        {{13, 17, 11}, 0.02, 32}, {{20, 20, 20}, 0.001, 4}, {{9, 9, 9}, 0.0, 3},
                        {{30, 5, 19}, 0.3, 32},   {{70, 64, 3}, 0.0005, 32}};
  for (const Case& c : cases) {
    const std::size_t total = std::size_t(c.n[0]) * std::size_t(c.n[1]) * std::size_t(c.n[2]);
    std::vector<std::uint8_t> blocking(total);
    std::bernoulli_distribution block(c.density);
    std::vector<std::array<int, 3>> blockers;
    for (int z = 0, i = 0; z < c.n[2]; ++z)
      for (int y = 0; y < c.n[1]; ++y)
        for (int x = 0; x < c.n[0]; ++x, ++i)
          if ((blocking[std::size_t(i)] = block(rng) ? 1 : 0)) blockers.push_back({x, y, z});
    const std::vector<std::uint8_t> reach = chessboardReach(c.n, blocking, c.maxReach);
    ASSERT_EQ(reach.size(), total);
    int largest = 0;
    for (int z = 0, i = 0; z < c.n[2]; ++z)
      for (int y = 0; y < c.n[1]; ++y)
        for (int x = 0; x < c.n[0]; ++x, ++i) {
          int nearest = INT_MAX;
          for (const auto& q : blockers)
            nearest =
                std::min(nearest, std::max({std::abs(q[0] - x), std::abs(q[1] - y), std::abs(q[2] - z)}));
          const int expected = blocking[std::size_t(i)] ? 0 : std::min(nearest - 1, c.maxReach);
          ASSERT_EQ(int(reach[std::size_t(i)]), expected)
              << c.n[0] << "x" << c.n[1] << "x" << c.n[2] << " at " << x << " " << y << " " << z;
          largest = std::max(largest, expected);
        }
    if (blockers.empty()) {
      EXPECT_EQ(largest, c.maxReach);
    }
  }
}

}  // namespace
}  // namespace voxsurf::test
