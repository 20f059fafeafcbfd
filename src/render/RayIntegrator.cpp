#include "render/RayIntegrator.h"

#include "render/RayState.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "field/CellRaySampler.h"
#include "lattice/CellWalker.h"
#include "render/WorkEstimate.h"
#include "surface/RayTriangle.h"

namespace voxsurf {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Slab entry t of the ray into `b` (may be negative), or +inf if the line misses the box.
double boxEntry(const Box3& b, const Vec3& o, const Vec3& d) {
  double t0 = -kInf, t1 = kInf;
  for (std::size_t a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < b.lo[a] || o[a] > b.hi[a]) return kInf;
      continue;
    }
    double ta = (b.lo[a] - o[a]) / d[a], tb = (b.hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1 ? t0 : kInf;
}
}  // namespace

double defaultStep(const Volume& volume) { return chooseDefaultStep(volume).step; }

bool makesBrickTable(const RenderScene& scene, const RenderSettings& settings) {
  return scene.volume && scene.transferFunction.anyOpacity() && settings.sampling == Sampling::Lattice &&
         !scene.volume->piecewiseConstant() &&
         BrickTable::bricksFor(scene.volume->lattice()) <= BrickTable::kMaxBricks;
}

std::shared_ptr<const BrickTable> makeBrickTable(const RenderScene& scene, const RenderSettings& settings) {
  if (!makesBrickTable(scene, settings)) return nullptr;
  return std::make_shared<BrickTable>(*scene.volume, scene.transferFunction, settings.skipEmpty,
                                      scene.accel->grid, scene.accel->index);
}

RayIntegrator::RayIntegrator(const RenderScene& scene, const RenderSettings& settings)
    : m_scene(scene),
      m_settings(settings),
      m_shader(scene.lighting),
      m_volumeShininess(scene.volumeShading.shininess),
      m_stopTransmittance(1.0 - double(settings.terminationOpacity)) {
  if (scene.volume) {
    m_step = (settings.step > 0 ? settings.step : defaultStep(*scene.volume)) * settings.stepScale;
    m_volumeVisible = scene.transferFunction.anyOpacity();
    m_needGradient = scene.transferFunction.hasIsoContours() || scene.volumeShading.enabled;
    if (m_step > 0 && std::isfinite(m_step)) m_stepOpacity = StepOpacity(scene.transferFunction, m_step);
  }
  // A piecewise-constant volume is cut at every cell face (the CellPieces walk), never sampled from nodes.
  if (settings.sampling == Sampling::Lattice && m_volumeVisible && !scene.volume->piecewiseConstant())
    m_bricks = scene.bricks ? scene.bricks : makeBrickTable(scene, settings);
  if (m_bricks) {
    // Cells narrower than the step (or settings.thinStep) along an axis, world units, get their
    // faces cut, unless they are as wide as the default step (half the typical cell) or wider:
    // those are the grid's ordinary cells, which a step coarser than the default samples as coarsely
    // as it was asked to (docs/algorithm.md, "Where else a ray is cut").
    const double typical = defaultStep(*scene.volume);
    const double asked = settings.thinStep > 0 ? settings.thinStep : m_step;
    const double thin = typical > 0 ? std::min(asked, typical) : asked;
    const Lattice& L = scene.volume->lattice();
    const Affine3 toWorld = scene.volume->worldToVolume().inverse();
    std::vector<std::uint8_t> thinBrick[3];  // per axis and brick: holds a thin cell
    for (int a = 0; a < 3; ++a) {
      Vec3 axis;
      axis[std::size_t(a)] = 1.0;
      const double worldPerUnit = length(toWorld.linear(axis));
      m_thin[a].resize(std::size_t(L.cellCount(a)));
      thinBrick[a].assign(std::size_t(m_bricks->count(a)), 0);
      m_brickMinWidth[a].assign(std::size_t(m_bricks->count(a)), std::numeric_limits<double>::infinity());
      m_invWidth[a].resize(std::size_t(L.cellCount(a)));
      for (int i = 0; i < L.cellCount(a); ++i) {
        const double width = L.coord(a, i + 1) - L.coord(a, i);
        const std::size_t brick = std::size_t(i / BrickTable::kSize);
        m_invWidth[a][std::size_t(i)] = 1.0 / width;
        m_thin[a][std::size_t(i)] = width * worldPerUnit < thin ? 1 : 0;
        thinBrick[a][brick] |= m_thin[a][std::size_t(i)];
        m_brickMinWidth[a][brick] = std::min(m_brickMinWidth[a][brick], width * worldPerUnit);
      }
    }
    const IndexGrid& grid = scene.accel->grid;
    for (int a = 0; a < 3; ++a) {
      const std::size_t ax = std::size_t(a);
      m_brickFace[a].resize(std::size_t(m_bricks->count(a)) + 1);
      for (int j = 0; j <= m_bricks->count(a); ++j)
        m_brickFace[a][std::size_t(j)] = grid.lattice.coord(
            a, std::min(j * BrickTable::kSize, grid.volumeCells[ax]) + grid.volumeOffset[ax]);
    }
    m_brickStride[0] = 1;
    m_brickStride[1] = std::size_t(m_bricks->count(0));
    m_brickStride[2] = m_brickStride[1] * std::size_t(m_bricks->count(1));
    m_emptyBoxes = settings.brickRuns && settings.emptyCubes;
    m_marchable.resize(m_bricks->size());
    for (int bz = 0, id = 0; bz < m_bricks->count(2); ++bz)
      for (int by = 0; by < m_bricks->count(1); ++by)
        for (int bx = 0; bx < m_bricks->count(0); ++bx, ++id) {
          const BrickTable::Brick& brick = m_bricks->at(std::size_t(id));
          m_marchable[std::size_t(id)] = brick.state == BrickTable::State::Full && !brick.triangles &&
                                         !(thinBrick[0][std::size_t(bx)] | thinBrick[1][std::size_t(by)] |
                                           thinBrick[2][std::size_t(bz)]);
        }
    if (!scene.volume->denseNodes(m_needGradient, m_dense)) m_dense = DenseNodes{};
    m_cellBits = settings.skipEmpty && !scene.transferFunction.hasIsoContours();
    m_visibleHull = scene.transferFunction.visibleHull();
  }
  for (const auto& o : scene.surfaces->objects()) m_anySolid = m_anySolid || o.solid;
  m_constantBoxes = settings.constantBoxes && !m_bricks && scene.volume && m_volumeVisible &&
                    scene.surfaces->triangles().empty();
  // The region table also where triangles are (its regions hold none of them).
  if (settings.constantBoxes && settings.emptyRegions && !m_bricks && scene.volume && m_volumeVisible) {
    m_regions = scene.regions ? scene.regions : makeRegionTable(scene, settings);
    if (m_regions && m_regions->closedCount() == 0) m_regions = nullptr;  // nothing to cross
  }
  m_solidBounds = scene.surfaces->solidBounds();
  if (!m_solidBounds.empty()) {
    const Vec3 e = m_solidBounds.hi - m_solidBounds.lo;
    const double margin =
        1e-6 * std::max({e.x, e.y, e.z}) + 1e-9 * scene.surfaces->coordinateScale() + 1e-300;
    m_solidBounds.lo -= Vec3{margin, margin, margin};
    m_solidBounds.hi += Vec3{margin, margin, margin};
  }
}

void RayIntegrator::integrateVolume(RayState& s, double a, double b, const CellIndex& vc) const {
  a = std::max(a, s.tStart);
  if (!(b > a) || s.done) return;
  if (s.solidsInside > 0 && !m_settings.showVolumeInside) return;
  const TransferFunction& tf = m_scene.transferFunction;
  const bool needGradient = tf.hasIsoContours() || m_scene.volumeShading.enabled;
  // Exact skip from the corners (the cell-level test ActiveCells precomputes for dense grids).
  // Without iso contours it needs the corner values only: tested before the gradients are
  // loaded (24 more probes of a sparse volume), which most skipped cells of a walk without a
  // brick table never need. With them, on the values and the largest corner gradient.
  const bool cornerTest = m_settings.skipEmpty && !m_scene.activeCells.cellCount();
  if (cornerTest && !tf.hasIsoContours()) {
    float corner[8];
    if (!m_scene.volume->loadCellValues(vc, corner, s.scratch->accessor.get())) return;  // no data here
    const auto [lo, hi] = std::minmax_element(corner, corner + 8);
    if (!tf.mayBeVisible(*lo, *hi, 0.0f)) return;
  }
  CellData cell;
  if (!m_scene.volume->loadCell(vc, cell, s.scratch->accessor.get())) return;  // no data here
  if (cornerTest && tf.hasIsoContours()) {
    float lo = cell.value[0], hi = cell.value[0], gmax = 0;
    for (int n = 0; n < 8; ++n) {
      lo = std::min(lo, cell.value[n]);
      hi = std::max(hi, cell.value[n]);
      gmax = std::max(gmax, length(cell.gradient[n]));
    }
    if (!tf.mayBeVisible(lo, hi, gmax)) return;
  }
  const CellRaySampler field(m_scene.volume->lattice(), vc, cell, s.origin, s.dir, a, needGradient);
  const double step = m_step;
  // Pieces between consecutive global lattice points k*step (relative to tStart).
  double k = std::floor((a - s.tStart) / step);
  double p0 = a;
  while (p0 < b) {
    double p1 = s.tStart + (k + 1) * step;
    if (p1 <= p0) {  // rounding at a lattice point
      k += 1;
      continue;
    }
    p1 = std::min(p1, b);
    const double len = p1 - p0;
    const double mid = 0.5 * (p0 + p1);
    ++s.scratch->samples;
    TfSample ts;
    Vec3f grad;
    const float value = field.value(mid);
    if (needGradient) {
      grad = field.gradient(mid);
      ts = tf.evaluate(value, length(grad));
    } else {
      ts = tf.lookup(value);
    }
    if (ts.sigma > 0) {
      const double alpha = std::isinf(ts.sigma) ? 1.0 : -std::expm1(-ts.sigma * len);
      const Rgb c =
          m_shader.shadeVolume(ts.color, grad, s.viewDir, mid, m_scene.volumeShading, m_volumeShininess);
      s.composite(c, alpha, mid);
      if (s.transmittance <= m_stopTransmittance || s.transmittance <= 0.0) {
        s.done = true;
        return;
      }
    }
    p0 = p1;
    k += 1;
  }
}

void RayIntegrator::shadeHit(RayState& s, const SurfaceHit& h) const {
  const SurfaceTriangle& tri = m_scene.surfaces->triangles()[h.triangle];
  const SurfaceObject& obj = m_scene.surfaces->objects()[h.object];
  const float b0 = 1.0f - h.b1 - h.b2;
  Vec3f n = normalize(tri.normals[0] * b0 + tri.normals[1] * h.b1 + tri.normals[2] * h.b2);
  if (dot(n, n) == 0.0f) n = tri.normals[0];
  Rgb color = tri.color;
  if (obj.material.colorMapped && m_scene.volume) {
    const float v = m_scene.volume->valueAt(s.origin + s.dir * h.t, s.scratch->accessor.get());
    if (!std::isnan(v)) color = m_scene.transferFunction.lookup(v).color;
  }
  const Rgb c = m_shader.shadeSurface(color, n, s.viewDir, h.t, obj.material);
  const float alpha = Shader::surfaceAlpha(obj.material, n, s.viewDir);
  s.composite(c, alpha, h.t);
  if (alpha >= 1.0f || s.transmittance <= m_stopTransmittance) s.done = true;
}

double RayIntegrator::brickPlaneT(const RayState& s, int a, int first, int size) const {
  const IndexGrid& grid = m_scene.accel->grid;
  const std::size_t ax = std::size_t(a);
  const int hi = std::min(first + size, grid.volumeCells[ax]);
  const int node = (s.dir[ax] > 0 ? hi : first) + grid.volumeOffset[ax];
  return (grid.lattice.coord(a, node) - s.origin[ax]) / s.dir[ax];
}

void RayIntegrator::exitPlaneTimes(const RayState& s, const CellIndex& block, int size, double ta[3]) const {
  for (int a = 0; a < 3; ++a)
    ta[a] = s.dir[std::size_t(a)] == 0.0 ? kInf : brickPlaneT(s, a, block[std::size_t(a)] * size, size);
}

double RayIntegrator::brickExit(const RayState& s, const CellIndex& vc, int size, int* exitAxis) const {
  double ta[3];
  exitPlaneTimes(s, {vc[0] / size, vc[1] / size, vc[2] / size}, size, ta);
  int axis = -1;
  const double t = nearestPlane(ta, axis);
  if (exitAxis) *exitAxis = axis;
  return t;
}

void RayIntegrator::emptyBoxFrom(const RayState& s, const CellIndex& brick, std::size_t id,
                                 EmptyBox& box) const {
  constexpr int K = BrickTable::kSize;
  if (m_bricks->at(id).emptyBox == BrickTable::EmptyBox::Block) {
    for (int a = 0; a < 3; ++a) {
      box.lo[a] = brick[std::size_t(a)] / K * K;
      box.hi[a] = std::min(box.lo[a] + K, m_bricks->count(a)) - 1;
    }
  } else {
    const int reach = m_bricks->at(id).reach;
    for (int a = 0; a < 3; ++a) {
      box.lo[a] = std::max(0, brick[std::size_t(a)] - reach);
      box.hi[a] = std::min(m_bricks->count(a) - 1, brick[std::size_t(a)] + reach);
    }
  }
  // The box's exit plane per axis (its last brick's exit plane), and the first of them.
  for (int a = 0; a < 3; ++a) {
    const std::size_t ax = std::size_t(a);
    box.tc[a] = s.dir[ax] == 0.0 ? kInf : brickFaceT(s, a, s.dir[ax] > 0 ? box.hi[a] : box.lo[a]);
  }
  box.tExit = nearestPlane(box.tc, box.axis);
}

void RayIntegrator::leaveEmptyBox(const RayState& s, const EmptyBox& box, int& axis, CellIndex& brick,
                                  double ta[3]) const {
  axis = box.axis;
  if (axis < 0) return;
  // Along the other axes, the brick the ray is in at the box's exit: the first, from `brick` on,
  // whose exit plane time is not before it (the walk brick by brick steps an axis at each plane
  // time below the others'), found by bisection on the same plane times. One equal to the exit
  // is a tie: the ray leaves through an edge or a corner, and the walker decides.
  const double tExit = box.tExit;
  CellIndex next = brick;
  double nextTa[3] = {ta[0], ta[1], ta[2]};
  for (int a = 0; a < 3; ++a) {
    const std::size_t ax = std::size_t(a);
    if (a == axis || s.dir[ax] == 0.0) continue;
    const int sign = s.dir[ax] > 0 ? 1 : -1;
    int passed = brick[ax], notPassed = sign > 0 ? box.hi[a] : box.lo[a];  // time < tExit, >= tExit
    double tNotPassed = box.tc[a];
    if (ta[a] >= tExit) {
      notPassed = brick[ax];
      tNotPassed = ta[a];
    } else {
      while ((notPassed - passed) * sign > 1) {
        const int m = (passed + notPassed) / 2;
        const double tm = brickFaceT(s, a, m);
        if (tm >= tExit)
          notPassed = m, tNotPassed = tm;
        else
          passed = m;
      }
    }
    if (tNotPassed == tExit) {
      axis = -1;
      return;
    }
    next[ax] = notPassed;
    nextTa[a] = tNotPassed;
  }
  next[std::size_t(axis)] = s.dir[std::size_t(axis)] > 0 ? box.hi[axis] : box.lo[axis];
  nextTa[axis] = tExit;
  brick = next;
  ta[0] = nextTa[0], ta[1] = nextTa[1], ta[2] = nextTa[2];
}

bool RayIntegrator::volumeHidden(const RayState& s) const {
  return m_settings.hiddenBricks && s.solidsInside > 0 && !m_settings.showVolumeInside;
}

double RayIntegrator::crossEmptyBricks(RayState& s, CellIndex brick, std::size_t& lastBrick,
                                       std::size_t* enteredId, CellIndex* entered, int* enteredAxis) const {
  // brickExit's plane times, kept per axis: a step changes one axis's brick, so one division
  // per brick instead of three (the same division on the same operands, so the same t).
  double ta[3];
  brickExitTimes(s, brick, ta);
  std::size_t brickId = m_bricks->id(brick);
  // A hit held back for merging may lie in the next brick: the walker decides. (Nothing below
  // adds a hit.)
  if (!m_settings.brickRuns || s.scratch->history.pending() != 0) {
    int axis = -1;
    return nearestPlane(ta, axis);
  }
  for (;;) {
    int axis = -1;
    double tExit = nearestPlane(ta, axis);
    // Deep in empty space, the box the brick table keeps for this brick (BrickTable::Brick::
    // emptyBox: its empty coarse block, or the cube of empty bricks within its reach) is crossed
    // in one step to the box's last brick on the exit axis, the brick the step below leaves.
    if (m_emptyBoxes && m_bricks->at(brickId).emptyBox != BrickTable::EmptyBox::None) {
      EmptyBox box;
      emptyBoxFrom(s, brick, brickId, box);
      leaveEmptyBox(s, box, axis, brick, ta);
      if (axis < 0) return box.tExit;
      tExit = box.tExit;
      ++s.scratch->emptyCubes;  // (and one walk step with the brick after it, as the walker counts a block)
      brickId = m_bricks->id(brick);
    }
    // Through an edge or a corner the walker steps every tied axis at once: it decides.
    if (axis < 0) return tExit;
    const std::size_t ax = std::size_t(axis);
    const bool forward = s.dir[ax] > 0;
    const int nextCoord = brick[ax] + (forward ? 1 : -1);
    if (nextCoord < 0 || nextCoord >= m_bricks->count(axis)) return tExit;
    const std::size_t nextId = forward ? brickId + m_brickStride[ax] : brickId - m_brickStride[ax];
    const BrickTable::Brick& b = m_bricks->at(nextId);
    if ((b.state != BrickTable::State::Empty && !volumeHidden(s)) || b.triangles) {
      if (enteredId) {
        *enteredId = nextId;
        *entered = brick;
        (*entered)[ax] = nextCoord;
        *enteredAxis = axis;
      }
      return tExit;
    }
    brick[ax] = nextCoord;
    // Without empty boxes, an empty coarse block is crossed whole by the walker, from its first
    // brick.
    if (!m_emptyBoxes &&
        m_bricks->blockEmpty(BrickTable::blockOf(
            {brick[0] * BrickTable::kSize, brick[1] * BrickTable::kSize, brick[2] * BrickTable::kSize})))
      return tExit;
    ++s.scratch->cellsVisited;  // as the walker counts a brick it crosses in one step
    ++s.scratch->emptyBricksInRuns;
    lastBrick = brickId = nextId;
    ta[axis] = brickFaceT(s, axis, nextCoord);
  }
}

bool RayIntegrator::crossConstantBox(RayState& s, const CellIndex& vc, double t1, CellWalker& walker) const {
  CellIndex first{}, end{};
  float value = 0;
  bool data = false;
  const TransferFunction& tf = m_scene.transferFunction;
  // With iso contours the cells' corner gradients count too: the box keeps their stencils in
  // the region, where every gradient is 0 (integrateVolume's test on the same values).
  if (!m_scene.volume->constantBox(vc, tf.hasIsoContours(), first, end, value, data,
                                   s.scratch->accessor.get()))
    return false;
  if (data && (!m_settings.skipEmpty || tf.mayBeVisible(value, value, 0.0f))) return false;
  const Lattice& L = m_scene.volume->lattice();
  double tExit = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const std::size_t ax = std::size_t(a);
    if (s.dir[ax] == 0) continue;
    const double face = L.coord(a, s.dir[ax] > 0 ? end[ax] : first[ax]);
    tExit = std::min(tExit, (face - s.origin[ax]) / s.dir[ax]);
  }
  // Past the cell's own exit, or the walker goes on cell by cell (and ends a box whose exit
  // rounded to that face).
  if (!(tExit > t1)) return false;
  walker.jumpTo(tExit);
  return true;
}

bool RayIntegrator::crossRegions(const RayState& s, const CellIndex& vc, double t1,
                                 CellWalker& walker) const {
  const RegionTable& regions = *m_regions;
  const CellIndex r = RegionTable::regionOf(vc);
  const std::size_t id = regions.id(r);
  if (!regions.closed(id)) return false;
  // The cube of closed regions within the reach, clipped to the lattice: its exit, as
  // crossConstantBox leaves a box.
  const int reach = regions.reach(id);
  const Lattice& L = m_scene.volume->lattice();
  double tExit = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const std::size_t ax = std::size_t(a);
    if (s.dir[ax] == 0) continue;
    const int node = s.dir[ax] > 0
                         ? std::min((std::min(r[ax] + reach, regions.count(a) - 1) + 1) * RegionTable::kSize,
                                    L.cellCount(a))
                         : std::max(r[ax] - reach, 0) * RegionTable::kSize;
    tExit = std::min(tExit, (L.coord(a, node) - s.origin[ax]) / s.dir[ax]);
  }
  if (!(tExit > t1)) return false;  // no further than the cell's own exit: the walker steps on
  walker.jumpTo(tExit);
  return true;
}

bool RayIntegrator::handOff(RayState& s, RayScratch& scratch, const CellIndex& brick, std::size_t brickId,
                            int entryAxis, double tIn, std::size_t& lastBrick, double& walkEnd) const {
  if (!m_settings.brickRuns || !marchableBrick(s, brick)) return false;
  // The walker reports only cells the ray crosses over a positive length: a brick it leaves where
  // it enters (through an edge the plane times do not tie at) is left to the walker.
  double ta[3];
  brickExitTimes(s, brick, ta);
  int axis = -1;
  if (!(nearestPlane(ta, axis) > tIn)) return false;
  BrickNodes nodes;
  if (!brickNodes(scratch, brickId, brick, nodes)) return false;
  // The entry cell: the brick's first along the entry axis, any other of the brick along the
  // others (marchBrick's cell search finds the cell of each sample from any cell of the brick).
  const IndexGrid& grid = m_scene.accel->grid;
  CellIndex vc{};
  for (int a = 0; a < 3; ++a) {
    const std::size_t ax = std::size_t(a);
    const int first = brick[ax] * BrickTable::kSize,
              last = std::min(first + BrickTable::kSize, grid.volumeCells[ax]) - 1;
    vc[ax] = a == entryAxis && s.dir[ax] < 0 ? last : first;
  }
  ++scratch.cellsVisited;  // the walker's step into the brick
  walkEnd = marchBricks(s, nodes, brick, brickId, vc, tIn, lastBrick);
  s.cur->t1 = s.prev->t1 = -1;  // the cells the Lattice sampler held are behind the ray now
  return true;
}

RayResult RayIntegrator::trace(const Vec3& origin, const Vec3& dir, double tStart,
                               RayScratch& scratch) const {
  RayResult result;
  result.depth = std::numeric_limits<float>::infinity();
  if (!isFinite(origin) || !isFinite(dir) || dot(dir, dir) == 0.0 || !(tStart >= 0)) return result;

  const SurfaceSet& surfaces = *m_scene.surfaces;
  const auto& tris = surfaces.triangles();
  const auto& objects = surfaces.objects();
  scratch.prepare(tris.size(), objects.size(), m_scene.volume);
  scratch.history.clear(1e-7, 1e-12 * m_scene.surfaces->coordinateScale());
  std::fill(scratch.insideDepth.begin(), scratch.insideDepth.end(), 0);
  if (++scratch.stamp == 0) {  // wrapped: reset the mailbox
    std::fill(scratch.mailbox.begin(), scratch.mailbox.end(), 0);
    scratch.stamp = 1;
  }

  RayState s;
  if (m_scene.volume && !m_scene.volume->worldToVolume().isIdentity()) {
    s.origin = m_scene.volume->worldToVolume().apply(origin);
    s.dir = m_scene.volume->worldToVolume().linear(dir);
  } else {
    s.origin = origin;
    s.dir = dir;
  }
  s.viewDir = Vec3f(-dir);
  s.tStart = tStart;
  s.scratch = &scratch;

  // Backward extension: start outside every solid so the inside state is known.
  double tBegin = tStart;
  if (m_anySolid) {
    const double entry = boxEntry(m_solidBounds, s.origin, s.dir);
    if (entry < tStart) tBegin = entry;
  }
  const RayTriangleSetup setup(s.origin, s.dir);
  const IndexGrid& grid = m_scene.accel->grid;
  const SurfaceIndex& index = m_scene.accel->index;
  const bool sampleVolume = m_volumeVisible && m_scene.volume;

  auto applyHit = [&](const SurfaceHit& h) {
    const SurfaceObject& obj = objects[h.object];
    if (obj.solid && h.changesState) {
      int& d = scratch.insideDepth[h.object];
      const bool entering = h.front != obj.inverted;
      if (entering) {
        if (d++ == 0) ++s.solidsInside;
      } else if (d > 0) {
        if (--d == 0) --s.solidsInside;
      }
    }
    if (h.t >= tStart) shadeHit(s, h);
  };

  auto testTriangles = [&](const CellIndex& cell) {
    for (const std::uint32_t ti : index.trianglesIn(grid.lattice.cellId(cell))) {
      if (scratch.mailbox[ti] == scratch.stamp) continue;
      scratch.mailbox[ti] = scratch.stamp;
      ++scratch.triangleTests;
      const SurfaceTriangle& tri = tris[ti];
      TriangleHit th;
      if (!intersectWatertight(setup, tri.v0, tri.v1, tri.v2, tBegin, kInf, th)) continue;
      SurfaceHit h;
      h.t = th.t;
      h.triangle = ti;
      h.object = tri.object;
      h.primitive = tri.primitive;
      h.front = th.front;
      h.b1 = float(th.b1);
      h.b2 = float(th.b2);
      scratch.history.insert(h);
    }
  };
  const bool lattice = sampleVolume && m_bricks;
  CellWalker walker(grid.lattice, s.origin, s.dir, tBegin, kInf);
  CellSpan span;
  std::size_t lastBrick = SIZE_MAX;
  double walkEnd = tBegin;
  while (!s.done && walker.next(span)) {
    ++scratch.cellsVisited;
    walkEnd = span.t1;
    CellIndex vc{};
    const bool inVolume = sampleVolume && grid.toVolumeCell(span.cell, vc);
    if (!lattice) {
      // In a closed region (RegionTable), the cube of closed regions around it is crossed in
      // one step: no triangle lies in it, and with no hit pending none is taken on the way (as
      // an empty brick run is crossed).
      if (m_regions && inVolume && scratch.history.pending() == 0 && crossRegions(s, vc, span.t1, walker)) {
        ++scratch.emptyRegions;
        continue;
      }
      // In an invisible region of one value (a tile of a sparse volume, or no node at all),
      // every cell would be skipped below: the region's cells are crossed in one step, which a
      // huge sparse box without a brick table needs (two blobs 3000 voxels apart took 143 s at
      // 640x480, cell by cell).
      if (m_constantBoxes && inVolume && crossConstantBox(s, vc, span.t1, walker)) {
        ++scratch.constantBoxes;
        continue;
      }
      testTriangles(span.cell);
      const bool volumeCell =
          inVolume && (!m_settings.skipEmpty || m_scene.activeCells.active(vc, m_scene.volume->lattice()));
      double cursor = span.t0;
      while (!s.done && scratch.history.takeCluster(span.t1, false, scratch.events)) {
        if (volumeCell) integrateVolume(s, cursor, scratch.events.front().t, vc);
        for (const SurfaceHit& e : scratch.events)
          if (!s.done) applyHit(e);
        cursor = std::max(cursor, scratch.events.front().t);
      }
      if (volumeCell && !s.done) integrateVolume(s, cursor, span.t1, vc);
      continue;
    }
    const CellIndex brickCoord = BrickTable::brickOf(vc);
    const std::size_t brickId = inVolume ? m_bricks->id(brickCoord) : SIZE_MAX;
    const BrickTable::Brick* brick = inVolume ? &m_bricks->at(brickId) : nullptr;
    // A Full brick with nothing to hit and no thin cell: sampled from its nodes, crossed in one step.
    if (brick && marchableBrick(s, brickCoord)) {
      BrickNodes nodes;
      if (brickNodes(scratch, brickId, brickCoord, nodes)) {
        const double tExit = marchBricks(s, nodes, brickCoord, brickId, vc, span.t0, lastBrick);
        s.cur->t1 = s.prev->t1 = -1;  // the cells the Lattice sampler held are behind the ray now
        walkEnd = std::max(span.t1, tExit);
        if (!s.done && tExit > span.t1) walker.jumpTo(tExit);
        continue;
      }
    }
    if (!brick || brick->triangles) testTriangles(span.cell);
    const bool cutFaces = !inVolume || brick->state == BrickTable::State::Partial || thinCell(vc);
    std::swap(s.prev, s.cur);  // the pointers: the cell data stays where it is
    s.cur->t0 = span.t0;
    s.cur->t1 = span.t1;
    s.cur->vc = vc;
    s.cur->volumeCell = inVolume && brick->state != BrickTable::State::Empty;
    s.cur->loaded = false;
    s.zero = !s.cur->volumeCell;
    if (cutFaces || (brickId != lastBrick && !m_bricks->seamlessFace(lastBrick, brickId)))
      closeAt(s, span.t0);
    lastBrick = brickId;
    double cursor = span.t0;
    while (!s.done && scratch.history.takeCluster(span.t1, false, scratch.events)) {
      march(s, cursor, scratch.events.front().t, true);
      for (const SurfaceHit& e : scratch.events)
        if (!s.done) applyHit(e);
      cursor = std::max(cursor, scratch.events.front().t);
    }
    if (!s.done) march(s, cursor, span.t1, cutFaces);
    // An Empty brick without triangles: nothing in it to sample or hit, cross it in one step.
    // So is any brick without triangles where the volume is hidden (inside a solid): a camera
    // inside a closed mesh around the volume walked every cell of it (0.82 s against 0.037 s
    // from outside).
    if (!s.done && brick && (brick->state == BrickTable::State::Empty || volumeHidden(s)) &&
        !brick->triangles) {
      // ...or its whole coarse block, when every brick of that is empty too.
      // Else the bricks after it while they are Empty too (a ray past a thin shell crosses many
      // in a block the shell keeps from being empty: a walker step, a jump and the loop's
      // bookkeeping each, half of a shell frame's time at coarse steps).
      // (With empty boxes, crossEmptyBricks crosses the block, or a cube that goes further.)
      const bool block = !m_emptyBoxes && m_bricks->blockEmpty(BrickTable::blockOf(vc));
      std::size_t nextId = SIZE_MAX;
      CellIndex next{};
      int entryAxis = -1;
      const double tExit = block ? brickExit(s, vc, BrickTable::kSize * BrickTable::kSize)
                                 : crossEmptyBricks(s, brickCoord, lastBrick, &nextId, &next, &entryAxis);
      if (tExit > span.t1) {
        s.pend = std::numeric_limits<double>::quiet_NaN();  // the next piece starts at tExit
        walkEnd = tExit;
        // The run ends in a brick the brick sampler takes, entered through a face at tExit: it
        // starts there without the walker, which would report that brick's first cell from tExit
        // (a walker step, a jump and this loop's bookkeeping: ~1 % of a thin shell's instructions).
        if (nextId != SIZE_MAX && handOff(s, scratch, next, nextId, entryAxis, tExit, lastBrick, walkEnd)) {
          if (!s.done) walker.jumpTo(walkEnd);
          continue;
        }
        walker.jumpTo(tExit);
      }
    }
  }
  if (lattice && !s.done) closeAt(s, walkEnd);
  // Clusters left when the walk ends (hits on or just past the lattice's exit face).
  while (!s.done && scratch.history.takeCluster(kInf, true, scratch.events))
    for (const SurfaceHit& e : scratch.events)
      if (!s.done) applyHit(e);

  const double a = 1.0 - s.transmittance;
  result.color = Rgba{float(s.r), float(s.g), float(s.b), float(std::clamp(a, 0.0, 1.0))};
  result.depth = s.depth;
  return result;
}

}  // namespace voxsurf
