#include "lattice/Lattice.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/Error.h"

namespace voxsurf {

std::optional<AxisProblem> Lattice::checkAxis(const std::vector<double>& c, int axis) {
  if (c.size() < 2) return AxisProblem{AxisProblem::Kind::TooFewNodes, axis, c.size()};
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!std::isfinite(c[i])) return AxisProblem{AxisProblem::Kind::NotFinite, axis, i, c[i]};
    if (i > 0 && !(c[i] > c[i - 1]))
      return AxisProblem{AxisProblem::Kind::NotIncreasing, axis, i, c[i], c[i - 1]};
  }
  return std::nullopt;
}

std::string Lattice::describe(const AxisProblem& p) {
  static const char* names = "xyz";
  std::ostringstream os;
  os << "lattice axis " << names[p.axis];
  switch (p.kind) {
    case AxisProblem::Kind::TooFewNodes:
      os << " has " << p.index << " coordinate(s); at least 2 are needed to form a cell";
      break;
    case AxisProblem::Kind::NotFinite:
      os << " coordinate " << p.index << " is not finite (" << p.value << ")";
      break;
    case AxisProblem::Kind::NotIncreasing:
      os.precision(17);
      os << " coordinates must be strictly increasing, but coordinate " << p.index << " (" << p.value
         << ") <= coordinate " << p.index - 1 << " (" << p.previous << ")";
      break;
  }
  return os.str();
}

Lattice::Lattice(std::vector<double> x, std::vector<double> y, std::vector<double> z)
    : m_coords{std::move(x), std::move(y), std::move(z)} {
  for (int a = 0; a < 3; ++a)
    if (const auto problem = checkAxis(m_coords[a], a)) throw InputError(describe(*problem));
  for (int a = 0; a < 3; ++a) {
    const std::vector<double>& v = m_coords[a];
    double lo = v[1] - v[0], hi = lo;
    for (std::size_t i = 1; i + 1 < v.size(); ++i) {
      lo = std::min(lo, v[i + 1] - v[i]);
      hi = std::max(hi, v[i + 1] - v[i]);
    }
    // Widths within 2x of each other: the guess from the mean width is at most ~2 cells off.
    const double scale = double(v.size() - 1) / (v.back() - v.front());
    if (hi <= 2 * lo && std::isfinite(scale)) m_guessScale[std::size_t(a)] = scale;
  }
}

std::size_t Lattice::totalNodes() const {
  return m_coords[0].size() * m_coords[1].size() * m_coords[2].size();
}

std::size_t Lattice::totalCells() const {
  if (m_coords[0].empty()) return 0;
  return std::size_t(cellCount(0)) * std::size_t(cellCount(1)) * std::size_t(cellCount(2));
}

Box3 Lattice::bounds() const {
  Box3 b;
  if (m_coords[0].empty()) return b;
  b.lo = {m_coords[0].front(), m_coords[1].front(), m_coords[2].front()};
  b.hi = {m_coords[0].back(), m_coords[1].back(), m_coords[2].back()};
  return b;
}

int Lattice::locate(int axis, double c) const {
  const auto& v = m_coords[axis];
  if (!(c >= v.front())) return -1;  // also NaN
  if (c > v.back()) return cellCount(axis);
  if (const double scale = m_guessScale[std::size_t(axis)]; scale > 0) {
    // The cell i with v[i] <= c < v[i + 1] (the last cell also holding its upper face), found
    // from a guess by the same comparisons as the search below: the same answer.
    const int last = cellCount(axis) - 1;
    int i = std::clamp(int((c - v.front()) * scale), 0, last);
    while (i > 0 && v[std::size_t(i)] > c) --i;
    while (i < last && v[std::size_t(i) + 1] <= c) ++i;
    return i;
  }
  // First node strictly greater than c; the cell is the one before it.
  const auto it = std::upper_bound(v.begin(), v.end(), c);
  const int i = int(it - v.begin()) - 1;
  return std::min(i, cellCount(axis) - 1);
}

}  // namespace voxsurf
