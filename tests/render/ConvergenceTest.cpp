// Error against a converged reference as the step shrinks: the measured order of the midpoint
// scheme with opacity correction and partial segments (docs/hard-cases.md rows 21-24).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "TestScene.h"

namespace voxsurf::test {
namespace {

// v(x) = x / 4 on [0,4]; colour c(v) = v (grey); sigma(v) linear from s0 to s1; an opaque
// sheet of colour 0.5 at x = xs ends the ray.
struct LinearSlab {
  double s0 = -std::log(1 - 0.1), s1 = -std::log(1 - 0.6);
  double xs = 3.3;
  double sigma(double x) const { return s0 + (s1 - s0) * x / 4; }
  double tau(double x) const { return s0 * x + (s1 - s0) * x * x / 8; }
  // Reference along a ray with direction cosine dx to the x axis: path length s, x = s dx.
  double reference(double dx) const {
    // Composite 5-point Gauss-Legendre on 4000 panels over s in [0, xs / dx].
    static const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                 0.9061798459386640};
    static const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                 0.4786286704993665, 0.2369268850561891};
    const double S = xs / dx;
    const int n = 4000;
    double I = 0;
    for (int p = 0; p < n; ++p) {
      const double a = S * p / n, b = S * (p + 1) / n;
      for (int g = 0; g < 5; ++g) {
        const double s = 0.5 * (a + b) + 0.5 * (b - a) * xg[g];
        const double x = s * dx;
        I += 0.5 * (b - a) * wg[g] * (x / 4) * sigma(x) * dx * std::exp(-tau(x)) / dx;
      }
    }
    // sigma is per unit path length; along the ray x = s dx so tau_path(s) = tau(x) / dx.
    return I;
  }
};

TEST(Convergence, MidpointWithPartialSegmentsIsSecondOrder) {
  const LinearSlab slab;
  SceneFixture f;
  f.setField(Lattice(stretched(0, 4, 11, 20.0), stretched(-2, 2, 6, 3.0), stretched(-2, 2, 5, 0.2)),
             [](const Vec3& p) { return p.x / 4; });
  f.setTransfer(0.0, 1.0, {0, 0, 0}, {1, 1, 1}, 0.1f, 0.6f);
  f.surfaces.addObject(sheetX(slab.xs, -3, 3, -3, 3), flatMaterial({0.5f, 0.5f, 0.5f}), false, "stop");
  f.finish();

  // Rays along +x (path = x) from x = 0.
  // Coarse steps are pre-asymptotic on this stretched grid (the error changes sign near 0.2);
  // the order is fitted over the asymptotic range, where the error is far above float output
  // precision (~1e-8).
  std::vector<double> steps = {0.4, 0.2, 0.1, 0.05, 0.025, 0.0125, 0.00625};
  std::vector<double> errors;
  for (double h : steps) {
    f.settings.step = h;
    double sq = 0;
    int n = 0;
    for (double y : {-1.3, 0.0, 0.77}) {
      for (double z : {-0.9, 0.31, 1.5}) {
        const RayResult r = f.trace({0, y, z}, {1, 0, 0});
        const double Tend = std::exp(-slab.tau(slab.xs));
        const double expected = slab.reference(1.0) + Tend * 0.5;
        sq += (r.color.r - expected) * (r.color.r - expected);
        ++n;
        EXPECT_NEAR(r.color.a, 1.0, 1e-12);
      }
    }
    errors.push_back(std::sqrt(sq / n));
  }
  std::printf("step      RMSE\n");
  for (std::size_t i = 0; i < steps.size(); ++i) std::printf("%-8g  %.3e\n", steps[i], errors[i]);
  // Least-squares slope of log(error) against log(step) over the last four steps.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const std::size_t first = steps.size() - 4;
  for (std::size_t i = first; i < steps.size(); ++i) {
    const double lx = std::log(steps[i]), ly = std::log(errors[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  const double order = (4 * sxy - sx * sy) / (4 * sxx - sx * sx);
  std::printf("measured order (steps %g..%g): %.3f\n", steps[first], steps.back(), order);
  EXPECT_GE(order, 1.8);
  EXPECT_LT(errors.back(), 2e-7);
}

TEST(Convergence, StepMuchLargerThanCellsStaysBounded) {
  // Thin cells (1e-3) beside wide ones; a step 512x the thin cells still samples every cell.
  const LinearSlab slab;
  SceneFixture f;
  std::vector<double> x = {0, 1e-3, 2e-3, 3e-3, 1.0, 2.0, 2.001, 2.002, 4.0};
  f.setField(Lattice(x, {-1, 1}, {-1, 1}), [](const Vec3& p) { return p.x / 4; });
  f.setTransfer(0.0, 1.0, {0, 0, 0}, {1, 1, 1}, 0.1f, 0.6f);
  f.surfaces.addObject(sheetX(slab.xs, -3, 3, -3, 3), flatMaterial({0.5f, 0.5f, 0.5f}), false, "stop");
  f.finish();
  const double expected = slab.reference(1.0) + std::exp(-slab.tau(slab.xs)) * 0.5;
  for (double h : {0.512, 1.0, 4.0}) {
    f.settings.step = h;
    const RayResult r = f.trace({0, 0, 0}, {1, 0, 0});
    EXPECT_NEAR(r.color.r, expected, 0.05) << "step " << h;
    // Sub-step camera motion: no flicker (the answer changes continuously).
    const RayResult r2 = f.trace({-1e-4, 0, 0}, {1, 0, 0});
    EXPECT_NEAR(r2.color.r, r.color.r, 1e-3) << "step " << h;
  }
  // Step far smaller than the thin cells: converges to the reference.
  f.settings.step = 1e-4;
  EXPECT_NEAR(f.trace({0, 0, 0}, {1, 0, 0}).color.r, expected, 1e-6);
}

}  // namespace
}  // namespace voxsurf::test
