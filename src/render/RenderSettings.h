#pragma once
#include "base/Color.h"
#include "render/ErrorControl.h"
#include "surface/IndexBuilder.h"

namespace voxsurf {

/// How the sampled part of a ray is cut into midpoint-rule pieces (docs/algorithm.md).
enum class Sampling {
  /// At the global step lattice t = tStart + k step, at surface hits, at the faces of bricks that
  /// are not seamless (BrickTable::seamlessFace), and at the faces of cells thinner than the step
  /// (and than the default step) or next to missing data: about one sample per step.
  Lattice,
  /// Also at every cell face (the scheme before 0.2): more samples, the same order.
  CellPieces,
};

/// The largest render.threads / --threads accepted: oneTBB crashed destroying an arena of
/// more than 65 535 threads, and no machine this runs on has 4 096.
constexpr int kMaxThreads = 4096;

struct RenderSettings {
  int width = 640;
  int height = 360;
  double step = 0.0;       ///< volume sampling distance, world units; 0 = defaultStep()
  double stepScale = 1.0;  ///< multiplies the step (given or default): quality presets
  /// Cells narrower than this (world units) have their faces cut (RayIntegrator.h); 0 = the
  /// step. The error estimate renders its levels h/2 and 2h with the frame's h here, so that
  /// the three levels cut the same faces and differ only in the step (ErrorEstimate.h).
  double thinStep = 0.0;
  bool showVolumeInside = false;      ///< sample the volume inside solids too (paper's INflag variation)
  Rgb background{0, 0, 0};            ///< composited under the image only for previews; EXR alpha stays
  float terminationOpacity = 0.999f;  ///< early ray termination threshold
  int tileSize = 16;
  IndexBuilder indexBuilder = IndexBuilder::Exact;  ///< None: every polygon tested in every cell
  /// Exact empty-space skipping: cells whose corner values and gradients cannot reach any
  /// opacity are not sampled (RenderScene::activeCells when built, else tested per visit);
  /// false samples every cell (the reference for the bit-identity test).
  bool skipEmpty = true;
  /// A run of Full bricks (RayIntegrator.h) is crossed face to face by the brick sampler without
  /// the walker; false: brick by brick through the walker (the reference for the bit-identity
  /// test).
  bool brickRuns = true;
  /// With runs, a ray deep in empty space leaves the cube of Empty bricks around it, or its empty
  /// coarse block, in one step (BrickTable::Brick::emptyBox); false: brick by brick, and blocks
  /// through the walker (the reference for the bit-identity test).
  bool emptyCubes = true;
  /// Without a brick table (CellPieces sampling, or a lattice over BrickTable::kMaxBricks), a
  /// ray in an invisible region of constant value (an OpenVDB tile or missing node:
  /// Volume::constantBox) crosses the region's cells in one step; false: cell by cell (the
  /// reference for the bit-identity test). Only in scenes without triangles.
  bool constantBoxes = true;
  /// With constantBoxes, a ray in a closed region of the region table (render/RegionTable.h:
  /// 64^3 cells where no sample can be visible) leaves the cube of closed regions around it in one
  /// step; false: through the constant boxes alone (the reference for the bit-identity test).
  bool emptyRegions = true;
  /// Where a ray's volume is hidden (inside a solid, without showVolumeInside), every brick
  /// without triangles is crossed in one step, as an Empty brick is; false: only Empty bricks
  /// (the reference for the bit-identity test).
  bool hiddenBricks = true;
  /// 0 = all hardware threads; at most kMaxThreads. More than the machine has run as many as it
  /// has (runParallel): oneTBB gives an arena no more workers than that anyway.
  int threads = 0;
  Sampling sampling = Sampling::Lattice;
  /// The work bound (render/WorkEstimate.h): a frame whose estimated volume samples exceed it
  /// is refused before rendering; 0 = no bound.
  double maxSamples = 1e11;
  /// The error estimate and render-to-error (used by the frame pipeline, not by one render).
  ErrorControl error;
};

}  // namespace voxsurf
