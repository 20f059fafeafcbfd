// CellRaySampler (cubic-in-t form of the trilinear field along a ray) against ScalarField::sample.
#include "field/CellRaySampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace voxsurf {
namespace {

TEST(CellRaySampler, MatchesDirectTrilinearValueAndGradient) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1), val(-3, 3);
  const Lattice L({0, 0.1, 1.5, 1.6, 4.0}, {-2, -1.99, 0, 3}, {10, 10.5, 17, 17.01});
  std::vector<float> v(L.totalNodes());
  for (float& x : v) x = float(val(rng));
  const ScalarField f(L, v);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const CellIndex c{int(rng() % 4), int(rng() % 3), int(rng() % 3)};
    const Vec3 lo{L.coord(0, c[0]), L.coord(1, c[1]), L.coord(2, c[2])};
    const Vec3 hi{L.coord(0, c[0] + 1), L.coord(1, c[1] + 1), L.coord(2, c[2] + 1)};
    auto inside = [&] {
      return Vec3{lo.x + (hi.x - lo.x) * u(rng), lo.y + (hi.y - lo.y) * u(rng),
                  lo.z + (hi.z - lo.z) * u(rng)};
    };
    const Vec3 a = inside(), b = inside();
    // A ray from far away (the eye 1e3 cell widths off) through a then b.
    const Vec3 d = normalize(b - a);
    const double back = 1e3 * std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    const Vec3 o = a - d * back;
    const double ta = back, tb = back + length(b - a);
    const CellRaySampler s(f, c, o, d, ta, true);
    for (double w : {0.0, 0.3, 0.77, 1.0}) {
      const double t = ta + (tb - ta) * w;
      const FieldSample ref = f.sample(c, o + d * t);
      EXPECT_NEAR(s.value(t), ref.value, 2e-5) << trial;
      const Vec3f g = s.gradient(t);
      for (std::size_t k = 0; k < 3; ++k)
        EXPECT_NEAR(g[k], ref.gradient[k], 2e-4 * (1 + std::abs(ref.gradient[k])));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 8000);
}

TEST(CellRaySampler, NoDataCornerGivesNaNEverywhereInTheCell) {
  std::vector<float> v(8, 1.0f);
  v[5] = NAN;
  const ScalarField f(Lattice({0, 1}, {0, 1}, {0, 1}), v);
  const CellRaySampler s(f, {0, 0, 0}, {-1, 0.5, 0.5}, {1, 0, 0}, 1.0, true);
  EXPECT_TRUE(std::isnan(s.value(1.0)));
  EXPECT_TRUE(std::isnan(s.value(1.5)));
}

}  // namespace
}  // namespace voxsurf
