#pragma once
// 3-D DDA through a non-uniform rectilinear lattice (paper 4.2 and 4.6).
//
// Contract:
//  - The ray is o + d t; t is in the units of d (world distance when d is unit length).
//  - Cells are reported in order, each with its [t0, t1] inside [tMin, tMax]; only cells with
//    t1 > t0 are reported (no zero-length visits). Consecutive spans are contiguous.
//  - Every grid-plane t is computed from the node coordinate, the origin and the direction,
//    t = (c - o) / d, in double; never accumulated. The start cell is chosen in that same t
//    domain, so the start cell and the next-plane times always agree.
//  - Ties (the ray crosses two or three planes at one t, e.g. through an edge or vertex) step
//    every tied axis at once.
//  - A zero (+0 or -0) direction component never steps; the ray lies in a slab of that axis
//    and the half-open convention [c_i, c_{i+1}) picks the cell (the last node belongs to the
//    last cell).
//  - NaN/Inf in o or d, or tMin > tMax, yield no cells. The walk ends after at most
//    (nx + ny + nz) steps.
#include "lattice/Lattice.h"

namespace voxsurf {

namespace walker_detail {
// jumpTo's per-axis search, apart so that tests can hand it any guess. `time(node)` is the ray's
// plane time at a node, non-decreasing in the node index when the ray goes forward along the
// axis and non-increasing when it goes backward.

/// Forward: the cell that stepping from `cur` reaches (it steps while the cell's upper plane
/// time is <= t; the caller knows that of `cur` is), from any `guess`; -1 when stepping would
/// leave the `cells` cells.
template <typename Time>
int settleForward(const Time& time, int cur, int cells, int guess, double t) {
  const int first = cur + 1;
  if (first >= cells) return -1;
  int c = guess < first ? first : (guess > cells - 1 ? cells - 1 : guess);
  while (c > first && time(c) > t) --c;  // the answer is below c
  while (time(c + 1) <= t)               // ... or above it
    if (++c >= cells) return -1;
  return c;
}

/// Backward: the same while the cell's lower plane time is <= t; -1 below cell 0.
template <typename Time>
int settleBackward(const Time& time, int cur, int guess, double t) {
  const int first = cur - 1;
  if (first < 0) return -1;
  int c = guess < 0 ? 0 : (guess > first ? first : guess);
  while (c < first && time(c + 1) > t) ++c;  // the answer is above c
  while (time(c) <= t)                       // ... or below it
    if (--c < 0) return -1;
  return c;
}
/// The start cell going forward: the largest cell i < `cells` with time(i) <= t (the caller
/// knows time(0) <= t), from any `guess`.
template <typename Time>
int startForward(const Time& time, int cells, int guess, double t) {
  int c = guess < 0 ? 0 : (guess > cells - 1 ? cells - 1 : guess);
  while (c > 0 && time(c) > t) --c;
  while (c + 1 < cells && time(c + 1) <= t) ++c;
  return c;
}

/// Going backward (time non-increasing in the node): the cell below the smallest node i >= 1
/// with time(i) <= t (the caller knows time(cells) <= t), from any `guess`.
template <typename Time>
int startBackward(const Time& time, int cells, int guess, double t) {
  int c = guess < 0 ? 0 : (guess > cells - 1 ? cells - 1 : guess);
  while (c + 1 < cells && time(c + 1) > t) ++c;
  while (c > 0 && time(c) <= t) --c;
  return c;
}
}  // namespace walker_detail

struct CellSpan {
  CellIndex cell{};
  double t0 = 0, t1 = 0;
};

class CellWalker {
 public:
  CellWalker(const Lattice& lattice, const Vec3& origin, const Vec3& dir, double tMin, double tMax);

  /// Next cell along the ray; false once the ray has left the lattice or passed tMax.
  bool next(CellSpan& span);

  /// Moves the walk forward to `t` without reporting the cells in between: the next cell
  /// reported starts at t (or the walk ends, if t is at or past the exit). The cells and plane
  /// times are those a walker started at t would have (each axis steps while its next plane
  /// time is <= t), found in O(1) plane times on a uniform axis. t before the current
  /// position: no-op.
  void jumpTo(double t);

  /// t at which the ray enters / leaves the lattice box (clipped to [tMin, tMax]);
  /// entry > exit when the ray misses.
  double entryT() const { return m_tEnter; }
  double exitT() const { return m_tExit; }

 private:
  double planeT(int axis, int node) const {
    return (m_lattice->coord(axis, node) - m_origin[std::size_t(axis)]) / m_dir[std::size_t(axis)];
  }

  const Lattice* m_lattice;
  Vec3 m_origin, m_dir;
  double m_tEnter = 1, m_tExit = 0;
  double m_tCur = 0;
  CellIndex m_cell{};
  int m_step[3] = {0, 0, 0};
  double m_tNext[3] = {0, 0, 0};
  bool m_done = true;
};

}  // namespace voxsurf
