// Watertight ray/triangle intersection: exact hits, facing, in-plane and degenerate cases, and
// watertightness on closed meshes (brute force over all triangles, merged by HitHistory with
// the integrator's tolerance rule).
#include "surface/RayTriangle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "surface/HitHistory.h"
#include "surface/SurfaceSet.h"
#include "surface/TestMeshes.h"

namespace voxsurf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool hitOf(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c, TriangleHit& h,
           double tMin = 0.0, double tMax = kInf) {
  return intersectWatertight(RayTriangleSetup(o, d), a, b, c, tMin, tMax, h);
}

// Independent reference: solve o + t d = b0 a + b1 b + b2 c (b0 = 1 - b1 - b2) by Cramer's rule
// in long double.
struct RefHit {
  long double t, b0, b1, b2;
};
RefHit reference(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
  using LD = long double;
  const LD e1[3] = {LD(b.x) - a.x, LD(b.y) - a.y, LD(b.z) - a.z};
  const LD e2[3] = {LD(c.x) - a.x, LD(c.y) - a.y, LD(c.z) - a.z};
  const LD s[3] = {LD(o.x) - a.x, LD(o.y) - a.y, LD(o.z) - a.z};
  const LD md[3] = {-LD(d.x), -LD(d.y), -LD(d.z)};
  auto det3 = [](const LD* x, const LD* y, const LD* z) {
    return x[0] * (y[1] * z[2] - y[2] * z[1]) - y[0] * (x[1] * z[2] - x[2] * z[1]) +
           z[0] * (x[1] * y[2] - x[2] * y[1]);
  };
  // [e1 e2 -d] (b1 b2 t)^T = s
  const LD D = det3(e1, e2, md);
  RefHit r;
  r.b1 = det3(s, e2, md) / D;
  r.b2 = det3(e1, s, md) / D;
  r.t = det3(e1, e2, s) / D;
  r.b0 = 1 - r.b1 - r.b2;
  return r;
}

TEST(RayTriangle, HitHasExactTAndBarycentrics) {
  const Vec3 v0{0, 0, 2}, v1{4, 0, 2}, v2{0, 4, 2};
  TriangleHit h;
  ASSERT_TRUE(hitOf({1, 1, 0}, {0, 0, 1}, v0, v1, v2, h));
  EXPECT_EQ(h.t, 2.0);
  EXPECT_EQ(h.b0, 0.5);
  EXPECT_EQ(h.b1, 0.25);
  EXPECT_EQ(h.b2, 0.25);
  EXPECT_FALSE(h.front);  // N = +z, d = +z: leaves through the back
  // From above, scaled direction: t in units of d.
  ASSERT_TRUE(hitOf({3, 0.5, 10}, {0, 0, -4}, v0, v1, v2, h));
  EXPECT_EQ(h.t, 2.0);
  EXPECT_EQ(h.b1, 0.75);
  EXPECT_EQ(h.b2, 0.125);
  EXPECT_EQ(h.b0, 0.125);
  EXPECT_TRUE(h.front);
  // Oblique ray, dominant axis x, through the point (1, 2, 2).
  ASSERT_TRUE(hitOf({-3, 0, 0}, {4, 2, 2}, v0, v1, v2, h));
  EXPECT_EQ(h.t, 1.0);
  EXPECT_EQ(h.b1, 0.25);
  EXPECT_EQ(h.b2, 0.5);
  EXPECT_EQ(h.b0, 0.25);
  // Exactly at vertices and on an edge (closed triangle: boundary counts).
  ASSERT_TRUE(hitOf({4, 0, 0}, {0, 0, 1}, v0, v1, v2, h));
  EXPECT_EQ(h.b1, 1.0);
  EXPECT_EQ(h.b0, 0.0);
  ASSERT_TRUE(hitOf({2, 2, 0}, {0, 0, 1}, v0, v1, v2, h));
  EXPECT_EQ(h.b1, 0.5);
  EXPECT_EQ(h.b2, 0.5);
  EXPECT_EQ(h.b0, 0.0);
}

TEST(RayTriangle, MissesOutsideEachEdgeAndOutsideTheInterval) {
  const Vec3 v0{0, 0, 2}, v1{4, 0, 2}, v2{0, 4, 2};
  TriangleHit h;
  EXPECT_FALSE(hitOf({-0.001, 1, 0}, {0, 0, 1}, v0, v1, v2, h));  // beyond edge v0-v2
  EXPECT_FALSE(hitOf({1, -0.001, 0}, {0, 0, 1}, v0, v1, v2, h));  // beyond edge v0-v1
  EXPECT_FALSE(hitOf({2.001, 2, 0}, {0, 0, 1}, v0, v1, v2, h));   // beyond edge v1-v2
  EXPECT_FALSE(hitOf({5, 5, 0}, {0, 0, 1}, v0, v1, v2, h));
  EXPECT_FALSE(hitOf({1, 1, 3}, {0, 0, 1}, v0, v1, v2, h));  // behind the origin
  EXPECT_FALSE(hitOf({1, 1, 0}, {0, 0, 1}, v0, v1, v2, h, 0.0, 1.999));
  EXPECT_FALSE(hitOf({1, 1, 0}, {0, 0, 1}, v0, v1, v2, h, 2.001, kInf));
  EXPECT_TRUE(hitOf({1, 1, 0}, {0, 0, 1}, v0, v1, v2, h, 2.0, 2.0));  // closed interval
  EXPECT_TRUE(hitOf({1, 1, 3}, {0, 0, 1}, v0, v1, v2, h, -kInf, kInf));
  EXPECT_EQ(h.t, -1.0);
}

TEST(RayTriangle, TAndBarycentricsMatchAnIndependentSolveOnRandomRays) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  long checked = 0, frontCount = 0;
  for (int r = 0; r < 10000; ++r) {
    const Vec3 a{g(rng), g(rng), g(rng)}, b{g(rng), g(rng), g(rng)}, c{g(rng), g(rng), g(rng)};
    const Vec3 n = cross(b - a, c - a);
    if (length(n) < 0.05) continue;
    double b1 = u(rng), b2 = u(rng);
    if (b1 + b2 > 1) {
      b1 = 1 - b1;
      b2 = 1 - b2;
    }
    const Vec3 target = a * (1 - b1 - b2) + b * b1 + c * b2;
    const Vec3 d = normalize(Vec3{g(rng), g(rng), g(rng)}) * (0.1 + 3 * u(rng));
    // Non-grazing only: |cos| between the ray and the plane normal >= 0.05.
    if (std::abs(dot(normalize(d), normalize(n))) < 0.05) continue;
    // Keep the target away from the edges so the reference decides the hit unambiguously.
    if (std::min({b1, b2, 1 - b1 - b2}) < 1e-6) continue;
    const Vec3 o = target - d * (0.5 + 4 * u(rng));
    TriangleHit h;
    ASSERT_TRUE(hitOf(o, d, a, b, c, h)) << "missed a non-grazing interior ray";
    ++checked;
    // Facing: front <=> D . N < 0.
    EXPECT_EQ(h.front, dot(d, n) < 0);
    frontCount += h.front;
    const RefHit ref = reference(o, d, a, b, c);
    EXPECT_NEAR(h.t, double(ref.t), 1e-9 * std::max(1.0, std::abs(double(ref.t))));
    EXPECT_NEAR(h.b0, double(ref.b0), 1e-9);
    EXPECT_NEAR(h.b1, double(ref.b1), 1e-9);
    EXPECT_NEAR(h.b2, double(ref.b2), 1e-9);
    EXPECT_NEAR(h.b0 + h.b1 + h.b2, 1.0, 1e-12);
  }
  std::printf("[ RayTriangle ] %ld random non-grazing rays: facing and t/barycentrics checked (%ld front)\n",
              checked, frontCount);
  EXPECT_GE(checked, 8000);
  EXPECT_GT(frontCount, checked / 4);
  EXPECT_LT(frontCount, 3 * checked / 4);
}

TEST(RayTriangle, FacingOfTenThousandRandomRaysFollowsTheGeometricNormal) {
  std::mt19937_64 rng(4242);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  long n = 0;
  while (n < 10000) {
    const Vec3 a{g(rng), g(rng), g(rng)}, b{g(rng), g(rng), g(rng)}, c{g(rng), g(rng), g(rng)};
    const Vec3 N = cross(b - a, c - a);
    const double b1 = 0.2 + 0.3 * u(rng), b2 = 0.2 + 0.3 * u(rng);
    const Vec3 target = a * (1 - b1 - b2) + b * b1 + c * b2;
    const Vec3 d{g(rng), g(rng), g(rng)};
    if (length(N) < 1e-3 || std::abs(dot(normalize(d), normalize(N))) < 0.01) continue;
    TriangleHit h;
    ASSERT_TRUE(hitOf(target - d, d, a, b, c, h));
    ASSERT_EQ(h.front, dot(d, N) < 0) << "ray " << n;
    // Reversing the winding flips the facing and keeps t.
    TriangleHit hr;
    ASSERT_TRUE(hitOf(target - d, d, a, c, b, hr));
    EXPECT_EQ(hr.front, !h.front);
    EXPECT_NEAR(hr.t, h.t, 1e-12 * std::abs(h.t));
    ++n;
  }
  std::printf("[ RayTriangle ] %ld random rays: front == (dot(d, N) < 0)\n", n);
}

TEST(RayTriangle, RayInTheTrianglePlaneNeverHits) {
  TriangleHit h;
  // Axis plane z = 0: rays along x, y and diagonals, through the interior, edges and vertices.
  const Vec3 a{0, 0, 0}, b{2, 0, 0}, c{0, 2, 0};
  for (const Vec3& o : {Vec3{-1, 0.5, 0}, Vec3{-1, 0, 0}, Vec3{0.5, 0.5, 0}, Vec3{-1, -1, 0}})
    for (const Vec3& d :
         {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 1, 0}, Vec3{1, 0.25, 0}, Vec3{-1, 0, 0}, Vec3{1, 0, -0.0}}) {
      EXPECT_FALSE(hitOf(o, d, a, b, c, h, -kInf, kInf)) << o.x << "," << o.y << " d " << d.x << "," << d.y;
      EXPECT_FALSE(hitOf(o, d, a, c, b, h, -kInf, kInf));
    }
  // The plane x = y (exact in binary): rays along (1, 1, 0) and (1, 1, 0.5) inside it.
  const Vec3 p{0, 0, 0}, q{1, 1, 0}, s{0, 0, 1};
  for (const Vec3& d : {Vec3{1, 1, 0}, Vec3{1, 1, 0.5}, Vec3{-1, -1, 2}, Vec3{0, 0, 1}})
    EXPECT_FALSE(hitOf({-1, -1, 0.25}, d, p, q, s, h, -kInf, kInf));
}

TEST(RayTriangle, DegenerateTrianglesNeverHitNorProduceNaN) {
  const Vec3 a{0, 0, 1}, b{1, 1, 1}, c{2, 2, 1};
  // Repeated vertices make det exactly 0 for ANY ray (two edge functions cancel exactly);
  // non-finite vertices make det non-finite.
  const std::vector<std::array<Vec3, 3>> anyRay = {
      {a, a, b},
      {a, b, a},
      {b, a, a},
      {a, a, a},
      {Vec3{kNaN, 0, 1}, Vec3{1, 0, 1}, Vec3{0, 1, 1}},
      {Vec3{0, 0, 1}, Vec3{kInf, 0, 1}, Vec3{0, 1, 1}},
      {Vec3{0, 0, 1}, Vec3{1, 0, 1}, Vec3{0, -kInf, 1}},
      {Vec3{kNaN, kNaN, kNaN}, Vec3{1, 0, 1}, Vec3{0, 1, 1}},
  };
  // Collinear (zero area) with dyadic coordinates, rays whose dominant direction component is a
  // power of two and the others dyadic: the shear is exact, so det is exactly 0. (For general
  // rays see CollinearTriangleIsNotHitByGeneralRays.)
  const std::vector<std::array<Vec3, 3>> collinear = {{a, b, c},
                                                      {a, c, b},
                                                      {Vec3{0, 0, 1}, Vec3{0.5, 0, 1}, Vec3{1, 0, 1}},
                                                      {Vec3{0, 0, 0}, Vec3{0.25, 0.5, 0.75}, Vec3{1, 2, 3}}};
  const std::vector<Vec3> targets = {
      a, b, c, {0.5, 0.5, 1}, {1.5, 1.5, 1}, {0.25, 0, 1}, {0.125, 0.25, 0.375}, {0.1, 0.1, 1}};
  const std::vector<Vec3> dyadicOrigins = {{0.25, -0.5, -1}, {0, 0, 5}, {-2, 1, 1}, {3, 2, 0.5}};
  const std::vector<Vec3> otherOrigins = {{0.3, -0.2, -1}, {0.1, 0.7, 3.3}, {-2.2, 1.1, 0.9}};
  long rays = 0;
  auto expectNoHit = [&](const std::array<Vec3, 3>& t, const Vec3& o, const Vec3& d) {
    TriangleHit h;
    h.t = 12345;
    EXPECT_FALSE(hitOf(o, d, t[0], t[1], t[2], h, -kInf, kInf))
        << "degenerate hit: tri (" << t[0].x << "," << t[0].y << "," << t[0].z << ")(" << t[1].x << ","
        << t[1].y << "," << t[1].z << ")(" << t[2].x << "," << t[2].y << "," << t[2].z << ") o=(" << o.x
        << "," << o.y << "," << o.z << ") d=(" << d.x << "," << d.y << "," << d.z << ") t=" << h.t;
    EXPECT_EQ(h.t, 12345.0) << "hit record written on a miss";
    ++rays;
  };
  for (const auto& t : anyRay)
    for (const Vec3& target : targets) {
      for (const Vec3& o : dyadicOrigins) expectNoHit(t, o, target - o);
      for (const Vec3& o : otherOrigins) expectNoHit(t, o, target - o);
      expectNoHit(t, {target.x, target.y, 0}, {0, 0, 1});
    }
  for (const auto& t : collinear)
    for (const Vec3& target : targets) {
      if (target.x == 0.1) continue;  // not dyadic
      for (const Vec3& d :
           {Vec3{0, 0, 1}, Vec3{0.5, 0.25, -2}, Vec3{4, -1, 3}, Vec3{1, 1, -1}, Vec3{-1, 0.75, 0.125}})
        expectNoHit(t, target - d * 2.0, d);
      expectNoHit(t, {target.x, target.y, 0}, {0, 0, 1});
    }
  // A tiny but valid triangle: if it hits, the result is finite.
  TriangleHit h;
  const Vec3 t0{0, 0, 1}, t1{1e-150, 0, 1}, t2{0, 1e-150, 1};
  if (hitOf({2.5e-151, 2.5e-151, 0}, {0, 0, 1}, t0, t1, t2, h)) {
    EXPECT_TRUE(std::isfinite(h.t) && std::isfinite(h.b0) && std::isfinite(h.b1) && std::isfinite(h.b2));
    EXPECT_EQ(h.t, 1.0);
  }
  std::printf("[ RayTriangle ] degenerate triangles: %ld rays, no hits\n", rays);
}

// Collinear triangle, ray with non-dyadic components: the shear rounds the projected vertices
// off their common line, det becomes ~1e-16 instead of 0, and the raw test HITS the zero-area
// triangle with a facing decided by rounding. The contract (RayTriangle.h) is therefore that
// callers filter degenerate triangles: SurfaceSet drops every triangle whose corner angle
// sine is below 1e-10 (collinear or near-collinear slivers), so none reaches the test.
TEST(RayTriangle, CollinearAndSliverTrianglesNeverReachTheRayTest) {
  TriangleHit h;
  ASSERT_TRUE(hitOf({0.3, -0.2, -1}, {0.7, 1.2, 2}, {0, 0, 1}, {1, 1, 1}, {2, 2, 1}, h, -kInf, kInf))
      << "the raw test's known limitation this contract exists for";
  TriangleMesh m;
  m.positions = {{0, 0, 1},     {1, 1, 1}, {2, 2, 1}, {0.1, 0.7, 1}, {1.3, 1.9, 1 + 1e-13},
                 {2.5, 3.1, 1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};  // exactly collinear, 1e-13 sliver, a real triangle
  setFlatNormals(m);
  SurfaceSet set;
  set.addObject(m, Material{}, false, "slivers");
  EXPECT_EQ(set.size(), 1u);
  EXPECT_EQ(set.skippedDegenerate(), 2u);
}

// ---------------------------------------------------------------------------------------------
// Watertightness on closed meshes
// ---------------------------------------------------------------------------------------------
struct WatertightStats {
  long rays = 0, rawHits = 0, merged = 0, vertexRays = 0, vertexMerged = 0, edgeRays = 0, edgeMerged = 0;
  long throughRays = 0, insideRays = 0, missRays = 0, grazingRays = 0, failures = 0;
};

// Cyrus-Beck clip of the ray against the convex mesh's face planes; returns the chord length
// (negative when the ray misses).
double convexChord(const TriangleMesh& m, const Vec3& o, const Vec3& d, double& tEnter) {
  double t0 = 0, t1 = kInf;
  const double dl = length(d);
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const Vec3 n = normalize(faceNormal(m, f));
    const Vec3& p = m.positions[m.triangles[f][0]];
    const double den = dot(n, d), num = dot(n, p - o);
    if (den == 0) {
      if (num < 0) return -1;
      continue;
    }
    const double t = num / den;
    if (den < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  tEnter = t0;
  return (t1 - t0) * dl;
}

enum class Aim { Vertex, Edge, Diagonal };

void castAll(const TriangleMesh& m, const Vec3& o, const Vec3& d, bool originInside, Aim aim,
             double coordScale, WatertightStats& st, HitHistory& hist) {
  const RayTriangleSetup setup(o, d);
  hist.clear(1e-7, 1e-12 * coordScale);  // the integrator's rule (src/render/RayIntegrator.cpp)
  long raw = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    TriangleHit th;
    if (!intersectWatertight(setup, m.positions[tri[0]], m.positions[tri[1]], m.positions[tri[2]], 0.0, kInf,
                             th))
      continue;
    ++raw;
    SurfaceHit h;
    h.t = th.t;
    h.triangle = h.primitive = std::uint32_t(t);
    h.front = th.front;
    hist.insert(h);
  }
  // State-changing events only: an enter/exit pair at one place (grazing) is not a crossing.
  std::vector<SurfaceHit> crossings, events;
  while (hist.takeCluster(kInf, true, events))
    for (const auto& e : events)
      if (e.changesState) crossings.push_back(e);
  ++st.rays;
  st.rawHits += raw;
  const long removed = raw - long(crossings.size());
  st.merged += removed;
  if (aim == Aim::Vertex) {
    ++st.vertexRays;
    st.vertexMerged += removed;
  } else {
    ++st.edgeRays;
    st.edgeMerged += removed;
  }

  int fronts = 0, backs = 0;
  for (const auto& c : crossings) (c.front ? fronts : backs)++;
  std::string problem;
  if (originInside) {
    ++st.insideRays;
    if (!(crossings.size() == 1 && !crossings[0].front))
      problem = "inside ray: expected exactly one back crossing";
  } else {
    double tEnter = 0;
    const double chord = convexChord(m, o, d, tEnter);
    if (chord > 1e-6) {
      ++st.throughRays;
      if (!(crossings.size() == 2 && crossings[0].front && !crossings[1].front))
        problem = "outside ray through the interior: expected front then back";
    } else {
      (chord < -1e-6 ? st.missRays : st.grazingRays)++;
      // Misses and silhouette touches: nothing, or enter/exit pairs that cancel.
      if (fronts != backs) problem = "outside ray missing the interior: unbalanced crossings";
    }
  }
  if (!problem.empty() && ++st.failures <= 10) {
    std::string list;
    for (const auto& c : crossings)
      list += " (t=" + std::to_string(c.t) + (c.front ? " F" : " B") + " tri " + std::to_string(c.primitive) +
              ")";
    ADD_FAILURE() << m.name << ": " << problem << "; raw " << raw << ", merged:" << list << "\n  o=(" << o.x
                  << "," << o.y << "," << o.z << ") d=(" << d.x << "," << d.y << "," << d.z << ")";
  }
}

double meshScale(const TriangleMesh& m) {
  double s = 0;
  for (const Vec3& p : m.positions) s = std::max({s, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  return s;
}

double signedVolume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) v += dot(m.positions[t[0]], cross(m.positions[t[1]], m.positions[t[2]]));
  return v / 6;
}

// Rays from outside (a shell around the mesh) and inside (near the centre), aimed at every kind
// of shared feature.
// `inner`: a radius inside the mesh; `outer`: a radius enclosing it.
WatertightStats runWatertight(const TriangleMesh& m, const Vec3& centre, double inner, double outer,
                              int raysPerKind, std::uint64_t seed, bool dyadicOrigins) {
  EXPECT_TRUE(isClosedTriangleMesh(m)) << m.name;
  EXPECT_GT(signedVolume(m), 0) << m.name << " must wind outwards";
  const auto es = testmesh::edges(m);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<std::size_t> pickV(0, m.positions.size() - 1), pickE(0, es.size() - 1);
  const double scale = meshScale(m);
  auto snap = [&](double x) { return dyadicOrigins ? std::round(x * 1024) / 1024 : x; };
  WatertightStats st;
  HitHistory hist;
  for (int inside = 0; inside < 2; ++inside)
    for (int kind = 0; kind < 3; ++kind)
      for (int r = 0; r < raysPerKind; ++r) {
        Vec3 dirv = normalize(Vec3{g(rng), g(rng), g(rng)});
        Vec3 o =
            inside ? centre + dirv * (0.9 * inner * u(rng)) : centre + dirv * (outer * (1.05 + 3 * u(rng)));
        o = {snap(o.x), snap(o.y), snap(o.z)};
        Vec3 target;
        Aim aim;
        if (kind == 0) {
          target = m.positions[pickV(rng)];
          aim = Aim::Vertex;
        } else {
          const auto e = es[pickE(rng)];
          const Vec3 &a = m.positions[e.first], &b = m.positions[e.second];
          const double s =
              kind == 1 ? u(rng) : std::ldexp(double(1 + int(u(rng) * 15)), -4);  // random / dyadic
          target = a + (b - a) * s;
          aim = kind == 1 ? Aim::Edge : Aim::Diagonal;
        }
        castAll(m, o, target - o, inside == 1, aim, scale, st, hist);
      }
  std::printf(
      "[ RayTriangle ] %s: %ld rays (%ld through the interior from outside, %ld from inside, %ld misses, "
      "%ld grazing), raw hits %ld, duplicates merged %ld (vertex rays %ld of %ld, edge rays %ld of %ld), "
      "failures %ld\n",
      m.name.c_str(), st.rays, st.throughRays, st.insideRays, st.missRays, st.grazingRays, st.rawHits,
      st.merged, st.vertexMerged, st.vertexRays, st.edgeMerged, st.edgeRays, st.failures);
  EXPECT_EQ(st.failures, 0) << m.name;
  EXPECT_GT(st.vertexMerged, 0) << m.name << ": vertex rays must exercise duplicate merging";
  EXPECT_GT(st.throughRays, st.rays / 4);
  return st;
}

TEST(RayTriangle, WatertightOnClosedMeshesOneCrossingPerSurfacePass) {
  long total = 0, merged = 0;
  {
    const Vec3 c{0.3, -0.2, 0.1};
    const TriangleMesh m = testmesh::icosphere(3, c, 1.0);
    const auto st = runWatertight(m, c, 0.9, 1.0, 6000, 1, false);
    total += st.rays;
    merged += st.merged;
  }
  {
    const Vec3 c{-0.4, 0.25, 0.6};
    TriangleMesh m = testmesh::uvSphere(32, 16, c, 1.5);
    const auto st = runWatertight(m, c, 1.3, 1.5, 6000, 2, false);
    total += st.rays;
    merged += st.merged;
  }
  {
    // Cube with dyadic corners and dyadic camera positions: rays pass EXACTLY through vertices,
    // edge points and quad-diagonal points.
    const TriangleMesh m = testmesh::box({-1, -1, -1}, {1, 1, 1});
    const auto st = runWatertight(m, {0, 0, 0}, 1.0, std::sqrt(3.0), 6000, 3, true);
    total += st.rays;
    merged += st.merged;
  }
  {
    // Far from the origin (hard case 18): cube at 1e4 and icosphere at 1e3.
    const Vec3 c{10000.0, -10000.0, 5000.0};
    const TriangleMesh m = testmesh::box(c - Vec3{1, 1, 1}, c + Vec3{1, 1, 1});
    const auto st = runWatertight(m, c, 1.0, std::sqrt(3.0), 1000, 4, true);
    total += st.rays;
    merged += st.merged;
    const Vec3 c2{1000.3, 999.8, -1000.1};
    const TriangleMesh s = testmesh::icosphere(2, c2, 1.0);
    const auto st2 = runWatertight(s, c2, 0.9, 1.0, 1000, 5, false);
    total += st2.rays;
    merged += st2.merged;
  }
  std::printf("[ RayTriangle ] watertightness: %ld rays in total, %ld raw duplicate hits merged\n", total,
              merged);
  EXPECT_GE(total, 100000);
}

// Axis-aligned cube on grid planes seen by an orthographic axis-aligned camera (hard case 3):
// rays exactly on the cube's edges and diagonals from every side.
TEST(RayTriangle, AxisAlignedCubeOrthographicRaysOnEdgesAndDiagonals) {
  const TriangleMesh m = testmesh::box({-1, -1, -1}, {1, 1, 1});
  WatertightStats st;
  HitHistory hist;
  for (int axis = 0; axis < 3; ++axis)
    for (int sgn : {1, -1})
      for (int i = -8; i <= 8; ++i)
        for (int j = -8; j <= 8; ++j) {
          Vec3 o, d;
          const std::size_t s = std::size_t(axis), p = std::size_t((axis + 1) % 3),
                            q = std::size_t((axis + 2) % 3);
          o[s] = -3.0 * sgn;
          o[p] = i / 8.0;
          o[q] = j / 8.0;
          d[s] = sgn;
          castAll(m, o, d, false,
                  (i == j || i == -j || std::abs(i) == 8 || std::abs(j) == 8) ? Aim::Vertex : Aim::Edge, 1.0,
                  st, hist);
        }
  std::printf(
      "[ RayTriangle ] orthographic cube: %ld rays, %ld through, %ld grazing, %ld merged, failures %ld\n",
      st.rays, st.throughRays, st.grazingRays, st.merged, st.failures);
  EXPECT_EQ(st.failures, 0);
  // Every ray meets the closed box [-1, 1]^3 (rays on the border lie in a face plane and cross
  // at its edges): exactly front then back, no holes on edges or diagonals.
  EXPECT_EQ(st.throughRays, 6 * 17 * 17);
  EXPECT_GT(st.merged, 0);
}

}  // namespace
}  // namespace voxsurf
