#pragma once
// One ray through the unified voxel/polygon scene (paper figure 2): walk the cells, test each
// cell's polygons once per ray into the hit history, integrate the volume between hits outside
// solids, shade and composite hits front to back, stop on exit, opacity ~1 or an opaque hit.
//
// Sampling (RenderSettings::sampling): the sampled part of the ray is cut into pieces, each
// integrated with the midpoint rule, alpha = 1 - exp(-sigma(mid) L), with sigma from the
// trilinear field of the cell that holds the midpoint. Lattice (default): cuts at the global
// step lattice t = tStart + k*step (never restarted per cell), at surface hits, at the faces of
// bricks that are not seamless (BrickTable.h: no visible sample, or missing data), and at the faces of cells
// that are thinner than the step (and the default step), lie next to missing data or outside the volume; so
// there is about one sample per step, no piece crosses a jump in the data, and thin cells are still sampled.
// CellPieces: also at every cell face. Partial pieces before a hit or the grid exit are integrated, not
// dropped (2nd-order convergence). Bricks that are Empty under the transfer function and hold no triangles
// are crossed in one step of the walk. A Full brick without triangles or thin cells, met with no hit pending,
// is also crossed in one step: its pieces (the same cuts) are sampled straight from the brick's nodes
// (BrickNodeCache.h), trilinearly as ScalarField::sampleValue blends, with no per-cell set-up; the hit
// history cannot hold a hit inside it, as no triangle overlaps it. The sampler goes on into the next brick
// through the face the ray leaves by while that is such a brick too (marchBricks), and the walker takes over
// where the run ends or the ray leaves through an edge or a corner: the same cuts and the same image as the
// walk brick by brick (RenderSettings::brickRuns), without a walker step per brick. Opacity: StepOpacity, the
// transfer function's table with the step's 1 - exp(-sigma step) baked in.
//
// Inside state: one depth counter per solid object. Rays whose start lies inside the solids'
// bounding box are extended backwards to outside it; crossings on that unseen prefix only
// update the counters, so a camera inside a solid (or on its surface) starts inside it,
// consistently with the ray's own crossings.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "base/Color.h"
#include "render/BrickNodeCache.h"
#include "render/RenderScene.h"
#include "render/RenderSettings.h"
#include "shading/Shader.h"
#include "shading/StepOpacity.h"
#include "surface/HitHistory.h"

namespace voxsurf {

class CellWalker;

/// Per-thread scratch, reused for every ray of a tile; owned by the Renderer's thread-local
/// storage. Sized for one SurfaceSet.
struct RayScratch {
  HitHistory history;
  std::vector<SurfaceHit> events;      ///< the current cluster's resolved events
  std::vector<std::uint32_t> mailbox;  ///< per triangle: stamp of the last ray that tested it
  std::uint32_t stamp = 0;
  std::vector<int> insideDepth;              ///< per object
  std::unique_ptr<VolumeAccessor> accessor;  ///< for `accessorOwner`
  const Volume* accessorOwner = nullptr;
  std::uint64_t samples = 0;  ///< volume samples taken (statistics)
  std::uint64_t triangleTests = 0;
  std::uint64_t cellsVisited = 0;       ///< walk steps (a crossed empty or sampled brick counts once)
  std::uint64_t bricksInRuns = 0;       ///< Full bricks entered from the one before without the walker
  std::uint64_t emptyBricksInRuns = 0;  ///< Empty bricks likewise (RayIntegrator::crossEmptyBricks)
  std::uint64_t emptyCubes =
      0;  ///< boxes of them (cubes or blocks, BrickTable::Brick::emptyBox) crossed in one step
  std::uint64_t emptyRegions = 0;   ///< without a brick table: cubes of closed regions crossed in one step
  std::uint64_t constantBoxes = 0;  ///< without a brick table: Volume::constantBox boxes crossed in one step
  /// For sparse volumes' Full bricks: the thread's own cache (BrickNodeCache::forThisThread),
  /// shared by every scratch on the thread and kept between renders.
  BrickNodeCache& brickNodes = BrickNodeCache::forThisThread();

  void prepare(std::size_t triangles, std::size_t objects, const Volume* volume) {
    if (volume != accessorOwner) {
      accessor = volume ? volume->makeAccessor() : nullptr;
      accessorOwner = volume;
    }
    if (mailbox.size() != triangles) {
      mailbox.assign(triangles, 0);
      stamp = 0;
    }
    if (insideDepth.size() != objects) insideDepth.assign(objects, 0);
  }
};

struct RayResult {
  Rgba color;       ///< premultiplied
  float depth = 0;  ///< world distance where accumulated alpha first reached 0.5, else +inf
};

class RayIntegrator {
 public:
  RayIntegrator(const RenderScene& scene, const RenderSettings& settings);

  /// dir must be unit length; the visible part of the ray starts at tStart >= 0.
  RayResult trace(const Vec3& origin, const Vec3& dir, double tStart, RayScratch& scratch) const;

  double step() const { return m_step; }
  const BrickTable* bricks() const { return m_bricks.get(); }

 private:
  struct RayState;
  struct MarchCell;
  // CellPieces: one cell's range [a, b].
  void integrateVolume(RayState& s, double a, double b, const CellIndex& volumeCell) const;
  /// Without a brick table: the walker past the invisible constant box around volume cell vc
  /// (Volume::constantBox) when it ends beyond t1, the cell's exit; false: no such box.
  bool crossConstantBox(RayState& s, const CellIndex& vc, double t1, CellWalker& walker) const;
  /// The same for the cube of closed regions (RegionTable) around volume cell vc's region.
  bool crossRegions(const RayState& s, const CellIndex& vc, double t1, CellWalker& walker) const;
  // Lattice (VolumeMarch.cpp): pieces up to b, the last one closed at b when `close`.
  void march(RayState& s, double a, double b, bool close) const;
  void closeAt(RayState& s, double t) const;
  void samplePiece(RayState& s, double p0, double p1) const;
  /// The weights of the ray point at `mid` in volume cell vc, as the brick sampler computes them.
  CellWeights cellWeights(const RayState& s, const CellIndex& vc, double mid) const;
  /// What the brick sampler does with the piece open where the ray leaves a brick at b.
  enum class BrickExit {
    Close,     ///< a cut at b: the piece ends there
    Open,      ///< no cut at b; the piece is left open for the route that takes the next brick
    Straddle,  ///< no cut up to the next brick's exit: a piece with its midpoint in this brick
               ///< is sampled here whole, the others are left open
  };
  /// Brick sampler: the pieces of [pend, b] inside brick `brick`, cells [lo, hi), entered at tIn
  /// (a piece open since before tIn whose midpoint lies before it goes to samplePiece), the
  /// last one as `exit` says (`nextExit`: the next brick's exit, for Straddle). The cell search
  /// starts at `cell`, which is left at the cell of the last sample.
  void marchBrick(RayState& s, const BrickNodes& nodes, const CellIndex& brick, const CellIndex& lo,
                  const CellIndex& hi, CellIndex& cell, double tIn, double b, BrickExit exit,
                  double nextExit) const;
  /// marchBrick for one combination of the flags that hold for a whole render (gradients
  /// needed, iso contours, volume shading), so its per-sample loop carries none of the others'
  /// code: the same arithmetic, so the same image.
  template <bool NeedGradient, bool Iso, bool Shading>
  void marchBrickWith(RayState& s, const BrickNodes& nodes, const CellIndex& brick, const CellIndex& lo,
                      const CellIndex& hi, CellIndex& cell, double tIn, double b, BrickExit exit,
                      double nextExit) const;
  /// A Full brick without triangles or thin cells, with no hit pending and the volume visible:
  /// the brick sampler crosses it.
  bool marchableBrick(const RayState& s, const CellIndex& brick) const;
  /// The run of such bricks the ray crosses from `brick` (its nodes in `nodes`, entered at tIn in
  /// volume cell vc), face to face, without the walker; returns the t at which it leaves the last.
  double marchBricks(RayState& s, BrickNodes nodes, CellIndex brick, std::size_t brickId, CellIndex vc,
                     double tIn, std::size_t& lastBrick) const;
  /// The t at which the ray leaves the brick (or coarse block, `size` cells a side) of volume
  /// cell vc, from the index lattice's planes as the walker computes them, so the walker moved
  /// there (jumpTo) is in the next cell. `exitAxis`: the axis of the face it leaves by, -1 for
  /// an edge or a corner.
  double brickExit(const RayState& s, const CellIndex& vc, int size, int* exitAxis = nullptr) const;
  /// The time of the plane by which the ray leaves, along axis a, the cells [first, first + size).
  double brickPlaneT(const RayState& s, int a, int first, int size) const;
  /// brickPlaneT for brick `brick` along axis a (size BrickTable::kSize), from the bricks' face
  /// coordinates kept per axis: the same operands, so the same t, without the lattice lookups.
  /// Inline (RayState.h): once per brick a ray crosses.
  double brickFaceT(const RayState& s, int a, int brick) const;
  /// brickPlaneT on the three axes for block `block` of size^3 cells (+inf where the ray is
  /// parallel to an axis): nearestPlane's input.
  void exitPlaneTimes(const RayState& s, const CellIndex& block, int size, double ta[3]) const;
  /// The same for a brick.
  void brickExitTimes(const RayState& s, const CellIndex& brick, double ta[3]) const;
  /// The run of Empty bricks without triangles from `brick` on (no hit pending), face to face
  /// or a box at a time (emptyBoxFrom), without the walker: the t at which the ray leaves the
  /// last, as the walker finds it brick by brick. `lastBrick` becomes the last brick id stepped to.
  /// Where the run ends at a brick that is not Empty (or holds triangles), entered through a
  /// face, that brick, its id and the axis of the face go to `entered`, `enteredId` and
  /// `enteredAxis` (when given). For a ray whose volume is hidden (inside a solid, without
  /// render.show_volume_inside: volumeHidden) every brick without triangles counts as Empty.
  double crossEmptyBricks(RayState& s, CellIndex brick, std::size_t& lastBrick,
                          std::size_t* enteredId = nullptr, CellIndex* entered = nullptr,
                          int* enteredAxis = nullptr) const;
  /// The brick sampler takes brick `brick`, entered at tIn through a face on `entryAxis` at the
  /// end of an empty run, as the walk would from the walker's first cell in it; false, doing
  /// nothing, where the walk would not (not marchable, crossed over no length, no data).
  /// `walkEnd` becomes the t at which the sampler's run ends.
  bool handOff(RayState& s, RayScratch& scratch, const CellIndex& brick, std::size_t brickId, int entryAxis,
               double tIn, std::size_t& lastBrick, double& walkEnd) const;
  /// A box of bricks, all Empty without triangles, that a ray in one of them leaves in one step:
  /// bricks [lo, hi] per axis; the ray's exit plane time per axis (+inf if parallel), the first
  /// of them and its axis (-1 for an edge or a corner).
  struct EmptyBox {
    int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    double tc[3] = {0, 0, 0};
    double tExit = 0;
    int axis = -1;
  };
  /// The box crossEmptyBricks leaves Empty brick `brick` (id `id`) by in one step, as
  /// BrickTable::Brick::emptyBox says (not None): its coarse block, or the cube within its reach,
  /// with the ray's exit.
  void emptyBoxFrom(const RayState& s, const CellIndex& brick, std::size_t id, EmptyBox& box) const;
  /// Moves `brick` (exit plane times `ta`) to the box's last brick on the exit axis, where the
  /// ray leaves the box, with that brick's plane times; `axis` the exit axis, -1 (nothing moved)
  /// where the ray leaves by an edge or a corner.
  void leaveEmptyBox(const RayState& s, const EmptyBox& box, int& axis, CellIndex& brick, double ta[3]) const;
  /// One sample (midpoint `mid`, length `len`): classify = transfer function and shading, its
  /// colour and opacity; composite = onto the ray; addSample = both.
  struct SampleLight;
  SampleLight classify(const RayState& s, float value, const Vec3f& grad, double len, double mid) const;
  /// The same with the scene's iso-contour and shading flags given (the brick sampler's locals).
  SampleLight classify(const RayState& s, float value, const Vec3f& grad, double len, double mid, bool iso,
                       bool shaded) const;
  void composite(RayState& s, const SampleLight& light, double mid) const;
  void addSample(RayState& s, float value, const Vec3f& grad, double len, double mid) const;
  bool brickNodes(RayScratch& scratch, std::size_t brickId, const CellIndex& brick, BrickNodes& out) const;
  /// The same for the brick's cells [first, end), already known.
  bool brickNodes(RayScratch& scratch, std::size_t brickId, const CellIndex& first, const CellIndex& end,
                  BrickNodes& out) const;
  void loadMarchCell(RayState& s, MarchCell& c) const;
  bool thinCell(const CellIndex& volumeCell) const;
  /// The ray is inside a solid and the volume there is not shown, so no sample is taken (and
  /// settings.hiddenBricks lets the bricks without triangles be crossed whole).
  bool volumeHidden(const RayState& s) const;
  void shadeHit(RayState& s, const SurfaceHit& h) const;

  const RenderScene& m_scene;
  RenderSettings m_settings;
  Shader m_shader;
  SpecularExponent m_volumeShininess;  ///< scene.volumeShading.shininess, classified once
  double m_stopTransmittance;          ///< 1 - settings.terminationOpacity: a ray stops at or below it
  double m_step = 0;
  StepOpacity m_stepOpacity;  ///< the transfer function at pieces of length m_step
  bool m_volumeVisible = false;
  Box3 m_solidBounds;
  bool m_anySolid = false;
  bool m_needGradient = false;
  std::shared_ptr<const BrickTable> m_bricks;  ///< Lattice sampling with a volume
  std::vector<std::uint8_t> m_thin[3];     ///< per axis and cell: narrower than the step and the default step
  std::vector<double> m_brickMinWidth[3];  ///< per axis and brick: its narrowest cell (world)
  /// Per brick: Full, without triangles or thin cells, so the brick sampler may cross it
  /// (marchableBrick adds the ray's state).
  std::vector<std::uint8_t> m_marchable;
  bool m_emptyBoxes = false;  ///< settings.brickRuns and emptyCubes: crossEmptyBricks's boxes
  /// Without a brick table, no triangles and settings.constantBoxes: the walk crosses the
  /// volume's invisible constant boxes (Volume::constantBox) in one step.
  bool m_constantBoxes = false;
  /// Without a brick table: the closed regions, crossed a cube at a time (crossRegions); may be null.
  std::shared_ptr<const RegionTable> m_regions;
  std::vector<double> m_invWidth[3];  ///< per axis and cell: 1 / width (volume space)
  /// Per axis, the index lattice's coordinate of the faces between bricks: face j is node
  /// min(j kSize, volume cells) of the volume (brickFaceT); count + 1 of them.
  std::vector<double> m_brickFace[3];
  std::size_t m_brickStride[3] = {0, 0, 0};  ///< per axis: the brick id's change for one brick
  DenseNodes m_dense;                        ///< a dense volume's arrays (values null: sparse)
  /// The brick sampler skips samples in cells whose corners miss the visible hull (the bits of
  /// BrickNodes::visibleCells): with empty-space skipping and no iso contours.
  bool m_cellBits = false;
  TransferFunction::ValueHull m_visibleHull{};
};

/// The first of the three exit planes a ray meets, at plane times ta (+inf on an axis the ray
/// is parallel to): its t, and its axis, -1 when another axis ties it (an edge or a corner).
/// Inline: twice per brick a ray crosses.
inline double nearestPlane(const double ta[3], int& axis) {
  // Branch-free: the minimum, and how many axes hold it.
  const double t = std::min(ta[0], std::min(ta[1], ta[2]));
  const int holders = int(ta[0] == t) + int(ta[1] == t) + int(ta[2] == t);
  axis = holders == 1 && t < std::numeric_limits<double>::infinity() ? (ta[0] == t   ? 0
                                                                        : ta[1] == t ? 1
                                                                                     : 2)
                                                                     : -1;
  return t;
}

/// The brick table the Lattice sampler uses for `scene` under `settings` (null where it uses
/// none: no visible volume, CellPieces sampling, or a lattice over BrickTable::kMaxBricks).
/// Build it once per frame into RenderScene::bricks so every view shares it.
std::shared_ptr<const BrickTable> makeBrickTable(const RenderScene& scene, const RenderSettings& settings);
/// Whether makeBrickTable gives a table (a visible volume, Lattice sampling, not piecewise
/// constant, a lattice of at most BrickTable::kMaxBricks bricks).
bool makesBrickTable(const RenderScene& scene, const RenderSettings& settings);

/// The default step for `step == 0`, in world units: chooseDefaultStep() (render/WorkEstimate.h).
double defaultStep(const Volume& volume);

}  // namespace voxsurf
