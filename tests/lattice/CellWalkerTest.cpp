// CellWalker (3-D DDA on a non-uniform lattice) against an independent brute-force oracle:
// every cell's box is intersected with the ray by a slab test, t = (c - o) / d per plane in
// double, and the cells with a positive-length overlap inside [tMin, tMax] are sorted by t0.
// The walker must report exactly those cells, in that order, with the same t0 / t1.
#include "lattice/CellWalker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace voxsurf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------------------------
// Oracle
// ---------------------------------------------------------------------------------------------
std::vector<CellSpan> oracleCells(const Lattice& L, const Vec3& o, const Vec3& d, double tMin, double tMax) {
  std::vector<CellSpan> out;
  if (d.x == 0.0 && d.y == 0.0 && d.z == 0.0) return out;  // contract: zero direction -> nothing
  std::vector<std::pair<double, double>> iv[3];
  for (int a = 0; a < 3; ++a) {
    const std::size_t s = std::size_t(a);
    const int n = L.cellCount(a);
    for (int i = 0; i < n; ++i) {
      const double lo = L.coord(a, i), hi = L.coord(a, i + 1);
      if (d[s] != 0.0) {
        double ta = (lo - o[s]) / d[s], tb = (hi - o[s]) / d[s];
        if (ta > tb) std::swap(ta, tb);
        iv[a].push_back({ta, tb});
      } else {
        const bool in = (lo <= o[s] && o[s] < hi) || (i == n - 1 && o[s] == hi);
        iv[a].push_back(in ? std::make_pair(-kInf, kInf) : std::make_pair(kInf, -kInf));
      }
    }
  }
  for (int i = 0; i < L.cellCount(0); ++i) {
    const double a0 = std::max(tMin, iv[0][std::size_t(i)].first);
    const double a1 = std::min(tMax, iv[0][std::size_t(i)].second);
    if (!(a1 > a0)) continue;
    for (int j = 0; j < L.cellCount(1); ++j) {
      const double b0 = std::max(a0, iv[1][std::size_t(j)].first);
      const double b1 = std::min(a1, iv[1][std::size_t(j)].second);
      if (!(b1 > b0)) continue;
      for (int k = 0; k < L.cellCount(2); ++k) {
        const double c0 = std::max(b0, iv[2][std::size_t(k)].first);
        const double c1 = std::min(b1, iv[2][std::size_t(k)].second);
        if (!(c1 > c0)) continue;
        out.push_back(CellSpan{{i, j, k}, c0, c1});
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const CellSpan& p, const CellSpan& q) { return p.t0 < q.t0; });
  return out;
}

// Runs the walker to completion; fails if it does not stop within (nx + ny + nz) cells.
std::vector<CellSpan> walk(const Lattice& L, const Vec3& o, const Vec3& d, double tMin, double tMax,
                           bool* bounded = nullptr) {
  std::vector<CellSpan> out;
  CellWalker w(L, o, d, tMin, tMax);
  CellSpan s;
  const std::size_t limit = std::size_t(L.cellCount(0) + L.cellCount(1) + L.cellCount(2));
  while (w.next(s)) {
    out.push_back(s);
    if (out.size() > limit + 1) break;
  }
  if (bounded) *bounded = out.size() <= limit;
  return out;
}

std::string describe(const Vec3& o, const Vec3& d, double tMin, double tMax) {
  std::ostringstream os;
  os.precision(17);
  os << "o=(" << o.x << "," << o.y << "," << o.z << ") d=(" << d.x << "," << d.y << "," << d.z << ") t=["
     << tMin << "," << tMax << "]";
  return os.str();
}

std::string dump(const std::vector<CellSpan>& v) {
  std::ostringstream os;
  os.precision(17);
  for (const auto& s : v)
    os << " (" << s.cell[0] << "," << s.cell[1] << "," << s.cell[2] << ")[" << s.t0 << "," << s.t1 << "]";
  return os.str();
}

bool closeRel(double a, double b, double rel) {
  if (a == b) return true;
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b));
}

// Returns an empty string when equal (cells identical, t within `rel`, 0 = bit-exact).
std::string compareSpans(const std::vector<CellSpan>& got, const std::vector<CellSpan>& want,
                         double rel = 0.0) {
  bool ok = got.size() == want.size();
  for (std::size_t i = 0; ok && i < got.size(); ++i)
    ok = got[i].cell == want[i].cell && closeRel(got[i].t0, want[i].t0, rel) &&
         closeRel(got[i].t1, want[i].t1, rel);
  if (ok) return {};
  return "\n  walker:" + dump(got) + "\n  oracle:" + dump(want);
}

// Invariants of the contract that do not need the oracle.
std::string checkInvariants(const std::vector<CellSpan>& v, double tMin, double tMax) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!(v[i].t1 > v[i].t0)) return "zero-length visit at " + std::to_string(i) + dump(v);
    if (v[i].t0 < tMin || v[i].t1 > tMax) return "span outside [tMin, tMax]" + dump(v);
    if (i > 0) {
      if (v[i].t0 != v[i - 1].t1) return "non-contiguous spans at " + std::to_string(i) + dump(v);
      for (std::size_t a = 0; a < 3; ++a)
        if (std::abs(v[i].cell[a] - v[i - 1].cell[a]) > 1) return "jump of more than one cell" + dump(v);
      if (v[i].cell == v[i - 1].cell) return "cell repeated" + dump(v);
    }
  }
  return {};
}

struct Checker {
  long rays = 0, cells = 0, failures = 0;
  // Compares walker against oracle for one ray; returns the walker's list.
  std::vector<CellSpan> check(const Lattice& L, const Vec3& o, const Vec3& d, double tMin, double tMax,
                              double rel = 0.0) {
    ++rays;
    bool bounded = false;
    const auto got = walk(L, o, d, tMin, tMax, &bounded);
    const auto want = oracleCells(L, o, d, tMin, tMax);
    cells += long(got.size());
    const std::string diff = compareSpans(got, want, rel);
    const std::string inv = checkInvariants(got, tMin, tMax);
    if (!diff.empty() || !inv.empty() || !bounded) {
      if (++failures <= 10)
        ADD_FAILURE() << describe(o, d, tMin, tMax) << diff << (inv.empty() ? "" : "\n  " + inv)
                      << (bounded ? "" : "\n  walk did not terminate within nx+ny+nz cells");
    }
    return got;
  }
  void report(const char* what) const {
    std::printf("[ CellWalker ] %s: %ld rays checked against the oracle, %ld cells, %ld failures\n", what,
                rays, cells, failures);
    EXPECT_EQ(failures, 0);
  }
};

std::vector<double> uniformAxis(int cells, double width, double origin = 0.0) {
  std::vector<double> c;
  for (int i = 0; i <= cells; ++i) c.push_back(origin + double(i) * width);
  return c;
}

std::vector<double> randomAxis(std::mt19937_64& rng, int cells) {
  std::uniform_real_distribution<double> start(-5, 5), width(0.01, 2.0), pick(0, 1);
  std::vector<double> c{start(rng)};
  for (int i = 0; i < cells; ++i) {
    const double p = pick(rng);
    const double w = p < 0.1 ? 1e-6 * (1 + pick(rng)) : (p < 0.2 ? 1.0 : width(rng));
    c.push_back(c.back() + w);
  }
  return c;
}

// ---------------------------------------------------------------------------------------------
// Random rays on random non-uniform grids
// ---------------------------------------------------------------------------------------------
TEST(CellWalker, MatchesOracleOnRandomRaysAndRandomNonUniformGrids) {
  std::mt19937_64 rng(20240611);
  std::uniform_int_distribution<int> ncells(1, 12);
  std::uniform_real_distribution<double> u01(0, 1);
  std::normal_distribution<double> gauss(0, 1);
  Checker chk;
  long inside = 0, outside = 0;
  for (int g = 0; g < 250; ++g) {
    const Lattice L(randomAxis(rng, ncells(rng)), randomAxis(rng, ncells(rng)), randomAxis(rng, ncells(rng)));
    const Box3 b = L.bounds();
    for (int r = 0; r < 40; ++r) {
      Vec3 o, d;
      const bool in = u01(rng) < 0.5;
      for (std::size_t a = 0; a < 3; ++a) {
        const double lo = b.lo[a], hi = b.hi[a], e = hi - lo;
        o[a] = in ? lo + e * u01(rng) : lo - e + 3 * e * u01(rng);
        // Snap to a node coordinate now and then (origins on cell faces and edges).
        if (u01(rng) < 0.15) o[a] = L.coord(int(a), int(u01(rng) * L.nodeCount(int(a)) * 0.999));
      }
      if (u01(rng) < 0.25) {
        // Aim at a random vertex (rays through vertices).
        for (std::size_t a = 0; a < 3; ++a)
          d[a] = L.coord(int(a), int(u01(rng) * L.nodeCount(int(a)) * 0.999)) - o[a];
      } else {
        d = {gauss(rng), gauss(rng), gauss(rng)};
      }
      for (std::size_t a = 0; a < 3; ++a) {
        const double p = u01(rng);
        if (p < 0.08)
          d[a] = 0.0;
        else if (p < 0.12)
          d[a] = -0.0;
        else if (p < 0.14)
          d[a] = std::copysign(1e-9, d[a]);
      }
      const double pt = u01(rng);
      const double tMin = pt < 0.5 ? 0.0 : (pt < 0.7 ? -kInf : 3 * gauss(rng));
      const double tMax = u01(rng) < 0.6 ? kInf : tMin + 4 * u01(rng);
      const bool oInside =
          o.x >= b.lo.x && o.x <= b.hi.x && o.y >= b.lo.y && o.y <= b.hi.y && o.z >= b.lo.z && o.z <= b.hi.z;
      (oInside ? inside : outside)++;
      chk.check(L, o, d, tMin, tMax);
    }
  }
  std::printf("[ CellWalker ] random: origins inside %ld, outside %ld\n", inside, outside);
  EXPECT_GE(chk.rays, 10000);
  EXPECT_GT(inside, 2000);
  EXPECT_GT(outside, 2000);
  EXPECT_GT(chk.cells, 20000);
  chk.report("random rays, random non-uniform grids");
}

// ---------------------------------------------------------------------------------------------
// Axis-parallel rays: +0, -0 and 1e-9 components, both directions (hard case 14)
// ---------------------------------------------------------------------------------------------
TEST(CellWalker, AxisParallelRaysWithSignedZeroAndTinyComponents) {
  Checker chk;
  for (const double width : {0.25, 0.1, 1.0 / 3.0}) {
    const int n = 8;
    const std::vector<double> pos = uniformAxis(n, width);
    // Mirrored axis -n*w .. 0 for negative directions, so that the plane times from the origin
    // at 0 are exactly i * width in both directions.
    std::vector<double> neg;
    for (int i = n; i >= 0; --i) neg.push_back(-(double(i) * width));
    const double top = pos.back();
    // Transverse positions: interior, an interior plane, the first and the last node.
    const double transverse[] = {2.5 * width, 3 * width, 0.0, top, pos[5]};
    for (int axis = 0; axis < 3; ++axis) {
      const std::size_t s = std::size_t(axis), p = std::size_t((axis + 1) % 3),
                        q = std::size_t((axis + 2) % 3);
      for (const double tp : transverse)
        for (const double tq : transverse)
          for (const int dirSign : {+1, -1}) {
            std::vector<double> axes[3] = {pos, pos, pos};
            if (dirSign < 0) axes[s] = neg;
            const Lattice L(axes[0], axes[1], axes[2]);
            Vec3 o;
            o[p] = tp;
            o[q] = tq;
            o[s] = 0.0;  // origin on the first face (+) or the last face (-)
            std::vector<CellSpan> lists[4];
            const double zeros[4][2] = {{0.0, 0.0}, {-0.0, -0.0}, {0.0, -0.0}, {-0.0, 0.0}};
            for (int z = 0; z < 4; ++z) {
              Vec3 d;
              d[s] = double(dirSign);
              d[p] = zeros[z][0];
              d[q] = zeros[z][1];
              lists[z] = chk.check(L, o, d, 0.0, kInf);
            }
            for (int z = 1; z < 4; ++z)
              EXPECT_EQ(compareSpans(lists[z], lists[0]), "") << "+0/-0 lists differ";
            // n cells, times exactly i * width (the node coordinates), transverse cell by the
            // half-open rule.
            ASSERT_EQ(lists[0].size(), std::size_t(n));
            const int cp = std::min(int(std::floor(tp / width + 1e-9)), n - 1);
            const int cq = std::min(int(std::floor(tq / width + 1e-9)), n - 1);
            for (int i = 0; i < n; ++i) {
              const CellSpan& sp = lists[0][std::size_t(i)];
              EXPECT_EQ(sp.cell[s], dirSign > 0 ? i : n - 1 - i);
              EXPECT_EQ(sp.cell[p], cp);
              EXPECT_EQ(sp.cell[q], cq);
              EXPECT_EQ(sp.t0, double(i) * width);
              EXPECT_EQ(sp.t1, double(i + 1) * width);
            }
            // 1e-9 transverse components: the oracle decides; where the origin is inside a
            // transverse slab (not on a plane) the list is the zero-component one.
            for (const double e1 : {1e-9, -1e-9})
              for (const double e2 : {1e-9, -1e-9, 0.0}) {
                Vec3 d;
                d[s] = double(dirSign);
                d[p] = e1;
                d[q] = e2;
                const auto got = chk.check(L, o, d, 0.0, kInf);
                const bool pInterior = tp == 2.5 * width;
                const bool qInterior = tq == 2.5 * width || e2 == 0.0;
                if (pInterior && qInterior) {
                  EXPECT_EQ(compareSpans(got, lists[0]), "") << "1e-9 component";
                }
              }
          }
    }
  }
  chk.report("axis-parallel rays (+0, -0, 1e-9)");
}

// A transverse component of +1e-9 from a grid plane stays in the cell above; -1e-9 steps into
// the cell below at once (the oracle agrees; spelled out here as a named check).
TEST(CellWalker, TinyTransverseComponentFromAPlanePicksTheCellItEnters) {
  const Lattice L(uniformAxis(4, 1.0), uniformAxis(4, 1.0), uniformAxis(4, 1.0));
  const auto up = walk(L, {0.0, 2.0, 0.5}, {1.0, 1e-9, 0.0}, 0.0, kInf);
  const auto down = walk(L, {0.0, 2.0, 0.5}, {1.0, -1e-9, 0.0}, 0.0, kInf);
  ASSERT_EQ(up.size(), 4u);
  ASSERT_EQ(down.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(up[i].cell, (CellIndex{int(i), 2, 0}));
    EXPECT_EQ(down[i].cell, (CellIndex{int(i), 1, 0}));
  }
}

// ---------------------------------------------------------------------------------------------
// Rays through vertices and along edges and faces (hard case 15)
// ---------------------------------------------------------------------------------------------
TEST(CellWalker, RaysThroughVerticesAndAlongEdgesHaveNoZeroLengthVisits) {
  Checker chk;
  // Uniform dyadic grid: integer-step directions from a vertex pass exactly through vertices.
  {
    const int n = 8;
    const Lattice L(uniformAxis(n, 0.5), uniformAxis(n, 0.5), uniformAxis(n, 0.5));
    const int steps[][3] = {{1, 1, 1}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}, {2, 1, 1},
                            {1, 2, 0}, {1, 1, 2}, {3, 2, 1}, {2, 2, 1}, {1, 0, 0}};
    long diagonals = 0;
    for (const auto& st : steps)
      for (int sx : {1, -1})
        for (int sy : {1, -1})
          for (int sz : {1, -1})
            for (int i0 = 0; i0 <= n; i0 += 2)
              for (int j0 = 0; j0 <= n; j0 += 4)
                for (int k0 = 0; k0 <= n; k0 += 4) {
                  const Vec3 o{0.5 * i0, 0.5 * j0, 0.5 * k0};
                  const Vec3 d{double(sx * st[0]), double(sy * st[1]), double(sz * st[2])};
                  const auto got = chk.check(L, o, d, 0.0, kInf);
                  // The main diagonal from a corner steps all three axes at every vertex.
                  if (st[0] == 1 && st[1] == 1 && st[2] == 1 && !got.empty()) {
                    ++diagonals;
                    for (std::size_t c = 1; c < got.size(); ++c)
                      for (std::size_t a = 0; a < 3; ++a)
                        EXPECT_EQ(std::abs(got[c].cell[a] - got[c - 1].cell[a]), 1);
                  }
                  // Also from outside the grid, aimed through the vertex.
                  chk.check(L, o - d * 3.0, d, 0.0, kInf);
                  chk.check(L, o - d * 3.0, d, -kInf, kInf);
                }
    EXPECT_GT(diagonals, 0);
    // Corner to corner: exactly n cells on the diagonal, t exactly i * 0.5.
    const auto diag = walk(L, {0, 0, 0}, {1, 1, 1}, 0.0, kInf);
    ASSERT_EQ(diag.size(), std::size_t(n));
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(diag[std::size_t(i)].cell, (CellIndex{i, i, i}));
      EXPECT_EQ(diag[std::size_t(i)].t0, 0.5 * i);
      EXPECT_EQ(diag[std::size_t(i)].t1, 0.5 * (i + 1));
    }
  }
  // Non-uniform grid: vertex to vertex (three planes tie exactly at t = 1), and rays lying in
  // grid planes (one zero component) and along grid edges (two zero components).
  {
    const std::vector<double> xs{0.0, 0.5, 1.5, 1.75, 3.0, 3.1}, ys{-2.0, -1.0, 0.3, 0.7, 2.0},
        zs{1.0, 1.2, 1.4, 2.9, 3.0, 5.0, 5.5};
    const Lattice L(xs, ys, zs);
    for (std::size_t i = 0; i < xs.size(); ++i)
      for (std::size_t j = 0; j < ys.size(); ++j)
        for (std::size_t k = 0; k < zs.size(); ++k) {
          const Vec3 o{xs[i], ys[j], zs[k]};
          for (std::size_t i1 = 0; i1 < xs.size(); i1 += 2)
            for (std::size_t j1 = 0; j1 < ys.size(); j1 += 2)
              for (std::size_t k1 = 0; k1 < zs.size(); k1 += 3) {
                const Vec3 d = Vec3{xs[i1], ys[j1], zs[k1]} - o;
                chk.check(L, o, d, 0.0, kInf);
                chk.check(L, o, d, 0.0, 1.0);
              }
          for (int a = 0; a < 3; ++a)
            for (int sgn : {1, -1}) {
              Vec3 d{0.3 * sgn, -0.7 * sgn, 0.45 * sgn};
              d[std::size_t(a)] = 0.0;  // in a grid plane
              chk.check(L, o, d, 0.0, kInf);
              d[std::size_t(a)] = -0.0;
              chk.check(L, o, d, 0.0, kInf);
              Vec3 e;
              e[std::size_t(a)] = double(sgn);  // along a grid edge
              chk.check(L, o, e, 0.0, kInf);
              chk.check(L, o - e * 10.0, e, 0.0, kInf);
            }
        }
  }
  chk.report("vertex, edge and in-plane rays");
}

// ---------------------------------------------------------------------------------------------
// Origin exactly on a cell face (hard case 16)
// ---------------------------------------------------------------------------------------------
TEST(CellWalker, OriginOnACellFaceStartsInTheCellItEnters) {
  const std::vector<double> xs{0.0, 0.3, 0.35, 1.0, 2.5}, ys{0.0, 1.0, 2.0}, zs{-1.0, 0.0, 1.0};
  const Lattice L(xs, ys, zs);
  Checker chk;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int axis = 0; axis < 3; ++axis) {
    const std::size_t s = std::size_t(axis);
    for (int f = 0; f < L.nodeCount(axis); ++f)
      for (int sgn : {1, -1})
        for (int r = 0; r < 20; ++r) {
          Vec3 o{0.7, 0.5, 0.25};
          o[s] = L.coord(axis, f);
          Vec3 d{u(rng), u(rng), u(rng)};
          d[s] = sgn * (0.1 + std::abs(d[s]));
          const auto got = chk.check(L, o, d, 0.0, kInf);
          const int expectCell = sgn > 0 ? f : f - 1;
          if (expectCell < 0 || expectCell >= L.cellCount(axis)) {
            EXPECT_TRUE(got.empty()) << "leaving through the face it starts on";
            continue;
          }
          ASSERT_FALSE(got.empty());
          EXPECT_EQ(got.front().cell[s], expectCell) << "axis " << axis << " face " << f << " sign " << sgn;
          EXPECT_EQ(got.front().t0, 0.0);
        }
  }
  chk.report("origins on cell faces");
}

// ---------------------------------------------------------------------------------------------
// Width ratios of 1e6 and stretched grids (hard case 17)
// ---------------------------------------------------------------------------------------------
std::vector<double> thinThickAxis(int pairs, double origin) {
  std::vector<double> c{origin};
  for (int i = 0; i < pairs; ++i) {
    c.push_back(c.back() + 2.0);
    c.push_back(c.back() + 1e-6);
  }
  c.push_back(c.back() + 2.0);
  return c;
}

// Chord of the ray through the lattice box within [tMin, inf), in long double.
long double exactChord(const Lattice& L, const Vec3& o, const Vec3& d) {
  long double t0 = 0, t1 = kInf;
  for (int a = 0; a < 3; ++a) {
    const std::size_t s = std::size_t(a);
    const long double ta = ((long double)L.coord(a, 0) - o[s]) / d[s];
    const long double tb = ((long double)L.coord(a, L.nodeCount(a) - 1) - o[s]) / d[s];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  return t1 > t0 ? t1 - t0 : 0;
}

TEST(CellWalker, WidthRatioOneMillionGivesExactChordSums) {
  std::vector<double> geometric{0.0};
  for (int i = 0; i < 40; ++i) geometric.push_back(geometric.back() + 1e-5 * std::pow(1.5, i));
  const Lattice grids[] = {
      Lattice(thinThickAxis(10, 0.0), thinThickAxis(10, -3.0), thinThickAxis(10, 5.0)),
      Lattice(geometric, thinThickAxis(6, 0.0), geometric),
  };
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u01(0, 1);
  std::normal_distribution<double> gauss(0, 1);
  Checker chk;
  double worstRel = 0;
  long thinVisits = 0;
  for (const Lattice& L : grids) {
    const Box3 b = L.bounds();
    const Vec3 ext = b.hi - b.lo;
    for (int r = 0; r < 2000; ++r) {
      // From outside the box through a random interior point.
      Vec3 target{b.lo.x + ext.x * u01(rng), b.lo.y + ext.y * u01(rng), b.lo.z + ext.z * u01(rng)};
      Vec3 d{gauss(rng), gauss(rng), gauss(rng)};
      d = normalize(d);
      const double reach = 2 * length(ext);
      const Vec3 o = target - d * reach;
      const auto got = chk.check(L, o, d, 0.0, kInf);
      double sum = 0;
      for (const auto& s : got) {
        sum += s.t1 - s.t0;
        for (int a = 0; a < 3; ++a)
          if (L.coord(a, s.cell[std::size_t(a)] + 1) - L.coord(a, s.cell[std::size_t(a)]) < 1e-5)
            ++thinVisits;
      }
      const long double chord = exactChord(L, o, d);
      ASSERT_GT(chord, 0.0L);
      const double rel = double(std::abs((long double)sum - chord) / chord);
      worstRel = std::max(worstRel, rel);
      EXPECT_LE(rel, 1e-12) << describe(o, d, 0, kInf);
    }
    // Axis-parallel rays visit every thin cell, each with length equal to its width.
    for (int axis = 0; axis < 3; ++axis) {
      Vec3 o{b.lo.x + 0.3 * ext.x, b.lo.y + 0.6 * ext.y, b.lo.z + 0.45 * ext.z};
      o[std::size_t(axis)] = b.lo[std::size_t(axis)] - 1.0;
      Vec3 d;
      d[std::size_t(axis)] = 1.0;
      const auto got = chk.check(L, o, d, 0.0, kInf);
      ASSERT_EQ(got.size(), std::size_t(L.cellCount(axis)));
      for (std::size_t i = 0; i < got.size(); ++i) {
        const double w = L.coord(axis, int(i) + 1) - L.coord(axis, int(i));
        EXPECT_NEAR(got[i].t1 - got[i].t0, w, 1e-15 * (std::abs(L.coord(axis, int(i))) + 2.0));
      }
    }
  }
  std::printf("[ CellWalker ] 1e6 ratio: worst relative chord error %.3g, thin-cell visits %ld\n", worstRel,
              thinVisits);
  EXPECT_GT(thinVisits, 1000);
  chk.report("1e6 width ratio and stretched grids");
}

// ---------------------------------------------------------------------------------------------
// Grids shifted far from the origin (hard case 18)
// ---------------------------------------------------------------------------------------------
TEST(CellWalker, ShiftedGridsGiveTheSameCellsAsUnshifted) {
  std::mt19937_64 rng(1234);
  std::uniform_int_distribution<int> ncells(2, 10), q(1, 512);
  std::uniform_real_distribution<double> u01(0, 1);
  std::normal_distribution<double> gauss(0, 1);
  Checker chk;
  long exactRays = 0, randomRays = 0;
  // Dyadic coordinates (multiples of 1/1024): shifting is exact, so every plane time c - o is
  // bit-identical and the lists must match bit for bit, including vertex-aimed rays.
  auto dyadicAxis = [&](int n) {
    std::vector<double> c{double(q(rng) - 256) / 1024.0};
    for (int i = 0; i < n; ++i) c.push_back(c.back() + double(q(rng)) / 1024.0);
    return c;
  };
  auto shifted = [](std::vector<double> c, double s) {
    for (double& x : c) x += s;
    return c;
  };
  for (const double shift : {1e3, 1e4, 1e5, 1e6, 1e7}) {
    for (int g = 0; g < 20; ++g) {
      const std::vector<double> ax[3] = {dyadicAxis(ncells(rng)), dyadicAxis(ncells(rng)),
                                         dyadicAxis(ncells(rng))};
      const Lattice L0(ax[0], ax[1], ax[2]);
      const Lattice L1(shifted(ax[0], shift), shifted(ax[1], shift), shifted(ax[2], shift));
      for (int r = 0; r < 50; ++r) {
        Vec3 o, d;
        for (std::size_t a = 0; a < 3; ++a) {
          o[a] =
              std::round((ax[a].front() - 1 + (ax[a].back() - ax[a].front() + 2) * u01(rng)) * 1024) / 1024;
          if (u01(rng) < 0.2) o[a] = ax[a][std::size_t(u01(rng) * double(ax[a].size()) * 0.999)];
        }
        if (u01(rng) < 0.3) {
          for (std::size_t a = 0; a < 3; ++a)
            d[a] = ax[a][std::size_t(u01(rng) * double(ax[a].size()) * 0.999)] - o[a];
        } else {
          d = {gauss(rng), gauss(rng), gauss(rng)};
        }
        const auto a0 = chk.check(L0, o, d, 0.0, kInf);
        const auto a1 = chk.check(L1, o + Vec3{shift, shift, shift}, d, 0.0, kInf);
        ++exactRays;
        EXPECT_EQ(compareSpans(a1, a0), "") << "shift " << shift << " " << describe(o, d, 0, kInf);
      }
    }
    // Arbitrary (non-dyadic) coordinates: the shifted lattice is rounded, so only the cells
    // must agree; times agree to the rounding of the shifted coordinates.
    for (int g = 0; g < 20; ++g) {
      const std::vector<double> ax[3] = {randomAxis(rng, ncells(rng)), randomAxis(rng, ncells(rng)),
                                         randomAxis(rng, ncells(rng))};
      const Lattice L0(ax[0], ax[1], ax[2]);
      const Lattice L1(shifted(ax[0], shift), shifted(ax[1], shift), shifted(ax[2], shift));
      for (int r = 0; r < 50; ++r) {
        Vec3 o, d;
        for (std::size_t a = 0; a < 3; ++a) {
          o[a] = ax[a].front() - 1 + (ax[a].back() - ax[a].front() + 2) * u01(rng);
          d[a] = std::copysign(0.2 + std::abs(gauss(rng)), gauss(rng));
        }
        const auto a0 = chk.check(L0, o, d, 0.0, kInf);
        const auto a1 = chk.check(L1, o + Vec3{shift, shift, shift}, d, 0.0, kInf);
        ++randomRays;
        bool same = a0.size() == a1.size();
        const double tol = 16 * shift * std::numeric_limits<double>::epsilon() / 0.2;
        for (std::size_t i = 0; same && i < a0.size(); ++i)
          same = a0[i].cell == a1[i].cell && std::abs(a0[i].t0 - a1[i].t0) <= tol &&
                 std::abs(a0[i].t1 - a1[i].t1) <= tol;
        EXPECT_TRUE(same) << "shift " << shift << " " << describe(o, d, 0, kInf) << compareSpans(a1, a0);
      }
    }
  }
  std::printf("[ CellWalker ] shifted: %ld bit-exact ray pairs, %ld rounded ray pairs\n", exactRays,
              randomRays);
  chk.report("shifted grids (1e3..1e7)");
}

// ---------------------------------------------------------------------------------------------
// Invalid input (hard case 29)
// ---------------------------------------------------------------------------------------------
TEST(CellWalker, NonFiniteOrZeroInputAndEmptyIntervalsYieldNoCells) {
  const Lattice L(uniformAxis(5, 1.0), uniformAxis(5, 1.0), uniformAxis(5, 1.0));
  const Vec3 o{0.5, 0.5, 0.5}, d{1.0, 0.3, 0.2};
  const double bad[] = {kNaN, kInf, -kInf};
  long rays = 0;
  auto expectNone = [&](const Vec3& oo, const Vec3& dd, double tMin, double tMax) {
    ++rays;
    CellWalker w(L, oo, dd, tMin, tMax);
    CellSpan s;
    int n = 0;
    while (w.next(s) && n < 100) ++n;
    EXPECT_EQ(n, 0) << describe(oo, dd, tMin, tMax);
    EXPECT_FALSE(w.next(s)) << "next() after the end must stay false";
  };
  for (std::size_t a = 0; a < 3; ++a)
    for (double v : bad) {
      Vec3 oo = o, dd = d;
      oo[a] = v;
      expectNone(oo, d, 0.0, kInf);
      dd[a] = v;
      expectNone(o, dd, 0.0, kInf);
    }
  expectNone(o, {0.0, 0.0, 0.0}, 0.0, kInf);
  expectNone(o, {-0.0, 0.0, -0.0}, 0.0, kInf);
  expectNone(o, {-0.0, -0.0, -0.0}, -kInf, kInf);
  expectNone(o, d, 1.0, 0.5);  // tMin > tMax
  expectNone(o, d, 2.0, 2.0);  // empty interval: no positive-length span
  expectNone(o, d, kNaN, 1.0);
  expectNone(o, d, 0.0, kNaN);
  expectNone(o, d, kInf, kInf);
  expectNone(o, d, 100.0, kInf);                              // starts past the exit
  expectNone({10.0, 0.5, 0.5}, d, 0.0, kInf);                 // pointing away
  expectNone({0.5, 7.0, 0.5}, {1.0, 0.0, 0.0}, -kInf, kInf);  // parallel, outside the slab
  expectNone({0.5, 5.0 + 1e-15, 0.5}, {1.0, -0.0, 0.0}, -kInf, kInf);
  // An empty (default) lattice.
  {
    const Lattice empty;
    CellWalker w(empty, o, d, 0.0, kInf);
    CellSpan s;
    EXPECT_FALSE(w.next(s));
  }
  // Denormal and huge directions still terminate within nx+ny+nz cells and match the oracle.
  Checker chk;
  for (const Vec3& dd : {Vec3{5e-324, 1.0, 0.0}, Vec3{1e-300, -1e-300, 1e-300}, Vec3{1e300, 1e-300, -1e300},
                         Vec3{-1.0, 4.9e-324, -4.9e-324}})
    for (const Vec3& oo : {o, Vec3{1.0, 2.0, 3.0}, Vec3{-1.0, 2.5, 2.5}}) chk.check(L, oo, dd, 0.0, kInf);
  std::printf("[ CellWalker ] invalid input: %ld rays, all empty\n", rays);
  chk.report("extreme directions");
}

// The entry and exit times clip to [tMin, tMax].
TEST(CellWalker, EntryAndExitTimesAreClipped) {
  const Lattice L(uniformAxis(4, 1.0), uniformAxis(4, 1.0), uniformAxis(4, 1.0));
  CellWalker w(L, {-1.0, 0.5, 0.5}, {1.0, 0.0, 0.0}, 0.0, kInf);
  EXPECT_EQ(w.entryT(), 1.0);
  EXPECT_EQ(w.exitT(), 5.0);
  CellWalker c(L, {-1.0, 0.5, 0.5}, {1.0, 0.0, 0.0}, 1.5, 3.25);
  EXPECT_EQ(c.entryT(), 1.5);
  EXPECT_EQ(c.exitT(), 3.25);
  const auto spans = walk(L, {-1.0, 0.5, 0.5}, {1.0, 0.0, 0.0}, 1.5, 3.25);
  ASSERT_EQ(spans.size(), 3u);
  EXPECT_EQ(spans[0].cell[0], 0);
  EXPECT_EQ(spans[0].t0, 1.5);
  EXPECT_EQ(spans[2].cell[0], 2);
  EXPECT_EQ(spans[2].t1, 3.25);
  CellWalker miss(L, {-1.0, 7.0, 0.5}, {1.0, 0.0, 0.0}, 0.0, kInf);
  EXPECT_GT(miss.entryT(), miss.exitT());
}

}  // namespace
}  // namespace voxsurf

namespace voxsurf {
namespace {

// ---------------------------------------------------------------------------------------------
// jumpTo (the brick skips of the integrator): the rest of the walk is exactly that of a walker
// started at the jump target, for targets on planes (ties, edges, vertices) and between them.
// ---------------------------------------------------------------------------------------------
std::vector<CellSpan> drain(CellWalker& w) {
  std::vector<CellSpan> out;
  CellSpan s;
  while (w.next(s)) out.push_back(s);
  return out;
}

struct JumpCounts {
  long jumps = 0, onPlanes = 0, compared = 0;
};

// For `grids` lattices from makeLattice(rng), random rays (some through a vertex, some parallel
// to an axis): walk a few cells, jump to a plane (a span end) or into a span, and compare the
// rest of the walk with a fresh walker started at the jump target.
template <typename MakeLattice>
void checkJumps(std::mt19937_64& rng, int grids, MakeLattice makeLattice, JumpCounts& n) {
  std::uniform_real_distribution<double> u01(0, 1);
  std::normal_distribution<double> gauss(0, 1);
  long& jumps = n.jumps;
  long& onPlanes = n.onPlanes;
  long& compared = n.compared;
  for (int g = 0; g < grids; ++g) {
    const Lattice L = makeLattice(rng);
    const Box3 b = L.bounds();
    for (int r = 0; r < 30; ++r) {
      Vec3 o, d;
      for (std::size_t a = 0; a < 3; ++a) {
        const double e = b.hi[a] - b.lo[a];
        o[a] = b.lo[a] - e + 3 * e * u01(rng);
        d[a] = u01(rng) < 0.1 ? 0.0 : gauss(rng);
      }
      if (u01(rng) < 0.3)  // through a vertex
        for (std::size_t a = 0; a < 3; ++a)
          d[a] = L.coord(int(a), int(u01(rng) * L.nodeCount(int(a)) * 0.999)) - o[a];
      CellWalker full(L, o, d, 0.0, kInf);
      const std::vector<CellSpan> cells = drain(full);
      if (cells.empty()) continue;
      CellWalker w(L, o, d, 0.0, kInf);
      CellSpan s;
      std::size_t at = 0;  // cells consumed so far
      while (at < cells.size()) {
        // Walk a few cells, then jump to a plane (a span end) or into a span.
        const std::size_t walk = std::size_t(u01(rng) * 3);
        for (std::size_t i = 0; i < walk && at < cells.size(); ++i, ++at) {
          ASSERT_TRUE(w.next(s));
          ASSERT_EQ(s.cell, cells[at].cell);
        }
        if (at >= cells.size()) break;
        const std::size_t target = at + std::size_t(u01(rng) * double(cells.size() - at));
        const bool plane = u01(rng) < 0.5;
        const double t =
            plane ? cells[target].t1 : cells[target].t0 + u01(rng) * (cells[target].t1 - cells[target].t0);
        onPlanes += plane;
        ++jumps;
        w.jumpTo(t);
        CellWalker fresh(L, o, d, t, kInf);
        CellWalker copy = w;
        const std::vector<CellSpan> a = drain(copy), e = drain(fresh);
        ASSERT_EQ(a.size(), e.size()) << "jump to " << t;
        for (std::size_t i = 0; i < a.size(); ++i) {
          ASSERT_EQ(a[i].cell, e[i].cell) << i;
          ASSERT_EQ(a[i].t0, e[i].t0) << i;
          ASSERT_EQ(a[i].t1, e[i].t1) << i;
          ++compared;
        }
        // Where the remaining cells start in the full walk: the first one ending after t.
        at = target + (plane ? 1 : 0);
        if (!plane && a.empty()) break;
        if (!plane) {
          // The jump landed inside cells[target]: consume that partial span.
          ASSERT_TRUE(w.next(s));
          ASSERT_EQ(s.cell, cells[target].cell);
          ASSERT_EQ(s.t0, t);
          at = target + 1;
        }
      }
    }
  }
}

TEST(CellWalker, JumpToContinuesExactlyAsAWalkerStartedThere) {
  std::mt19937_64 rng(77);
  std::uniform_int_distribution<int> ncells(1, 16);
  JumpCounts n;
  checkJumps(
      rng, 150,
      [&](std::mt19937_64& r) {
        return Lattice(randomAxis(r, ncells(r)), randomAxis(r, ncells(r)), randomAxis(r, ncells(r)));
      },
      n);
  EXPECT_GT(n.jumps, 2000);
  EXPECT_GT(n.onPlanes, 800);
  EXPECT_GT(n.compared, 5000);
}

// Long jumps, where jumpTo's guess from the point's coordinate (Lattice::locate) decides the
// cost: uniform axes of up to 400 cells, far from the origin (1e6, where a coordinate's ulp is
// 1e-10 and the guess can be a cell off), nearly uniform ones (widths within 2x: the guessed
// path) and wildly non-uniform ones (widths spanning 1e4: the binary-search path).
TEST(CellWalker, LongJumpsOnLargeUniformAndNonUniformLatticesContinueExactly) {
  std::mt19937_64 rng(4242);
  std::uniform_int_distribution<int> ncells(100, 400);
  std::uniform_real_distribution<double> u01(0, 1);
  auto axis = [&](std::mt19937_64& r, int kind) {
    const int cells = ncells(r);
    const double origin = kind == 0 ? 1e6 * (u01(r) < 0.5 ? 1 : -1) : 10 * u01(r);
    std::vector<double> c{origin};
    for (int i = 0; i < cells; ++i) {
      double w = 1.0;                                 // uniform
      if (kind == 1) w = 1.0 + 0.9 * u01(r);          // within 2x
      if (kind == 2) w = std::pow(10.0, 4 * u01(r));  // 1 to 1e4
      c.push_back(c.back() + w * (kind == 0 ? 0.5 : 1e-3));
    }
    return c;
  };
  JumpCounts n;
  checkJumps(
      rng, 100,
      [&](std::mt19937_64& r) {
        const int k = int(u01(r) * 3);
        return Lattice(axis(r, k), axis(r, (k + 1) % 3), axis(r, (k + 2) % 3));
      },
      n);
  EXPECT_GT(n.jumps, 5000);
  EXPECT_GT(n.compared, 100000);
}

// Lattice::locate's guessed path (axes within 2x) against the plain definition, on node
// coordinates, between them, at the ends and outside.
TEST(Lattice, LocateMatchesTheDefinitionOnUniformAndNonUniformAxes) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u01(0, 1);
  for (int g = 0; g < 40; ++g) {
    std::vector<double> c{g % 2 ? 1e6 : -3.0};
    const int cells = 1 + int(u01(rng) * 300);
    for (int i = 0; i < cells; ++i) c.push_back(c.back() + (g % 4 < 2 ? 0.25 : 0.25 * (1 + 0.99 * u01(rng))));
    const Lattice L(c, {0, 1}, {0, 1});
    auto expected = [&](double x) {
      if (!(x >= c.front())) return -1;
      if (x > c.back()) return cells;
      int i = 0;
      while (i + 1 < cells && c[std::size_t(i) + 1] <= x) ++i;
      return i;
    };
    for (int i = 0; i <= cells; ++i) {
      const double x = c[std::size_t(i)];
      for (double q : {x, std::nextafter(x, -1e300), std::nextafter(x, 1e300), x + 0.1 * u01(rng)})
        ASSERT_EQ(L.locate(0, q), expected(q)) << "g " << g << " q " << q;
    }
    EXPECT_EQ(L.locate(0, std::nan("")), -1);
  }
}

}  // namespace
}  // namespace voxsurf

namespace voxsurf {
namespace {

// jumpTo's per-axis search from any guess (walker_detail::settleForward / settleBackward)
// against stepping plane by plane, on monotonic plane times with ties (equal times at distinct
// nodes, as rounding makes them far from the origin), for every guess from below the lattice to
// above it and t on, between and beyond the plane times.
// Node times of 1-12 cells from -1, non-decreasing (forward) with some ties.
std::vector<double> randomNodeTimes(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0, 1);
  const int cells = 1 + int(u01(rng) * 12);
  std::vector<double> times{-1.0};
  for (int i = 0; i < cells; ++i) times.push_back(times.back() + (u01(rng) < 0.3 ? 0.0 : u01(rng)));
  return times;
}

TEST(CellWalker, JumpSearchFromAnyGuessMatchesStepping) {
  std::mt19937_64 rng(5150);
  long checked = 0;
  for (int g = 0; g < 300; ++g) {
    const std::vector<double> times = randomNodeTimes(rng);
    const int cells = int(times.size()) - 1;
    const auto forward = [&](int node) { return times[std::size_t(node)]; };
    const auto backward = [&](int node) { return times[std::size_t(cells - node)]; };  // mirrored
    std::vector<double> ts = {times.front() - 1, times.back() + 1};
    for (double x : times) ts.insert(ts.end(), {x, x + 1e-3, std::nextafter(x, -1e9)});
    for (int cur = 0; cur < cells; ++cur)
      for (double t : ts) {
        // Forward: only called when the current cell's upper plane time is <= t.
        if (forward(cur + 1) <= t) {
          int want = cur;
          while (want < cells && forward(want + 1) <= t) ++want;
          if (want >= cells) want = -1;
          for (int guess = -2; guess <= cells + 1; ++guess, ++checked)
            ASSERT_EQ(walker_detail::settleForward(forward, cur, cells, guess, t), want)
                << "g " << g << " cur " << cur << " guess " << guess << " t " << t;
        }
        // Backward, on the mirrored times: called when the current cell's lower time is <= t.
        if (backward(cur) <= t) {
          int want = cur;
          while (want >= 0 && backward(want) <= t) --want;
          for (int guess = -2; guess <= cells + 1; ++guess, ++checked)
            ASSERT_EQ(walker_detail::settleBackward(backward, cur, guess, t), want)
                << "g " << g << " cur " << cur << " guess " << guess << " t " << t;
        }
      }
  }
  EXPECT_GT(checked, 20000);
}

// The constructor's start cell from any guess (walker_detail::startForward / startBackward)
// against its definition, on the same kind of times: forward, the largest cell whose lower plane
// time is <= t; backward (mirrored times), the cell below the smallest node with time <= t.
TEST(CellWalker, StartSearchFromAnyGuessMatchesTheDefinition) {
  std::mt19937_64 rng(2412);
  long checked = 0;
  for (int g = 0; g < 300; ++g) {
    const std::vector<double> times = randomNodeTimes(rng);
    const int cells = int(times.size()) - 1;
    const auto forward = [&](int node) { return times[std::size_t(node)]; };
    const auto backward = [&](int node) { return times[std::size_t(cells - node)]; };
    std::vector<double> ts = {times.back() + 1};
    for (double x : times) ts.insert(ts.end(), {x, x + 1e-3, std::nextafter(x, 1e9)});
    for (double t : ts) {
      int wantForward = 0;  // forward(0) = times[0] <= t
      for (int i = 0; i < cells; ++i)
        if (forward(i) <= t) wantForward = i;
      int smallest = cells;  // backward(cells) = times[0] <= t
      for (int i = cells; i >= 1; --i)
        if (backward(i) <= t) smallest = i;
      for (int guess = -2; guess <= cells + 1; ++guess, ++checked) {
        ASSERT_EQ(walker_detail::startForward(forward, cells, guess, t), wantForward)
            << "g " << g << " guess " << guess << " t " << t;
        ASSERT_EQ(walker_detail::startBackward(backward, cells, guess, t), smallest - 1)
            << "g " << g << " guess " << guess << " t " << t;
      }
    }
  }
  EXPECT_GT(checked, 20000);
}

}  // namespace
}  // namespace voxsurf
