#pragma once
// RayIntegrator's per-ray state, shared by its two source files (RayIntegrator.cpp: walk, hits;
// VolumeMarch.cpp: the Lattice sampler). Internal to the render module.
#include <cmath>
#include <limits>

#include "render/CornerBlend.h"
#include "render/RayIntegrator.h"

namespace voxsurf {

/// One walked cell as the Lattice sampler sees it; corner data loaded only when a piece's
/// midpoint falls in it.
struct RayIntegrator::MarchCell {
  double t0 = 0, t1 = -1;   ///< the cell's span on the ray
  CellIndex vc{};           ///< volume cell
  bool volumeCell = false;  ///< a volume cell whose brick may be visible (else samples are 0)
  bool loaded = false, active = false;
  /// The corners (n = i + 2j + 4k), blended per sample as the brick sampler blends its nodes
  /// (CornerBlend.h), so that either gives a piece the same bits: the values, and with
  /// gradients the same records as the brick sampler's.
  CellData data;
  ShadedNode shaded[8];

  bool covers(double t) const { return t >= t0 && t <= t1; }
};

struct RayIntegrator::RayState {
  Vec3 origin, dir;  // in the volume's space (walk, triangle tests, sampling); t is shared with world
  Vec3f viewDir;     // towards the eye
  double tStart = 0;
  double transmittance = 1;
  double r = 0, g = 0, b = 0;
  float depth = std::numeric_limits<float>::infinity();
  int solidsInside = 0;  // objects with insideDepth > 0
  bool done = false;
  RayScratch* scratch = nullptr;

  // Lattice sampler: the open piece starts at `pend` (NaN: none); `cur` is the walked cell,
  // `prev` the one before it (a piece crossing a face that is not cut has its midpoint in one
  // of them, except after a corner clip: then the volume is sampled directly).
  double pend = std::numeric_limits<double>::quiet_NaN();
  bool zero = false;  // the walked cell is in an Empty brick: pieces there contribute nothing
  MarchCell cells[2];
  MarchCell* cur = &cells[0];
  MarchCell* prev = &cells[1];

  void composite(const Rgb& c, double alpha, double t) {
    const double w = transmittance * alpha;
    r += w * c.r;
    g += w * c.g;
    b += w * c.b;
    transmittance *= (1.0 - alpha);
    if (transmittance <= 0.5 && std::isinf(depth)) depth = float(t);
  }
};

inline double RayIntegrator::brickFaceT(const RayState& s, int a, int brick) const {
  const std::size_t ax = std::size_t(a);
  return (m_brickFace[ax][std::size_t(brick + (s.dir[ax] > 0 ? 1 : 0))] - s.origin[ax]) / s.dir[ax];
}

inline void RayIntegrator::brickExitTimes(const RayState& s, const CellIndex& brick, double ta[3]) const {
  for (int a = 0; a < 3; ++a)
    ta[a] = s.dir[std::size_t(a)] == 0.0 ? std::numeric_limits<double>::infinity()
                                         : brickFaceT(s, a, brick[std::size_t(a)]);
}

}  // namespace voxsurf
