// SurfaceIndex (MinMax / Exact / None builders, CSR over occupied cells) and IndexGrid.
#include "surface/SurfaceIndex.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "base/Error.h"
#include "surface/IndexGrid.h"
#include "surface/SurfaceSet.h"

#include <tbb/global_control.h>

namespace voxsurf {
namespace {

using Tri = std::array<Vec3, 3>;

SurfaceSet makeSet(const std::vector<Tri>& tris) {
  TriangleMesh m;
  for (const auto& t : tris) {
    const auto base = std::uint32_t(m.positions.size());
    m.positions.insert(m.positions.end(), t.begin(), t.end());
    m.triangles.push_back({base, base + 1, base + 2});
  }
  SurfaceSet s;
  s.addObject(m, Material{}, false, "tris");
  EXPECT_EQ(s.size(), tris.size());
  return s;
}

IndexGrid gridOf(Lattice L) {
  IndexGrid g;
  g.lattice = std::move(L);
  return g;
}

// The point at fractions (x, y, z) of box b (0: its low corner, 1: its high one).
Vec3 pointOfBox(const Box3& b, double x, double y, double z) {
  return Vec3{b.lo.x + (b.hi.x - b.lo.x) * x, b.lo.y + (b.hi.y - b.lo.y) * y, b.lo.z + (b.hi.z - b.lo.z) * z};
}

std::vector<double> uniformAxis(int cells, double lo, double hi) {
  std::vector<double> c;
  for (int i = 0; i <= cells; ++i) c.push_back(lo + (hi - lo) * i / cells);
  return c;
}

// Oracle: cells (closed boxes) holding densely sampled points of the triangle.
std::set<std::size_t> sampledCells(const Lattice& L, const Tri& t, int n = 80) {
  std::set<std::size_t> out;
  auto addPoint = [&](const Vec3& p) {
    int r[3][2];
    for (int a = 0; a < 3; ++a) {
      const auto& c = L.coords(a);
      const double x = p[std::size_t(a)];
      if (x < c.front() || x > c.back()) return;
      // All cells i with c[i] <= x <= c[i+1] (two when x is on an interior node).
      int lo = int(std::lower_bound(c.begin(), c.end(), x) - c.begin()) - 1;
      int hi = int(std::upper_bound(c.begin(), c.end(), x) - c.begin()) - 1;
      r[a][0] = std::clamp(lo, 0, L.cellCount(a) - 1);
      r[a][1] = std::clamp(hi, 0, L.cellCount(a) - 1);
    }
    for (int k = r[2][0]; k <= r[2][1]; ++k)
      for (int j = r[1][0]; j <= r[1][1]; ++j)
        for (int i = r[0][0]; i <= r[0][1]; ++i) out.insert(L.cellId({i, j, k}));
  };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double b1 = double(i) / n, b2 = double(j) / n;
      addPoint(t[0] * (1 - b1 - b2) + t[1] * b1 + t[2] * b2);
    }
  // Dense along the edges too (thin slivers of overlap near edges).
  for (int e = 0; e < 3; ++e)
    for (int i = 0; i <= 20 * n; ++i) {
      const double s = double(i) / (20 * n);
      addPoint(t[std::size_t(e)] * (1 - s) + t[std::size_t((e + 1) % 3)] * s);
    }
  return out;
}

// Second, exact-geometry oracle: clip the triangle against the closed cell box grown by `grow`
// (Sutherland-Hodgman); any remaining point means the triangle meets the box.
bool clipOverlaps(const Tri& t, Vec3 lo, Vec3 hi, double grow) {
  lo -= Vec3{grow, grow, grow};
  hi += Vec3{grow, grow, grow};
  std::vector<Vec3> poly(t.begin(), t.end());
  for (std::size_t a = 0; a < 3 && !poly.empty(); ++a)
    for (int side = 0; side < 2 && !poly.empty(); ++side) {
      const double plane = side ? hi[a] : lo[a];
      auto inside = [&](const Vec3& p) { return side ? p[a] <= plane : p[a] >= plane; };
      std::vector<Vec3> out;
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec3 &p = poly[i], &q = poly[(i + 1) % poly.size()];
        const bool pin = inside(p), qin = inside(q);
        if (pin) out.push_back(p);
        if (pin != qin) {
          Vec3 r = p + (q - p) * ((plane - p[a]) / (q[a] - p[a]));
          r[a] = plane;
          out.push_back(r);
        }
      }
      poly = std::move(out);
    }
  return !poly.empty();
}

std::set<std::size_t> clippedCells(const Lattice& L, const Tri& t, double grow) {
  std::set<std::size_t> out;
  for (int k = 0; k < L.cellCount(2); ++k)
    for (int j = 0; j < L.cellCount(1); ++j)
      for (int i = 0; i < L.cellCount(0); ++i)
        if (clipOverlaps(t, {L.coord(0, i), L.coord(1, j), L.coord(2, k)},
                         {L.coord(0, i + 1), L.coord(1, j + 1), L.coord(2, k + 1)}, grow))
          out.insert(L.cellId({i, j, k}));
  return out;
}

bool listHas(std::span<const std::uint32_t> l, std::uint32_t t) {
  return std::find(l.begin(), l.end(), t) != l.end();
}

// Stats must describe the arrays exactly.
void checkStats(const SurfaceIndex& idx, const Lattice& L, std::size_t triangles) {
  std::size_t entries = 0, occupied = 0, maxList = 0;
  for (std::size_t c = 0; c < L.totalCells(); ++c) {
    const auto l = idx.trianglesIn(c);
    entries += l.size();
    occupied += !l.empty();
    maxList = std::max(maxList, l.size());
    EXPECT_TRUE(std::is_sorted(l.begin(), l.end()));
    EXPECT_EQ(std::adjacent_find(l.begin(), l.end()), l.end()) << "duplicate entry in cell " << c;
    for (auto t : l) EXPECT_LT(t, triangles);
  }
  const auto& s = idx.stats();
  if (idx.builder() == IndexBuilder::None) {
    EXPECT_EQ(s.entries, triangles);
    EXPECT_EQ(s.maxListSize, triangles);
    return;
  }
  EXPECT_EQ(s.entries, entries);
  EXPECT_EQ(s.occupiedCells, occupied);
  EXPECT_EQ(s.maxListSize, maxList);
  EXPECT_EQ(s.bytes, occupied * sizeof(std::uint64_t) + (occupied + 1) * sizeof(std::uint32_t) +
                         entries * sizeof(std::uint32_t));
}

const Lattice kNonUniform({0.0, 0.3, 0.5, 1.2, 1.25, 2.0, 3.0}, {-1.0, -0.5, 0.0, 0.1, 0.9, 1.0},
                          {2.0, 2.05, 2.5, 3.0, 4.5, 5.0});

std::vector<Tri> randomTriangles(std::mt19937_64& rng, const Lattice& L, int n) {
  const Box3 b = L.bounds();
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Tri> out;
  for (int i = 0; i < n; ++i) {
    const double size = u(rng) < 0.3 ? 1.0 : 0.15;  // some large, most small
    Vec3 c{b.lo.x + (b.hi.x - b.lo.x) * u(rng), b.lo.y + (b.hi.y - b.lo.y) * u(rng),
           b.lo.z + (b.hi.z - b.lo.z) * u(rng)};
    Tri t;
    for (auto& v : t) {
      v = c + Vec3{(u(rng) - 0.5) * (b.hi.x - b.lo.x), (u(rng) - 0.5) * (b.hi.y - b.lo.y),
                   (u(rng) - 0.5) * (b.hi.z - b.lo.z)} *
                  size;
      v = cwiseMax(b.lo, cwiseMin(b.hi, v));
    }
    if (length(cross(t[1] - t[0], t[2] - t[0])) < 1e-6) continue;
    out.push_back(t);
  }
  return out;
}

TEST(SurfaceIndex, ExactIsASubsetOfMinMaxAndContainsEveryTrulyOverlappedCell) {
  std::mt19937_64 rng(17);
  const auto tris = randomTriangles(rng, kNonUniform, 300);
  const SurfaceSet set = makeSet(tris);
  const IndexGrid g = gridOf(kNonUniform);
  const SurfaceIndex mm = SurfaceIndex::build(set, g, IndexBuilder::MinMax);
  const SurfaceIndex ex = SurfaceIndex::build(set, g, IndexBuilder::Exact);
  EXPECT_EQ(mm.builder(), IndexBuilder::MinMax);
  EXPECT_EQ(ex.builder(), IndexBuilder::Exact);
  const Lattice& L = g.lattice;
  for (std::size_t c = 0; c < L.totalCells(); ++c) {
    const auto a = mm.trianglesIn(c), b = ex.trianglesIn(c);
    EXPECT_TRUE(std::includes(a.begin(), a.end(), b.begin(), b.end()))
        << "Exact not within MinMax in cell " << c;
  }
  long oracleCells = 0, exactOnly = 0;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const auto cells = sampledCells(L, tris[t]);
    oracleCells += long(cells.size());
    for (std::size_t c : cells)
      EXPECT_TRUE(listHas(ex.trianglesIn(c), std::uint32_t(t))) << "tri " << t << " cell " << c;
  }
  exactOnly = long(ex.stats().entries) - oracleCells;
  // Clipping oracle: Exact holds every cell the closed triangle meets, and nothing further
  // than a 1e-6 margin away.
  long clipTight = 0, clipLoose = 0;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const auto tight = clippedCells(L, tris[t], 0.0), loose = clippedCells(L, tris[t], 1e-6);
    clipTight += long(tight.size());
    clipLoose += long(loose.size());
    for (std::size_t c : tight)
      EXPECT_TRUE(listHas(ex.trianglesIn(c), std::uint32_t(t))) << "clip: tri " << t << " cell " << c;
    for (std::size_t c = 0; c < L.totalCells(); ++c)
      if (listHas(ex.trianglesIn(c), std::uint32_t(t))) {
        EXPECT_TRUE(loose.count(c)) << "Exact lists tri " << t << " in cell " << c << " it does not meet";
      }
  }
  std::printf("[ SurfaceIndex ] clipping oracle: %ld cells met (%ld within 1e-6)\n", clipTight, clipLoose);
  std::printf(
      "[ SurfaceIndex ] %zu triangles: oracle cells %ld, Exact entries %zu (+%ld beyond the samples), MinMax "
      "entries %zu\n",
      tris.size(), oracleCells, ex.stats().entries, exactOnly, mm.stats().entries);
  EXPECT_GE(exactOnly, 0);
  EXPECT_LT(ex.stats().entries, mm.stats().entries) << "Exact must prune oblique triangles";
  checkStats(mm, L, tris.size());
  checkStats(ex, L, tris.size());
}

TEST(SurfaceIndex, TriangleExactlyOnACellFaceIsInBothCells) {
  const Lattice& L = kNonUniform;
  // In the plane x = 0.5 (node 2), inside y cell 3 ([0.1, 0.9]) and z cell 2 ([2.5, 3.0]).
  const Tri onX{Vec3{0.5, 0.2, 2.6}, Vec3{0.5, 0.8, 2.6}, Vec3{0.5, 0.5, 2.9}};
  // In the plane z = 3.0 (node 3), spanning several x and y cells.
  const Tri onZ{Vec3{0.1, -0.9, 3.0}, Vec3{1.9, -0.9, 3.0}, Vec3{0.1, 0.95, 3.0}};
  // On the lattice's outer face x = 0: only cell 0 exists.
  const Tri onBorder{Vec3{0.0, 0.2, 2.6}, Vec3{0.0, 0.8, 2.6}, Vec3{0.0, 0.5, 2.9}};
  const SurfaceSet set = makeSet({onX, onZ, onBorder});
  const IndexGrid g = gridOf(L);
  for (IndexBuilder b : {IndexBuilder::Exact, IndexBuilder::MinMax}) {
    const SurfaceIndex idx = SurfaceIndex::build(set, g, b);
    // onX: exactly cells (1,3,2) and (2,3,2).
    for (std::size_t c = 0; c < L.totalCells(); ++c) {
      const bool expect = c == L.cellId({1, 3, 2}) || c == L.cellId({2, 3, 2});
      EXPECT_EQ(listHas(idx.trianglesIn(c), 0), expect) << "builder " << int(b) << " cell " << c;
      const bool border = c == L.cellId({0, 3, 2});
      EXPECT_EQ(listHas(idx.trianglesIn(c), 2), border) << "builder " << int(b) << " cell " << c;
    }
    // onZ: every cell it covers, on both sides of z = 3.0 (z cells 2 and 3), none elsewhere.
    const auto cells = sampledCells(L, onZ);
    long both = 0;
    for (std::size_t c : cells) {
      EXPECT_TRUE(listHas(idx.trianglesIn(c), 1));
      const int k = int(c / std::size_t(L.cellCount(0) * L.cellCount(1)));
      EXPECT_TRUE(k == 2 || k == 3);
      both += k == 2;
    }
    EXPECT_EQ(both * 2, long(cells.size())) << "same cells on both sides of the face";
    if (b == IndexBuilder::Exact) {
      for (std::size_t c = 0; c < L.totalCells(); ++c)
        if (!cells.count(c)) {
          EXPECT_FALSE(listHas(idx.trianglesIn(c), 1)) << "cell " << c;
        }
    }
  }
}

TEST(SurfaceIndex, TriangleSpanningHundredsOfCellsIsListedInAllOfThem) {
  const Lattice L(uniformAxis(20, 0, 1), uniformAxis(20, 0, 1), uniformAxis(20, 0, 1));
  const Tri big{Vec3{0.01, 0.01, 0.01}, Vec3{0.99, 0.02, 0.5}, Vec3{0.3, 0.98, 0.97}};
  const Tri flat{Vec3{0.02, 0.02, 0.5}, Vec3{0.98, 0.03, 0.5}, Vec3{0.5, 0.97, 0.5}};  // on the z = 0.5 plane
  const SurfaceSet set = makeSet({big, flat});
  const IndexGrid g = gridOf(L);
  const SurfaceIndex ex = SurfaceIndex::build(set, g, IndexBuilder::Exact);
  const SurfaceIndex mm = SurfaceIndex::build(set, g, IndexBuilder::MinMax);
  for (std::uint32_t t = 0; t < 2; ++t) {
    const auto cells = sampledCells(L, t == 0 ? big : flat, 200);
    EXPECT_GE(cells.size(), 100u);
    long missing = 0;
    for (std::size_t c : cells) missing += !listHas(ex.trianglesIn(c), t) + !listHas(mm.trianglesIn(c), t);
    EXPECT_EQ(missing, 0) << "triangle " << t;
    std::size_t listed = 0;
    for (std::size_t c = 0; c < L.totalCells(); ++c) listed += listHas(ex.trianglesIn(c), t);
    std::printf("[ SurfaceIndex ] triangle %u: %zu sampled cells, %zu Exact cells\n", t, cells.size(),
                listed);
    EXPECT_GE(listed, cells.size());
    // Exactly the cells the triangle meets (clipping oracle, 1e-6 slack for the margin).
    const auto tight = clippedCells(L, t == 0 ? big : flat, 0.0),
               loose = clippedCells(L, t == 0 ? big : flat, 1e-6);
    EXPECT_GE(listed, tight.size());
    EXPECT_LE(listed, loose.size());
    for (std::size_t c : tight) EXPECT_TRUE(listHas(ex.trianglesIn(c), t));
  }
  checkStats(ex, L, 2);
  checkStats(mm, L, 2);
}

TEST(SurfaceIndex, NoneListsEveryTriangleInEveryCell) {
  std::mt19937_64 rng(3);
  const auto tris = randomTriangles(rng, kNonUniform, 40);
  const SurfaceSet set = makeSet(tris);
  const IndexGrid g = gridOf(kNonUniform);
  const SurfaceIndex none = SurfaceIndex::build(set, g, IndexBuilder::None);
  EXPECT_EQ(none.builder(), IndexBuilder::None);
  for (std::size_t c = 0; c < g.lattice.totalCells(); ++c) {
    const auto l = none.trianglesIn(c);
    ASSERT_EQ(l.size(), tris.size());
    for (std::size_t i = 0; i < l.size(); ++i) EXPECT_EQ(l[i], i);
  }
  checkStats(none, g.lattice, tris.size());
  // Empty set: empty lists for every builder.
  const SurfaceSet empty;
  for (IndexBuilder b : {IndexBuilder::Exact, IndexBuilder::MinMax, IndexBuilder::None}) {
    const SurfaceIndex idx = SurfaceIndex::build(empty, g, b);
    EXPECT_TRUE(idx.trianglesIn(0).empty());
    EXPECT_EQ(idx.stats().entries, 0u);
  }
}

// CSR memory depends on occupied cells and entries only: the same triangles in a 10^3 lattice
// and a 200^3 lattice whose cells near the geometry are identical give identical bytes.
TEST(SurfaceIndex, CsrMemoryIsIndependentOfTheNumberOfEmptyCells) {
  std::vector<double> fine{0.0, 0.1, 0.2, 0.3};
  const auto tail = uniformAxis(197, 0.3, 1.0);
  fine.insert(fine.end(), tail.begin() + 1, tail.end());
  ASSERT_EQ(fine.size(), 201u);
  const Lattice small(uniformAxis(10, 0, 1), uniformAxis(10, 0, 1), uniformAxis(10, 0, 1));
  const Lattice large(fine, fine, fine);
  ASSERT_EQ(small.coord(0, 3), large.coord(0, 3));
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(0.02, 0.28);
  std::vector<Tri> tris;
  for (int i = 0; i < 50; ++i)
    tris.push_back(
        {Vec3{u(rng), u(rng), u(rng)}, Vec3{u(rng), u(rng), u(rng)}, Vec3{u(rng), u(rng), u(rng)}});
  const SurfaceSet set = makeSet(tris);
  for (IndexBuilder b : {IndexBuilder::Exact, IndexBuilder::MinMax}) {
    const SurfaceIndex a = SurfaceIndex::build(set, gridOf(small), b);
    const SurfaceIndex c = SurfaceIndex::build(set, gridOf(large), b);
    EXPECT_EQ(a.stats().occupiedCells, c.stats().occupiedCells);
    EXPECT_EQ(a.stats().entries, c.stats().entries);
    EXPECT_EQ(a.stats().bytes, c.stats().bytes)
        << small.totalCells() << " vs " << large.totalCells() << " cells";
    std::printf("[ SurfaceIndex ] builder %d: %zu bytes for %zu and for %zu cells\n", int(b), a.stats().bytes,
                small.totalCells(), large.totalCells());
  }
  // A uniform 200^3 lattice of the same box: more occupied cells, but still bytes only for them.
  const Lattice uni(uniformAxis(200, 0, 1), uniformAxis(200, 0, 1), uniformAxis(200, 0, 1));
  const SurfaceIndex d = SurfaceIndex::build(set, gridOf(uni), IndexBuilder::Exact);
  const auto& s = d.stats();
  EXPECT_EQ(s.bytes, s.occupiedCells * 12 + 4 + s.entries * 4);
  EXPECT_LT(s.occupiedCells, uni.totalCells() / 50);
  EXPECT_LT(double(s.bytes), 0.1 * double(uni.totalCells())) << "well under a byte per cell of the lattice";
  std::printf("[ SurfaceIndex ] uniform 200^3: %zu occupied of %zu cells, %zu bytes\n", s.occupiedCells,
              uni.totalCells(), s.bytes);
}

// ---------------------------------------------------------------------------------------------
// IndexGrid
// ---------------------------------------------------------------------------------------------
Box3 box(const Vec3& lo, const Vec3& hi) {
  Box3 b;
  b.lo = lo;
  b.hi = hi;
  return b;
}

TEST(IndexGrid, GeometryOutsideTheVolumeGetsPaddingCellsAndMapsBack) {
  const Lattice vol({0.0, 1.0, 2.0, 4.0}, {0.0, 0.5, 1.0}, {-1.0, 0.0, 1.0, 2.0});
  const Box3 geom = box({-2.5, 0.2, -1.0}, {4.0, 0.8, 3.7});  // x: both sides, y: inside, z: on lo, beyond hi
  const IndexGrid g = makeIndexGrid(&vol, geom, 100);
  ASSERT_TRUE(g.hasVolume);
  const Lattice& L = g.lattice;
  for (int a = 0; a < 3; ++a) {
    const std::size_t s = std::size_t(a);
    const int off = g.volumeOffset[s];
    EXPECT_EQ(g.volumeCells[s], vol.cellCount(a));
    // The volume's own coordinates appear unchanged, as one run starting at the offset.
    ASSERT_GE(L.nodeCount(a), off + vol.nodeCount(a));
    for (int i = 0; i < vol.nodeCount(a); ++i)
      EXPECT_EQ(L.coord(a, off + i), vol.coord(a, i)) << "axis " << a;
    // The index lattice covers the geometry (strictly where it pokes out) and the volume.
    EXPECT_LE(L.coords(a).front(), std::min(geom.lo[s], vol.coords(a).front()));
    EXPECT_GE(L.coords(a).back(), std::max(geom.hi[s], vol.coords(a).back()));
    const int padLo = off, padHi = L.cellCount(a) - off - vol.cellCount(a);
    EXPECT_LE(padLo, 16);
    EXPECT_LE(padHi, 16);
    std::printf("[ IndexGrid ] axis %d: %d padding cells below, %d above\n", a, padLo, padHi);
  }
  EXPECT_GE(g.volumeOffset[0], 1);
  EXPECT_EQ(g.volumeOffset[1], 0);
  EXPECT_EQ(g.lattice.cellCount(1), vol.cellCount(1));
  EXPECT_EQ(g.volumeOffset[2], 0) << "geometry exactly on the volume's lower z face needs no padding cell";
  EXPECT_LT(L.coords(0).front(), -2.5);
  EXPECT_GT(L.coords(2).back(), 3.7);
  EXPECT_GT(L.cellCount(0), vol.cellCount(0) + 1);
  // toVolumeCell: identity on the volume run, false on padding, and the cell boxes agree.
  long mapped = 0, padding = 0;
  for (int k = 0; k < L.cellCount(2); ++k)
    for (int j = 0; j < L.cellCount(1); ++j)
      for (int i = 0; i < L.cellCount(0); ++i) {
        const CellIndex c{i, j, k};
        CellIndex vc{-7, -7, -7};
        const bool in = g.toVolumeCell(c, vc);
        bool expectIn = true;
        for (std::size_t a = 0; a < 3; ++a) {
          const int v = c[a] - g.volumeOffset[a];
          expectIn = expectIn && v >= 0 && v < vol.cellCount(int(a));
        }
        ASSERT_EQ(in, expectIn) << i << " " << j << " " << k;
        if (!in) {
          ++padding;
          continue;
        }
        ++mapped;
        for (int a = 0; a < 3; ++a) {
          EXPECT_EQ(vc[std::size_t(a)], c[std::size_t(a)] - g.volumeOffset[std::size_t(a)]);
          EXPECT_EQ(L.coord(a, c[std::size_t(a)]), vol.coord(a, vc[std::size_t(a)]));
          EXPECT_EQ(L.coord(a, c[std::size_t(a)] + 1), vol.coord(a, vc[std::size_t(a)] + 1));
        }
      }
  EXPECT_EQ(std::size_t(mapped), vol.totalCells());
  EXPECT_GT(padding, 0);
  // A point of the geometry just outside the volume lies in a padding cell.
  CellIndex c{L.locate(0, -2.0), L.locate(1, 0.5), L.locate(2, 3.5)};
  CellIndex vc;
  EXPECT_FALSE(g.toVolumeCell(c, vc));
  c = {L.locate(0, 1.5), L.locate(1, 0.5), L.locate(2, 0.5)};
  ASSERT_TRUE(g.toVolumeCell(c, vc));
  EXPECT_EQ(vc, (CellIndex{1, 1, 1}));
}

TEST(IndexGrid, GeometryInsideOrAbsentLeavesTheVolumeLatticeUnchanged) {
  const Lattice vol({0.0, 1.0, 2.0, 4.0}, {0.0, 0.5, 1.0}, {-1.0, 0.0, 1.0, 2.0});
  for (const Box3& geom : {Box3{}, box({0.5, 0.1, -0.5}, {3.0, 0.9, 1.5})}) {
    const IndexGrid g = makeIndexGrid(&vol, geom, 10);
    EXPECT_EQ(g.volumeOffset, (CellIndex{0, 0, 0}));
    for (int a = 0; a < 3; ++a) EXPECT_EQ(g.lattice.coords(a), vol.coords(a));
    CellIndex vc;
    ASSERT_TRUE(g.toVolumeCell({2, 1, 2}, vc));
    EXPECT_EQ(vc, (CellIndex{2, 1, 2}));
    EXPECT_FALSE(g.toVolumeCell({3, 1, 2}, vc));
    EXPECT_FALSE(g.toVolumeCell({-1, 0, 0}, vc));
  }
}

TEST(IndexGrid, WithoutVolumeAUniformGridCoversTheGeometry) {
  const Box3 geom = box({-1.0, 2.0, 10.0}, {1.0, 3.0, 10.5});
  const IndexGrid g = makeIndexGrid(nullptr, geom, 1000);
  EXPECT_FALSE(g.hasVolume);
  const Lattice& L = g.lattice;
  for (int a = 0; a < 3; ++a) {
    const std::size_t s = std::size_t(a);
    EXPECT_LT(L.coords(a).front(), geom.lo[s]) << "faces on the bounds must be strictly inside";
    EXPECT_GT(L.coords(a).back(), geom.hi[s]);
    EXPECT_LT(L.coords(a).back() - L.coords(a).front(), (geom.hi[s] - geom.lo[s]) * 1.001);
    EXPECT_GE(L.cellCount(a), 1);
    EXPECT_LE(L.cellCount(a), 128);
    const double w = (L.coords(a).back() - L.coords(a).front()) / L.cellCount(a);
    for (int i = 0; i < L.cellCount(a); ++i)
      EXPECT_NEAR(L.coord(a, i + 1) - L.coord(a, i), w, 1e-12 * (1 + std::abs(L.coord(a, i))));
  }
  // About two cells per triangle, shaped like the box.
  EXPECT_GE(L.totalCells(), 2000u);
  EXPECT_LE(L.totalCells(), 4000u);
  EXPECT_GT(L.cellCount(0), L.cellCount(1));
  EXPECT_GT(L.cellCount(1), L.cellCount(2));
  CellIndex vc;
  EXPECT_FALSE(g.toVolumeCell({0, 0, 0}, vc));
  // Flat geometry still gives a valid lattice with positive extent.
  const IndexGrid f = makeIndexGrid(nullptr, box({0, 0, 5}, {1, 1, 5}), 10);
  EXPECT_LT(f.lattice.coords(2).front(), 5.0);
  EXPECT_GT(f.lattice.coords(2).back(), 5.0);
  // Far from the origin.
  const IndexGrid far = makeIndexGrid(nullptr, box({1e7, 1e7, 1e7}, {1e7 + 1, 1e7 + 2, 1e7 + 3}), 100);
  EXPECT_LT(far.lattice.coords(0).front(), 1e7);
  EXPECT_GT(far.lattice.coords(2).back(), 1e7 + 3);
  // Nothing at all.
  EXPECT_THROW(makeIndexGrid(nullptr, Box3{}, 0), InputError);
}

}  // namespace
}  // namespace voxsurf

namespace voxsurf {
namespace {

// The build runs in parallel over blocks of triangles; the lists must not depend on how many
// threads ran it (20 000 triangles: several blocks of 4096).
TEST(SurfaceIndex, ParallelBuildIsIdenticalWithOneAndManyThreads) {
  std::mt19937_64 rng(23);
  const SurfaceSet set = makeSet(randomTriangles(rng, kNonUniform, 20000));
  const IndexGrid g = gridOf(kNonUniform);
  for (const IndexBuilder b : {IndexBuilder::Exact, IndexBuilder::MinMax}) {
    SurfaceIndex one;
    {
      const tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
      one = SurfaceIndex::build(set, g, b);
    }
    const SurfaceIndex many = SurfaceIndex::build(set, g, b);
    ASSERT_EQ(one.stats().entries, many.stats().entries);
    ASSERT_GT(one.stats().entries, 20000u);
    ASSERT_TRUE(std::equal(one.occupiedCells().begin(), one.occupiedCells().end(),
                           many.occupiedCells().begin(), many.occupiedCells().end()));
    for (const std::uint64_t c : one.occupiedCells()) {
      const auto x = one.trianglesIn(std::size_t(c)), y = many.trianglesIn(std::size_t(c));
      ASSERT_TRUE(std::equal(x.begin(), x.end(), y.begin(), y.end())) << "cell " << c;
    }
  }
}

}  // namespace
}  // namespace voxsurf

namespace voxsurf {
namespace {

// The index as the first parallel builder defined it, written plainly: per triangle, the cell
// range of its bounding box grown by relativeMargin (binary search per axis), each cell box grown
// by its own relativeMargin and tested with the generic 13-axis separating-axis loop; lists by
// ascending triangle. The optimised build (table margins, guessed searches, written-out edge
// axes, radix sort) must give exactly these lists.
double referenceMargin(const Vec3& lo, const Vec3& hi) {
  const double scale = std::max(
      {std::abs(lo.x), std::abs(lo.y), std::abs(lo.z), std::abs(hi.x), std::abs(hi.y), std::abs(hi.z)});
  const Vec3 e = hi - lo;
  return 1e-9 * std::max({e.x, e.y, e.z}) + 4e-16 * scale;
}

bool referenceSeparated(const Vec3& axis, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& h) {
  const double pa = dot(axis, a), pb = dot(axis, b), pc = dot(axis, c);
  const double r = h.x * std::abs(axis.x) + h.y * std::abs(axis.y) + h.z * std::abs(axis.z);
  return std::min({pa, pb, pc}) > r || std::max({pa, pb, pc}) < -r;
}

bool referenceOverlap(const Vec3& v0, const Vec3& v1, const Vec3& v2, const Vec3& lo, const Vec3& hi) {
  const Vec3 centre = (lo + hi) * 0.5, h = (hi - lo) * 0.5;
  const Vec3 a = v0 - centre, b = v1 - centre, c = v2 - centre;
  for (std::size_t k = 0; k < 3; ++k)
    if (std::min({a[k], b[k], c[k]}) > h[k] || std::max({a[k], b[k], c[k]}) < -h[k]) return false;
  const Vec3 e0 = b - a, e1 = c - b, e2 = a - c;
  if (referenceSeparated(cross(e0, e1), a, b, c, h)) return false;
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const Vec3& e : {e0, e1, e2})
    for (const Vec3& u : axes) {
      const Vec3 ax = cross(e, u);
      if (!(ax == Vec3{}) && referenceSeparated(ax, a, b, c, h)) return false;
    }
  return true;
}

// Calls list(cellId, triangle) for every pair of the reference lists, by ascending triangle.
template <typename List>
void forEachReferencePair(const SurfaceSet& set, const Lattice& L, bool exact, List&& list) {
  for (std::size_t ti = 0; ti < set.size(); ++ti) {
    const SurfaceTriangle& t = set.triangles()[ti];
    const Vec3 lo = cwiseMin(t.v0, cwiseMin(t.v1, t.v2)), hi = cwiseMax(t.v0, cwiseMax(t.v1, t.v2));
    const double m = referenceMargin(lo, hi);
    int r[3][2];
    for (int a = 0; a < 3; ++a) {
      const auto& c = L.coords(a);
      const int l = int(std::lower_bound(c.begin(), c.end(), lo[std::size_t(a)] - m) - c.begin()) - 1;
      const int h = int(std::upper_bound(c.begin(), c.end(), hi[std::size_t(a)] + m) - c.begin()) - 1;
      r[a][0] = std::clamp(l, 0, L.cellCount(a) - 1);
      r[a][1] = std::clamp(h, 0, L.cellCount(a) - 1);
    }
    for (int k = r[2][0]; k <= r[2][1]; ++k)
      for (int j = r[1][0]; j <= r[1][1]; ++j)
        for (int i = r[0][0]; i <= r[0][1]; ++i) {
          if (exact) {
            Vec3 blo{L.coord(0, i), L.coord(1, j), L.coord(2, k)};
            Vec3 bhi{L.coord(0, i + 1), L.coord(1, j + 1), L.coord(2, k + 1)};
            const double bm = referenceMargin(blo, bhi);
            blo -= Vec3{bm, bm, bm};
            bhi += Vec3{bm, bm, bm};
            if (!referenceOverlap(t.v0, t.v1, t.v2, blo, bhi)) continue;
          }
          list(L.cellId({i, j, k}), std::uint32_t(ti));
        }
  }
}

std::vector<std::vector<std::uint32_t>> referenceLists(const SurfaceSet& set, const Lattice& L, bool exact) {
  std::vector<std::vector<std::uint32_t>> lists(L.totalCells());
  forEachReferencePair(set, L, exact, [&](std::size_t cell, std::uint32_t t) { lists[cell].push_back(t); });
  return lists;
}

// Sinh-stretched axes (non-uniform, so the guessed searches walk and fall back), 40 x 36 x 44
// cells (two radix passes), 150 000 triangles snapped in part to the nodes (triangles on cell
// faces), far from the origin: well over one radix run of keys.
// `cells` cells over [offset, offset + len], crowded towards the middle by sinh (`strength`).
std::vector<double> sinhAxis(int cells, double len, double strength, double offset) {
  std::vector<double> c;
  for (int i = 0; i <= cells; ++i) {
    const double s = 2.0 * i / cells - 1.0;
    c.push_back(offset + 0.5 * len * (1.0 + std::sinh(strength * s) / std::sinh(strength)));
  }
  return c;
}

TEST(SurfaceIndex, BuildEqualsThePlainReferenceBuilderOnAManyKeyNonUniformCase) {
  const Lattice L(sinhAxis(40, 3.0, 2.5, 1e5), sinhAxis(36, 2.0, 1.5, -2e3), sinhAxis(44, 4.0, 3.0, 0.0));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> node(0, 36);
  const Box3 b = L.bounds();
  std::vector<Tri> tris;
  while (tris.size() < 150000) {
    const double size = u(rng) < 0.05 ? 0.5 : 0.04;
    const Vec3 c{b.lo.x + (b.hi.x - b.lo.x) * u(rng), b.lo.y + (b.hi.y - b.lo.y) * u(rng),
                 b.lo.z + (b.hi.z - b.lo.z) * u(rng)};
    Tri t;
    for (auto& v : t) v = c + Vec3{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5} * size;
    if (u(rng) < 0.3) {  // one coordinate of every corner on a node plane
      const int a = int(u(rng) * 3) % 3;
      const double plane = L.coord(a, node(rng));
      for (auto& v : t) v[std::size_t(a)] = plane;
    }
    if (length(cross(t[1] - t[0], t[2] - t[0])) < 1e-6) continue;
    tris.push_back(t);
  }
  const SurfaceSet set = makeSet(tris);
  const IndexGrid g = gridOf(L);
  for (const IndexBuilder builder : {IndexBuilder::Exact, IndexBuilder::MinMax}) {
    const auto expected = referenceLists(set, L, builder == IndexBuilder::Exact);
    for (const int threads : {1, 2, 3}) {
      const tbb::global_control c(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
      const SurfaceIndex index = SurfaceIndex::build(set, g, builder);
      ASSERT_GT(index.stats().entries, 300000u);  // more than one radix run (2^18 keys)
      std::size_t entries = 0;
      for (std::size_t cell = 0; cell < expected.size(); ++cell) {
        const auto got = index.trianglesIn(cell);
        ASSERT_TRUE(std::equal(got.begin(), got.end(), expected[cell].begin(), expected[cell].end()))
            << toString(builder) << ", " << threads << " thread(s), cell " << cell;
        entries += got.size();
      }
      EXPECT_EQ(entries, index.stats().entries);
    }
  }
}

// Triangles many cells wide take per row of cells only the x range of their part in it
// (forEachCandidateCell): the same lists as the plain builder's scan of the whole bounding box.
// Large tilted triangles across the lattice, slivers, triangles in node planes and along cell
// edges, some reaching outside the lattice, on a non-uniform lattice far from the origin and on
// a uniform one.
TEST(SurfaceIndex, WideTrianglesListTheCellsOfTheirWholeBoundingBoxScan) {
  const Lattice lattices[] = {
      Lattice(sinhAxis(60, 3.0, 2.5, 1e5), sinhAxis(48, 2.0, 1.5, -2e3), sinhAxis(56, 4.0, 3.0, 0.0)),
      Lattice(uniformAxis(64, 0, 64), uniformAxis(64, 0, 64), uniformAxis(64, 0, 64))};
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-0.1, 1.1);  // a little outside the lattice too
  for (const Lattice& L : lattices) {
    const auto at = [&](double x, double y, double z) { return pointOfBox(L.bounds(), x, y, z); };
    std::vector<Tri> tris;
    std::uniform_int_distribution<int> node(0, 40);
    while (tris.size() < 400) {
      Tri t{at(u(rng), u(rng), u(rng)), at(u(rng), u(rng), u(rng)), at(u(rng), u(rng), u(rng))};
      const int kind = int(tris.size() % 6);
      if (kind == 1) t[2] = t[0] + (t[1] - t[0]) * 0.5 + Vec3{1e-7, -2e-7, 3e-7};  // a sliver
      if (kind == 2) {  // every corner on one node plane
        const std::size_t a = tris.size() % 3;
        const double plane = L.coord(int(a), node(rng));
        for (auto& v : t) v[a] = plane;
      }
      if (kind == 4) {  // a node plane of y or z missed by 1e-11, inside the cells' margins
        const std::size_t a = 1 + tris.size() % 2;
        const double plane = L.coord(int(a), node(rng)) + (tris.size() % 4 < 2 ? 1e-11 : -1e-11);
        for (auto& v : t) v[a] = plane;
      }
      if (kind == 3) {  // along a cell edge line: two coordinates on node planes, one spread
        const double y = L.coord(1, node(rng)), z = L.coord(2, node(rng));
        t = {Vec3{at(0.05, 0, 0).x, y, z}, Vec3{at(0.95, 0, 0).x, y, z},
             Vec3{at(0.5, 0, 0).x, y + 0.3, z + 0.2}};
      }
      if (length(cross(t[1] - t[0], t[2] - t[0])) < 1e-12) continue;
      tris.push_back(t);
    }
    const SurfaceSet set = makeSet(tris);
    const IndexGrid g = gridOf(L);
    const auto expected = referenceLists(set, L, true);
    const SurfaceIndex index = SurfaceIndex::build(set, g, IndexBuilder::Exact);
    std::size_t entries = 0;
    for (std::size_t cell = 0; cell < expected.size(); ++cell) {
      const auto got = index.trianglesIn(cell);
      ASSERT_TRUE(std::equal(got.begin(), got.end(), expected[cell].begin(), expected[cell].end()))
          << "cell " << cell;
      entries += got.size();
    }
    EXPECT_EQ(entries, index.stats().entries);
    EXPECT_GT(entries, 200000u) << "wide triangles meet many cells";
  }
}

// Triangles of more than 4096 rows of cells (SurfaceIndex.cpp, kParallelRows) have their z
// layers listed by parallel tasks: the lists must be the bounding-box scan's, with one thread
// and with two, whatever the layers per task (one layer a task on the lattice of 1100 rows a
// layer, 6 on the one of 160, 42 on the one of 24).
TEST(SurfaceIndex, TrianglesOfManyRowsListTheSameCellsFromParallelLayers) {
  const Lattice lattices[] = {
      Lattice(uniformAxis(12, 0, 12), sinhAxis(1100, 3.0, 2.5, 1e4), sinhAxis(10, 2.0, 1.5, 0.0)),
      Lattice(uniformAxis(12, 0, 12), sinhAxis(160, 3.0, 2.5, 1e4), sinhAxis(150, 2.0, 1.5, 0.0)),
      Lattice(sinhAxis(20, 3.0, 2.5, 0.0), uniformAxis(24, 0, 24), uniformAxis(400, -200, 200))};
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-0.05, 1.05);
  for (const Lattice& L : lattices) {
    const auto at = [&](double x, double y, double z) { return pointOfBox(L.bounds(), x, y, z); };
    std::vector<Tri> tris;
    while (tris.size() < 12) {
      // Corners near opposite y and z ends of the lattice, so every triangle spans most rows;
      // every other one is a sheet on a node plane of x.
      Tri t{at(u(rng), 0.1 * u(rng), 0.1 * u(rng)), at(u(rng), 1 - 0.1 * u(rng), 0.5 * u(rng)),
            at(u(rng), 0.5 * u(rng), 1 - 0.1 * u(rng))};
      if (tris.size() % 2 == 1) {
        const double plane = L.coord(0, int(tris.size() % 10));
        for (auto& v : t) v.x = plane;
      }
      tris.push_back(t);
    }
    const SurfaceSet set = makeSet(tris);
    const IndexGrid g = gridOf(L);
    const auto expected = referenceLists(set, L, true);
    for (const int threads : {1, 2}) {
      const tbb::global_control c(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
      const SurfaceIndex index = SurfaceIndex::build(set, g, IndexBuilder::Exact);
      std::size_t entries = 0;
      for (std::size_t cell = 0; cell < expected.size(); ++cell) {
        const auto got = index.trianglesIn(cell);
        ASSERT_TRUE(std::equal(got.begin(), got.end(), expected[cell].begin(), expected[cell].end()))
            << "cell " << cell << ", " << threads << " thread(s)";
        entries += got.size();
      }
      EXPECT_EQ(entries, index.stats().entries);
      EXPECT_GT(entries, 20000u) << "the triangles meet many cells";
    }
  }
}

// Lattices of 2^36 and 2^63 cells: the pairs are packed with the triangle in the low bits
// (36 + 3 bits) or, past 64 bits (63 + 3), kept as (cell, triangle) pairs and sorted so. Both
// must give the reference lists (kept sparse here), for triangles near the lattice's far
// corner, where cell ids use every bit.
TEST(SurfaceIndex, HugeLatticesListTheReferenceCells) {
  for (const int perAxis : {4096, 2097152}) {
    const double n = perAxis;
    const Lattice L(uniformAxis(perAxis, 0, n), uniformAxis(perAxis, -n, 0),
                    uniformAxis(perAxis, 1e3, 1e3 + n));
    const Vec3 corner{n - 40, -30, 1e3 + n - 50};
    std::vector<Tri> tris;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0, 25);
    for (int i = 0; i < 6; ++i)
      tris.push_back({corner + Vec3{u(rng), u(rng), u(rng)}, corner + Vec3{u(rng), u(rng), u(rng)},
                      corner + Vec3{u(rng), u(rng), u(rng)}});
    tris.push_back(
        {corner + Vec3{0, 0, 0}, corner + Vec3{40, 0, 0}, corner + Vec3{0, 30, 50}});  // to the corner
    const SurfaceSet set = makeSet(tris);
    const IndexGrid g = gridOf(L);
    std::map<std::size_t, std::vector<std::uint32_t>> expected;
    forEachReferencePair(set, L, true,
                         [&](std::size_t cell, std::uint32_t t) { expected[cell].push_back(t); });
    const SurfaceIndex index = SurfaceIndex::build(set, g, IndexBuilder::Exact);
    std::size_t entries = 0;
    for (const auto& [cell, list] : expected) {
      const auto got = index.trianglesIn(cell);
      ASSERT_TRUE(std::equal(got.begin(), got.end(), list.begin(), list.end())) << "cell " << cell;
      entries += list.size();
    }
    EXPECT_EQ(entries, index.stats().entries) << perAxis << " cells per axis";
    EXPECT_EQ(expected.size(), index.stats().occupiedCells);
    EXPECT_GT(entries, 1000u);
    EXPECT_GT(expected.rbegin()->first, std::size_t(1) << (perAxis > 4096 ? 62 : 35))
        << "ids use the top bits";
  }
}

}  // namespace
}  // namespace voxsurf
