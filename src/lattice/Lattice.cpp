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
  // First node strictly greater than c; the cell is the one before it.
  const auto it = std::upper_bound(v.begin(), v.end(), c);
  const int i = int(it - v.begin()) - 1;
  return std::min(i, cellCount(axis) - 1);
}

}  // namespace voxsurf
