#include "meshio/Triangulate.h"

#include <cmath>

namespace voxsurf {
namespace {

struct Point2 {
  double x = 0, y = 0;
  bool operator==(const Point2&) const = default;
};

/// Twice the signed area of triangle abc (> 0 when counter-clockwise).
double orient(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

/// Ear clipping over a circular doubly linked list of the polygon's corners, in 2D
/// coordinates where the polygon winds counter-clockwise.
class EarClipper {
 public:
  EarClipper(std::vector<Point2> points, double areaTolerance, PolygonTriangles& out)
      : m_q(std::move(points)), m_tol(areaTolerance), m_out(out) {
    const std::uint32_t n = std::uint32_t(m_q.size());
    m_prev.resize(n);
    m_next.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) {
      m_prev[i] = (i + n - 1) % n;
      m_next[i] = (i + 1) % n;
    }
    m_count = n;
  }

  void run() {
    std::uint32_t v = 0;
    std::size_t misses = 0;  // consecutive corners that were not ears
    while (m_count > 3) {
      if (isEar(v)) {
        v = clip(v);
        misses = 0;
        continue;
      }
      v = m_next[v];
      if (++misses >= m_count) {  // a full lap without an ear: numerically stuck or self-intersecting
        v = clip(fallbackCorner(v));
        misses = 0;
      }
    }
    emit(m_prev[v], v, m_next[v]);
  }

 private:
  double cornerOrient(std::uint32_t v) const { return orient(m_q[m_prev[v]], m_q[v], m_q[m_next[v]]); }

  bool isEar(std::uint32_t v) const {
    const std::uint32_t p = m_prev[v], n = m_next[v];
    if (cornerOrient(v) <= m_tol) return false;  // reflex or flat: clipping would flip or degenerate
    const Point2 &a = m_q[p], &b = m_q[v], &c = m_q[n];
    // Only reflex or flat corners can lie inside a convex corner's triangle (or on its
    // diagonal); a corner coincident with a, b or c (a pinch or bridge) does not block.
    for (std::uint32_t r = m_next[n]; r != p; r = m_next[r]) {
      const Point2& x = m_q[r];
      if (cornerOrient(r) > m_tol || x == a || x == b || x == c) continue;
      if (orient(a, b, x) >= -m_tol && orient(b, c, x) >= -m_tol && orient(c, a, x) >= -m_tol) return false;
    }
    return true;
  }

  /// Corner to clip when no ear exists: a flat one (its triangle has zero area and is
  /// dropped), else the most convex one.
  std::uint32_t fallbackCorner(std::uint32_t start) const {
    std::uint32_t flattest = start, mostConvex = start;
    double flattestAbs = std::abs(cornerOrient(start)), mostConvexOrient = cornerOrient(start);
    for (std::uint32_t v = m_next[start]; v != start; v = m_next[v]) {
      const double o = cornerOrient(v);
      if (std::abs(o) < flattestAbs) {
        flattestAbs = std::abs(o);
        flattest = v;
      }
      if (o > mostConvexOrient) {
        mostConvexOrient = o;
        mostConvex = v;
      }
    }
    return flattestAbs <= m_tol ? flattest : mostConvex;
  }

  /// Emits corner v's triangle, unlinks v and returns its successor.
  std::uint32_t clip(std::uint32_t v) {
    const std::uint32_t p = m_prev[v], n = m_next[v];
    emit(p, v, n);
    m_next[p] = n;
    m_prev[n] = p;
    --m_count;
    return n;
  }

  void emit(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (orient(m_q[a], m_q[b], m_q[c]) > m_tol) {
      // Rotate (winding unchanged) so the smallest corner comes first: deterministic output.
      if (b < a && b < c)
        m_out.triangles.push_back({b, c, a});
      else if (c < a && c < b)
        m_out.triangles.push_back({c, a, b});
      else
        m_out.triangles.push_back({a, b, c});
    } else {
      ++m_out.degenerateTriangles;
    }
  }

  std::vector<Point2> m_q;
  std::vector<std::uint32_t> m_prev, m_next;
  std::uint32_t m_count = 0;
  double m_tol;
  PolygonTriangles& m_out;
};

}  // namespace

Vec3 newellNormal(std::span<const Vec3> polygon) {
  Vec3 n{};
  if (polygon.size() < 3) return n;
  // Relative to the first corner: the same sum for a closed loop, with less cancellation.
  const Vec3 origin = polygon[0];
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
    n += cross(polygon[i] - origin, polygon[i + 1] - origin);
  return n;
}

PolygonDefect polygonDefect(std::span<const Vec3> polygon, Vec3& normal) {
  normal = Vec3{};
  if (polygon.size() < 3) return PolygonDefect::TooFewVertices;
  Box3 bounds;
  for (const Vec3& p : polygon) {
    if (!isFinite(p)) return PolygonDefect::NonFinite;
    bounds.extend(p);
  }
  const Vec3 diagonal = bounds.hi - bounds.lo;
  const double areaTolerance = kRelativeAreaEpsilon * dot(diagonal, diagonal);  // on twice the area
  normal = newellNormal(polygon);
  if (!(length(normal) > areaTolerance)) return PolygonDefect::ZeroArea;
  return PolygonDefect::None;
}

PolygonTriangles triangulatePolygon(std::span<const Vec3> polygon) {
  PolygonTriangles out;
  const std::size_t n = polygon.size();
  out.defect = polygonDefect(polygon, out.normal);
  if (out.defect != PolygonDefect::None) return out;
  if (n == 3) {  // most of any mesh: its projected area is its area, already checked
    out.triangles.push_back({0, 1, 2});
    return out;
  }
  Box3 bounds;
  for (const Vec3& p : polygon) bounds.extend(p);
  const Vec3 diagonal = bounds.hi - bounds.lo;
  const double areaTolerance = kRelativeAreaEpsilon * dot(diagonal, diagonal);  // on twice the area
  const Vec3 normal = out.normal;
  const double twiceArea = length(normal);

  // Orthonormal (u, v) with u x v = unit normal, so the projected polygon winds CCW.
  const Vec3 w = normal / twiceArea;
  const Vec3 axis = std::abs(w.x) <= std::abs(w.y) && std::abs(w.x) <= std::abs(w.z) ? Vec3{1, 0, 0}
                    : std::abs(w.y) <= std::abs(w.z)                                 ? Vec3{0, 1, 0}
                                                                                     : Vec3{0, 0, 1};
  const Vec3 u = normalize(cross(w, axis));
  const Vec3 v = cross(w, u);
  std::vector<Point2> projected(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = polygon[i] - polygon[0];
    projected[i] = {dot(d, u), dot(d, v)};
  }
  out.triangles.reserve(n - 2);
  EarClipper(std::move(projected), areaTolerance, out).run();
  return out;
}

}  // namespace voxsurf
