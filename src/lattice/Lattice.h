#pragma once
// A non-uniform rectilinear lattice: per-axis strictly increasing node coordinates (world
// units). Cell (i,j,k) is the box [x_i, x_{i+1}] x [y_j, y_{j+1}] x [z_k, z_{k+1}].
// A uniform grid is the special case with constant spacing.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "base/Vec3.h"

namespace voxsurf {

using CellIndex = std::array<int, 3>;

/// The first thing wrong with one axis's node coordinates (Lattice::checkAxis), for callers that
/// report it in their own terms (a file reader names the file, line and keyword).
struct AxisProblem {
  enum class Kind { TooFewNodes, NotFinite, NotIncreasing };
  Kind kind = Kind::TooFewNodes;
  int axis = 0;           ///< 0, 1, 2: x, y, z
  std::size_t index = 0;  ///< the offending coordinate; TooFewNodes: the number of coordinates
  double value = 0;       ///< coordinate `index` (NotFinite, NotIncreasing)
  double previous = 0;    ///< coordinate `index - 1` (NotIncreasing)
};

class Lattice {
 public:
  Lattice() = default;
  /// Throws InputError unless every axis has >= 2 finite, strictly increasing coordinates.
  Lattice(std::vector<double> x, std::vector<double> y, std::vector<double> z);

  /// The check the constructor makes on each axis: nullopt when `coords` are >= 2 finite,
  /// strictly increasing values, else the first problem.
  static std::optional<AxisProblem> checkAxis(const std::vector<double>& coords, int axis);
  /// The constructor's message for `problem` ("lattice axis y coordinate 2 is not finite (inf)").
  static std::string describe(const AxisProblem& problem);

  int nodeCount(int axis) const { return int(m_coords[axis].size()); }
  int cellCount(int axis) const { return int(m_coords[axis].size()) - 1; }
  std::size_t totalNodes() const;
  std::size_t totalCells() const;
  const std::vector<double>& coords(int axis) const { return m_coords[axis]; }
  double coord(int axis, int i) const { return m_coords[axis][std::size_t(i)]; }
  Box3 bounds() const;

  /// Cell along `axis` whose half-open interval [c_i, c_{i+1}) holds `c`; the upper face of
  /// the last cell belongs to the last cell. -1 below the lattice, cellCount(axis) above it.
  /// O(1) on an axis whose cell widths differ by at most 2x (a guess from the mean width, then
  /// the comparisons that decide), else a binary search: O(log n).
  int locate(int axis, double c) const;

  /// Linear ids, x fastest: node (i,j,k) -> i + nx*(j + ny*k); cells likewise with cell counts.
  std::size_t nodeId(int i, int j, int k) const {
    return std::size_t(i) +
           std::size_t(nodeCount(0)) * (std::size_t(j) + std::size_t(nodeCount(1)) * std::size_t(k));
  }
  std::size_t cellId(const CellIndex& c) const {
    return std::size_t(c[0]) +
           std::size_t(cellCount(0)) * (std::size_t(c[1]) + std::size_t(cellCount(1)) * std::size_t(c[2]));
  }

 private:
  std::array<std::vector<double>, 3> m_coords;
  /// Cells per unit length on axes whose widths differ by at most 2x (locate's guess), else 0.
  std::array<double, 3> m_guessScale{0, 0, 0};
};

}  // namespace voxsurf
