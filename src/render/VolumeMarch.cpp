// RayIntegrator's Lattice sampler (see RayIntegrator.h): midpoint-rule pieces between lattice
// points and the cuts the walk asks for, each sampled with the trilinear field of the cell that
// holds its midpoint. The corner data of a cell is loaded only when a midpoint falls in it.
#include <algorithm>
#include <cmath>

#include "render/BrickTable.h"
#include "render/RayState.h"
#include "shading/StepOpacity.h"

namespace voxsurf {

namespace {
// A cell's corners (CellData order) as the brick sampler's records.
void shadedCorners(const CellData& d, ShadedNode out[8]) {
  for (int n = 0; n < 8; ++n)
    out[n] = ShadedNode{d.gradient[n].x, d.gradient[n].y, d.gradient[n].z, d.value[n]};
}

// The exact per-cell skip, as ActiveCells precomputes it: can any point of the trilinear cell
// whose 8 corners are value(n), gradient(n) (n = 0..7) be visible? The values in the cell lie
// within the corners' range, and its gradients' length within the largest corner's, which only
// iso contours need.
template <typename Value, typename Gradient>
bool cornersMayBeVisible(const TransferFunction& tf, const Value& value, const Gradient& gradient) {
  float lo = value(0), hi = value(0), gmax = 0;
  for (int n = 1; n < 8; ++n) {
    lo = std::min(lo, value(n));
    hi = std::max(hi, value(n));
  }
  if (tf.hasIsoContours())
    for (int n = 0; n < 8; ++n) gmax = std::max(gmax, length(gradient(n)));
  return tf.mayBeVisible(lo, hi, gmax);
}
}  // namespace

// A volume sample's colour and opacity (alpha 0: it adds nothing), from its value, gradient,
// piece length and position. Inlined into both samplers (their per-sample loop).
struct RayIntegrator::SampleLight {
  Rgb color;
  double alpha = 0;
};

__attribute__((always_inline)) inline RayIntegrator::SampleLight RayIntegrator::classify(
    const RayState& s, float value, const Vec3f& grad, double len, double mid) const {
  return classify(s, value, grad, len, mid, m_scene.transferFunction.hasIsoContours(),
                  m_scene.volumeShading.enabled);
}

__attribute__((always_inline)) inline RayIntegrator::SampleLight RayIntegrator::classify(
    const RayState& s, float value, const Vec3f& grad, double len, double mid, bool iso, bool shaded) const {
  const TransferFunction& tf = m_scene.transferFunction;
  SampleLight out;
  Rgb color;
  if (iso) {
    // The gradient's length matters only to iso contours (Levoy's shells).
    const TfSample ts = tf.evaluate(value, length(grad));
    if (!(ts.sigma > 0)) return {};
    out.alpha = opticalDepthOpacity(ts.sigma * len);
    color = ts.color;
  } else {
    // The table with the step's opacity baked in: no exp for a piece of the step's length.
    const PieceLight ss = m_stepOpacity.sample(value, len);
    if (!(ss.alpha > 0)) return {};
    out.alpha = ss.alpha;
    color = ss.color;
  }
  out.color =
      shaded ? m_shader.shadeVolume(color, grad, s.viewDir, mid, m_scene.volumeShading, m_volumeShininess)
             : color;  // (shadeVolume's own first test, without the call)
  return out;
}

__attribute__((always_inline)) inline void RayIntegrator::composite(RayState& s, const SampleLight& l,
                                                                    double mid) const {
  if (!(l.alpha > 0)) return;
  s.composite(l.color, l.alpha, mid);
  if (s.transmittance <= m_stopTransmittance || s.transmittance <= 0.0) s.done = true;
}

__attribute__((always_inline)) inline void RayIntegrator::addSample(RayState& s, float value,
                                                                    const Vec3f& grad, double len,
                                                                    double mid) const {
  composite(s, classify(s, value, grad, len, mid), mid);
}

CellWeights RayIntegrator::cellWeights(const RayState& s, const CellIndex& vc, double mid) const {
  const Lattice& L = m_scene.volume->lattice();
  CellWeights w;
  for (int a = 0; a < 3; ++a) {
    const std::size_t ax = std::size_t(a);
    w.w[ax] = cellWeight(s.origin[ax], s.dir[ax], mid, L.coords(a).data(), m_invWidth[ax].data(), vc[ax]);
  }
  return w;
}

bool RayIntegrator::thinCell(const CellIndex& vc) const {
  return m_thin[0][std::size_t(vc[0])] | m_thin[1][std::size_t(vc[1])] | m_thin[2][std::size_t(vc[2])];
}

void RayIntegrator::closeAt(RayState& s, double t) const {
  if (s.solidsInside > 0 && !m_settings.showVolumeInside) {
    s.pend = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  if (!(t > s.pend)) return;  // also when pend is NaN: no open piece
  samplePiece(s, s.pend, t);
  s.pend = t;
}

void RayIntegrator::march(RayState& s, double a, double b, bool close) const {
  if (s.done) return;
  if (s.solidsInside > 0 && !m_settings.showVolumeInside) {
    s.pend = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  if (std::isnan(s.pend)) {
    a = std::max(a, s.tStart);
    if (!(b > a)) return;
    s.pend = a;
  }
  // With a piece open, `a` does not matter: a hit the history held back to merge it with
  // duplicates across a cell face arrives with b < a, and its partial piece [pend, b] must
  // still be closed (dropping it costs the second order).
  if (!(b > s.pend)) return;
  if (s.zero) {  // an Empty brick or no volume data: every piece here contributes nothing
    s.pend = std::max(s.pend, b);
    return;
  }
  const double step = m_step;
  double k = std::floor((s.pend - s.tStart) / step);
  while (!s.done) {
    double p1 = s.tStart + (k + 1) * step;
    if (p1 <= s.pend) {  // rounding at a lattice point
      k += 1;
      continue;
    }
    if (p1 > b) break;
    samplePiece(s, s.pend, p1);
    const double mid = 0.5 * (s.pend + p1);
    s.pend = p1;
    k += 1;
    if (s.cur->loaded && !s.cur->active && mid >= s.cur->t0) {
      // The walked cell cannot be visible, and the midpoints of the pieces left before b lie in it
      // (b <= its exit): they add nothing and count for nothing (samplePiece), so the march
      // moves to the last lattice point at or before b at once. At fine steps most pieces of an
      // iso shell's bricks fall in such cells.
      double last = std::floor((b - s.tStart) / step);
      while (last > k && s.tStart + last * step > b) last -= 1;
      while (s.tStart + (last + 1) * step <= b) last += 1;
      if (last > k) {
        const double p = s.tStart + last * step;
        if (p > s.pend) s.pend = p;
        k = last;
      }
    }
  }
  if (close && !s.done && b > s.pend) {
    samplePiece(s, s.pend, b);
    s.pend = b;
  }
}

void RayIntegrator::loadMarchCell(RayState& s, MarchCell& c) const {
  c.loaded = true;
  c.active = false;
  const Volume& volume = *m_scene.volume;
  if (m_settings.skipEmpty && !m_scene.activeCells.active(c.vc, volume.lattice())) return;
  VolumeAccessor* acc = s.scratch->accessor.get();
  const bool ok =
      m_needGradient ? volume.loadCell(c.vc, c.data, acc) : volume.loadCellValues(c.vc, c.data.value, acc);
  if (!ok) return;  // no data here
  if (m_settings.skipEmpty && !cornersMayBeVisible(
                                  m_scene.transferFunction, [&](int n) { return c.data.value[n]; },
                                  [&](int n) { return c.data.gradient[n]; }))
    return;
  if (m_needGradient) shadedCorners(c.data, c.shaded);
  c.active = true;
}

void RayIntegrator::samplePiece(RayState& s, double p0, double p1) const {
  const double len = p1 - p0;
  if (!(len > 0)) return;
  const double mid = 0.5 * (p0 + p1);
  MarchCell* c = s.cur->covers(mid) ? s.cur : s.prev->covers(mid) ? s.prev : nullptr;
  if (c && !c->volumeCell) return;  // outside the data, or an Empty brick
  float value;
  Vec3f grad{};
  if (c) {
    if (!c->loaded) loadMarchCell(s, *c);
    if (!c->active) return;  // skipped exactly: no value in the cell has opacity
    ++s.scratch->samples;
    if (m_needGradient) {
      const ShadedLanes q = blendShaded(c->shaded, 2, 4, cellWeights(s, c->vc, mid));
      value = q[3];
      grad = Vec3f{q[0], q[1], q[2]};
    } else {
      value = blendValues(c->data.value, 2, 4, cellWeights(s, c->vc, mid));
    }
  } else {
    // A corner-clipped cell behind the previous one: the cell that holds the midpoint, sampled
    // from its corners in the brick sampler's arithmetic.
    ++s.scratch->samples;
    const Volume& volume = *m_scene.volume;
    const Lattice& L = volume.lattice();
    CellIndex vc{};
    for (int a = 0; a < 3; ++a) {
      const std::size_t ax = std::size_t(a);
      const int i = L.locate(a, s.origin[ax] + s.dir[ax] * mid);
      if (i < 0 || i >= L.cellCount(a)) return;
      vc[ax] = i;
    }
    CellData data;
    VolumeAccessor* acc = s.scratch->accessor.get();
    if (!(m_needGradient ? volume.loadCell(vc, data, acc) : volume.loadCellValues(vc, data.value, acc)))
      return;
    const CellWeights w = cellWeights(s, vc, mid);
    if (m_needGradient) {
      ShadedNode corners[8];
      shadedCorners(data, corners);
      const ShadedLanes q = blendShaded(corners, 2, 4, w);
      value = q[3];
      grad = Vec3f{q[0], q[1], q[2]};
    } else {
      value = blendValues(data.value, 2, 4, w);
    }
  }
  addSample(s, value, grad, len, mid);
}

namespace {
// The volume cells [first, end) of brick `brick` (the last brick on an axis may be short).
void brickCells(const CellIndex& brick, const IndexGrid& grid, CellIndex& first, CellIndex& end) {
  for (std::size_t a = 0; a < 3; ++a) {
    first[a] = brick[a] * BrickTable::kSize;
    end[a] = std::min(first[a] + BrickTable::kSize, grid.volumeCells[a]);
  }
}
}  // namespace

bool RayIntegrator::brickNodes(RayScratch& scratch, std::size_t brickId, const CellIndex& brick,
                               BrickNodes& out) const {
  CellIndex first{}, end{};
  brickCells(brick, m_scene.accel->grid, first, end);
  return brickNodes(scratch, brickId, first, end, out);
}

bool RayIntegrator::brickNodes(RayScratch& scratch, std::size_t brickId, const CellIndex& first,
                               const CellIndex& end, BrickNodes& out) const {
  if (m_dense.values && !m_needGradient) {  // a dense volume's own values: nothing to load
    // (With gradients, the cache's ShadedNode records, one load per corner, cost less than the
    // dense arrays' separate values and gradients, fills included: 3 % of a shaded fog.vtk.)
    out.values = m_dense.values;
    out.shaded = nullptr;
    out.strideY = m_dense.strideY;
    out.strideZ = m_dense.strideZ;
    out.base = CellIndex{0, 0, 0};
    return true;
  }
  const CellIndex cells{end[0] - first[0], end[1] - first[1], end[2] - first[2]};
  return scratch.brickNodes.get(*m_scene.volume, scratch.accessor.get(), brickId, first, cells,
                                m_needGradient, m_cellBits ? &m_visibleHull : nullptr, out);
}

bool RayIntegrator::marchableBrick(const RayState& s, const CellIndex& b) const {
  return m_marchable[m_bricks->id(b)] && s.scratch->history.pending() == 0 &&
         (s.solidsInside == 0 || m_settings.showVolumeInside);
}

double RayIntegrator::marchBricks(RayState& s, BrickNodes nodes, CellIndex brick, std::size_t brickId,
                                  CellIndex vc, double tIn, std::size_t& lastBrick) const {
  const IndexGrid& grid = m_scene.accel->grid;
  // brickExit's plane times per axis: entering the next brick through a face changes one of
  // them (one division per brick, not three; the same t).
  double ta[3];
  brickExitTimes(s, brick, ta);
  // The cut at the brick face, by the walker's rule (trace).
  if (brickId != lastBrick && !m_bricks->seamlessFace(lastBrick, brickId)) closeAt(s, tIn);
  CellIndex first{}, end{};  // the brick's cells, carried from brick to brick of the run
  brickCells(brick, grid, first, end);
  for (;;) {
    lastBrick = brickId;
    int axis = -1;
    const double tExit = nearestPlane(ta, axis);
    // How the ray leaves the brick decides what happens to the piece open at tExit. Into a brick
    // it is not cut from (BrickTable::seamlessFace) the piece stays open; when the brick sampler
    // takes that brick too (through a face, no tie), the piece is sampled here if its midpoint is
    // here (it ends before anything could cut it: such a brick has no hit and no cut inside).
    // The same decision with brickRuns false, so the walk brick by brick cuts where a run does.
    // Through an edge or a corner the walker decides; where the piece is cut after all (the
    // brick entered is not seamless), closeAt samples it where its midpoint lies.
    BrickExit exit = axis < 0 ? BrickExit::Open : BrickExit::Close;
    double nextTa[3] = {ta[0], ta[1], ta[2]};
    CellIndex next = brick;
    std::size_t nextId = SIZE_MAX;
    if (axis >= 0) {
      const std::size_t ax = std::size_t(axis);
      next[ax] += s.dir[ax] > 0 ? 1 : -1;
      if (next[ax] >= 0 && next[ax] < m_bricks->count(axis)) {
        nextId = m_bricks->id(next);
        if (m_bricks->seamlessFace(brickId, nextId)) {
          exit = BrickExit::Open;
          if (marchableBrick(s, next)) {
            exit = BrickExit::Straddle;
            nextTa[ax] = brickFaceT(s, axis, next[ax]);
          }
        }
      }
    }
    int nextAxis = -1;
    const double nextExit = exit == BrickExit::Straddle ? nearestPlane(nextTa, nextAxis) : tExit;
    if (std::isnan(s.pend) && tExit > std::max(tIn, s.tStart)) s.pend = std::max(tIn, s.tStart);
    if (!std::isnan(s.pend)) marchBrick(s, nodes, brick, first, end, vc, tIn, tExit, exit, nextExit);
    // On into the next brick without the walker while that is one more such brick entered
    // through a face (a walker step, a jump and the trace loop's bookkeeping per brick: 7 % of
    // a dense fog's render instructions). Through an edge or a corner the walker decides: it
    // steps every tied axis at once.
    if (s.done || exit != BrickExit::Straddle || !m_settings.brickRuns) return tExit;
    brickCells(next, grid, first, end);
    if (!brickNodes(*s.scratch, nextId, first, end, nodes)) return tExit;
    ++s.scratch->cellsVisited;  // as the walker counts a brick it crosses in one step
    ++s.scratch->bricksInRuns;
    // The entry cell: the new brick's first cell along the axis; along the others the last
    // sample's cell, in the same brick row (marchBrick searches from any cell of the brick).
    const std::size_t ax = std::size_t(axis);
    vc[ax] = s.dir[ax] > 0 ? next[ax] * BrickTable::kSize
                           : std::min((next[ax] + 1) * BrickTable::kSize, grid.volumeCells[ax]) - 1;
    brick = next;
    brickId = nextId;
    tIn = tExit;
    ta[ax] = nextTa[ax];
  }
}

void RayIntegrator::marchBrick(RayState& s, const BrickNodes& nodes, const CellIndex& brick,
                               const CellIndex& lo, const CellIndex& hi, CellIndex& cell, double tIn,
                               double b, BrickExit exit, double nextExit) const {
  // Gradients are needed exactly for shading or iso contours (m_needGradient): four combinations.
  const bool iso = m_scene.transferFunction.hasIsoContours(), shading = m_scene.volumeShading.enabled;
  if (!m_needGradient)
    marchBrickWith<false, false, false>(s, nodes, brick, lo, hi, cell, tIn, b, exit, nextExit);
  else if (!iso)
    marchBrickWith<true, false, true>(s, nodes, brick, lo, hi, cell, tIn, b, exit, nextExit);
  else if (shading)
    marchBrickWith<true, true, true>(s, nodes, brick, lo, hi, cell, tIn, b, exit, nextExit);
  else
    marchBrickWith<true, true, false>(s, nodes, brick, lo, hi, cell, tIn, b, exit, nextExit);
}

template <bool NeedGradient, bool Iso, bool Shading>
void RayIntegrator::marchBrickWith(RayState& s, const BrickNodes& nodes, const CellIndex& brick,
                                   const CellIndex& lo, const CellIndex& hi, CellIndex& cell, double tIn,
                                   double b, BrickExit exit, double nextExit) const {
  const Lattice& L = m_scene.volume->lattice();
  constexpr bool needGradient = NeedGradient, iso = Iso, shading = Shading;
  const double* coord[3] = {L.coords(0).data(), L.coords(1).data(), L.coords(2).data()};
  const double* inv[3] = {m_invWidth[0].data(), m_invWidth[1].data(), m_invWidth[2].data()};
  const float* v = nodes.values;
  const std::ptrdiff_t sy = nodes.strideY, sz = nodes.strideZ;
  const double o[3] = {s.origin.x, s.origin.y, s.origin.z}, d[3] = {s.dir.x, s.dir.y, s.dir.z};
  // Where several pieces fall in one cell (the step at most half the brick's narrowest cell),
  // a cell whose corners cannot be visible is skipped, as the cell-by-cell march skips it
  // (loadMarchCell: the same test on the same corners, so the same image): a visible brick can
  // hold many such cells around the visible data. Decided once per cell the ray enters, which
  // costs more than it saves at one piece per cell.
  // The brick's visibility bits (BrickNodes::visibleCells) skip the same samples at any step,
  // for two comparisons a cell at the fill: the test is left for the bricks without them.
  const std::uint64_t* visibleCells = nodes.visibleCells;
  const bool cellCheck = !nodes.cellsKnown && m_settings.skipEmpty &&
                         2 * m_step <= std::min({m_brickMinWidth[0][std::size_t(brick[0])],
                                                 m_brickMinWidth[1][std::size_t(brick[1])],
                                                 m_brickMinWidth[2][std::size_t(brick[2])]});
  std::ptrdiff_t checkedCell = -1;  // n0 of the cell last tested, and its answer
  bool checkedVisible = true;
  // The cell the last point was in, per axis by its faces [faceLo, faceHi): a point between them
  // stays in the cell at two comparisons. Outside them, the search in `field` moves to the
  // point's cell, forward (while p >= c[i + 1], i + 1 < hi) or back (while p < c[i], i > lo):
  // the cell the two-way search from the last cell gives (only one way can move), so the cells,
  // weights and samples are those of cellWeight (cellWeightAt) on every route.
  double faceLo[3], faceHi[3];
  for (std::size_t a = 0; a < 3; ++a) faceLo[a] = coord[a][cell[a]], faceHi[a] = coord[a][cell[a] + 1];
  // The field at one point t: the cell holding it (tracked per axis as above; the points move
  // monotonically along the ray), then ScalarField::sampleValue's blend on the real corner
  // coordinates (with the cell widths' reciprocals precomputed). False, blending nothing, in a
  // cell skipped as above.
  const auto field = [&](double mid, float& value, ShadedLanes& shaded) __attribute__((always_inline)) {
    // Per axis, unrolled on plain arrays: through Vec3's operator[] the loop over the axes cost
    // ~100 instructions a sample in selects.
    double p[3];
    const auto search = [&](std::size_t a) __attribute__((always_inline)) {
      p[a] = o[a] + d[a] * mid;
      int i = cell[a];
      const double* c = coord[a];
      // Outside the faces the first step is known to be taken (p >= c[i + 1], or p < c[i]),
      // unless the cell is the brick's last that way.
      if (p[a] >= faceHi[a]) {
        if (i + 1 < hi[a]) {
          ++i;
          while (i + 1 < hi[a] && p[a] >= c[i + 1]) ++i;
          cell[a] = i;
          faceLo[a] = c[i], faceHi[a] = c[i + 1];
        }
      } else if (p[a] < faceLo[a]) {
        if (i > lo[a]) {
          --i;
          while (i > lo[a] && p[a] < c[i]) --i;
          cell[a] = i;
          faceLo[a] = c[i], faceHi[a] = c[i + 1];
        }
      }
    };
    search(0), search(1), search(2);
    if (visibleCells) {
      const unsigned bit = unsigned(cell[0] - nodes.base[0]) | unsigned(cell[1] - nodes.base[1]) << 3 |
                           unsigned(cell[2] - nodes.base[2]) << 6;
      if (!((visibleCells[bit >> 6] >> (bit & 63)) & 1)) return false;
    }
    const auto weight = [&](std::size_t a) __attribute__((always_inline)) {
      return cellWeightAt(p[a], faceLo[a], inv[a][std::size_t(cell[a])]);
    };
    const double u = weight(0), vv = weight(1), ww = weight(2);
    const std::ptrdiff_t n0 =
        (cell[0] - nodes.base[0]) + sy * (cell[1] - nodes.base[1]) + sz * (cell[2] - nodes.base[2]);
    if (cellCheck) {
      if (n0 != checkedCell) {
        checkedCell = n0;
        const std::ptrdiff_t corner[8] = {0, 1, sy, sy + 1, sz, sz + 1, sy + sz, sy + sz + 1};
        checkedVisible = cornersMayBeVisible(
            m_scene.transferFunction,
            [&](int c) { return nodes.shaded ? nodes.shaded[n0 + corner[c]].value : v[n0 + corner[c]]; },
            [&](int c) {
              const ShadedNode& g = nodes.shaded[n0 + corner[c]];
              return Vec3f{g.gx, g.gy, g.gz};
            });
      }
      if (!checkedVisible) return false;
    }
    if (needGradient) {
      // Value and gradient together, as the cell-by-cell march blends them (CornerBlend.h).
      shaded = blendShaded(nodes.shaded + n0, sy, sz, CellWeights{{u, vv, ww}});
      value = shaded[3];
    } else {
      value = blendValues(v + n0, sy, sz, CellWeights{{u, vv, ww}});
    }
    return true;
  };

  // The pieces of [pend, b] at the global step lattice, the last one as `exit` says: closed at b,
  // left open, or taken whole here when its midpoint is here and it ends before nextExit. Taken
  // in batches. Each stage runs over the whole batch before the next (the pieces, their field
  // values, their colour and opacity), and only the compositing runs sample by sample. The
  // stages of one sample form a long chain of dependent operations (cell, corners, blend, table,
  // exp); in a batch the processor overlaps the chains of several samples, where sample by
  // sample it waited on each. Each sample's arithmetic is unchanged, so is the image; a batch
  // computes at most kBatch - 1 samples past the one that ends the ray, and drops them.
  constexpr int kBatch = 8;
  double mids[kBatch], lens[kBatch], ends[kBatch];
  float values[kBatch];
  // Value and gradient lanes (with gradients) and the pieces' light, in types without default
  // initialisers: zeroing the two arrays on every brick visit cost 1 % of a shaded fog render.
  ShadedLanes shaded[kBatch];
  struct Light {
    float r, g, b;
    double alpha;
  } lights[kBatch];
  const double step = m_step;
  double k = std::floor((s.pend - s.tStart) / step);
  bool last = false;
  while (!s.done && !last) {
    int n = 0;
    double pend = s.pend;
    while (n < kBatch) {
      double p1 = s.tStart + (k + 1) * step;
      k += 1;
      if (p1 <= pend) continue;  // rounding at a lattice point
      if (p1 > b) {
        last = true;
        if (exit == BrickExit::Close) {
          if (!(b > pend)) break;
          p1 = b;  // the closing piece
        } else if (exit == BrickExit::Open || p1 > nextExit || !(0.5 * (pend + p1) < b)) {
          break;  // left open: the midpoint, or a cut, may lie beyond the brick
        }
      }
      const double mid = 0.5 * (pend + p1);
      if (mid < tIn) {
        // The piece left open before the brick has its midpoint there (only the first piece
        // can): sampled where it lies, as the walker samples it (samplePiece).
        samplePiece(s, pend, p1);
        s.pend = p1;
        pend = p1;
        if (s.done || last) break;
        continue;
      }
      lens[n] = p1 - pend;
      mids[n] = mid;
      ends[n] = p1;
      ++n;
      pend = p1;
      if (last) break;
    }
    if (s.done) break;
    bool sampled[kBatch];
    bool anySampled = false;
    for (int j = 0; j < n; ++j) anySampled |= (sampled[j] = field(mids[j], values[j], shaded[j]));
    if (!anySampled) {
      // Every piece of the batch in a cell that cannot be visible (42 % of a thin shell's
      // pieces): each adds nothing and counts, as the loops below would have it.
      if (n > 0) {
        s.scratch->samples += std::uint64_t(n);
        s.pend = ends[n - 1];
      }
      continue;
    }
    for (int j = 0; j < n; ++j) {
      const SampleLight l =
          sampled[j] ? classify(s, values[j],
                                needGradient ? Vec3f{shaded[j][0], shaded[j][1], shaded[j][2]} : Vec3f{},
                                lens[j], mids[j], iso, shading)
                     : SampleLight{};
      lights[j] = Light{l.color.r, l.color.g, l.color.b, l.alpha};
    }
    for (int j = 0; j < n && !s.done; ++j) {
      // Every piece counts, skipped or not: the error estimate budgets its second stage in these
      // counts, and counting only the blended pieces changed which blocks it refines.
      ++s.scratch->samples;
      composite(s, SampleLight{Rgb{lights[j].r, lights[j].g, lights[j].b}, lights[j].alpha}, mids[j]);
      s.pend = ends[j];
    }
  }
}

}  // namespace voxsurf
