#include "lattice/CellWalker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace voxsurf {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

CellWalker::CellWalker(const Lattice& lattice, const Vec3& origin, const Vec3& dir, double tMin, double tMax)
    : m_lattice(&lattice), m_origin(origin), m_dir(dir) {
  if (lattice.totalCells() == 0 || !isFinite(origin) || !isFinite(dir) || std::isnan(tMin) ||
      std::isnan(tMax) || !(tMin <= tMax) || dir == Vec3{})
    return;

  // Slab clip against the lattice box.
  double tEnter = tMin, tExit = tMax;
  for (int a = 0; a < 3; ++a) {
    const std::size_t s = std::size_t(a);
    const int last = lattice.nodeCount(a) - 1;
    if (dir[s] == 0.0) {
      // Parallel to this slab: inside it (half-open, last node included) or a miss.
      if (!(origin[s] >= lattice.coord(a, 0) && origin[s] <= lattice.coord(a, last))) return;
      continue;
    }
    double ta = planeT(a, 0), tb = planeT(a, last);
    if (ta > tb) std::swap(ta, tb);
    tEnter = std::max(tEnter, ta);
    tExit = std::min(tExit, tb);
  }
  if (!(tEnter < tExit)) return;
  m_tEnter = tEnter;
  m_tExit = tExit;
  m_tCur = tEnter;

  // Start cell, per axis, in the t domain: the cell whose next exit plane lies after tEnter.
  for (int a = 0; a < 3; ++a) {
    const std::size_t s = std::size_t(a);
    const int cells = lattice.cellCount(a);
    if (dir[s] == 0.0) {
      m_step[a] = 0;
      m_cell[s] = std::clamp(lattice.locate(a, origin[s]), 0, cells - 1);
      m_tNext[a] = kInf;
      continue;
    }
    // A guess from the entry point's coordinate, then plane-time comparisons both ways: plane
    // times are monotonic in the node index, so these single out the cell a bisection on the
    // plane times gives, at two or three divisions on a uniform axis instead of ~log2(cells).
    const int guess = lattice.locate(a, origin[s] + dir[s] * tEnter);
    const auto time = [&](int node) { return planeT(a, node); };
    if (dir[s] > 0) {
      m_cell[s] = walker_detail::startForward(time, cells, guess, tEnter);
      m_step[a] = 1;
      m_tNext[a] = planeT(a, m_cell[s] + 1);
    } else {
      m_cell[s] = walker_detail::startBackward(time, cells, guess, tEnter);
      m_step[a] = -1;
      m_tNext[a] = planeT(a, m_cell[s]);
    }
  }
  m_done = false;
}

void CellWalker::jumpTo(double t) {
  if (m_done || !(t > m_tCur)) return;
  if (t >= m_tExit) {
    m_done = true;
    return;
  }
  // Per axis, the cell that stepping plane by plane would reach (stepping while the next plane
  // time is <= t), found without crossing the planes one by one: a guess from the point's
  // coordinate, then plane-time comparisons in both directions. Plane times are monotonic in
  // the node index (in floating point too), so those comparisons single out the same cell as
  // stepping does, and the same next plane time: a jump across a brick costs O(1) divisions on a
  // uniform axis, not one per cell.
  for (int a = 0; a < 3; ++a) {
    if (!(m_tNext[a] <= t)) continue;  // m_step[a] == 0 has m_tNext[a] = +inf
    const std::size_t s = std::size_t(a);
    // One plane crossed (the common case off the ray's main axis): a step, as cheap as it gets.
    const int next = m_cell[s] + m_step[a];
    if (next >= 0 && next < m_lattice->cellCount(a)) {
      const double tNext = planeT(a, m_step[a] > 0 ? next + 1 : next);
      if (tNext > t) {
        m_cell[s] = next;
        m_tNext[a] = tNext;
        continue;
      }
    }
    const int guess = m_lattice->locate(a, m_origin[s] + m_dir[s] * t);
    const auto time = [&](int node) { return planeT(a, node); };
    const int c = m_step[a] > 0
                      ? walker_detail::settleForward(time, m_cell[s], m_lattice->cellCount(a), guess, t)
                      : walker_detail::settleBackward(time, m_cell[s], guess, t);
    if (c < 0) {
      m_done = true;
      return;
    }
    m_cell[s] = c;
    m_tNext[a] = planeT(a, m_step[a] > 0 ? c + 1 : c);
  }
  m_tCur = t;
}

bool CellWalker::next(CellSpan& span) {
  while (!m_done) {
    const double t1 = std::min({m_tNext[0], m_tNext[1], m_tNext[2], m_tExit});
    span.cell = m_cell;
    span.t0 = m_tCur;
    span.t1 = t1;
    const bool emit = t1 > m_tCur;
    if (t1 >= m_tExit) {
      m_done = true;
    } else {
      for (int a = 0; a < 3; ++a) {
        if (m_tNext[a] != t1) continue;
        const std::size_t s = std::size_t(a);
        m_cell[s] += m_step[a];
        if (m_cell[s] < 0 || m_cell[s] >= m_lattice->cellCount(a)) {
          m_done = true;
          break;
        }
        m_tNext[a] = planeT(a, m_step[a] > 0 ? m_cell[s] + 1 : m_cell[s]);
      }
      m_tCur = std::max(m_tCur, t1);
    }
    if (emit) return true;
  }
  return false;
}

}  // namespace voxsurf
