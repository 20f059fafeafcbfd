// The brick node cache's cell visibility bits (BrickNodes::visibleCells), against a brute-force
// test of each cell's eight corners: whole and short bricks, every kind of hull, and the bits
// the cache hands out with a brick's nodes (recomputed when the hull changes).
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "field/ScalarField.h"
#include "render/BrickNodeCache.h"

namespace voxsurf {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Bit i + 8 j + 64 k of cell (i, j, k): the range of its corners v[.] meets [lo, hi].
std::vector<bool> bruteForce(const float* v, const CellIndex& cells, TransferFunction::ValueHull hull) {
  const int nx = cells[0] + 1, ny = cells[1] + 1;
  std::vector<bool> out(512, false);
  for (int k = 0; k < cells[2]; ++k)
    for (int j = 0; j < cells[1]; ++j)
      for (int i = 0; i < cells[0]; ++i) {
        float lo = kInf, hi = -kInf;
        for (int c = 0; c < 8; ++c) {
          const float x = v[(i + (c & 1)) + nx * ((j + ((c >> 1) & 1)) + ny * (k + (c >> 2)))];
          lo = std::min(lo, x), hi = std::max(hi, x);
        }
        out[std::size_t(i + 8 * j + 64 * k)] = hi >= hull.lo && lo <= hull.hi;
      }
  return out;
}

bool bit(const std::uint64_t* bits, int i) { return (bits[i >> 6] >> (i & 63)) & 1; }

TEST(BrickNodeCache, CellVisibilityBitsAreTheCornersRangeTest) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> uni(0, 1);
  const std::vector<CellIndex> shapes = {{8, 8, 8}, {3, 8, 5}, {8, 1, 8}, {1, 1, 1}, {7, 8, 8}};
  int visible = 0, invisible = 0;
  for (const CellIndex& cells : shapes)
    for (int trial = 0; trial < 20; ++trial) {
      const int n = (cells[0] + 1) * (cells[1] + 1) * (cells[2] + 1);
      std::vector<float> v(std::size_t(n) + 8, 99.0f);  // padding past the nodes, never read as a node
      // Sparse bumps over a floor, as around a thin shell: many cells below any threshold.
      for (int i = 0; i < n; ++i) v[std::size_t(i)] = uni(rng) < 0.15f ? uni(rng) : 0.01f * uni(rng);
      const float a = uni(rng), b = a + uni(rng);
      const TransferFunction::ValueHull hulls[] = {{a, b},        {a, kInf},     {-kInf, a},
                                                   {-kInf, kInf}, {kInf, -kInf}, {0.01f, 0.01f}};
      for (const auto& hull : hulls) {
        std::uint64_t bits[8];
        std::fill(bits, bits + 8, ~std::uint64_t(0));
        cellVisibility(v.data(), cells, hull, bits);
        const std::vector<bool> want = bruteForce(v.data(), cells, hull);
        for (int c = 0; c < 512; ++c) {
          ASSERT_EQ(bit(bits, c), want[std::size_t(c)])
              << "cells " << cells[0] << "x" << cells[1] << "x" << cells[2] << " cell " << c << " hull ["
              << hull.lo << ", " << hull.hi << "]";
          if (want[std::size_t(c)])
            ++visible;
          else
            ++invisible;
        }
      }
    }
  EXPECT_GT(visible, 10000);
  EXPECT_GT(invisible, 10000);
}

TEST(BrickNodeCache, HandsOutEachBricksBitsAndRecomputesThemForANewHull) {
  // A 12^3-cell field: brick (0, 0, 0) whole, brick (1, 0, 0) four cells wide.
  std::vector<double> c;
  for (int i = 0; i <= 12; ++i) c.push_back(0.5 * i);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> uni(0, 1);
  const Lattice L(c, c, c);
  std::vector<float> values(std::size_t(L.nodeCount(0) * L.nodeCount(1) * L.nodeCount(2)));
  for (float& x : values) x = uni(rng) < 0.2 ? float(uni(rng)) : 0.0f;
  const ScalarField field(L, values);
  BrickNodeCache& cache = BrickNodeCache::forThisThread();
  const auto accessor = field.makeAccessor();
  for (const bool gradient : {false, true})
    for (int brick = 0; brick < 2; ++brick) {
      const CellIndex first{8 * brick, 0, 0}, cells{brick == 0 ? 8 : 4, 8, 8};
      const std::size_t id = std::size_t(brick);
      for (const TransferFunction::ValueHull hull :
           {TransferFunction::ValueHull{0.5f, kInf}, TransferFunction::ValueHull{0.1f, 0.3f}}) {
        BrickNodes nodes;
        ASSERT_TRUE(cache.get(field, accessor.get(), id, first, cells, gradient, &hull, nodes));
        ASSERT_NE(nodes.visibleCells, nullptr);  // some cells are invisible under either hull
        EXPECT_TRUE(nodes.cellsKnown);
        std::vector<float> v;
        for (int n = 0; n < (cells[0] + 1) * (cells[1] + 1) * (cells[2] + 1); ++n)
          v.push_back(gradient ? nodes.shaded[n].value : nodes.values[n]);
        const std::vector<bool> want = bruteForce(v.data(), cells, hull);
        int set = 0;
        for (int b = 0; b < 512; ++b) {
          EXPECT_EQ(bit(nodes.visibleCells, b), want[std::size_t(b)]) << "brick " << brick << " cell " << b;
          set += want[std::size_t(b)];
        }
        EXPECT_GT(set, 0);
        EXPECT_LT(set, cells[0] * cells[1] * cells[2]);
      }
      // Every cell visible: no bits to test per sample, though the cells were tested.
      const TransferFunction::ValueHull everything{-kInf, kInf};
      BrickNodes all;
      ASSERT_TRUE(cache.get(field, accessor.get(), id, first, cells, gradient, &everything, all));
      EXPECT_EQ(all.visibleCells, nullptr);
      EXPECT_TRUE(all.cellsKnown);
      BrickNodes plain;
      ASSERT_TRUE(cache.get(field, accessor.get(), id, first, cells, gradient, nullptr, plain));
      EXPECT_EQ(plain.visibleCells, nullptr);
      EXPECT_FALSE(plain.cellsKnown);
    }
}

// The bricks a cache fills are kept in the first storage slots, in the order filled, not where
// their hashed slot lies: a frame that fills few bricks touches little memory (the first touch
// of each page is zeroed by the kernel). Each brick still reads back its own nodes after the
// others were filled, with and without gradients.
TEST(BrickNodeCache, KeepsTheBricksItFillsTogetherAtTheStartOfItsStorage) {
  std::vector<double> c;
  for (int i = 0; i <= 64; ++i) c.push_back(0.25 * i);
  const std::vector<double> cz{0, 1, 2, 3, 4, 5, 6, 7, 8};
  const Lattice L(c, c, cz);  // 8 x 8 x 1 bricks
  std::vector<float> values(std::size_t(L.nodeCount(0) * L.nodeCount(1) * L.nodeCount(2)));
  for (std::size_t n = 0; n < values.size(); ++n) values[n] = float(n % 977) * 0.001f;
  const ScalarField field(L, values);
  const auto node = [&](int i, int j, int k) {
    return values[std::size_t(i + L.nodeCount(0) * (j + L.nodeCount(1) * k))];
  };
  for (const bool gradient : {false, true}) {
    // A thread of its own: a fresh cache (the cache is per thread and outlives renders).
    std::thread([&] {
      BrickNodeCache& cache = BrickNodeCache::forThisThread();
      const auto accessor = field.makeAccessor();
      const CellIndex cells{8, 8, 8};
      const auto check = [&](int b, std::uintptr_t& at) {
        const CellIndex first{8 * (b % 8), 8 * (b / 8), 0};
        BrickNodes nodes;
        ASSERT_TRUE(cache.get(field, accessor.get(), std::size_t(b), first, cells, gradient, nullptr, nodes));
        for (int k = 0; k <= 8; ++k)
          for (int j = 0; j <= 8; ++j)
            for (int i = 0; i <= 8; ++i) {
              const std::ptrdiff_t n = i + nodes.strideY * j + nodes.strideZ * k;
              const float v = gradient ? nodes.shaded[n].value : nodes.values[n];
              ASSERT_EQ(v, node(first[0] + i, first[1] + j, first[2] + k)) << "brick " << b;
            }
        at = gradient ? reinterpret_cast<std::uintptr_t>(nodes.shaded)
                      : reinterpret_cast<std::uintptr_t>(nodes.values);
      };
      std::uintptr_t lo = UINTPTR_MAX, hi = 0, at = 0;
      for (int b = 0; b < 64; ++b) {
        check(b, at);
        lo = std::min(lo, at), hi = std::max(hi, at);
      }
      const std::size_t record = gradient ? sizeof(ShadedNode) : sizeof(float);
      EXPECT_LT((hi - lo) / record, std::size_t(64) * BrickNodeCache::kNodes);
      for (int b = 0; b < 64; ++b) check(b, at);  // each still its own after the others
    }).join();
  }
}

}  // namespace
}  // namespace voxsurf
