#pragma once
// The per-ray intersection history of paper 4.3: every ray/polygon result stored once, sorted
// by the total order (t, object, primitive, facing), so its content never depends on the order
// triangles were tested in.
//
// Hits are consumed in CLUSTERS: maximal chains of consecutive hits whose t differ by at most
// the tolerance (1e-7 max(1,|t|) + an absolute term for far-from-origin scenes). A cluster is
// one place on the ray where surfaces meet: a shared edge or vertex reported by several
// triangles of one mesh (the watertight test never misses but may hit twice), coplanar or
// duplicate polygons, touching solids. A cluster resolves to one event per object, in object
// order:
//  - one facing present: one crossing (the first hit of that facing represents it);
//  - both facings present (a ray grazing a silhouette edge or lying in a face): a
//    consistent enter/exit pair, shaded once and leaving the inside state unchanged.
// A cluster is handed out only when no untested triangle can still join it: its last hit plus
// the tolerance lies before the current cell's exit, or the walk is over.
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
  bool changesState = true;  ///< false for the shaded half of an enter/exit pair (set by takeCluster)
  float b1 = 0, b2 = 0;      ///< barycentric weights of v1, v2 (v0: 1 - b1 - b2)
};

/// The total order the history is stored in.
inline bool hitBefore(const SurfaceHit& a, const SurfaceHit& b) {
  if (a.t != b.t) return a.t < b.t;
  if (a.object != b.object) return a.object < b.object;
  if (a.primitive != b.primitive) return a.primitive < b.primitive;
  return a.front < b.front;
}

class HitHistory {
 public:
  /// Resets for a new ray; `absoluteTolerance` covers coordinate rounding far from the origin.
  void clear(double relativeTolerance = 1e-7, double absoluteTolerance = 0) {
    m_hits.clear();
    m_next = 0;
    m_rel = relativeTolerance;
    m_abs = absoluteTolerance;
  }
  double tolerance(double t) const { return m_rel * std::max(1.0, std::abs(t)) + m_abs; }

  void insert(const SurfaceHit& h) {
    const auto it = std::upper_bound(m_hits.begin() + std::ptrdiff_t(m_next), m_hits.end(), h, hitBefore);
    m_hits.insert(it, h);
  }

  /// Resolves the next cluster into `events` (see above) if it is complete before `tLimit`
  /// (or `final`); false when there is none to hand out yet.
  bool takeCluster(double tLimit, bool final, std::vector<SurfaceHit>& events) {
    events.clear();
    if (m_next >= m_hits.size() || !(m_hits[m_next].t <= tLimit || final)) return false;
    std::size_t end = m_next + 1;
    while (end < m_hits.size() && m_hits[end].t - m_hits[end - 1].t <= tolerance(m_hits[end - 1].t)) ++end;
    const double last = m_hits[end - 1].t;
    if (!final && !(last + tolerance(last) <= tLimit)) return false;
    // Per object (ascending), the first hit of each facing.
    m_cluster.assign(m_hits.begin() + std::ptrdiff_t(m_next), m_hits.begin() + std::ptrdiff_t(end));
    std::stable_sort(m_cluster.begin(), m_cluster.end(),
                     [](const SurfaceHit& a, const SurfaceHit& b) { return a.object < b.object; });
    for (std::size_t i = 0; i < m_cluster.size();) {
      std::size_t j = i;
      const SurfaceHit* first[2] = {nullptr, nullptr};
      for (; j < m_cluster.size() && m_cluster[j].object == m_cluster[i].object; ++j) {
        const SurfaceHit*& f = first[m_cluster[j].front ? 1 : 0];
        if (!f) f = &m_cluster[j];
      }
      SurfaceHit e = (first[0] && first[1]) ? (hitBefore(*first[0], *first[1]) ? *first[0] : *first[1])
                                            : *(first[0] ? first[0] : first[1]);
      e.changesState = !(first[0] && first[1]);
      events.push_back(e);
      i = j;
    }
    m_next = end;
    return true;
  }

  std::size_t pending() const { return m_hits.size() - m_next; }

 private:
  std::vector<SurfaceHit> m_hits;
  std::vector<SurfaceHit> m_cluster;
  std::size_t m_next = 0;
  double m_rel = 1e-7, m_abs = 0;
};

}  // namespace voxsurf
