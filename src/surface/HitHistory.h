#pragma once
// The per-ray intersection history of paper 4.3: every ray/polygon result stored once, sorted by
// t, with hits closer than the tolerance (coplanar or touching surfaces) ordered by
// (object, primitive), so their order is deterministic.
//
// Duplicate merging: a ray through an edge or vertex shared by triangles of one mesh is
// reported by each of them (the watertight test never misses, but may hit twice). A new hit is
// dropped when a stored hit of the SAME object with the SAME facing lies within `tolerance`
// in t: along a ray the crossings of one closed mesh alternate front/back, so two same-facing
// crossings that close together are one crossing. Opposite-facing pairs (a ray grazing a
// silhouette edge) are kept: they enter and leave at the same t and leave the state unchanged.
//
// Ownership: one HitHistory per thread, reused for every ray (clear()); it never shrinks, so
// the hot path allocates nothing once warm.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace voxsurf {

struct SurfaceHit {
  double t = 0;
  std::uint32_t triangle = 0;
  std::uint32_t object = 0;
  std::uint32_t primitive = 0;
  bool front = false;
  float b1 = 0, b2 = 0;  ///< barycentric weights of v1, v2 (v0: 1 - b1 - b2)
};

inline bool hitBefore(const SurfaceHit& a, const SurfaceHit& b) {
  if (a.t != b.t) return a.t < b.t;
  if (a.object != b.object) return a.object < b.object;
  return a.primitive < b.primitive;
}

/// Hit order with coplanar hits (|dt| <= tolerance) ordered by (object, primitive) rather than
/// by t, whose last bits depend on which triangle computed it: coplanar surfaces (a face lying
/// on a sheet, duplicate polygons) then composite in the same order on every ray and at every
/// scene offset, instead of z-fighting.
inline bool hitBefore(const SurfaceHit& a, const SurfaceHit& b, double tolerance) {
  if (std::abs(a.t - b.t) > tolerance) return a.t < b.t;
  if (a.object != b.object) return a.object < b.object;
  if (a.primitive != b.primitive) return a.primitive < b.primitive;
  return a.t < b.t;
}

class HitHistory {
 public:
  void clear() { m_hits.clear(); m_next = 0; }

  /// Inserts in sorted position unless it duplicates a stored crossing; returns false if merged.
  bool insert(const SurfaceHit& h, double tolerance) {
    // Scan the few stored hits (histories are short: a handful per ray). A duplicate of a
    // consumed hit is dropped; among unconsumed duplicates the first in (t, object, primitive)
    // order is kept, so the result does not depend on the order triangles were tested in.
    for (std::size_t i = 0; i < m_hits.size(); ++i) {
      const SurfaceHit& o = m_hits[i];
      if (o.object != h.object || o.front != h.front || !(std::abs(o.t - h.t) <= tolerance)) continue;
      if (i < m_next || !hitBefore(h, o)) return false;
      m_hits.erase(m_hits.begin() + std::ptrdiff_t(i));
      break;
    }
    std::size_t pos = m_next;
    while (pos < m_hits.size() && !hitBefore(h, m_hits[pos], tolerance)) ++pos;
    m_hits.insert(m_hits.begin() + std::ptrdiff_t(pos), h);
    return true;
  }

  /// The next unconsumed hit with t <= tLimit, or nullptr.
  const SurfaceHit* peek(double tLimit) const {
    if (m_next < m_hits.size() && m_hits[m_next].t <= tLimit) return &m_hits[m_next];
    return nullptr;
  }
  void pop() { ++m_next; }
  std::size_t pending() const { return m_hits.size() - m_next; }
  std::size_t totalStored() const { return m_hits.size(); }

 private:
  std::vector<SurfaceHit> m_hits;
  std::size_t m_next = 0;
};

}  // namespace voxsurf
