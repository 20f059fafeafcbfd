#include "volumeio/NodeCoordinates.h"

#include "base/FormatNumber.h"
#include "lattice/Lattice.h"

namespace voxsurf::detail {

std::string coordinateProblem(const std::vector<double>& coords, int axis, const std::string& what) {
  const std::optional<AxisProblem> p = Lattice::checkAxis(coords, axis);
  if (!p) return {};
  const std::string letter(1, "xyz"[axis]);
  const auto at = [&](std::size_t i) { return letter + "[" + std::to_string(i) + "] = "; };
  switch (p->kind) {
    case AxisProblem::Kind::NotFinite:
      return what + ": " + at(p->index) + formatNumber(p->value) +
             " is not finite; every coordinate must be a finite number";
    case AxisProblem::Kind::NotIncreasing:
      return what + " are not strictly increasing: " + at(p->index) + formatNumber(p->value) +
             " is not greater than " + at(p->index - 1) + formatNumber(p->previous) +
             "; node coordinates must increase along each axis";
    case AxisProblem::Kind::TooFewNodes:
      break;
  }
  return what + ": " + Lattice::describe(*p);
}

}  // namespace voxsurf::detail
