#include "lattice/Lattice.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/Error.h"

namespace voxsurf {

namespace {
void validateAxis(const std::vector<double>& c, int axis) {
  static const char* names = "xyz";
  if (c.size() < 2) {
    std::ostringstream os;
    os << "lattice axis " << names[axis] << " has " << c.size()
       << " coordinate(s); at least 2 are needed to form a cell";
    throw InputError(os.str());
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!std::isfinite(c[i])) {
      std::ostringstream os;
      os << "lattice axis " << names[axis] << " coordinate " << i << " is not finite (" << c[i] << ")";
      throw InputError(os.str());
    }
    if (i > 0 && !(c[i] > c[i - 1])) {
      std::ostringstream os;
      os.precision(17);
      os << "lattice axis " << names[axis] << " coordinates must be strictly increasing, but coordinate " << i
         << " (" << c[i] << ") <= coordinate " << i - 1 << " (" << c[i - 1] << ")";
      throw InputError(os.str());
    }
  }
}
}  // namespace

Lattice::Lattice(std::vector<double> x, std::vector<double> y, std::vector<double> z)
    : m_coords{std::move(x), std::move(y), std::move(z)} {
  for (int a = 0; a < 3; ++a) validateAxis(m_coords[a], a);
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
