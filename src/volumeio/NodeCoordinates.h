#pragma once
// Internal to volumeio: the readers' check of the node coordinates they read. The rule is the
// lattice's own (Lattice::checkAxis), applied as soon as an axis is read so that the message
// can cite the file, line and array; only the wording is the readers'.
#include <string>
#include <vector>

namespace voxsurf::detail {

/// Empty when `coords` are valid nodes for `axis` (0, 1, 2); otherwise the problem named after
/// the array `what` ("X_COORDINATES: x[1] = nan is not finite; ...").
std::string coordinateProblem(const std::vector<double>& coords, int axis, const std::string& what);

}  // namespace voxsurf::detail
