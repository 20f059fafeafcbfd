#pragma once
// The work bound: an upper estimate of the volume samples a frame takes, made before it is
// rendered, so that a step far below the cell size (`render.step: 1e-12`, or an automatic step
// on cells a billion times narrower than the volume) is refused with a message instead of
// running for days. The estimate is a bound, not a prediction: every ray is assumed to cross the
// whole volume diagonal.
#include <string>

#include "field/Volume.h"
#include "render/RenderSettings.h"

namespace voxsurf {

/// The automatic step (render.step 0): half the smallest per-axis median cell width, world
/// units, over the axes whose median is at least kAxisRatio times the widest axis median.
struct DefaultStepChoice {
  static constexpr double kAxisRatio = 1e-3;
  double step = 0;    ///< 0 when the lattice has no cells
  int axis = -1;      ///< the axis that set it
  double median = 0;  ///< its median cell width
};
DefaultStepChoice chooseDefaultStep(const Volume& volume);

struct WorkEstimate {
  double step = 0;            ///< world units, as the renderer will use it
  bool automatic = false;     ///< settings.step == 0: defaultStep()
  int stepAxis = 0;           ///< automatic: the axis whose median cell width set the step
  double stepAxisMedian = 0;  ///< automatic: that median width, world units
  double diagonal = 0;        ///< world length of the volume's bounding-box diagonal
  double cutCells = 0;        ///< cells a ray may cross that add a sample of their own (thinner than
                              ///< the step and the default step, or all cells with
                              ///< Sampling::CellPieces), summed over axes
  double narrowest = 0;       ///< the narrowest cell, world units
  int narrowestAxis = 0;
  int narrowestCell = 0;
  double samplesPerRay = 0;  ///< upper bound: diagonal / step + cutCells
  double rays = 0;           ///< width x height x views
  double samplesPerFrame = 0;
};

/// Estimates the work of a frame of `views` views of `volume` under `settings`.
WorkEstimate estimateWork(const Volume& volume, const RenderSettings& settings, int views);

/// One line for `voxsurf info`: "up to 2.1e+08 volume samples per frame (...)".
std::string describeWork(const WorkEstimate& w, const RenderSettings& settings);

/// Empty when the estimate is within settings.maxSamples (or the bound is off); else the reason,
/// naming the step, where it came from and the cells responsible, and the two ways out.
std::string workBoundViolation(const WorkEstimate& w, const RenderSettings& settings);

}  // namespace voxsurf
