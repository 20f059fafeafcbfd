#pragma once
// The paper's 45 x 37 x 37 non-uniform rectilinear grid over the booth, refined around the work
// table: each axis is a two-sided sinh stretching clustered at the table centre (x, y) and at
// the table-top height (z), with a node exactly on the cluster point.
#include <vector>

#include "booth/BoothLayout.h"
#include "lattice/Lattice.h"

namespace voxsurf::booth {

inline constexpr int kNodesX = 45;
inline constexpr int kNodesY = 37;
inline constexpr int kNodesZ = 37;

/// `count` strictly increasing nodes from 0 to `length`, densest at `centre` (which is one of the
/// nodes) and smoothly coarser towards both ends:
///   x(s) = centre + side * sinh(beta (s - sc)) / sinh(beta |side_s|),  s = k / (count - 1),
/// with `side` = centre or length - centre. sc is the node whose two one-sided spacings at the
/// centre match best, so the spacing is (nearly) continuous there. `beta` = 0 is uniform;
/// the ratio of largest to smallest spacing grows like cosh(beta * max(sc, 1 - sc)).
std::vector<double> stretchedAxis(int count, double length, double centre, double beta);

/// Lattice of kNodesX x kNodesY x kNodesZ nodes covering the booth box exactly.
Lattice makeBoothLattice(const BoothLayout& layout);

}  // namespace voxsurf::booth
