#pragma once
// Closed meshes built in code for the surface tests: an icosphere, a UV sphere (pole fans and
// planar quads split along a diagonal) and an axis-aligned cube of 12 triangles. All wound
// counter-clockwise seen from outside.
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "surface/TriangleMesh.h"

namespace voxsurf::testmesh {

inline TriangleMesh icosphere(int subdivisions, const Vec3& centre, double radius) {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> u = {{-1, p, 0},  {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
                         {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  for (auto& v : u) v = normalize(v);
  std::vector<std::array<std::uint32_t, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      u.push_back(normalize((u[a] + u[b]) * 0.5));
      const auto id = std::uint32_t(u.size() - 1);
      mid[key] = id;
      return id;
    };
    std::vector<std::array<std::uint32_t, 3>> g;
    for (const auto& t : f) {
      const auto a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
      g.push_back({t[0], a, c});
      g.push_back({t[1], b, a});
      g.push_back({t[2], c, b});
      g.push_back({a, b, c});
    }
    f = std::move(g);
  }
  TriangleMesh m;
  m.name = "icosphere";
  for (const auto& v : u) m.positions.push_back(centre + v * radius);
  m.triangles = f;
  m.closed = true;
  return m;
}

inline TriangleMesh uvSphere(int segments, int rings, const Vec3& centre, double radius) {
  const double pi = std::acos(-1.0);
  TriangleMesh m;
  m.name = "uvsphere";
  m.positions.push_back(centre + Vec3{0, 0, radius});
  for (int r = 1; r < rings; ++r) {
    const double th = pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double ph = 2 * pi * s / segments;
      m.positions.push_back(
          centre + Vec3{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)} * radius);
    }
  }
  m.positions.push_back(centre + Vec3{0, 0, -radius});
  const auto south = std::uint32_t(m.positions.size() - 1);
  auto ring = [&](int r, int s) { return std::uint32_t(1 + (r - 1) * segments + (s % segments)); };
  for (int s = 0; s < segments; ++s) m.triangles.push_back({0, ring(1, s), ring(1, s + 1)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const auto a = ring(r, s), b = ring(r, s + 1), c = ring(r + 1, s + 1), d = ring(r + 1, s);
      m.triangles.push_back({a, d, c});  // quad split along the diagonal a-c
      m.triangles.push_back({a, c, b});
    }
  for (int s = 0; s < segments; ++s)
    m.triangles.push_back({south, ring(rings - 1, s + 1), ring(rings - 1, s)});
  // Make every triangle face outwards (the sphere is convex about its centre).
  for (auto& t : m.triangles) {
    const Vec3 n = cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
    const Vec3 c = (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) * (1.0 / 3.0);
    if (dot(n, c - centre) < 0) std::swap(t[1], t[2]);
  }
  m.closed = true;
  return m;
}

/// Axis-aligned box [lo, hi], 12 triangles, outward winding.
inline TriangleMesh box(const Vec3& lo, const Vec3& hi) {
  TriangleMesh m;
  m.name = "box";
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  // Faces as quads (CCW from outside), split along the diagonal q0-q2.
  const std::uint32_t quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  m.closed = true;
  return m;
}

/// Unique undirected edges of a mesh.
inline std::vector<std::pair<std::uint32_t, std::uint32_t>> edges(const TriangleMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> e;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) e[std::minmax(t[std::size_t(k)], t[std::size_t((k + 1) % 3)])]++;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const auto& [k, n] : e) out.push_back(k);
  return out;
}

}  // namespace voxsurf::testmesh
