// The work bound (render/WorkEstimate.h): the automatic step and the estimate of the samples a
// frame takes, checked against hand-computed values; the message names the step and the cells.
#include "render/WorkEstimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "field/ScalarField.h"
#include "render/RayIntegrator.h"

namespace voxsurf {
namespace {

std::vector<double> evenly(int cells, double width, double from = 0.0) {
  std::vector<double> c;
  for (int i = 0; i <= cells; ++i) c.push_back(from + width * i);
  return c;
}

ScalarField field(std::vector<double> x, std::vector<double> y, std::vector<double> z) {
  Lattice l(std::move(x), std::move(y), std::move(z));
  std::vector<float> v(l.totalNodes(), 0.5f);
  return ScalarField(std::move(l), std::move(v));
}

TEST(WorkEstimate, AutomaticStepIsHalfTheSmallestMedianCell) {
  // Medians 0.25 (x), 0.5 (y), 0.125 (z): z sets the step, exactly as before the axis rule.
  const ScalarField f = field(evenly(4, 0.25), evenly(2, 0.5), {0, 0.125, 0.25, 0.375, 1.0});
  EXPECT_EQ(defaultStep(f), 0.0625);
  const DefaultStepChoice c = chooseDefaultStep(f);
  EXPECT_EQ(c.axis, 2);
  EXPECT_EQ(c.median, 0.125);
}

// Regression: the automatic step was half the smallest per-axis median, so one axis of 1e-9
// cells (a thin slab resolved across its thickness) made the step 5e-10 for rays along the
// other axes too: ~1e9 samples per unit cell, a frame that never finished.
TEST(WorkEstimate, OneAxisOfTinyCellsDoesNotSetTheAutomaticStep) {
  const ScalarField f = field(evenly(8, 0.5), evenly(8, 0.25), evenly(100, 1e-9));
  const DefaultStepChoice c = chooseDefaultStep(f);
  EXPECT_EQ(c.axis, 1);
  EXPECT_EQ(c.step, 0.125);
  // Its cells are thinner than the step and each still gets a sample (counted as cut cells).
  RenderSettings s;
  s.width = 10;
  s.height = 10;
  const WorkEstimate w = estimateWork(f, s, 1);
  EXPECT_EQ(w.cutCells, 100);
  EXPECT_EQ(w.narrowestAxis, 2);
  // At a step coarser than the default, the ordinary cells (0.5 and 0.25 wide, at least the
  // default step) are not cut: only the 1e-9 ones still add a sample each.
  s.step = 1.0;
  EXPECT_EQ(estimateWork(f, s, 1).cutCells, 100);
  // An axis within the ratio still counts: 1e-3 of the widest median sets the step.
  const ScalarField g = field(evenly(8, 1.0), evenly(8, 1.0), evenly(8, 1e-3));
  EXPECT_EQ(chooseDefaultStep(g).axis, 2);
  EXPECT_EQ(chooseDefaultStep(g).step, 0.5e-3);
}

TEST(WorkEstimate, BoundsTheSamplesOfAFrame) {
  // A 2 x 1 x 2 box: diagonal 3; step 0.01: 300 samples per ray, no cell thinner than the step.
  const ScalarField f = field(evenly(4, 0.5), evenly(2, 0.5), evenly(4, 0.5));
  RenderSettings s;
  s.step = 0.01;
  s.width = 40;
  s.height = 30;
  const WorkEstimate w = estimateWork(f, s, 2);
  EXPECT_DOUBLE_EQ(w.diagonal, 3.0);
  EXPECT_EQ(w.cutCells, 0);
  EXPECT_DOUBLE_EQ(w.samplesPerRay, 300.0);
  EXPECT_EQ(w.rays, 2400);
  EXPECT_DOUBLE_EQ(w.samplesPerFrame, 720000.0);
  // cell_pieces samples every cell a ray crosses as well.
  s.sampling = Sampling::CellPieces;
  EXPECT_EQ(estimateWork(f, s, 1).cutCells, 10);
}

TEST(WorkEstimate, ViolationNamesTheStepAndTheNarrowestCell) {
  const ScalarField f = field(evenly(4, 0.5), {0, 1e-9, 1}, evenly(2, 0.5));
  RenderSettings s;
  s.step = 1e-12;
  const std::string why = workBoundViolation(estimateWork(f, s, 1), s);
  EXPECT_NE(why.find("the step 1e-12 (render.step or --step) needs up to "), std::string::npos) << why;
  EXPECT_NE(why.find("above render.max_samples 1e+11"), std::string::npos) << why;
  EXPECT_NE(why.find("the narrowest cell is y cell 0, 1e-09 wide"), std::string::npos) << why;
  s.step = 0.01;
  EXPECT_EQ(workBoundViolation(estimateWork(f, s, 1), s), "");
  s.step = 1e-12;
  s.maxSamples = 0;  // no bound
  EXPECT_EQ(workBoundViolation(estimateWork(f, s, 1), s), "");
}

TEST(WorkEstimate, AutomaticStepViolationSaysWhichAxisSetIt) {
  const ScalarField f = field(evenly(1000, 1e-9), evenly(1000, 1e-9), {0, 1e-9, 2e-9, 1000.0});
  RenderSettings s;
  const WorkEstimate w = estimateWork(f, s, 1);
  const std::string why = workBoundViolation(w, s);
  EXPECT_NE(why.find("the automatic step 5e-10 (half the median cell width 1e-09 along x)"),
            std::string::npos)
      << why;
}

}  // namespace
}  // namespace voxsurf
