#include "render/WorkEstimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "base/FormatNumber.h"
#include "render/RayIntegrator.h"

namespace voxsurf {

namespace {
const char* axisName(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }

/// Three significant digits, for estimates ("2.1e+18", "640").
std::string approx(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

double worldPerUnit(const Volume& volume, int axis) {
  Vec3 e;
  e[std::size_t(axis)] = 1.0;
  return length(volume.worldToVolume().inverse().linear(e));
}
}  // namespace

DefaultStepChoice chooseDefaultStep(const Volume& volume) {
  const Lattice& lattice = volume.lattice();
  double median[3] = {0, 0, 0};
  double widest = 0;
  for (int a = 0; a < 3; ++a) {
    if (lattice.cellCount(a) < 1) continue;
    std::vector<double> w;
    for (int i = 0; i < lattice.cellCount(a); ++i) w.push_back(lattice.coord(a, i + 1) - lattice.coord(a, i));
    std::nth_element(w.begin(), w.begin() + std::ptrdiff_t(w.size() / 2), w.end());
    median[a] = w[w.size() / 2] * worldPerUnit(volume, a);
    widest = std::max(widest, median[a]);
  }
  DefaultStepChoice c;
  for (int a = 0; a < 3; ++a) {
    // An axis of cells over kAxisRatio times narrower than another's does not set the step: its
    // cells are cut and sampled once each anyway (thin-cell faces), and a step that small would
    // spend ~1/kAxisRatio samples per cell along the other axes.
    if (!(median[a] > 0) || median[a] < DefaultStepChoice::kAxisRatio * widest) continue;
    if (c.axis < 0 || median[a] < c.median) {
      c.axis = a;
      c.median = median[a];
    }
  }
  c.step = c.axis < 0 ? 0.0 : 0.5 * c.median;
  return c;
}

WorkEstimate estimateWork(const Volume& volume, const RenderSettings& settings, int views) {
  WorkEstimate w;
  w.automatic = !(settings.step > 0);
  const DefaultStepChoice byDefault = chooseDefaultStep(volume);
  if (w.automatic) {
    w.step = byDefault.step;
    w.stepAxis = std::max(byDefault.axis, 0);
    w.stepAxisMedian = byDefault.median;
  } else {
    w.step = settings.step;
  }
  w.step *= settings.stepScale;  // a quality preset's step_scale, as RayIntegrator applies it
  // The faces RayIntegrator cuts: of cells narrower than the step and than the default step.
  const double thin = byDefault.step > 0 ? std::min(w.step, byDefault.step) : w.step;
  const Lattice& lattice = volume.lattice();
  w.narrowest = INFINITY;
  for (int a = 0; a < 3; ++a) {
    const double scale = worldPerUnit(volume, a);
    const int n = lattice.cellCount(a);
    if (n < 1) continue;
    for (int i = 0; i < n; ++i) {
      const double width = (lattice.coord(a, i + 1) - lattice.coord(a, i)) * scale;
      if (settings.sampling == Sampling::CellPieces || volume.piecewiseConstant() || width < thin)
        w.cutCells += 1;
      if (width < w.narrowest) {
        w.narrowest = width;
        w.narrowestAxis = a;
        w.narrowestCell = i;
      }
    }
  }
  // The longest chord of the (possibly sheared) box: the longest distance between two corners.
  const Affine3 toWorld = volume.worldToVolume().inverse();
  const Box3 box = lattice.bounds();
  std::vector<Vec3> corners;
  for (int c = 0; c < 8; ++c)
    corners.push_back(toWorld.apply(
        {(c & 1 ? box.hi : box.lo)[0], (c & 2 ? box.hi : box.lo)[1], (c & 4 ? box.hi : box.lo)[2]}));
  for (const Vec3& p : corners)
    for (const Vec3& q : corners) w.diagonal = std::max(w.diagonal, length(p - q));
  w.samplesPerRay = (w.step > 0 ? w.diagonal / w.step : INFINITY) + w.cutCells;
  w.rays = double(settings.width) * double(settings.height) * double(std::max(views, 1));
  w.samplesPerFrame = w.samplesPerRay * w.rays;
  return w;
}

std::string describeWork(const WorkEstimate& w, const RenderSettings& settings) {
  std::string s = "up to " + approx(w.samplesPerFrame) + " volume samples per frame (step " +
                  (w.automatic ? approx(w.step) + " automatic" : formatNumber(w.step)) + ", " +
                  approx(w.samplesPerRay) + " per ray over the " + approx(w.diagonal) + "-unit diagonal, " +
                  approx(w.rays) + " rays); render.max_samples ";
  s += settings.maxSamples > 0 ? approx(settings.maxSamples) : std::string("0 (no bound)");
  return s;
}

std::string workBoundViolation(const WorkEstimate& w, const RenderSettings& settings) {
  if (!(settings.maxSamples > 0) || w.samplesPerFrame <= settings.maxSamples) return {};
  std::string why;
  if (w.automatic) {
    why = "the automatic step " + approx(w.step) + " (half the median cell width " +
          approx(w.stepAxisMedian) + " along " + axisName(w.stepAxis);
  } else {
    why = "the step " + formatNumber(w.step) + " (render.step or --step";
  }
  if (settings.stepScale != 1)
    why += ", times the quality preset's step_scale " + formatNumber(settings.stepScale);
  why += ")";
  std::string s = why + " needs up to " + approx(w.samplesPerFrame) + " volume samples per frame (" +
                  approx(w.samplesPerRay) + " per ray over the volume's " + approx(w.diagonal) +
                  "-unit diagonal";
  if (w.cutCells > 0) s += " and " + approx(w.cutCells) + " cells thinner than the step and the default step";
  s += ", " + approx(w.rays) + " rays), above render.max_samples " + approx(settings.maxSamples) +
       "; the narrowest cell is " + axisName(w.narrowestAxis) + " cell " + std::to_string(w.narrowestCell) +
       ", " + approx(w.narrowest) + " wide. Set render.step (world units) to a fraction of the cells " +
       "you need to resolve, or raise render.max_samples (0: no bound) if the work is meant";
  return s;
}

}  // namespace voxsurf
