#include "booth/BoothGrid.h"

#include <cmath>
#include <stdexcept>

namespace voxsurf::booth {
namespace {

// Strength of the stretching: about 3.8:1 between the coarsest and finest cell on x and y.
constexpr double kBeta = 4.0;

/// Spacing mismatch at the centre node sc: d x / d s from the left minus from the right.
double slopeMismatch(double sc, double length, double centre, double beta) {
  return centre * beta / std::sinh(beta * sc) - (length - centre) * beta / std::sinh(beta * (1.0 - sc));
}

}  // namespace

std::vector<double> stretchedAxis(int count, double length, double centre, double beta) {
  if (count < 3 || !(centre > 0.0 && centre < length) || !(beta > 0.0))
    throw std::invalid_argument("stretchedAxis: need count >= 3, 0 < centre < length and beta > 0");
  // The mismatch decreases monotonically in sc from +inf to -inf: bisect, then snap to a node.
  double lo = 1e-6, hi = 1.0 - 1e-6;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (slopeMismatch(mid, length, centre, beta) > 0.0 ? lo : hi) = mid;
  }
  const int n = count - 1;
  int kc = int(std::lround(0.5 * (lo + hi) * n));
  kc = kc < 1 ? 1 : (kc > n - 1 ? n - 1 : kc);
  const double sc = double(kc) / n;

  std::vector<double> x(static_cast<std::size_t>(count));
  for (int k = 0; k <= n; ++k) {
    const double s = double(k) / n - sc;
    const double side =
        s < 0.0 ? centre / std::sinh(beta * sc) : (length - centre) / std::sinh(beta * (1.0 - sc));
    x[std::size_t(k)] = centre + side * std::sinh(beta * s);
  }
  x.front() = 0.0;  // exact ends and centre despite rounding
  x[std::size_t(kc)] = centre;
  x.back() = length;
  return x;
}

Lattice makeBoothLattice(const BoothLayout& L) {
  return Lattice(stretchedAxis(kNodesX, L.width, L.tableCentre.x, kBeta),
                 stretchedAxis(kNodesY, L.depth, L.tableCentre.y, kBeta),
                 stretchedAxis(kNodesZ, L.height, L.tableCentre.z, kBeta));
}

}  // namespace voxsurf::booth
