// HitHistory: total order, cluster resolution (duplicates, enter/exit pairs, coplanar objects),
// deferral until a cluster is complete, and independence from insertion order.
#include "surface/HitHistory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

namespace voxsurf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

SurfaceHit hit(double t, std::uint32_t object, std::uint32_t primitive, bool front) {
  SurfaceHit h;
  h.t = t;
  h.object = object;
  h.primitive = primitive;
  h.triangle = 1000 * object + primitive;
  h.front = front;
  return h;
}

using Key = std::tuple<double, std::uint32_t, std::uint32_t, bool,
                       bool>;  // t, object, primitive, front, changesState

// All events, cluster by cluster; a cluster boundary is marked by a Key with object = 999.
std::vector<Key> drain(HitHistory& hh) {
  std::vector<Key> out;
  std::vector<SurfaceHit> ev;
  while (hh.takeCluster(kInf, true, ev)) {
    for (const auto& e : ev) out.emplace_back(e.t, e.object, e.primitive, e.front, e.changesState);
    out.emplace_back(0.0, 999u, 0u, false, false);
  }
  return out;
}

const Key kEnd{0.0, 999u, 0u, false, false};

TEST(HitHistory, SeparateHitsComeOutInTOrderOnePerCluster) {
  HitHistory hh;
  hh.clear(1e-9, 0);
  for (const auto& h :
       {hit(3.0, 0, 5, true), hit(1.0, 2, 0, true), hit(2.0, 0, 1, false), hit(0.5, 3, 9, true)})
    hh.insert(h);
  EXPECT_EQ(hh.pending(), 4u);
  const std::vector<Key> expect = {{0.5, 3, 9, true, true},  kEnd, {1.0, 2, 0, true, true}, kEnd,
                                   {2.0, 0, 1, false, true}, kEnd, {3.0, 0, 5, true, true}, kEnd};
  EXPECT_EQ(drain(hh), expect);
  EXPECT_EQ(hh.pending(), 0u);
}

TEST(HitHistory, DuplicatesOfOneCrossingResolveToTheFirstInOrder) {
  HitHistory hh;
  hh.clear(1e-7, 0);
  hh.insert(hit(1.0, 0, 4, true));
  hh.insert(hit(1.0 + 5e-8, 0, 2, true));
  hh.insert(hit(1.0 - 5e-8, 0, 8, true));
  const std::vector<Key> expect = {{1.0 - 5e-8, 0, 8, true, true}, kEnd};
  EXPECT_EQ(drain(hh), expect);
}

TEST(HitHistory, EnterExitPairOfOneObjectLeavesTheStateUnchanged) {
  HitHistory hh;
  hh.clear(1e-7, 0);
  hh.insert(hit(2.0, 0, 3, false));
  hh.insert(hit(2.0, 0, 1, true));
  hh.insert(hit(2.0 + 1e-8, 0, 7, true));
  const auto out = drain(hh);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(std::get<2>(out[0]), 1u);  // the first in (t, object, primitive) order is shaded
  EXPECT_FALSE(std::get<4>(out[0]));   // ... and does not toggle
}

TEST(HitHistory, CoplanarObjectsResolveInObjectOrderWhateverTheirT) {
  HitHistory hh;
  hh.clear(1e-7, 0);
  hh.insert(hit(1.0, 2, 0, true));
  hh.insert(hit(1.0 + 5e-8, 0, 9, false));
  hh.insert(hit(1.0 + 6e-8, 1, 3, true));
  hh.insert(hit(1.0 + 1e-6, 0, 1, true));  // beyond the tolerance: its own cluster
  const std::vector<Key> expect = {{1.0 + 5e-8, 0, 9, false, true}, {1.0 + 6e-8, 1, 3, true, true},
                                   {1.0, 2, 0, true, true},         kEnd,
                                   {1.0 + 1e-6, 0, 1, true, true},  kEnd};
  EXPECT_EQ(drain(hh), expect);
}

TEST(HitHistory, ClustersAreChainsOfNeighboursWithinTolerance) {
  HitHistory hh;
  hh.clear(0.0, 1.0);  // absolute tolerance 1
  hh.insert(hit(0.0, 0, 0, true));
  hh.insert(hit(0.9, 0, 1, true));
  hh.insert(hit(1.8, 0, 2, true));
  hh.insert(hit(3.0, 0, 3, true));
  const std::vector<Key> expect = {{0.0, 0, 0, true, true}, kEnd, {3.0, 0, 3, true, true}, kEnd};
  EXPECT_EQ(drain(hh), expect);
}

TEST(HitHistory, AClusterWaitsUntilNoUntestedTriangleCanJoinIt) {
  HitHistory hh;
  hh.clear(0.0, 0.1);
  hh.insert(hit(0.95, 0, 0, true));
  std::vector<SurfaceHit> ev;
  EXPECT_FALSE(hh.takeCluster(1.0, false, ev))
      << "0.95 + 0.1 > 1.0: a hit from the next cell could still join";
  EXPECT_FALSE(hh.takeCluster(0.9, false, ev)) << "the cluster starts after the limit";
  hh.insert(hit(1.02, 0, 1, true));  // the next cell's duplicate
  ASSERT_TRUE(hh.takeCluster(2.0, false, ev));
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].primitive, 0u);
  EXPECT_FALSE(hh.takeCluster(2.0, false, ev));
  // The final flush hands out an incomplete-looking cluster anyway.
  hh.insert(hit(5.0, 1, 0, false));
  EXPECT_FALSE(hh.takeCluster(5.05, false, ev));
  EXPECT_TRUE(hh.takeCluster(5.05, true, ev));
}

// Former BUG cases (order-dependent results under the insertion-time merge and the
// non-transitive comparator): every permutation now gives one event stream.
TEST(HitHistory, ResultIsIndependentOfInsertionOrder) {
  const std::vector<std::vector<SurfaceHit>> sets = {
      {hit(0.0, 2, 0, true), hit(0.6, 1, 0, true), hit(1.2, 0, 0, true)},  // non-transitive order
      {hit(0.0, 0, 0, true), hit(0.6, 0, 1, true), hit(1.2, 0, 2, true)},  // merge chain
      {hit(1.0, 0, 3, true), hit(1.3, 0, 1, true), hit(0.8, 0, 7, true), hit(1.0, 0, 2, false),
       hit(1.0, 1, 0, true), hit(2.0, 0, 4, false), hit(2.0, 0, 5, false), hit(7.0, 0, 6, true)},
  };
  long perms = 0;
  for (const auto& set : sets) {
    std::vector<std::size_t> perm(set.size());
    for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = i;
    std::vector<Key> first;
    bool haveFirst = false;
    do {
      HitHistory hh;
      hh.clear(0.0, 1.0);
      for (std::size_t i : perm) hh.insert(set[i]);
      const auto k = drain(hh);
      if (!haveFirst) {
        first = k;
        haveFirst = true;
      }
      ASSERT_EQ(k, first) << "permutation " << perms;
      ++perms;
    } while (std::next_permutation(perm.begin(), perm.end()));
  }
  std::printf("[ HitHistory ] %ld permutations: one event stream per set\n", perms);
}

TEST(HitHistory, RandomOrdersOfClusteredHitsGiveOneEventStream) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> jitter(-4e-8, 4e-8);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<SurfaceHit> set;
    std::uint32_t prim = 0;
    for (int c = 0; c < 6; ++c) {
      const double t = 1.0 + c * 1e-3;
      for (std::uint32_t obj = 0; obj < 3; ++obj)
        for (int f = 0; f < 2; ++f)
          for (int r = 0; r < int(rng() % 4); ++r) set.push_back(hit(t + jitter(rng), obj, prim++, f == 1));
    }
    std::vector<Key> first;
    for (int order = 0; order < 30; ++order) {
      std::shuffle(set.begin(), set.end(), rng);
      HitHistory hh;
      hh.clear(1e-7, 0);
      for (const auto& h : set) hh.insert(h);
      const auto k = drain(hh);
      if (order == 0) first = k;
      ASSERT_EQ(k, first);
    }
  }
}

}  // namespace
}  // namespace voxsurf
