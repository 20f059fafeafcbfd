// Renders compared against closed-form answers (docs/hard-cases.md rows 3, 5-7, 11-13, 19, 24, 26, 27, 29).
#include <gtest/gtest.h>

#include <cmath>

#include "TestScene.h"

namespace voxsurf::test {
namespace {

constexpr double kSigmaOpacity = 0.3;  // opacity reached over one unit length

double sigma() { return -std::log(1.0 - kSigmaOpacity); }

// Constant field on a strongly non-uniform grid over [0,4]x[0,3]x[0,2].
SceneFixture constantVolume(double ratio = 50.0) {
  SceneFixture f;
  f.setField(Lattice(stretched(0, 4, 9, ratio), stretched(0, 3, 7, 1.0 / ratio), stretched(0, 2, 5, ratio)),
             [](const Vec3&) { return 0.5; });
  f.setTransfer(0.0, 1.0, {0.2f, 0.6f, 1.0f}, {0.2f, 0.6f, 1.0f}, float(kSigmaOpacity), float(kSigmaOpacity));
  return f;
}

void expectVolumeOnly(const RayResult& r, double L, double tol = 2e-6) {
  const double a = 1.0 - std::exp(-sigma() * L);
  EXPECT_NEAR(r.color.a, a, tol);
  EXPECT_NEAR(r.color.r, 0.2 * a, tol);
  EXPECT_NEAR(r.color.g, 0.6 * a, tol);
  EXPECT_NEAR(r.color.b, 1.0 * a, tol);
}

TEST(ClosedFormRender, ConstantFieldMatchesBeerLambertPerPixel) {
  SceneFixture f = constantVolume();
  f.finish();
  const Box3 b = f.field->lattice().bounds();
  // Random rays from outside and inside, the chord length gives the answer.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 o{2 + 5 * u(rng), 1.5 + 5 * u(rng), 1 + 5 * u(rng)};
    const Vec3 d = normalize(Vec3{u(rng), u(rng), u(rng)});
    expectVolumeOnly(f.trace(o, d), chord(b.lo, b.hi, o, d));
  }
}

// Hard case 4 at the image level: a box missing its top face has no inside, whatever the
// facing of the faces a ray crosses. Its faces are fully transparent (alpha 0), so only the
// inside state can change the image: the volume must be seen everywhere, through the hole, past
// a lone back face, from a camera within the box, with the random rays of the test above too.
// (The scene layer makes a mesh solid only when it is closed: SceneLoader; here the rule is
// applied the same way.)
TEST(ClosedFormRender, AnOpenBoxHasNoInsideAndTheVolumeIsSeenThroughItsHole) {
  SceneFixture f = constantVolume();
  TriangleMesh open = boxMesh({1.0, 0.5, 0.5}, {3.0, 2.5, 1.5});
  open.triangles.erase(open.triangles.begin() + 2, open.triangles.begin() + 4);  // the face z = 1.5
  open.cornerNormals.erase(open.cornerNormals.begin() + 2, open.cornerNormals.begin() + 4);
  open.closed = isClosedTriangleMesh(open);
  ASSERT_FALSE(open.closed);
  f.surfaces.addObject(open, flatMaterial({1.0f, 0.0f, 0.0f}, true, 1.0f), open.closed, "open box");
  f.finish();
  const Box3 b = f.field->lattice().bounds();
  const auto volumeOnly = [&](const Vec3& o, const Vec3& d) {
    expectVolumeOnly(f.trace(o, d), chord(b.lo, b.hi, o, normalize(d)));
  };
  volumeOnly({2, 1.5, 3}, {0, 0, -1});       // down through the hole, out through the bottom face
  volumeOnly({2, 1.5, -1}, {0, 0, 1});       // in through the bottom face, out through the hole
  volumeOnly({-1, 1.5, 0.7}, {1, 0, 0.3});   // in through a side face, out through the hole
  volumeOnly({-1, 1.5, 1.0}, {1, 0, 0});     // in and out through two side faces
  volumeOnly({2, 1.5, 1.0}, {0, 0, -1});     // from within the box, out through the bottom face
  volumeOnly({2, 1.5, 1.0}, {1, 0.2, 0.1});  // from within the box, out through a side face
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 500; ++i)
    volumeOnly({2 + 4 * u(rng), 1.5 + 4 * u(rng), 1 + 4 * u(rng)}, {u(rng), u(rng), u(rng)});
}

TEST(ClosedFormRender, CameraInsideVolumeIntegratesFromTheEyeAndNearPlane) {
  SceneFixture f = constantVolume();
  f.finish();
  const Box3 b = f.field->lattice().bounds();
  const Vec3 o{1.0, 1.0, 1.0};
  for (const Vec3 d : {Vec3{1, 0, 0}, Vec3{-1, -0.0, 0}, normalize(Vec3{1, 2, -3})}) {
    expectVolumeOnly(f.trace(o, d), chord(b.lo, b.hi, o, d));
    expectVolumeOnly(f.trace(o, d, 0.25), chord(b.lo, b.hi, o, d, 0.25));
  }
  // Eye exactly on a grid plane.
  const Vec3 onPlane{f.field->lattice().coord(0, 3), 1.0, 1.0};
  expectVolumeOnly(f.trace(onPlane, {1, 0, 0}), 4.0 - onPlane.x);
  expectVolumeOnly(f.trace(onPlane, {-1, 0, 0}), onPlane.x);
}

TEST(ClosedFormRender, OpaqueBoxOccludesExactly) {
  SceneFixture f = constantVolume();
  const Rgb boxColor{0.9f, 0.5f, 0.1f};
  // A box inside the volume and one in front of it (outside the grid).
  f.surfaces.addObject(boxMesh({1.5, 1.0, 0.5}, {2.5, 2.0, 1.5}), flatMaterial(boxColor), true, "inner");
  f.surfaces.addObject(boxMesh({-2.0, 2.5, 0.2}, {-1.0, 2.9, 0.6}), flatMaterial(boxColor), true, "front");
  f.finish();
  // Through the inner box along +x at y=1.5, z=1: volume [0,1.5] then the opaque face.
  {
    const RayResult r = f.trace({-5, 1.5, 1.0}, {1, 0, 0});
    const double T = std::exp(-sigma() * 1.5);
    EXPECT_NEAR(r.color.a, 1.0, 1e-12);
    EXPECT_NEAR(r.color.r, 0.2 * (1 - T) + T * boxColor.r, 2e-6);
    EXPECT_NEAR(r.color.b, 1.0 * (1 - T) + T * boxColor.b, 2e-6);
    EXPECT_NEAR(r.depth, 6.5, 1e-5);  // alpha passes 0.5 at the opaque face (1-T < 0.5)
  }
  // Through the front box (outside the grid): exactly the box colour, nothing behind.
  {
    const RayResult r = f.trace({-5, 2.7, 0.4}, {1, 0, 0});
    EXPECT_FLOAT_EQ(r.color.r, boxColor.r);
    EXPECT_FLOAT_EQ(r.color.g, boxColor.g);
    EXPECT_FLOAT_EQ(r.color.a, 1.0f);
    EXPECT_NEAR(r.depth, 3.0, 1e-6);
  }
}

// Regression: an opaque face lying exactly on a cell face is held back by the hit history (to
// merge duplicates across the face) and arrives in the next cell. The Lattice sampler once
// dropped the partial piece from the last step-lattice point to that face: first-order error.
TEST(ClosedFormRender, OpaqueFaceOnACellFaceEndsTheVolumeExactlyThere) {
  for (const Sampling sampling : {Sampling::Lattice, Sampling::CellPieces}) {
    for (const double step : {0.4, 0.3, 0.07}) {
      SceneFixture f;
      f.setField(Lattice(stretched(0, 4, 8, 1.0), stretched(0, 3, 6, 1.0), stretched(0, 2, 4, 1.0)),
                 [](const Vec3&) { return 0.5; });
      f.setTransfer(0.0, 1.0, {0.2f, 0.6f, 1.0f}, {0.2f, 0.6f, 1.0f}, float(kSigmaOpacity),
                    float(kSigmaOpacity));
      const Rgb boxColor{0.9f, 0.5f, 0.1f};
      f.surfaces.addObject(boxMesh({1.5, 1.0, 0.5}, {2.5, 2.0, 1.5}), flatMaterial(boxColor), true, "box");
      f.settings.step = step;
      f.settings.sampling = sampling;
      f.finish();
      const RayResult r = f.trace({-5, 1.25, 0.75}, {1, 0, 0});  // the face x = 1.5 is a grid plane
      const double T = std::exp(-sigma() * 1.5);
      EXPECT_NEAR(r.color.a, 1.0, 1e-12);
      EXPECT_NEAR(r.color.r, 0.2 * (1 - T) + T * boxColor.r, 2e-6) << "step " << step;
      EXPECT_NEAR(r.color.b, 1.0 * (1 - T) + T * boxColor.b, 2e-6) << "step " << step;
    }
  }
}

TEST(ClosedFormRender, TranslucentPlaneFollowsEquation5) {
  SceneFixture f = constantVolume();
  Material m = flatMaterial({1.0f, 1.0f, 0.0f}, true);
  m.kt0 = 0.8f;
  m.kt1 = 0.2f;
  m.ktPower = 2.0f;
  f.surfaces.addObject(sheetX(1.0, -1, 4, -1, 3), m, false, "sheet1");
  f.surfaces.addObject(sheetX(3.0, -1, 4, -1, 3), m, false, "sheet2");
  f.finish();
  // Face-on: alpha = 1 - kt0. Volume [0,1], sheet, volume [1,3], sheet, volume [3,4].
  {
    const RayResult r = f.trace({-1, 1.5, 1.0}, {1, 0, 0});
    const double as = 1.0 - 0.8, T1 = std::exp(-sigma() * 1.0), T2 = std::exp(-sigma() * 2.0);
    double R = 0, T = 1;
    auto vol = [&](double Tseg) {
      R += T * (1 - Tseg) * 0.2;
      T *= Tseg;
    };
    auto sheet = [&] {
      R += T * as * 1.0;
      T *= (1 - as);
    };
    vol(T1);
    sheet();
    vol(T2);
    sheet();
    vol(T1);
    EXPECT_NEAR(r.color.r, R, 2e-6);
    EXPECT_NEAR(r.color.a, 1 - T, 2e-6);
  }
  // Oblique: Kt = kt0 - (kt0 - kt1) (1 - |N.V|)^p.
  {
    const Vec3 d = normalize(Vec3{1, 0.5, 0});
    const double nv = d.x;
    const double kt = 0.8 - (0.8 - 0.2) * std::pow(1 - nv, 2.0);
    const RayResult r = f.trace(Vec3{0.5, 0.5, 1.0} - d * 0.5 / d.x, d);  // crosses x=0 at (0, 0.25, 1)
    // Entry (0,0.25,1); sheet at x=1 (t=1/nv), sheet at x=3, exit at y=3 or x=4 whichever first.
    const Vec3 o = Vec3{0.5, 0.5, 1.0} - d * 0.5 / d.x;
    const double tIn = (0 - o.x) / d.x, tS1 = (1 - o.x) / d.x, tS2 = (3 - o.x) / d.x;
    const double tOut = std::min((4 - o.x) / d.x, (3 - o.y) / d.y);
    double R = 0, T = 1;
    auto vol = [&](double L) {
      const double Ts = std::exp(-sigma() * L);
      R += T * (1 - Ts) * 0.2;
      T *= Ts;
    };
    auto sheet = [&] {
      R += T * (1 - kt);
      T *= kt;
    };
    vol(tS1 - tIn);
    sheet();
    if (tS2 < tOut) {
      vol(tS2 - tS1);
      sheet();
      vol(tOut - tS2);
    } else {
      vol(tOut - tS1);
      sheet();
    }
    EXPECT_NEAR(r.color.r, R, 5e-6);
    EXPECT_NEAR(r.color.a, 1 - T, 5e-6);
  }
}

TEST(ClosedFormRender, CameraInsideSolidHidesVolumeUntilExit) {
  SceneFixture f = constantVolume();
  // Fully transparent solid (alpha = 0): only the inside state matters.
  f.surfaces.addObject(boxMesh({0.5, 0.5, 0.5}, {2.0, 2.5, 1.5}), flatMaterial({1, 0, 0}, true, 1.0f), true,
                       "room");
  f.finish();
  const Vec3 eye{1.0, 1.0, 1.0};
  for (const Vec3 d : {Vec3{1, 0, 0}, Vec3{-1, 0, 0}, Vec3{0, 0, 1}, normalize(Vec3{1, 1, 0.2})}) {
    // Volume from the box exit to the grid exit.
    const double tGrid = chord({0, 0, 0}, {4, 3, 2}, eye, d);
    const double tBox = chord({0.5, 0.5, 0.5}, {2.0, 2.5, 1.5}, eye, d);
    expectVolumeOnly(f.trace(eye, d), tGrid - tBox);
  }
  // Eye exactly on the solid's face, looking in and out.
  const Vec3 onFace{2.0, 1.0, 1.0};
  expectVolumeOnly(f.trace(onFace, {1, 0, 0}), 2.0);
  expectVolumeOnly(f.trace(onFace, {-1, 0, 0}), 0.5);
  // 1e-7 outside / inside the face.
  expectVolumeOnly(f.trace({2.0 + 1e-7, 1, 1}, {-1, 0, 0}), 0.5, 1e-5);
  expectVolumeOnly(f.trace({2.0 - 1e-7, 1, 1}, {1, 0, 0}), 2.0 + 1e-7, 1e-5);
}

// The camera inside a solid that holds most of a 96 x 72 x 80-cell volume: where the volume is
// hidden, every brick without triangles is crossed in one step (crossEmptyBricks), not walked
// cell by cell, and the volume from the solid's exit on is Beer-Lambert as before. The walk
// steps counted are a small part of the cells the rays cross inside the solid.
TEST(ClosedFormRender, ACameraInsideASolidCrossesTheHiddenBricksWhole) {
  SceneFixture f;
  f.setField(Lattice(stretched(0, 4, 96, 5.0), stretched(0, 3, 72, 0.2), stretched(0, 4, 80, 1.0)),
             [](const Vec3&) { return 0.5; });
  f.setTransfer(0.0, 1.0, {0.2f, 0.6f, 1.0f}, {0.2f, 0.6f, 1.0f}, float(kSigmaOpacity), float(kSigmaOpacity));
  const Vec3 lo{0.3, 0.25, 0.35}, hi{3.6, 2.7, 3.5};
  f.surfaces.addObject(boxMesh(lo, hi), flatMaterial({1, 0, 0}, true, 1.0f), true, "room");
  f.finish();
  RenderSettings walk = f.settings;
  walk.hiddenBricks = false;
  const RayIntegrator integ(f.scene, f.settings), cells(f.scene, walk);
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(-1, 1);
  const Vec3 eye{1.3, 1.1, 2.2};
  std::uint64_t steps = 0, walkSteps = 0;
  for (int i = 0; i < 400; ++i) {
    const Vec3 d = normalize(Vec3{u(rng), u(rng), u(rng)});
    RayScratch s, sw;
    const RayResult r = integ.trace(eye, d, 0, s), rw = cells.trace(eye, d, 0, sw);
    expectVolumeOnly(r, chord({0, 0, 0}, {4, 3, 4}, eye, d) - chord(lo, hi, eye, d));
    EXPECT_EQ(r.color, rw.color) << i;
    EXPECT_EQ(r.depth, rw.depth) << i;
    EXPECT_EQ(s.samples, sw.samples) << i;
    steps += s.cellsVisited;
    walkSteps += sw.cellsVisited;
  }
  std::printf("[ inside   ] %llu walk steps, %llu without crossing the hidden bricks whole\n",
              static_cast<unsigned long long>(steps), static_cast<unsigned long long>(walkSteps));
  EXPECT_LT(2 * steps, walkSteps) << "the hidden bricks are crossed whole";
}

TEST(ClosedFormRender, NestedAndInterpenetratingSolidsHideTheUnion) {
  SceneFixture f = constantVolume();
  const Material clear = flatMaterial({1, 0, 0}, true, 1.0f);
  f.surfaces.addObject(boxMesh({0.5, 0.5, 0.5}, {2.0, 2.5, 1.5}), clear, true, "outer");
  f.surfaces.addObject(boxMesh({1.0, 1.0, 0.8}, {1.5, 1.5, 1.2}), clear, true, "nested");
  f.surfaces.addObject(boxMesh({1.8, 0.9, 0.7}, {3.0, 1.6, 1.3}), clear, true, "overlapping");
  f.surfaces.addObject(boxMesh({3.0, 0.9, 0.7}, {3.5, 1.6, 1.3}), clear, true, "touching");
  f.finish();
  // Along x at y=1.2, z=1: hidden over [0.5, 3.5] (union), visible [0,0.5] and [3.5,4].
  expectVolumeOnly(f.trace({-1, 1.2, 1.0}, {1, 0, 0}), 0.5 + 0.5);
  expectVolumeOnly(f.trace({5, 1.2, 1.0}, {-1, 0, 0}), 0.5 + 0.5);
  // Camera inside the nested box.
  expectVolumeOnly(f.trace({1.2, 1.2, 1.0}, {-1, 0, 0}), 0.5);
  // Through the outer box only at y = 2.0.
  expectVolumeOnly(f.trace({-1, 2.0, 1.0}, {1, 0, 0}), 0.5 + 2.0);
}

TEST(ClosedFormRender, AxisAlignedCubeOnGridPlanesHasNoLeaks) {
  // Cube faces exactly on grid planes, rays exactly through the cube's edges and vertices.
  SceneFixture f;
  f.setField(Lattice({0, 1, 2, 3, 4}, {0, 1, 2, 3, 4}, {0, 1, 2, 3, 4}), [](const Vec3&) { return 0.5; });
  f.setTransfer(0.0, 1.0, {1, 1, 1}, {1, 1, 1}, float(kSigmaOpacity), float(kSigmaOpacity));
  f.surfaces.addObject(boxMesh({1, 1, 1}, {3, 3, 3}), flatMaterial({1, 0, 0}, true, 1.0f), true, "cube");
  f.finish();
  int checked = 0;
  for (int iy = 0; iy <= 16; ++iy)
    for (int iz = 0; iz <= 16; ++iz) {
      const double y = 1 + iy * 0.125, z = 1 + iz * 0.125;  // hits vertices, edges, diagonals
      for (const Vec3 d : {Vec3{1, 0, 0}, Vec3{-1, 0, 0}}) {
        const Vec3 o{d.x > 0 ? -1.0 : 5.0, y, z};
        const double L = 4.0 - 2.0;  // the cube hides [1,3]
        const RayResult r = f.trace(o, d);
        const double a = 1 - std::exp(-sigma() * L);
        ASSERT_NEAR(r.color.a, a, 2e-6) << "y=" << y << " z=" << z << " dx=" << d.x;
        ++checked;
      }
    }
  EXPECT_EQ(checked, 17 * 17 * 2);
}

TEST(ClosedFormRender, OpacityExactlyOneStopsWithZeroTransmittance) {
  SceneFixture f;
  f.setField(Lattice({0, 1, 2}, {0, 1, 2}, {0, 1, 2}), [](const Vec3& p) { return p.x; });
  f.setTransfer(0.0, 2.0, {1, 0.5f, 0}, {1, 0.5f, 0}, 1.0f, 1.0f);
  f.finish();
  for (const Vec3 o : {Vec3{-1, 0.5, 0.5}, Vec3{0, 0.5, 0.5}, Vec3{1, 1, 1}}) {
    const RayResult r = f.trace(o, {1, 0, 0});
    EXPECT_EQ(r.color.a, 1.0f);
    EXPECT_FLOAT_EQ(r.color.r, 1.0f);
    EXPECT_FLOAT_EQ(r.color.g, 0.5f);
    EXPECT_FALSE(std::isnan(r.color.b));
  }
}

TEST(ClosedFormRender, NonFiniteDataIsTransparentAndNeverNaN) {
  SceneFixture f;
  f.setField(Lattice({0, 1, 2, 3}, {0, 1, 2, 3}, {0, 1, 2, 3}), [](const Vec3& p) {
    if (p.x == 1 && p.y == 1) return std::nan("");
    if (p.x == 2 && p.z == 2) return double(INFINITY);
    return 0.5;
  });
  f.setTransfer(0.0, 1.0, {1, 1, 1}, {1, 1, 1}, 0.3f, 0.3f);
  f.scene.volumeShading.enabled = true;
  f.scene.lighting.lights.push_back({normalize(Vec3{1, 1, 1}), {1, 1, 1}});
  f.finish();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 3000; ++i) {
    const RayResult r =
        f.trace({1.5 + 3 * u(rng), 1.5 + 3 * u(rng), 1.5 + 3 * u(rng)}, {u(rng), u(rng), u(rng)});
    ASSERT_TRUE(std::isfinite(r.color.r) && std::isfinite(r.color.g) && std::isfinite(r.color.b) &&
                std::isfinite(r.color.a));
  }
  // A ray through cells that touch no NaN/Inf node gets the full optical depth: x in (0,1),
  // y in (2,3), z from 0.5 to 3 (chord 2.5).
  const RayResult clean = f.trace({0.5, 2.5, 0.5}, {0, 0, 1});
  EXPECT_NEAR(clean.color.a, 1 - std::exp(-sigma() * 2.5), 2e-6);
  // Through the NaN column x=1,y=1 along z at (1,1): every cell touches a NaN node -> transparent.
  const RayResult nan = f.trace({1.0, 1.0, -1}, {0, 0, 1});
  EXPECT_EQ(nan.color.a, 0.0f);
}

TEST(ClosedFormRender, DegenerateRaysReturnBackground) {
  SceneFixture f = constantVolume();
  f.finish();
  for (const Vec3 d : {Vec3{0, 0, 0}, Vec3{NAN, 0, 1}, Vec3{INFINITY, 0, 0}}) {
    RayIntegrator integ(f.scene, f.settings);
    RayScratch s;
    const RayResult r = integ.trace({1, 1, 1}, d, 0, s);
    EXPECT_EQ(r.color.a, 0.0f);
  }
  RayIntegrator integ(f.scene, f.settings);
  RayScratch s;
  EXPECT_EQ(integ.trace({NAN, 1, 1}, {1, 0, 0}, 0, s).color.a, 0.0f);
}

}  // namespace
}  // namespace voxsurf::test

namespace voxsurf::test {
namespace {

// Regression: an opaque face lying on a translucent sheet z-fought (order decided by the last
// bits of t). Coplanar hits now composite in (object, primitive) order on every ray.
TEST(ClosedFormRender, CoplanarSurfacesCompositeInObjectOrder) {
  SceneFixture f;
  Material sheet = flatMaterial({0.0f, 1.0f, 0.0f}, true, 0.5f);
  f.surfaces.addObject(sheetX(1.0, -1, 3, -1, 3), sheet, false, "sheet");
  f.surfaces.addObject(boxMesh({1.0, 0.0, 0.0}, {2.0, 2.0, 2.0}), flatMaterial({1.0f, 0.0f, 0.0f}), true,
                       "box");
  f.finish();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.01, 1.99);
  for (int i = 0; i < 5000; ++i) {
    const Vec3 target{1.0, u(rng), u(rng)};
    const Vec3 o{-3.0, 1.0 + 0.3 * u(rng), 1.0 - 0.2 * u(rng)};
    const RayResult r = f.trace(o, target - o);
    // Sheet first (object 0): 0.5 green, then the opaque red face behind it.
    ASSERT_NEAR(r.color.g, 0.5, 1e-6) << i;
    ASSERT_NEAR(r.color.r, 0.5, 1e-6) << i;
    ASSERT_EQ(r.color.a, 1.0f);
  }
}

}  // namespace
}  // namespace voxsurf::test

namespace voxsurf::test {
namespace {

// Geometry exactly on the volume's boundary faces gets no padding cells; it must still be hit
// at exactly the right place from both sides.
TEST(ClosedFormRender, GeometryOnTheVolumeBoundaryRendersFromBothSides) {
  SceneFixture f = constantVolume();
  const Rgb red{1, 0, 0}, green{0, 1, 0};
  f.surfaces.addObject(boxMesh({-1.0, 1.0, 0.5}, {0.0, 2.0, 1.5}), flatMaterial(red), true,
                       "outside, touching x=0");
  f.surfaces.addObject(sheetX(4.0, 0.0, 3.0, 0.0, 2.0), flatMaterial(green, true, 0.5f), false, "on x=4");
  f.finish();
  const int padBelow = f.accel.grid.volumeOffset[0];
  EXPECT_GE(padBelow, 1) << "the box pokes out below x=0";
  EXPECT_EQ(f.accel.grid.lattice.cellCount(0), f.field->lattice().cellCount(0) + padBelow)
      << "nothing above x=4";
  // From +x: the sheet (alpha 0.5) on the far face, the whole volume, then the red face at x=0.
  const RayResult r = f.trace({6, 1.5, 1.0}, {-1, 0, 0});
  const double T = std::exp(-sigma() * 4.0);
  EXPECT_NEAR(r.color.g, 0.5 + 0.5 * 0.6 * (1 - T), 2e-6);
  EXPECT_NEAR(r.color.r, 0.5 * (0.2 * (1 - T) + T * 1.0), 2e-6);
  EXPECT_NEAR(r.color.a, 1.0, 1e-7);
  EXPECT_NEAR(r.depth, 2.0, 1e-6);  // alpha reaches 0.5 at the sheet
  // From -x: the red box first.
  const RayResult l = f.trace({-3, 1.5, 1.0}, {1, 0, 0});
  EXPECT_FLOAT_EQ(l.color.r, 1.0f);
  EXPECT_NEAR(l.depth, 2.0, 1e-6);
  // Along the boundary face x = 4 inside the sheet's plane: no hit, volume along y.
  const RayResult g = f.trace({4.0, -1.0, 1.0}, {0, 1, 0});
  EXPECT_NEAR(g.color.a, 1 - std::exp(-sigma() * 3.0), 2e-6);
}

}  // namespace
}  // namespace voxsurf::test
