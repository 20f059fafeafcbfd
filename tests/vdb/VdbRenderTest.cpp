// VdbVolumes rendered through the core ray caster against closed forms: Beer-Lambert through
// boxes of active voxels (axis-aligned and rotated/sheared/mirrored transforms), equality with
// the rectilinear path on a dense grid, inactive space never sampled, sparse memory and meshes
// inside a transformed grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>

#include "VdbFixtures.h"
#include "field/ScalarField.h"
#include "lattice/CellWalker.h"
#include "render/BrickTable.h"

namespace voxsurf::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Opacity 0 at value 0 rising linearly to 0.6 per unit length at 1: sigma(v) = v sigma(0.6).
void blueRamp(SceneFixture& f) { f.setTransfer(0.0, 1.0, {0, 0, 1}, {0, 0, 1}, 0.0f, 0.6f); }
double rampSigma(double v) { return v * TransferFunction::sigmaFromOpacity(0.6, 1.0); }

/// Counts loadCell calls on a wrapped volume (atomically: renders are multi-threaded).
class CountingVolume : public Volume {
 public:
  explicit CountingVolume(const Volume& v) : m_v(v) {}
  const Lattice& lattice() const override { return m_v.lattice(); }
  const Affine3& worldToVolume() const override { return m_v.worldToVolume(); }
  std::unique_ptr<VolumeAccessor> makeAccessor() const override { return m_v.makeAccessor(); }
  bool loadCell(const CellIndex& c, CellData& out, VolumeAccessor* a) const override {
    ++calls;
    const bool ok = m_v.loadCell(c, out, a);
    if (ok) ++withData;
    return ok;
  }
  bool loadCellValues(const CellIndex& c, float value[8], VolumeAccessor* a) const override {
    ++calls;
    const bool ok = m_v.loadCellValues(c, value, a);
    if (ok) ++withData;
    return ok;
  }
  bool loadNodes(const CellIndex& first, const CellIndex& count, float* values, Vec3f* gradients,
                 VolumeAccessor* a) const override {
    ++brickLoads;
    const bool ok = m_v.loadNodes(first, count, values, gradients, a);
    if (!ok) ++brickLoadsWithoutData;
    return ok;
  }
  BlockRange blockRange(const CellIndex& first, const CellIndex& end, bool withGradient,
                        VolumeAccessor* a) const override {
    return m_v.blockRange(first, end, withGradient, a);
  }
  float valueAt(const Vec3& p, VolumeAccessor* a) const override { return m_v.valueAt(p, a); }
  const std::string& name() const override { return m_v.name(); }
  void reset() { calls = withData = brickLoads = brickLoadsWithoutData = 0; }

  mutable std::atomic<std::uint64_t> calls{0}, withData{0};
  mutable std::atomic<std::uint64_t> brickLoads{0}, brickLoadsWithoutData{0};  ///< loadNodes

 private:
  const Volume& m_v;
};

// Random rays from a shell around `centre` aimed near it (world).
struct RayGen {
  std::mt19937 rng{11};
  std::uniform_real_distribution<double> u{-1, 1};
  void next(const Vec3& centre, double reach, double aim, Vec3& o, Vec3& d) {
    o = centre + Vec3{reach * u(rng), reach * u(rng), reach * u(rng)};
    d = normalize(centre + Vec3{aim * u(rng), aim * u(rng), aim * u(rng)} - o);
  }
};

// Under no_data the field is the box of active voxel centres, constant inside: Beer-Lambert
// along the chord. (Under value it also fades over the voxel past the box: the next test.)
TEST(VdbRender, AxisAlignedBoxOfActiveVoxelsIsBeerLambertThroughTheBoxOfVoxelCentres) {
  const Coord a(10, 5, 12), b(30, 25, 40);
  const double h = 0.1;
  const Vec3 t{0.3, -1.2, 2.0};
  VdbScene s(boxGrid(a, b, 0.5f, axisAlignedTransform(h, toVdb(t))), VdbInactive::NoData);
  blueRamp(s.f);
  s.finish();
  const Vec3 lo = t + Vec3{a.x() * h, a.y() * h, a.z() * h}, hi = t + Vec3{b.x() * h, b.y() * h, b.z() * h};
  const Vec3 centre = (lo + hi) * 0.5;
  const RayIntegrator integ(s.f.scene, s.f.settings);
  RayScratch scratch;
  RayGen gen;
  int through = 0;
  for (int i = 0; i < 2000; ++i) {
    Vec3 o, d;
    gen.next(centre, 5.0, 2.0, o, d);
    const double L = chord(lo, hi, o, d);
    through += L > 0;
    ASSERT_NEAR(integ.trace(o, d, 0, scratch).color.a, 1 - std::exp(-rampSigma(0.5) * L), 3e-6) << i;
  }
  EXPECT_GT(through, 1000);
}

// The exact optical depth of a box of value `rho` over the voxels [a, b] of each axis (index
// space) under value: the field is rho W(x) W(y) W(z), W = 1 on [a, b] falling linearly to 0
// over the voxel past each face, so along the ray o + d t it is a product of three linear
// functions between the times the ray crosses the planes a - 1, a, b, b + 1: a cubic, which
// Simpson's rule integrates exactly. sigma = v sigma(0.6) (blueRamp) is linear in the value.
double fadedBoxDepth(const Coord& a, const Coord& b, double rho, const Vec3& o, const Vec3& d) {
  std::vector<double> ts;
  for (std::size_t ax = 0; ax < 3; ++ax)
    if (d[ax] != 0)
      for (const double plane : {a[int(ax)] - 1.0, double(a[int(ax)]), double(b[int(ax)]), b[int(ax)] + 1.0})
        ts.push_back((plane - o[ax]) / d[ax]);
  std::sort(ts.begin(), ts.end());
  const auto f = [&](double t) {
    double w = rho;
    for (std::size_t ax = 0; ax < 3; ++ax) {
      const double u = o[ax] + d[ax] * t, lo = a[int(ax)], hi = b[int(ax)];
      w *= std::clamp(1 - std::max({lo - u, u - hi, 0.0}), 0.0, 1.0);
    }
    return w;
  };
  double depth = 0;
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const double t0 = std::max(ts[i], 0.0), t1 = ts[i + 1];
    if (t1 > t0) depth += (t1 - t0) / 6 * (f(t0) + 4 * f(0.5 * (t0 + t1)) + f(t1));
  }
  return rampSigma(1.0) * depth;
}

// Under value (the default) a box of active voxels fades to the background over the voxel past
// each face of its bounding box, as BoxSampler and vdb_render read it: the lattice takes one
// node more on each side. Rays through faces, edges and corners of a rotated box against the
// exact integral. The midpoint rule is exact where the field along the ray is linear; at the
// <= 12 kinks (the planes above) it errs by at most |slope jump| s^2 / 8 each, and on the
// pieces in the fade by s^3 max|f''| / 24 each. With s = 0.01 of the smallest voxel (5e-4
// world), |d index / dt| <= 20 and rho sigma(1) = 0.69: 12 * 13.8 * 3.1e-8 + 1200 * 2.9e-9,
// below 1e-5 in optical depth, so in alpha: the tolerance.
TEST(VdbRender, BoxOfActiveVoxelsFadesOverTheVoxelPastItsFacesUnderValue) {
  const Coord a(-4, 3, 10), b(20, 25, 23);
  const Transform::Ptr xf = rotatedScaledTransform();
  VdbScene s(boxGrid(a, b, 0.75f, xf));
  blueRamp(s.f);
  const Vec3d vs = xf->voxelSize();
  s.f.settings.step = 0.01 * std::min({vs[0], vs[1], vs[2]});
  s.finish();
  const Vec3 lo{double(a.x()), double(a.y()), double(a.z())}, hi{double(b.x()), double(b.y()), double(b.z())};
  const Vec3 centre = toVec3(xf->indexToWorld(toVdb((lo + hi) * 0.5)));
  const RayIntegrator integ(s.f.scene, s.f.settings);
  RayScratch scratch;
  RayGen gen;
  int faded = 0;
  double worst = 0;
  for (int i = 0; i < 300; ++i) {
    Vec3 o, d, oi, di;
    gen.next(centre, 6.0, 1.6, o, d);  // many rays graze the faces, edges and corners
    rayToIndex(*xf, o, d, oi, di);
    const double exact = 1 - std::exp(-fadedBoxDepth(a, b, 0.75, oi, di));
    const double inner = 1 - std::exp(-rampSigma(0.75) * chord(lo, hi, oi, di));
    faded += exact > inner + 1e-3;
    const double got = integ.trace(o, d, 0, scratch).color.a;
    worst = std::max(worst, std::abs(got - exact));
    ASSERT_NEAR(got, exact, 1e-5) << i;
  }
  std::printf("[ fade     ] %d of 300 rays see more than the box of centres; worst |error| %.2e\n", faded,
              worst);
  EXPECT_GT(faded, 200);
}

TEST(VdbRender, RotatedShearedMirroredBoxIsBeerLambertThroughTheOrientedBox) {
  const Coord a(-4, 3, 10), b(30, 45, 33);
  const Transform::Ptr xf = rotatedScaledTransform();
  VdbScene s(boxGrid(a, b, 0.75f, xf), VdbInactive::NoData);
  blueRamp(s.f);
  s.finish();
  const Vec3 lo{double(a.x()), double(a.y()), double(a.z())}, hi{double(b.x()), double(b.y()), double(b.z())};
  const Vec3 centre = toVec3(xf->indexToWorld(toVdb((lo + hi) * 0.5)));
  const RayIntegrator integ(s.f.scene, s.f.settings);
  RayScratch scratch;
  RayGen gen;
  int through = 0;
  for (int i = 0; i < 2000; ++i) {
    Vec3 o, d, oi, di;
    gen.next(centre, 8.0, 2.0, o, d);
    rayToIndex(*xf, o, d, oi, di);  // clip in index space; t is the same world distance
    const double L = chord(lo, hi, oi, di);
    through += L > 0;
    ASSERT_NEAR(integ.trace(o, d, 0, scratch).color.a, 1 - std::exp(-rampSigma(0.75) * L), 3e-6) << i;
  }
  EXPECT_GT(through, 1000);
}

// A ball of active voxels (radius 40 around (128,128,128)) in a 256^3 index box spanned by two
// marker voxels at its corners. Only cells whose 8 corners lie in the ball have data.
struct BallScene {
  static constexpr double kR = 40, kC = 128, kH = 0.1;
  static bool inBall(int i, int j, int k) {
    const double x = i - kC, y = j - kC, z = k - kC;
    return x * x + y * y + z * z <= kR * kR;
  }
  static FloatGrid::Ptr grid() {
    FloatGrid::Ptr g = FloatGrid::create(0.0f);
    g->setTransform(axisAlignedTransform(kH, {-5, 1, 0.5}));
    FloatGrid::Accessor acc = g->getAccessor();
    for (int k = 88; k <= 168; ++k)
      for (int j = 88; j <= 168; ++j)
        for (int i = 88; i <= 168; ++i)
          if (inBall(i, j, k)) acc.setValueOn(Coord(i, j, k), 0.5f);
    acc.setValueOn(Coord(0, 0, 0), 0.5f);
    acc.setValueOn(Coord(255, 255, 255), 0.5f);
    return g;
  }
  // Walk reference in index space: chord length over cells with data, and cell counts.
  struct Reference {
    double length = 0;
    std::uint64_t visited = 0, withData = 0;
  };
  static Reference reference(const Lattice& index, const Vec3& oi, const Vec3& di) {
    Reference r;
    CellWalker w(index, oi, di, 0, kInf);
    CellSpan s;
    while (w.next(s)) {
      ++r.visited;
      bool all = true;
      for (int n = 0; n < 8; ++n)
        all = all && inBall(s.cell[0] + (n & 1), s.cell[1] + ((n >> 1) & 1), s.cell[2] + ((n >> 2) & 1));
      if (!all) continue;
      ++r.withData;
      r.length += s.t1 - s.t0;
    }
    return r;
  }
};

TEST(VdbRender, SparseBallSamplesOnlyCellsWithAllCornersActive) {
  const VdbVolume vdb(BallScene::grid(), "", VdbInactive::NoData);
  ASSERT_EQ(vdb.lattice().nodeCount(0), 256);
  CountingVolume counting(vdb);
  SceneFixture f;
  blueRamp(f);
  f.scene.volume = &counting;
  f.scene.surfaces = &f.surfaces;
  f.accel = SurfaceAccel::build(&vdb.lattice(), f.surfaces, IndexBuilder::Exact);
  f.scene.accel = &f.accel;
  std::vector<double> axis(256);
  for (int i = 0; i < 256; ++i) axis[std::size_t(i)] = i;
  const Lattice index(axis, axis, axis);
  const Transform& xf = vdb.grid().transform();
  const RayIntegrator integ(f.scene, f.settings);
  RayScratch scratch;
  RayGen gen;
  int through = 0, missed = 0;
  std::uint64_t walkedCells = 0, referenceCells = 0;
  for (int i = 0; i < 300; ++i) {
    Vec3 o, d, oi, di;
    // Half aimed at the ball, half anywhere in the 256^3 box (mostly inactive space).
    const Vec3 ball = toVec3(xf.indexToWorld(Vec3d(128, 128, 128)));
    gen.next(ball, 30.0, i % 2 ? 3.0 : 12.0, o, d);
    rayToIndex(xf, o, d, oi, di);
    const BallScene::Reference ref = BallScene::reference(index, oi, di);
    counting.reset();
    scratch.samples = 0;
    scratch.cellsVisited = 0;
    const RayResult r = integ.trace(o, d, 0, scratch);
    ASSERT_NEAR(r.color.a, 1 - std::exp(-rampSigma(0.5) * ref.length), 3e-6) << i;
    // Corner data is loaded only where a sample falls, never outside the cells with data;
    // Full bricks (all cells with data) are loaded whole, at most once per brick crossed (each
    // crossed brick holds a visited cell with data), and never where a node lacks data...
    EXPECT_LE(counting.withData.load(), ref.withData) << i;
    EXPECT_LE(counting.calls.load(), ref.visited) << i;
    EXPECT_LE(counting.brickLoads.load(), ref.withData) << i;
    EXPECT_EQ(counting.brickLoadsWithoutData.load(), 0u) << i;
    // ...and empty bricks are crossed in one walk step each: the walk costs bricks, not cells.
    EXPECT_LE(scratch.cellsVisited, ref.visited) << i;
    walkedCells += scratch.cellsVisited;
    referenceCells += ref.visited;
    if (ref.withData == 0) {
      ++missed;
      EXPECT_EQ(r.color.a, 0.0f) << i;
      EXPECT_EQ(scratch.samples, 0u) << i << ": inactive space must never be sampled";
    } else {
      ++through;
      EXPECT_GT(scratch.samples, 0u);
    }
  }
  EXPECT_GT(through, 100);
  EXPECT_GT(missed, 30);
  std::printf("[ walk     ] %llu walk steps for %llu cells crossed\n", (unsigned long long)walkedCells,
              (unsigned long long)referenceCells);
  EXPECT_LT(walkedCells * 3, referenceCells) << "no hierarchical skip";
}

// A ray through empty space costs O(blocks crossed), not O(cells): along x at index (y, z) =
// (100, 10), far from the ball and the marker voxels, 256 cells make 32 bricks and 4 blocks.
// A volume-only scene (the blue ramp, no surfaces) over `v`; `f` must not move afterwards.
void volumeOnly(SceneFixture& f, const Volume& v) {
  blueRamp(f);
  f.scene.volume = &v;
  f.scene.surfaces = &f.surfaces;
  f.accel = SurfaceAccel::build(&v.lattice(), f.surfaces, IndexBuilder::Exact);
  f.scene.accel = &f.accel;
}

TEST(VdbRender, ARayThroughEmptySpaceCostsOneStepPerBrick) {
  const VdbVolume vdb(BallScene::grid());
  SceneFixture f;
  volumeOnly(f, vdb);
  const RayIntegrator integ(f.scene, f.settings);
  const Transform& xf = vdb.grid().transform();
  const Vec3 o = toVec3(xf.indexToWorld(Vec3d(-3, 100.5, 10.5)));
  const Vec3 d = normalize(toVec3(xf.indexToWorld(Vec3d(300, 100.5, 10.5))) - o);
  RayScratch scratch;
  const RayResult r = integ.trace(o, d, 0, scratch);
  EXPECT_EQ(r.color.a, 0.0f);
  EXPECT_EQ(scratch.samples, 0u);
  EXPECT_LE(scratch.cellsVisited, 32u) << "empty bricks walked cell by cell";
  // The row lies in coarse blocks (8^3 bricks, 64 cells a side) with nothing in them: four of
  // them span the 256 cells, each crossed in one step (OpenVDB's HDDA skips empty nodes so).
  EXPECT_LE(scratch.cellsVisited, 4u) << "empty coarse blocks walked brick by brick";
  EXPECT_GE(scratch.cellsVisited, 1u);
}

TEST(VdbRender, ImageOfInactiveSpaceTakesNoSamples) {
  const VdbVolume vdb(BallScene::grid());
  SceneFixture f;
  volumeOnly(f, vdb);
  f.settings.width = 24;
  f.settings.height = 16;
  const Transform& xf = vdb.grid().transform();
  CameraDesc cam;
  cam.projection = CameraDesc::Projection::Orthographic;
  cam.orthoHeight = 2.0;  // 2 world units = 20 voxels wide: a window onto the (20,20,*) corner
  cam.lookAt = toVec3(xf.indexToWorld(Vec3d(20, 20, 128)));
  cam.position = cam.lookAt + Vec3{0, 0, 40};
  cam.up = {0, 1, 0};
  RenderStats stats;
  Image img = renderImage(f.scene, cam, f.settings, &stats);
  EXPECT_EQ(stats.samples, 0u);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) ASSERT_EQ(img.at(x, y).a, 0.0f);
  // The same camera over the ball does sample.
  cam.lookAt = toVec3(xf.indexToWorld(Vec3d(128, 128, 128)));
  cam.position = cam.lookAt + Vec3{0, 0, 40};
  img = renderImage(f.scene, cam, f.settings, &stats);
  EXPECT_GT(stats.samples, 0u);
  EXPECT_GT(img.at(12, 8).a, 0.9f);
}

// A volume-only scene over `v` (transfer function `tf`, one white light, volume shading on or
// off), rendered at w x h with `step` from `cam`.
Image renderLitVolume(const Volume& v, const TransferFunctionDesc& tf, bool shaded, int w, int h, double step,
                      const CameraDesc& cam) {
  SceneFixture s;
  s.scene.transferFunction = TransferFunction(tf);
  s.scene.volumeShading.enabled = shaded;
  s.scene.lighting.lights = {{normalize(Vec3{1, 1, 2}), {1, 1, 1}}};
  s.scene.volume = &v;
  s.scene.surfaces = &s.surfaces;
  s.accel = SurfaceAccel::build(&v.lattice(), s.surfaces, IndexBuilder::Exact);
  s.scene.accel = &s.accel;
  s.settings.width = w;
  s.settings.height = h;
  s.settings.step = step;
  return renderImage(s.scene, cam, s.settings);
}

// The largest |difference| over every pixel and channel of two images of one size.
double maxAbsDiff(const Image& a, const Image& b) {
  double d = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const Rgba p = a.at(x, y), q = b.at(x, y);
      d = std::max({d, double(std::abs(p.r - q.r)), double(std::abs(p.g - q.g)), double(std::abs(p.b - q.b)),
                    double(std::abs(p.a - q.a))});
    }
  return d;
}

double maxAlphaOf(const Image& a) {
  double m = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) m = std::max(m, double(a.at(x, y).a));
  return m;
}

// Under volume.inactive: value (the default) a sparse grid is the field OpenVDB's samplers see:
// every node holds its stored value, active or not. So it must render like that field
// densified by hand (probeValue at every node, whatever the active state) into a ScalarField
// on the same lattice: the brick table, the brick node cache and the cell path read the tree's
// leaves and tiles, the reference reads one voxel at a time. The data is 0 near the lattice's
// boundary, where the dense field's one-sided differences and the grid's central ones (with
// the background beyond) would otherwise differ.
TEST(VdbRender, InactiveVoxelsAsValuesRenderLikeTheGridDensified) {
  // A smooth ball of active voxels, a shell of inactive voxels with stored values around it
  // and, unshaded only, an inactive 8^3 tile of value 0.4 beside it (a constant region has no
  // gradient direction: the grid's is exactly 0, emission only, while the dense field's
  // non-uniform differences leave ~1e-16 and a random normal, so shading is not comparable
  // there), in a 57^3 box spanned by two marker voxels of value 0.
  const auto makeGrid = [](bool tile) {
    FloatGrid::Ptr g = FloatGrid::create(0.0f);
    g->setTransform(axisAlignedTransform(0.05, {1, -2, 0.5}));
    FloatGrid::Accessor acc = g->getAccessor();
    for (int k = 8; k <= 40; ++k)
      for (int j = 8; j <= 40; ++j)
        for (int i = 8; i <= 40; ++i) {
          const double x = i - 24, y = j - 24, z = k - 24;
          const double r2 = x * x + y * y + z * z;
          if (r2 <= 12.0 * 12.0)
            acc.setValueOn(Coord(i, j, k),
                           float(0.55 + 0.3 * std::sin(0.4 * i) * std::cos(0.3 * j) + 0.01 * k));
          else if (r2 <= 14.0 * 14.0 && (i + j + k) % 3 == 0)
            acc.setValueOff(Coord(i, j, k), 0.3f);  // inactive, with a stored value
        }
    acc.setValueOn(Coord(0, 0, 0), 0.0f);
    acc.setValueOn(Coord(56, 56, 56), 0.0f);
    if (tile) g->tree().addTile(1, Coord(40, 16, 16), 0.4f, false);
    return g;
  };
  constexpr int kNodes = 59;  // the markers' box 0..56 and one node past it on each side
  TransferFunctionDesc tf;
  tf.points = {{0.0, {1, 0.5, 0}, 0.0f}, {0.25, {1, 0.5, 0}, 0.05f}, {0.9, {0.2, 0.4, 1}, 0.5f}};
  tf.tableSize = 128;
  for (const bool shaded : {false, true}) {
    const FloatGrid::Ptr g = makeGrid(!shaded);
    const VdbVolume vdb(g);
    ASSERT_EQ(vdb.lattice().nodeCount(0), kNodes);
    // The reference: every node probed one voxel at a time, active or not, into a dense field
    // on the same nodes in world space (the map is axis-aligned: world = 0.05 index + offset).
    const Affine3 toWorld = vdb.volumeToWorld();
    std::vector<double> axes[3];
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < kNodes; ++i) {
        Vec3 p{};
        p[std::size_t(a)] = double(vdb.origin()[a] + i);
        axes[a].push_back(toWorld.apply(p)[std::size_t(a)]);
      }
    std::vector<float> values;
    const auto acc = g->getConstAccessor();
    for (int k = 0; k < kNodes; ++k)
      for (int j = 0; j < kNodes; ++j)
        for (int i = 0; i < kNodes; ++i) values.push_back(acc.getValue(vdb.origin() + Coord(i, j, k)));
    const ScalarField dense(Lattice(axes[0], axes[1], axes[2]), values);
    const VdbVolume none(g, "", VdbInactive::NoData);

    CameraDesc cam;
    cam.lookAt = toWorld.apply(Vec3{24, 24, 24});
    cam.position = cam.lookAt + Vec3{1.3, -1.1, 2.2};
    cam.fovYDegrees = 40;
    const auto render = [&](const Volume& v) { return renderLitVolume(v, tf, shaded, 48, 40, 0.021, cam); };
    const Image a = render(vdb), b = render(dense), c = render(none);
    const double maxDiff = maxAbsDiff(a, b), maxAlpha = maxAlphaOf(b);
    // Alpha only: the inactive shell (and tile) carry values the transfer function shows.
    double diffNone = 0;
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x)
        diffNone = std::max(diffNone, double(std::abs(a.at(x, y).a - c.at(x, y).a)));
    EXPECT_LT(maxDiff, 2e-6) << (shaded ? "shaded" : "unshaded");
    EXPECT_GT(maxAlpha, 0.3) << "the image must show the volume";
    // The inactive shell (and tile) carry values the transfer function shows: no_data differs.
    EXPECT_GT(diffNone, 1e-2) << "inactive values must matter under value";
  }
}

TEST(VdbRender, DenseGridRendersLikeTheRectilinearField) {
  const Coord lo(-3, 5, 2), hi(6, 12, 13);
  const double h = 0.1;
  const Vec3 t{0.4, -0.2, 1.0};
  const auto f = [](const Coord& c) {
    return float(0.5 + 0.3 * std::sin(0.7 * c.x()) * std::cos(0.5 * c.y()) + 0.02 * c.z());
  };
  const FloatGrid::Ptr grid = gridFrom(CoordBBox(lo, hi), f, axisAlignedTransform(h, toVdb(t)));
  // no_data: one-sided differences at the grid's faces, as the ScalarField takes them.
  const VdbVolume vdb(grid, "", VdbInactive::NoData);
  std::vector<double> axes[3];
  std::vector<float> values;
  for (int a = 0; a < 3; ++a)
    for (int i = lo[a]; i <= hi[a]; ++i) axes[a].push_back(t[std::size_t(a)] + h * i);
  for (int k = lo.z(); k <= hi.z(); ++k)
    for (int j = lo.y(); j <= hi.y(); ++j)
      for (int i = lo.x(); i <= hi.x(); ++i) values.push_back(f(Coord(i, j, k)));
  const ScalarField field(Lattice(axes[0], axes[1], axes[2]), values);

  TransferFunctionDesc tf;
  tf.points = {{0.2, {1, 0.5, 0}, 0.1f}, {0.8, {0.2, 0.4, 1}, 0.9f}};
  tf.isoContours = {{0.55, {1, 1, 1}, 0.8f, 0.05}};
  tf.tableSize = 64;
  CameraDesc cam;
  cam.position = {2.5, -2.5, 2.6};
  cam.lookAt = {0.55, 0.65, 1.75};
  cam.fovYDegrees = 35;
  const Image a = renderLitVolume(vdb, tf, true, 40, 32, 0.013, cam);
  const Image b = renderLitVolume(field, tf, true, 40, 32, 0.013, cam);
  const double maxDiff = maxAbsDiff(a, b), maxAlpha = maxAlphaOf(b);
  EXPECT_LT(maxDiff, 1e-6);
  EXPECT_GT(maxAlpha, 0.5) << "the image must show the volume";
}

TEST(VdbRender, SmallActiveRegionInAHugeIndexBoxStaysSmall) {
  // 32^3 active voxels at index 1e5 and one stray voxel at -1e5: the lattice spans 200032
  // nodes per axis (8e15 cells), none of it densified. Under no_data the box ends sharply at
  // its outer voxel centres, which the closed form below assumes.
  const double h = 0.1;
  FloatGrid::Ptr g = boxGrid(Coord(100000), Coord(100031), 0.5f, axisAlignedTransform(h, {}));
  g->tree().setValueOn(Coord(-100000), 0.5f);
  VdbScene s(g, VdbInactive::NoData);
  const VdbVolumeStats& st = s.volume->stats();
  const double denseBytes = std::pow(200032.0, 3) * sizeof(float);
  std::cout << "[ sparse   ] active " << st.activeVoxels << " voxels, grid " << st.gridBytes << " B, lattice "
            << st.latticeBytes << " B; dense would be " << denseBytes << " B\n";
  EXPECT_EQ(st.activeVoxels, 32u * 32u * 32u + 1u);
  EXPECT_EQ(s.volume->lattice().nodeCount(0), 200032);
  EXPECT_LT(double(st.gridBytes), 2e6);
  EXPECT_EQ(st.latticeBytes, 3u * 200032u * sizeof(double));

  // An opaque red cube inside the active region; the volume is blue.
  const double c0 = 1e4;  // world x of index 1e5
  const Vec3 cubeLo{c0 + 1.05, c0 + 1.05, c0 + 1.05}, cubeHi{c0 + 2.05, c0 + 2.05, c0 + 2.05};
  s.addMesh(boxMesh(cubeLo, cubeHi), flatMaterial({1, 0, 0}), true, "cube");
  blueRamp(s.f);
  s.finish();
  const SurfaceIndexStats& is = s.f.accel.index.stats();
  std::cout << "[ sparse   ] surface index: " << is.occupiedCells << " occupied cells, " << is.bytes
            << " B\n";
  EXPECT_LT(is.bytes, std::size_t(64 * 1024));
  EXPECT_LE(is.occupiedCells, std::size_t(6 * 12 * 12));

  // A ray along +x through the cube's centre: blue volume from x = c0 to the cube, then red.
  const double T = std::exp(-rampSigma(0.5) * 1.05);
  const RayResult r = s.f.trace({c0 - 1, c0 + 1.55, c0 + 1.55}, {1, 0, 0});
  EXPECT_NEAR(r.color.b, 1 - T, 1e-6);
  EXPECT_NEAR(r.color.r, T, 1e-6);
  EXPECT_NEAR(r.color.a, 1.0, 1e-7);
  // The stray voxel never forms a cell with data: a ray through it sees nothing.
  const RayResult stray = s.f.trace({-c0 - 1, -c0, -c0}, {1, 0, 0});
  EXPECT_EQ(stray.color.a, 0.0f);
}

TEST(VdbRender, TransparentSolidCubeInsideARotatedGridHidesTheVolumeInsideIt) {
  const Coord a(10, 10, 10), b(50, 50, 50);
  const Transform::Ptr xf = rotatedScaledTransform();
  VdbScene s(boxGrid(a, b, 0.5f, xf), VdbInactive::NoData);  // the box of centres, as above
  blueRamp(s.f);
  const Vec3 centre = toVec3(xf->indexToWorld(Vec3d(30, 30, 30)));
  const Vec3 hw{0.3, 0.3, 0.3};
  s.addMesh(boxMesh(centre - hw, centre + hw), flatMaterial({1, 0, 0}, true, 1.0f), true, "cube");
  s.finish();
  const RayIntegrator integ(s.f.scene, s.f.settings);
  RayScratch scratch;
  RayGen gen;
  const Vec3 lo{10, 10, 10}, hi{50, 50, 50};
  int throughCube = 0;
  for (int i = 0; i < 2000; ++i) {
    Vec3 o, d, oi, di;
    gen.next(centre, 6.0, 0.4, o, d);
    rayToIndex(*xf, o, d, oi, di);
    const double Lbox = chord(lo, hi, oi, di), Lcube = chord(centre - hw, centre + hw, o, d);
    throughCube += Lcube > 0;
    ASSERT_NEAR(integ.trace(o, d, 0, scratch).color.a, 1 - std::exp(-rampSigma(0.5) * (Lbox - Lcube)), 3e-6)
        << i;
  }
  EXPECT_GT(throughCube, 1000);
}

// Two routes' results for ray i: the same pixel, depth and sample count, bit for bit.
void expectSameRay(const RayResult& a, const RayScratch& sa, const RayResult& b, const RayScratch& sb,
                   int i) {
  ASSERT_EQ(a.color.r, b.color.r) << i;
  ASSERT_EQ(a.color.g, b.color.g) << i;
  ASSERT_EQ(a.color.b, b.color.b) << i;
  ASSERT_EQ(a.color.a, b.color.a) << i;
  ASSERT_EQ(a.depth, b.depth) << i;
  ASSERT_EQ(sa.samples, sb.samples) << i;
}

// Without a brick table (a lattice over BrickTable::kMaxBricks, or CellPieces sampling) a ray
// crosses an invisible tile or missing node of the tree in one step (Volume::constantBox), not
// cell by cell: the same pixels, bit for bit, and the same sample counts as the walk, in far
// fewer steps. Blobs of random values, active tiles of a visible and of an invisible value, an
// inactive tile holding a visible value, a NaN tile; both inactive-voxel modes; unshaded, shaded
// and with an iso contour (whose gradient stencils the boxes keep inside the region); rays from
// outside and inside the box, axis-parallel ones and rays along region faces.
TEST(VdbRender, ConstantBoxesWithoutABrickTableGiveTheImageOfTheCellWalk) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<float> val(0, 1);
  for (const bool huge : {true, false}) {
    FloatGrid::Ptr g = FloatGrid::create(0.0f);
    g->setTransform(axisAlignedTransform(0.5, Vec3d(1e5, -2e4, 3e3)));
    auto acc = g->getAccessor();
    const int far = huge ? 2100 : 300;  // 2100: 18.6 M bricks, over kMaxBricks
    for (const Coord c0 : {Coord(0, 0, 0), Coord(far, far, far), Coord(far / 2, 3, far - 20)})
      for (int n = 0; n < 600; ++n)
        acc.setValueOn(c0 + Coord(int(val(rng) * 14), int(val(rng) * 14), int(val(rng) * 14)), val(rng));
    g->tree().addTile(2, Coord(128, 128, 128), 0.5f, true);  // 128^3, visible
    g->tree().addTile(2, Coord(256, 0, 128), 0.0f, true);    // invisible, active
    g->tree().addTile(1, Coord(64, 64, 64), 0.7f, false);    // 8^3, inactive, visible as a value
    g->tree().addTile(1, Coord(200, 40, 64), NAN, true);     // no data
    // Two 8^3 tiles of invisible values side by side (z = 8) whose blend crosses look 3's
    // visible bump: a region holding both cannot be closed.
    g->tree().addTile(1, Coord(0, 128, 0), 0.1f, true);
    g->tree().addTile(1, Coord(0, 128, 8), 0.9f, true);
    for (const VdbInactive mode : {VdbInactive::Value, VdbInactive::NoData}) {
      VdbScene s(g, mode);
      s.finish();
      if (huge) {
        ASSERT_GT(BrickTable::bricksFor(s.volume->lattice()), BrickTable::kMaxBricks);
      } else {
        s.f.settings.sampling = Sampling::CellPieces;
      }
      for (int look = 0; look < 4; ++look) {
        TransferFunctionDesc d;
        d.points = {{0.0, {0.2f, 0.3f, 0.9f}, 0.0f},
                    {0.3, {0.9f, 0.6f, 0.2f}, 0.0f},
                    {1.0, {1.0f, 0.2f, 0.1f}, 0.7f}};
        if (look == 3)  // a bump: 0.1 and 0.9 invisible, the values between them not
          d.points = {{0.0, {0.2f, 0.3f, 0.9f}, 0.0f},
                      {0.3, {0.9f, 0.6f, 0.2f}, 0.0f},
                      {0.5, {1.0f, 0.2f, 0.1f}, 0.7f},
                      {0.7, {0.9f, 0.6f, 0.2f}, 0.0f},
                      {1.0, {0.9f, 0.6f, 0.2f}, 0.0f}};
        d.unitLength = 2.0;
        if (look == 2) d.isoContours = {{0.05, {1.0f, 1.0f, 1.0f}, 0.5f, 0.5}};
        s.f.scene.transferFunction = TransferFunction(d);
        s.f.scene.volumeShading.enabled = look >= 1;
        s.f.scene.lighting.lights = {{normalize(Vec3{0.3, 0.5, -1}), {1, 1, 1}}};
        s.f.settings.step = 0.4;
        RenderSettings walk = s.f.settings, tilesOnly = s.f.settings;
        walk.constantBoxes = false;
        tilesOnly.emptyRegions = false;  // the constant boxes without the region table
        const RayIntegrator boxes(s.f.scene, s.f.settings), cells(s.f.scene, walk),
            tiles(s.f.scene, tilesOnly);
        const Transform& xf = g->transform();
        std::uniform_real_distribution<double> at(-40, far + 40);
        std::uint64_t boxSteps = 0, cellSteps = 0, tileSteps = 0, crossed = 0, regions = 0, samples = 0;
        for (int i = 0; i < 160; ++i) {
          Vec3d oi(at(rng), at(rng), at(rng)), ti(at(rng), at(rng), at(rng));
          if (i % 8 == 1) ti = oi + Vec3d(0, 0, i % 16 == 1 ? 1 : -1);  // along z
          if (i % 8 == 2) oi.y() = ti.y() = 128;                        // in a region face plane
          if (i % 8 == 3)
            oi = Vec3d(-400, 135.5, 140.25), ti = Vec3d(far + 9, 135.5, 140.25);  // through the 128^3 tile
          if (i % 8 == 4)  // along z through the two 8^3 tiles, across the face between them
            oi = Vec3d(4.5, 132.25, -400), ti = Vec3d(4.5 + 0.01 * (i % 5), 132.25, far + 9);
          const Vec3 o = toVec3(xf.indexToWorld(oi)), dir = normalize(toVec3(xf.indexToWorld(ti)) - o);
          RayScratch a, b, c;
          const RayResult ra = boxes.trace(o, dir, 0, a), rb = cells.trace(o, dir, 0, b),
                          rc = tiles.trace(o, dir, 0, c);
          expectSameRay(ra, a, rb, b, i);
          if (HasFatalFailure()) return;
          expectSameRay(rc, c, rb, b, i);
          if (HasFatalFailure()) return;
          boxSteps += a.cellsVisited;
          cellSteps += b.cellsVisited;
          tileSteps += c.cellsVisited;
          crossed += c.constantBoxes;
          regions += a.emptyRegions;
          samples += a.samples;
        }
        EXPECT_GT(samples, 1000u) << "the rays see the blobs and the tiles";
        EXPECT_GT(crossed, 100u);
        // With an iso contour the boxes keep the gradient stencils inside: three cells per
        // region face are walked, not one.
        const std::uint64_t fewer = look == 2 ? (huge ? 4 : 2) : (huge ? 20 : 4);
        EXPECT_LT(tileSteps * fewer, cellSteps)
            << "boxes crossed cell by cell: huge " << huge << ", mode " << int(mode) << ", look " << look;
        // The region table's cubes cut the steps further where the box is huge and empty.
        EXPECT_LE(boxSteps, tileSteps);
        if (huge) {
          EXPECT_GT(regions, 50u);
          EXPECT_LT(boxSteps * 2, tileSteps) << "mode " << int(mode) << ", look " << look;
        }
        std::printf(
            "[ steps    ] huge %d mode %d look %d: cells %llu, tiles %llu, regions %llu (%llu cubes)\n",
            int(huge), int(mode), look, (unsigned long long)cellSteps, (unsigned long long)tileSteps,
            (unsigned long long)boxSteps, (unsigned long long)regions);
      }
    }
  }
}

// The region table where triangles are: a huge sparse box (no brick table, so no constant
// boxes either: the walk tests the triangles of every cell it enters) with a translucent solid
// box around one blob and a translucent sheet in the empty middle. Crossing the closed regions,
// which hold no triangle, a cube at a time gives the walk's pixels, sample counts and triangle
// tests, from outside the box, from inside it and from inside the solid.
TEST(VdbRender, RegionsBesideTrianglesGiveTheImageOfTheCellWalk) {
  std::mt19937 rng(43);
  std::uniform_real_distribution<float> val(0, 1);
  FloatGrid::Ptr g = FloatGrid::create(0.0f);
  g->setTransform(axisAlignedTransform(0.5, Vec3d(-2e4, 1e3, 5e4)));
  auto acc = g->getAccessor();
  const int far = 2100;
  for (const Coord c0 : {Coord(0, 0, 0), Coord(far, far, far), Coord(far, 40, 900)})
    for (int n = 0; n < 600; ++n)
      acc.setValueOn(c0 + Coord(int(val(rng) * 14), int(val(rng) * 14), int(val(rng) * 14)), val(rng));
  g->tree().addTile(2, Coord(1024, 1024, 1024), 0.6f, true);  // 128^3, visible
  VdbScene s(g);
  const Transform& xf = g->transform();
  const auto world = [&](double x, double y, double z) { return toVec3(xf.indexToWorld(Vec3d(x, y, z))); };
  s.addMesh(boxMesh(world(-5, -5, -5), world(20, 20, 20)), flatMaterial({1, 0, 0}, true, 0.6f), true, "box");
  TriangleMesh sheet;
  sheet.positions = {world(900, 800, 1000), world(1150, 800, 1000), world(1150, 1000, 1040),
                     world(900, 1000, 1040)};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  setFlatNormals(sheet);
  s.addMesh(sheet, flatMaterial({0, 1, 0}, true, 0.5f), false, "sheet");
  s.finish();
  ASSERT_GT(BrickTable::bricksFor(s.volume->lattice()), BrickTable::kMaxBricks);
  for (const bool shaded : {false, true}) {
    TransferFunctionDesc d;
    d.points = {
        {0.0, {0.2f, 0.3f, 0.9f}, 0.0f}, {0.3, {0.9f, 0.6f, 0.2f}, 0.0f}, {1.0, {1.0f, 0.2f, 0.1f}, 0.7f}};
    d.unitLength = 2.0;
    s.f.scene.transferFunction = TransferFunction(d);
    s.f.scene.volumeShading.enabled = shaded;
    s.f.scene.lighting.lights = {{normalize(Vec3{0.3, 0.5, -1}), {1, 1, 1}}};
    s.f.settings.step = 0.4;
    RenderSettings walk = s.f.settings;
    walk.emptyRegions = false;
    const RayIntegrator regions(s.f.scene, s.f.settings), cells(s.f.scene, walk);
    std::uniform_real_distribution<double> at(-40, far + 40);
    std::uint64_t regionSteps = 0, cellSteps = 0, cubes = 0, samples = 0, tests = 0;
    for (int i = 0; i < 160; ++i) {
      Vec3d oi(at(rng), at(rng), at(rng)), ti(at(rng), at(rng), at(rng));
      if (i % 8 == 1) oi = Vec3d(7.5, 7.5, 7.5);                  // inside the solid box, by the blob
      if (i % 8 == 2) ti = Vec3d(5 + i % 7, 6, 4 + i % 5);        // at the blob in the box
      if (i % 8 == 3) ti = Vec3d(950 + 20 * (i % 9), 900, 1040);  // through the sheet
      if (i % 8 == 4) oi = Vec3d(1100, 1100, -300), ti = Vec3d(1100, 1100, far + 50);  // along z
      const Vec3 o = toVec3(xf.indexToWorld(oi)), dir = normalize(toVec3(xf.indexToWorld(ti)) - o);
      RayScratch a, b;
      const RayResult ra = regions.trace(o, dir, 0, a), rb = cells.trace(o, dir, 0, b);
      expectSameRay(ra, a, rb, b, i);
      if (HasFatalFailure()) return;
      ASSERT_EQ(a.triangleTests, b.triangleTests) << i;
      regionSteps += a.cellsVisited;
      cellSteps += b.cellsVisited;
      cubes += a.emptyRegions;
      samples += a.samples;
      tests += a.triangleTests;
    }
    EXPECT_GT(samples, 1000u) << "the rays see the blobs and the tile";
    EXPECT_GT(tests, 100u) << "and the box and the sheet";
    EXPECT_GT(cubes, 100u);
    EXPECT_LT(regionSteps * 10, cellSteps);
    std::printf("[ steps    ] shaded %d: cells %llu, regions %llu (%llu cubes)\n", int(shaded),
                (unsigned long long)cellSteps, (unsigned long long)regionSteps, (unsigned long long)cubes);
  }
}

TEST(VdbRender, EmptyVolumeRendersNothing) {
  VdbScene s(FloatGrid::create(0.0f));
  blueRamp(s.f);
  s.finish();
  RayScratch scratch;
  const RayIntegrator integ(s.f.scene, s.f.settings);
  const RayResult r = integ.trace({0.5, 0.5, -3}, {0, 0, 1}, 0, scratch);
  EXPECT_EQ(r.color.a, 0.0f);
  EXPECT_EQ(scratch.samples, 0u);
}

}  // namespace
}  // namespace voxsurf::test
