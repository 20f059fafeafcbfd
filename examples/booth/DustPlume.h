#pragma once
// Dust concentration in the clean booth: a steady, closed-form stand-in for the FDM result the
// paper visualises (section 5). Not a flow solver; it is built to have the features the paper's
// figures show and that a reader would expect physically:
//
//  * Source. Work at the balancer's tool raises dust at the work point on the table top, a
//    Gaussian puff around the tool (sigma 0.14 m sideways, 0.24 m upwards). The booth's laminar
//    downflow from the ceiling filters (about 0.3 m/s) keeps it below the tool housing.
//  * Layer along the table top. The downflow stagnates on the table and turns outwards, so the
//    dust spreads radially as a thin layer whose amplitude decays exponentially with the
//    distance from the work point (0.8 m) and whose thickness grows with it (boundary layer).
//  * Curtain down the edges. At the table edge the layer turns down with the downflow: a sheet
//    that starts at the edge, drifts a little outwards, widens (turbulent spreading, 0.12 m per
//    metre of drop) and thins out as it falls (decay length 0.8 m).
//  * Shadow. The table shields the air under it; concentration there is near zero.
//
// Everything is multiplied and summed from smooth pieces (C1 except on the table-top plane),
// then normalised so the maximum over the grid is exactly 1; far from the table it is ~0.
#include <vector>

#include "base/Vec3.h"
#include "booth/BoothLayout.h"
#include "field/ScalarField.h"
#include "lattice/Lattice.h"

namespace voxsurf::booth {

/// Un-normalised concentration at world point p (metres), >= 0, about 2 at the work point.
double rawDustConcentration(const Vec3& p, const BoothLayout& layout);

/// Node values of the lattice, x fastest, normalised to [0, 1] with the maximum exactly 1.
std::vector<float> dustValues(const Lattice& lattice, const BoothLayout& layout);

/// The booth's dust field ("dust") on `lattice`.
ScalarField makeDustField(const Lattice& lattice, const BoothLayout& layout);

}  // namespace voxsurf::booth
