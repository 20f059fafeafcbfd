// Invariants that need no closed form: the same image with and without the index, with either
// index builder, with any thread count and tile size, and for a scene shifted far from the origin.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>

#include "TestScene.h"

namespace voxsurf::test {
namespace {

// A lit scene with a smooth field, a solid sphere, a solid box crossing the grid boundary, a
// translucent sheet and a colour-mapped box outside the grid.
SceneFixture mixedScene(const Vec3& shift, IndexBuilder builder) {
  SceneFixture f;
  auto sh = [&](std::vector<double> c, int axis) {
    for (double& v : c) v += shift[std::size_t(axis)];
    return c;
  };
  f.setField(Lattice(sh(stretched(0, 4, 23, 8.0), 0), sh(stretched(0, 3, 17, 0.2), 1),
                     sh(stretched(0, 2, 13, 3.0), 2)),
             [&](const Vec3& q) {
               const Vec3 p = q - shift;
               return std::exp(-dot(p - Vec3{2, 1.5, 1}, p - Vec3{2, 1.5, 1}) / 1.5);
             });
  TransferFunctionDesc d;
  d.points = {{0.0, {0, 0, 1}, 0.0f}, {0.5, {0, 1, 0}, 0.4f}, {1.0, {1, 0, 0}, 0.9f}};
  d.isoContours = {{0.7, {1, 1, 0}, 0.8f, 0.05}};
  f.scene.transferFunction = TransferFunction(d);
  f.scene.volumeShading.enabled = true;
  f.scene.lighting.lights = {{normalize(Vec3{1, 2, 3}), {1, 1, 1}}};
  f.scene.lighting.headlight = true;
  f.scene.lighting.headlightIntensity = {0.3f, 0.3f, 0.3f};
  f.scene.lighting.depthCueK2 = 0.05;
  auto moved = [&](TriangleMesh m) {
    for (auto& p : m.positions) p += shift;
    return m;
  };
  Material glass = flatMaterial({0.8f, 0.9f, 1.0f}, true);
  glass.diffuse = 0.6f;
  glass.specular = 0.4f;
  glass.kt0 = 0.7f;
  glass.kt1 = 0.2f;
  Material opaque;
  opaque.color = {0.9f, 0.6f, 0.3f};
  Material mapped = opaque;
  mapped.colorMapped = true;
  f.surfaces.addObject(moved(sphereMesh({2.5, 1.2, 1.0}, 0.45, 12, 18)), opaque, true, "sphere");
  f.surfaces.addObject(moved(boxMesh({3.5, 2.0, 0.5}, {4.5, 2.5, 1.0})), glass, true, "box");
  f.surfaces.addObject(moved(sheetX(1.0, 0.2, 2.8, 0.1, 1.9)), glass, false, "sheet");
  f.surfaces.addObject(moved(boxMesh({1.0, 1.0, 0.0}, {3.0, 2.0, 0.2})), mapped, true, "table");
  f.settings.width = 48;
  f.settings.height = 32;
  f.settings.terminationOpacity = 0.999f;
  f.finish(builder);
  return f;
}

CameraDesc cameraFor(const Vec3& shift) {
  CameraDesc c;
  c.position = Vec3{-2.5, -3.0, 3.0} + shift;
  c.lookAt = Vec3{2.0, 1.5, 0.8} + shift;
  c.up = {0, 0, 1};
  c.fovYDegrees = 45;
  return c;
}

bool bitIdentical(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Rgba)) == 0 &&
         std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0;
}

// Fraction of pixels where something (volume or surface) is visible.
double coverage(const Image& img) {
  double n = 0;
  for (const auto& p : img.pixels) n += p.a > 0.05f;
  return n / double(img.pixels.size());
}

TEST(Invariants, IndexBuildersAndBruteForceGiveIdenticalImages) {
  const SceneFixture exact = mixedScene({}, IndexBuilder::Exact);
  const SceneFixture minmax = mixedScene({}, IndexBuilder::MinMax);
  const SceneFixture none = mixedScene({}, IndexBuilder::None);
  const Image a = renderImage(exact.scene, cameraFor({}), exact.settings);
  const Image b = renderImage(minmax.scene, cameraFor({}), minmax.settings);
  const Image c = renderImage(none.scene, cameraFor({}), none.settings);
  EXPECT_GT(coverage(a), 0.2);  // the scene is really in view
  EXPECT_TRUE(bitIdentical(a, b));
  EXPECT_TRUE(bitIdentical(a, c));
  EXPECT_LE(exact.accel.index.stats().entries, minmax.accel.index.stats().entries);
}

// The brick sampler (Full bricks without triangles), the cell-by-cell march (the other bricks)
// and its direct samples behind a clipped corner blend a piece's corners in one arithmetic
// (render/CornerBlend.h). Without an index every cell lists every triangle, so the brick
// sampler takes no piece: the image must still be the same to the bit. A graded grid of
// 4 x 4 x 3 bricks, a field that fills them, a small solid in one corner brick, so most pieces
// are the brick sampler's with the index; shaded (specular), shaded with iso contours, and
// unshaded. Before the shared blend, 26 of the 3072 pixels differed in their last bits (a
// sample behind a clipped corner went through another formula); with the float blend in the
// brick sampler alone, 166.
TEST(Invariants, EveryRouteSamplesAPieceAlike) {
  for (int variant = 0; variant < 3; ++variant) {
    const bool iso = variant == 1, shaded = variant < 2;
    auto make = [&](IndexBuilder builder) {
      auto f = std::make_unique<SceneFixture>();
      f->setField(Lattice(stretched(0, 4, 32, 1.5), stretched(0, 3, 30, 2.0), stretched(0, 2, 20, 1.0)),
                  [](const Vec3& p) {
                    return 0.6 * std::exp(-dot(p - Vec3{2, 1.5, 1}, p - Vec3{2, 1.5, 1}) / 2.0) +
                           0.1 * std::sin(3 * p.x) * std::cos(2 * p.y + p.z) + 0.25;
                  });
      TransferFunctionDesc d;
      d.points = {{0.0, {0, 0, 1}, 0.05f}, {0.5, {0, 1, 0}, 0.3f}, {1.0, {1, 0, 0}, 0.8f}};
      if (iso) d.isoContours = {{0.55, {1, 1, 0}, 0.8f, 0.05}};
      f->scene.transferFunction = TransferFunction(d);
      f->scene.volumeShading.enabled = shaded;
      f->scene.volumeShading.specular = 0.4f;
      f->scene.volumeShading.shininess = 20;
      f->scene.lighting.lights = {{normalize(Vec3{1, 2, 3}), {1, 1, 1}}};
      f->scene.lighting.headlight = true;
      f->scene.lighting.headlightIntensity = {0.3f, 0.3f, 0.3f};
      Material opaque;
      opaque.color = {0.9f, 0.6f, 0.3f};
      f->surfaces.addObject(sphereMesh({0.4, 0.3, 0.3}, 0.2, 8, 12), opaque, true, "corner");
      f->settings.width = 64;
      f->settings.height = 48;
      f->settings.terminationOpacity = 0.999f;
      f->finish(builder);
      return f;
    };
    const auto exact = make(IndexBuilder::Exact);
    const auto none = make(IndexBuilder::None);
    CameraDesc cam;
    cam.position = {-1.5, -2.0, 4.0};
    cam.lookAt = {2.0, 1.5, 1.0};
    cam.up = {0, 0, 1};
    cam.fovYDegrees = 50;
    const Image a = renderImage(exact->scene, cam, exact->settings);
    const Image b = renderImage(none->scene, cam, none->settings);
    EXPECT_GT(coverage(a), 0.3) << "variant " << variant;
    int differ = 0;
    double maxDiff = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
      differ += std::memcmp(&a.pixels[i], &b.pixels[i], sizeof(Rgba)) != 0;
      const Rgba &p = a.pixels[i], &q = b.pixels[i];
      maxDiff = std::max({maxDiff, double(std::abs(p.r - q.r)), double(std::abs(p.g - q.g)),
                          double(std::abs(p.b - q.b)), double(std::abs(p.a - q.a))});
    }
    std::printf("variant %d: %d of %zu pixels differ, max |diff| %.3e\n", variant, differ, a.pixels.size(),
                maxDiff);
    EXPECT_EQ(differ, 0) << "variant " << variant << ": pixels differing, of " << a.pixels.size();
    EXPECT_TRUE(bitIdentical(a, b)) << "variant " << variant;
  }
}

TEST(Invariants, ThreadCountAndTileSizeDoNotChangeABit) {
  SceneFixture f = mixedScene({}, IndexBuilder::Exact);
  f.settings.threads = 1;
  f.settings.tileSize = 16;
  const Image ref = renderImage(f.scene, cameraFor({}), f.settings);
  for (int threads : {2, 4})
    for (int tile : {1, 7, 16, 64}) {
      f.settings.threads = threads;
      f.settings.tileSize = tile;
      EXPECT_TRUE(bitIdentical(ref, renderImage(f.scene, cameraFor({}), f.settings)))
          << threads << " threads, tile " << tile;
    }
}

TEST(Invariants, FarFromOriginGivesTheSameImage) {
  const SceneFixture base = mixedScene({}, IndexBuilder::Exact);
  const Image ref = renderImage(base.scene, cameraFor({}), base.settings);
  for (double s : {1e3, 1e5, 1e7}) {
    const Vec3 shift{s, -0.7 * s, 0.3 * s};
    const SceneFixture f = mixedScene(shift, IndexBuilder::Exact);
    const Image img = renderImage(f.scene, cameraFor(shift), f.settings);
    double maxDiff = 0;
    int bad = 0;
    for (std::size_t i = 0; i < img.pixels.size(); ++i) {
      const Rgba& p = img.pixels[i];
      const Rgba& q = ref.pixels[i];
      const double d =
          std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b), std::abs(p.a - q.a)});
      maxDiff = std::max(maxDiff, d);
      bad += d > 1e-3;
    }
    std::printf("shift %.0e: max |diff| %.2e, pixels > 1e-3: %d of %zu\n", s, maxDiff, bad,
                img.pixels.size());
    EXPECT_EQ(bad, 0) << "shift " << s;
  }
}

}  // namespace
}  // namespace voxsurf::test

namespace voxsurf::test {
namespace {

// Empty-space skipping is exact: the same bits with and without it, and it really skips.
TEST(Invariants, EmptySpaceSkippingIsBitIdentical) {
  for (int variant = 0; variant < 2; ++variant) {
    SceneFixture f = mixedScene({}, IndexBuilder::Exact);
    if (variant == 1) {
      // Iso-contour only: the table is transparent, so most cells are inactive.
      TransferFunctionDesc d;
      d.points = {{0.0, {0, 0, 1}, 0.0f}, {1.0, {1, 0, 0}, 0.0f}};
      d.isoContours = {{0.6, {1, 1, 0}, 0.9f, 0.08}, {0.3, {0, 1, 1}, 0.5f, 0.05}};
      d.unitLength = 0.1;
      f.scene.transferFunction = TransferFunction(d);
    }
    RenderStats all, skipped, perVisit;
    f.settings.skipEmpty = false;  // the reference: every cell sampled
    const Image full = renderImage(f.scene, cameraFor({}), f.settings, &all);
    f.settings.skipEmpty = true;
    f.scene.activeCells = ActiveCells(*f.field, f.scene.transferFunction);  // precomputed per cell
    const Image skip = renderImage(f.scene, cameraFor({}), f.settings, &skipped);
    f.scene.activeCells = ActiveCells();  // tested from the corners at each visit
    const Image visit = renderImage(f.scene, cameraFor({}), f.settings, &perVisit);
    ActiveCells cells(*f.field, f.scene.transferFunction);
    std::printf(
        "variant %d: %zu of %zu cells active, samples %llu -> %llu (precomputed) / %llu (per visit)\n",
        variant, cells.activeCount(), cells.cellCount(), (unsigned long long)all.samples,
        (unsigned long long)skipped.samples, (unsigned long long)perVisit.samples);
    EXPECT_TRUE(bitIdentical(full, visit)) << "variant " << variant;
    EXPECT_EQ(skipped.samples, perVisit.samples);
    EXPECT_TRUE(bitIdentical(full, skip)) << "variant " << variant;
    if (variant == 1) {
      EXPECT_LT(cells.activeCount(), cells.cellCount() / 2);
      EXPECT_LT(skipped.samples, all.samples / 2);
    }
  }
}

}  // namespace
}  // namespace voxsurf::test

namespace voxsurf::test {
namespace {

// The march through the cells of a Partial brick crosses a cell that cannot be visible at once
// (VolumeMarch.cpp, march): at a fine step a dozen pieces fall in each cell, and the ray leaves
// such cells into visible ones, where the first piece must start at the same lattice point as
// when every piece is sampled (skipEmpty = false).
TEST(Invariants, InvisibleCellsAreCrossedAtOnceWithTheSameImage) {
  for (int variant = 0; variant < 2; ++variant) {
    SceneFixture f;
    const Lattice lattice(stretched(0, 4, 21, 3.0), stretched(0, 3, 15, 0.5), stretched(0, 2, 11, 2.0));
    TransferFunctionDesc d;
    if (variant == 0) {  // smooth blobs
      f.setField(lattice, [](const Vec3& p) {
        const double r2 = dot(p - Vec3{2.2, 1.4, 1.1}, p - Vec3{2.2, 1.4, 1.1});
        return std::exp(-r2 / 0.6) +
               0.4 * std::exp(-dot(p - Vec3{0.8, 2.2, 0.6}, p - Vec3{0.8, 2.2, 0.6}) / 0.1);
      });
      d.points = {
          {0.0, {0, 0, 1}, 0.0f}, {0.3, {0, 0, 1}, 0.0f}, {0.6, {0, 1, 0}, 0.4f}, {1.0, {1, 0, 0}, 0.7f}};
      d.unitLength = 0.3;
    } else {
      // A cliff at the nodes x = lattice node 11: invisible cells (every corner 0.29) before it, and in the
      // cells after their face the value passes the threshold 0.3 within a hundredth of the cell,
      // so the first piece past the face is visible.
      const double cliff = lattice.coord(0, 11);
      f.setField(lattice, [cliff](const Vec3& p) { return p.x <= cliff ? 0.29 : 100.0 + p.y; });
      d.points = {
          {0.0, {0, 0, 1}, 0.0f}, {0.295, {0, 0, 1}, 0.0f}, {0.3, {0, 1, 0}, 0.3f}, {110.0, {1, 0, 0}, 0.3f}};
      d.tableSize = 1 << 16;
      d.unitLength = 2.0;
    }
    f.scene.transferFunction = TransferFunction(d);
    f.scene.volumeShading.enabled = true;
    f.scene.lighting.lights = {{normalize(Vec3{1, -2, 3}), {1, 1, 1}}};
    f.settings.width = 48;
    f.settings.height = 36;
    f.settings.step = 0.012;  // about 16 pieces in a median cell
    // Faint sheets through every brick: bricks with triangles are marched cell by cell (dense
    // data makes every other visible brick Full, crossed by the brick sampler).
    for (const double x : {0.5 * (lattice.coord(0, 3) + lattice.coord(0, 4)),
                           0.5 * (lattice.coord(0, 12) + lattice.coord(0, 13)),
                           0.5 * (lattice.coord(0, 18) + lattice.coord(0, 19))})
      f.surfaces.addObject(sheetX(x, -0.1, 3.1, -0.1, 2.1), flatMaterial({0.5f, 0.5f, 0.5f}, true, 0.95f),
                           false, "sheet");
    f.finish();
    CameraDesc cam;
    cam.position = {-2.5, -4.0, 4.5};
    cam.lookAt = {2.0, 1.5, 1.0};
    cam.fovYDegrees = 45;
    RenderStats all, skipped;
    RenderSettings every = f.settings;
    every.skipEmpty = false;
    const Image reference = renderImage(f.scene, cam, every, &all);
    const Image image = renderImage(f.scene, cam, f.settings, &skipped);
    EXPECT_TRUE(bitIdentical(reference, image)) << "variant " << variant;
    if (variant == 0) {
      EXPECT_LT(skipped.samples, all.samples * 3 / 4);  // many cells are invisible
    }
    // Rays along x through the cliff, each leaving an invisible cell through the cliff's face.
    const RayIntegrator skipping(f.scene, f.settings), sampling(f.scene, every);
    int differ = 0;
    for (double y = 0.13; y < 3.0; y += 0.37)
      for (double z = 0.11; z < 2.0; z += 0.29) {
        RayScratch a, b;
        const Vec3 o{-1.0, y, z}, dir = normalize(Vec3{1.0, 0.01, -0.02});
        const RayResult ra = skipping.trace(o, dir, 0, a), rb = sampling.trace(o, dir, 0, b);
        differ += std::memcmp(&ra.color, &rb.color, sizeof ra.color) != 0;
      }
    EXPECT_EQ(differ, 0) << "variant " << variant;
  }
}

// Rays along (1, 1, 0), (1, 1, 1), (-1, 1, 0) and (1, 0.31, 0.17) from voxel-centre offsets of
// a uniform lattice of `cells` unit cells starting at `shift`: the first three meet brick edges
// and corners at tied plane times. Each must give the bits and walk steps with runs that it
// gives without (alpha above `minAlpha`); returns the bricks the runs crossed.
struct RunCounts {
  std::uint64_t full = 0, empty = 0;
};
RunCounts tieRaysMatchTheWalk(const RayIntegrator& withRuns, const RayIntegrator& withWalk, int cells,
                              double shift, std::initializer_list<double> zs, float minAlpha) {
  RunCounts runs;
  const double far = cells - 0.5;
  for (const Vec3& dir : {Vec3{1, 1, 0}, Vec3{1, 1, 1}, Vec3{-1, 1, 0}, Vec3{1, 0.31, 0.17}})
    for (const double z : zs) {
      const Vec3 o = Vec3{dir.x < 0 ? far : 0.5, 0.5, dir.z > 0 ? 0.5 : z} + Vec3{shift, shift, shift};
      RayScratch a, b;
      const RayResult ra = withRuns.trace(o, normalize(dir), 0, a),
                      rb = withWalk.trace(o, normalize(dir), 0, b);
      EXPECT_EQ(std::memcmp(&ra.color, &rb.color, sizeof ra.color), 0)
          << dir.x << " " << dir.y << " " << dir.z << " z " << z << " shift " << shift;
      EXPECT_EQ(a.cellsVisited, b.cellsVisited);
      EXPECT_GE(ra.color.a, minAlpha);
      runs.full += a.bricksInRuns;
      runs.empty += a.emptyBricksInRuns;
    }
  return runs;
}

// Runs of Full bricks (RayIntegrator::marchBricks): the brick sampler goes on into the next brick
// through the face the ray leaves by, without the walker. Where the run ends (a brick with
// triangles, a Partial or Empty one, the lattice's edge, a ray through an edge or corner of a
// brick) the walker takes over. Every ray must give the bits the walker gives brick by brick:
// the same cuts at the same faces, the same cells. A graded lattice (cell widths varying 5x and
// 3x), a field that is transparent in one corner (Partial and Empty bricks), a sphere's
// triangles, rays from outside and from inside the volume, one camera looking along the z axis.
TEST(Invariants, BrickRunsGiveTheImageOfTheWalkBrickByBrick) {
  SceneFixture f;
  f.setField(Lattice(stretched(0, 4, 41, 5.0), stretched(0, 3, 35, 0.33), stretched(0, 3, 27, 2.0)),
             [](const Vec3& p) {
               return 0.6 * std::exp(-dot(p - Vec3{1.5, 1.2, 1.4}, p - Vec3{1.5, 1.2, 1.4}) / 2.0) +
                      0.3 * (p.x + p.y) / 7.0;
             });
  TransferFunctionDesc d;
  d.points = {
      {0.0, {0, 0, 1}, 0.0f}, {0.12, {0, 0, 1}, 0.0f}, {0.4, {0, 1, 0}, 0.3f}, {0.9, {1, 0, 0}, 0.8f}};
  d.unitLength = 0.5;
  f.scene.transferFunction = TransferFunction(d);
  f.scene.volumeShading.enabled = true;
  f.scene.lighting.lights = {{normalize(Vec3{1, 2, 3}), {1, 1, 1}}};
  f.surfaces.addObject(sphereMesh({3.0, 2.2, 1.0}, 0.4, 10, 14), flatMaterial({0.9f, 0.6f, 0.3f}, false),
                       true, "sphere");
  f.settings.width = 40;
  f.settings.height = 30;
  f.settings.terminationOpacity = 0.99f;
  f.settings.step = 0.05;
  f.finish();
  CameraDesc oblique;
  oblique.position = {-3.0, 5.5, 6.0};
  oblique.lookAt = {2.0, 1.5, 1.5};
  oblique.fovYDegrees = 40;
  CameraDesc inside = oblique;
  inside.position = {1.0, 1.0, 1.0};
  inside.lookAt = {4.0, 3.0, 2.5};
  inside.fovYDegrees = 70;
  CameraDesc alongZ;
  alongZ.position = {2.0, 1.5, 9.0};
  alongZ.lookAt = {2.0, 1.5, 0.0};
  alongZ.up = {0, 1, 0};
  alongZ.fovYDegrees = 30;
  std::uint64_t inRuns = 0;
  for (const CameraDesc& cam : {oblique, inside, alongZ}) {
    RenderSettings walk = f.settings;
    walk.brickRuns = false;
    const Image runs = renderImage(f.scene, cam, f.settings);
    const Image bricks = renderImage(f.scene, cam, walk);
    EXPECT_TRUE(bitIdentical(runs, bricks));
    // The runs happen, and the walk steps are counted as before: one per brick.
    const Camera camera(cam, f.settings.width, f.settings.height);
    const RayIntegrator withRuns(f.scene, f.settings), withWalk(f.scene, walk);
    RayScratch a, b;
    for (int y = 0; y < f.settings.height; y += 3)
      for (int x = 0; x < f.settings.width; x += 3) {
        Vec3 o, dir;
        camera.ray(x + 0.5, y + 0.5, o, dir);
        withRuns.trace(o, dir, 0, a);
        withWalk.trace(o, dir, 0, b);
      }
    EXPECT_EQ(a.cellsVisited, b.cellsVisited);
    EXPECT_EQ(b.bricksInRuns, 0u);
    inRuns += a.bricksInRuns;
  }
  EXPECT_GT(inRuns, 100u);

  // Rays through brick edges and corners: on a uniform lattice with integer nodes, a ray along
  // (1, 1, 0) or (1, 1, 1) from (0.5, 0.5, z) meets the x and y (and z) planes of a brick at one
  // t, in floating point too. The walker steps the tied axes at once; a run must not go on into
  // the face neighbour.
  // Also 1e6 from the origin, where the ties stay exact (integers and halves) and a plane time
  // carries 10 fewer bits.
  std::uint64_t edgeRuns = 0;
  for (const double shift : {0.0, 1e6}) {
    std::vector<double> nodes;
    for (int i = 0; i <= 32; ++i) nodes.push_back(shift + i);
    f.setField(Lattice(nodes, nodes, nodes), [shift](const Vec3& p) {
      return 0.5 + 0.4 * std::sin(0.3 * (p.x - shift) + 0.2 * (p.y - shift) - 0.25 * (p.z - shift));
    });
    f.surfaces = SurfaceSet();
    d.points = {{0.0, {0, 0, 1}, 0.02f}, {1.0, {1, 0, 0}, 0.05f}};  // faint: the rays cross the lattice
    d.unitLength = 1.0;
    f.scene.transferFunction = TransferFunction(d);
    f.finish();
    const RayIntegrator withRuns(f.scene, f.settings);
    RenderSettings walk = f.settings;
    walk.brickRuns = false;
    const RayIntegrator withWalk(f.scene, walk);
    edgeRuns += tieRaysMatchTheWalk(withRuns, withWalk, 32, shift, {0.5, 3.25, 8.5}, 0.1f).full;
  }
  EXPECT_GT(edgeRuns, 20u);  // (1, 0.31, 0.17) crosses faces only: its runs go on
}

// Runs of Empty bricks (RayIntegrator::crossEmptyBricks): past a thin shell the rays cross many
// Empty bricks of blocks the shell keeps from being empty, face to face without the walker.
// A shell of radius 12 in a 40^3-cell lattice (one coarse block: it is never empty), a small
// sphere's triangles inside it (bricks with triangles end a run), rays from outside and from
// inside, through brick edges and corners (ties: the walker takes over) and 1e6 from the
// origin: the image and the walk steps the walker gives brick by brick.
TEST(Invariants, EmptyBrickRunsGiveTheImageOfTheWalkBrickByBrick) {
  std::uint64_t inRuns = 0;
  for (const double shift : {0.0, 1e6}) {
    SceneFixture f;
    std::vector<double> nodes;
    for (int i = 0; i <= 40; ++i) nodes.push_back(shift + i);
    const Vec3 centre{shift + 20.0, shift + 20.0, shift + 20.0};
    f.setField(Lattice(nodes, nodes, nodes), [centre](const Vec3& p) {
      const double r = length(p - centre), u = (r - 12.0) / 2.0;
      return std::abs(u) < 1.0 ? 0.8 * (1 - u * u) * (1 - u * u) : 0.0;
    });
    TransferFunctionDesc d;
    d.points = {
        {0.0, {0, 0, 1}, 0.0f}, {0.05, {0, 0, 1}, 0.0f}, {0.3, {0, 1, 0}, 0.2f}, {0.8, {1, 0, 0}, 0.6f}};
    d.unitLength = 1.0;
    f.scene.transferFunction = TransferFunction(d);
    f.scene.volumeShading.enabled = true;
    f.scene.lighting.lights = {{normalize(Vec3{1, 2, 3}), {1, 1, 1}}};
    f.surfaces.addObject(sphereMesh(centre + Vec3{3.0, -2.0, 1.0}, 2.5, 10, 14),
                         flatMaterial({0.9f, 0.6f, 0.3f}, false), true, "sphere");
    f.settings.width = 32;
    f.settings.height = 24;
    f.settings.step = 0.7;
    f.finish();
    RenderSettings walk = f.settings;
    walk.brickRuns = false;
    const RayIntegrator withRuns(f.scene, f.settings), withWalk(f.scene, walk);
    CameraDesc outside;
    outside.position = centre + Vec3{-30.0, 21.0, 35.0};
    outside.lookAt = centre;
    outside.fovYDegrees = 50;
    CameraDesc inside = outside;
    inside.position = centre + Vec3{-4.0, 3.0, 2.0};
    inside.fovYDegrees = 90;
    for (const CameraDesc& cam : {outside, inside}) {
      EXPECT_TRUE(bitIdentical(renderImage(f.scene, cam, f.settings), renderImage(f.scene, cam, walk)))
          << "shift " << shift;
      const Camera camera(cam, f.settings.width, f.settings.height);
      RayScratch a, b;
      for (int y = 0; y < f.settings.height; y += 2)
        for (int x = 0; x < f.settings.width; x += 2) {
          Vec3 o, dir;
          camera.ray(x + 0.5, y + 0.5, o, dir);
          withRuns.trace(o, dir, 0, a);
          withWalk.trace(o, dir, 0, b);
        }
      EXPECT_EQ(a.cellsVisited, b.cellsVisited) << "shift " << shift;
      EXPECT_EQ(b.emptyBricksInRuns, 0u);
      inRuns += a.emptyBricksInRuns;
    }
    // Along (1, 1, 0) and (1, 1, 1) from voxel-centre offsets the ray meets brick edges and
    // corners at tied plane times.
    inRuns += tieRaysMatchTheWalk(withRuns, withWalk, 40, shift, {0.5, 8.0, 20.5}, 0.0f).empty;
  }
  EXPECT_GT(inRuns, 200u);
}

// Cubes of Empty bricks (BrickTable::Brick::reach) crossed in one step by crossEmptyBricks:
// two small blobs in a 160^3-cell lattice leave bricks up to ~10 bricks from anything visible.
// Uniform, 1e6 from the origin and graded (cell widths varying 30x on x), cameras outside and
// inside the empty space, and rays along (1, 1, 0), (1, 1, 1) that meet brick edges and
// corners at tied plane times, inside cubes too: the image the walker gives brick by brick, in
// fewer walk steps.
TEST(Invariants, EmptyCubesAreCrossedInOneStepWithTheImageOfTheWalk) {
  std::uint64_t cubes = 0;
  for (int variant = 0; variant < 4; ++variant) {
    const double shift = variant == 1 ? 1e6 : 0.0;
    SceneFixture f;
    std::vector<double> uniform;
    for (int i = 0; i <= 160; ++i) uniform.push_back(shift + i);
    const std::vector<double> x = variant == 2 ? stretched(0, 160, 160, 30.0) : uniform;
    // Variant 3: also 40 specks of one or two bricks, so a cube that took the wrong brick on
    // the way out would step past one.
    std::vector<Vec3> specks;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(4.0, 156.0);
    for (int i = 0; variant == 3 && i < 40; ++i) specks.push_back({u(rng), u(rng), u(rng)});
    f.setField(Lattice(x, uniform, uniform), [shift, &specks](const Vec3& q) {
      const Vec3 p = q - Vec3{shift, shift, shift};
      const double a = length(p - Vec3{37.0, 52.0, 61.0}) / 9.0,
                   b = length(p - Vec3{118.0, 99.0, 124.0}) / 11.0;
      double v = std::max({0.0, 1.0 - a, 0.8 * (1.0 - b)});
      for (const Vec3& c : specks) v = std::max(v, 1.0 - length(p - c) / 2.5);
      return v;
    });
    TransferFunctionDesc d;
    d.points = {
        {0.0, {0, 0, 1}, 0.0f}, {0.05, {0, 0, 1}, 0.0f}, {0.4, {0, 1, 0}, 0.3f}, {1.0, {1, 0, 0}, 0.7f}};
    f.scene.transferFunction = TransferFunction(d);
    f.scene.volumeShading.enabled = true;
    f.scene.lighting.lights = {{normalize(Vec3{1, 2, 3}), {1, 1, 1}}};
    f.settings.width = variant == 3 ? 64 : 32;
    f.settings.height = variant == 3 ? 48 : 24;
    f.settings.step = 0.7;
    f.finish();
    RenderSettings walk = f.settings, noCubes = f.settings;
    walk.brickRuns = false;
    noCubes.emptyCubes = false;
    const RayIntegrator withRuns(f.scene, f.settings), withWalk(f.scene, walk),
        withoutCubes(f.scene, noCubes);
    const Vec3 centre = Vec3{80.0, 80.0, 80.0} + Vec3{shift, shift, shift};
    CameraDesc outside;
    outside.position = centre + Vec3{-90.0, 60.0, 100.0};
    outside.lookAt = centre;
    outside.fovYDegrees = 60;
    CameraDesc inside = outside;  // in the empty space between the blobs, looking at one
    inside.position = centre + Vec3{-20.0, 15.0, 10.0};
    inside.lookAt = Vec3{118.0, 99.0, 124.0} + Vec3{shift, shift, shift};
    inside.fovYDegrees = 100;
    std::uint64_t stepsWithCubes = 0, stepsWithout = 0;
    for (const CameraDesc& cam : {outside, inside}) {
      const Image runs = renderImage(f.scene, cam, f.settings);
      EXPECT_TRUE(bitIdentical(runs, renderImage(f.scene, cam, walk))) << "variant " << variant;
      EXPECT_TRUE(bitIdentical(runs, renderImage(f.scene, cam, noCubes))) << "variant " << variant;
      EXPECT_GT(coverage(runs), 0.002) << "variant " << variant;  // the blobs are in view
      const Camera camera(cam, f.settings.width, f.settings.height);
      RayScratch a, b, c;
      for (int y = 0; y < f.settings.height; ++y)
        for (int xp = 0; xp < f.settings.width; ++xp) {
          Vec3 o, dir;
          camera.ray(xp + 0.5, y + 0.5, o, dir);
          withRuns.trace(o, dir, 0, a);
          withWalk.trace(o, dir, 0, b);
          withoutCubes.trace(o, dir, 0, c);
        }
      EXPECT_EQ(b.emptyCubes + c.emptyCubes, 0u);
      cubes += a.emptyCubes;
      stepsWithCubes += a.cellsVisited;
      stepsWithout += c.cellsVisited;
    }
    std::printf("[ cubes    ] variant %d: %llu walk steps with cubes, %llu without\n", variant,
                (unsigned long long)stepsWithCubes, (unsigned long long)stepsWithout);
    // Fewer in the graded lattice (its bricks are up to 30 times longer on x at one end) and
    // among the specks.
    const bool open = variant < 2;
    EXPECT_LT(stepsWithCubes * (open ? 4 : 1), stepsWithout * (open ? 3 : 1)) << "variant " << variant;
    if (variant == 2) continue;
    // Tied plane times: from voxel-centre offsets along (1, 1, 0) and (1, 1, 1) (and a ray that
    // crosses faces only), in the empty corner and past a blob.
    for (const Vec3& dir : {Vec3{1, 1, 0}, Vec3{1, 1, 1}, Vec3{-1, 1, 0}, Vec3{1, 0.31, 0.17}})
      for (const double z : {0.5, 60.5, 123.5}) {
        const Vec3 o = Vec3{dir.x < 0 ? 159.5 : 0.5, 0.5, dir.z > 0 ? 0.5 : z} + Vec3{shift, shift, shift};
        RayScratch a, b, c;
        const RayResult ra = withRuns.trace(o, normalize(dir), 0, a),
                        rb = withWalk.trace(o, normalize(dir), 0, b),
                        rc = withoutCubes.trace(o, normalize(dir), 0, c);
        EXPECT_EQ(std::memcmp(&ra.color, &rb.color, sizeof ra.color), 0)
            << dir.x << " " << dir.y << " " << dir.z << " z " << z << " variant " << variant;
        EXPECT_EQ(std::memcmp(&ra.color, &rc.color, sizeof ra.color), 0);
        EXPECT_LE(a.cellsVisited, c.cellsVisited);
        cubes += a.emptyCubes;
      }
  }
  EXPECT_GT(cubes, 500u);
}

// The brick sampler's own skip (VolumeMarch.cpp, marchBrick): at steps of at most half a cell,
// the cells of a visible Full brick whose corners cannot be visible are skipped. A thin
// spherical shell on a dense 32^3-cell grid puts most cells of the bricks it crosses outside
// it. Unshaded, shaded and with an iso contour: the same bits as without skipping. (Sample counts
// do not show this skip, as the brick sampler counts every piece; counting blended pieces only,
// it removed 80 % of them here. The speed-up is measured in docs/benchmarks.md.)
// Between two seamless bricks (every node has data, some sample may be visible) the ray is not
// cut: inside a visible field with no triangles the pieces are those of the step lattice alone,
// one per lattice interval the ray's span in the volume overlaps. A uniform lattice of 8 x 2 x 2
// bricks, rays along x and obliquely through brick faces on every axis, steps that put lattice
// points nowhere near a face, the brick sampler's runs and the walk brick by brick, with and
// without the index (without, every brick is walked cell by cell). Cutting at every brick face
// (the scheme before) adds a piece per face crossed: 7 or more on each ray here. Also rays along
// x lying in brick and cell planes (y = z = 8, and y = 5, z = 11): every variant must give the
// same bits.
TEST(Invariants, SeamlessBricksAreNotCutAtTheirFaces) {
  SceneFixture f;
  std::vector<double> x, yz;
  for (int i = 0; i <= 64; ++i) x.push_back(i);
  for (int i = 0; i <= 16; ++i) yz.push_back(i);
  f.setField(Lattice(x, yz, yz),
             [](const Vec3& p) { return 0.5 + 0.3 * std::sin(0.2 * p.x) * std::cos(0.3 * p.y + 0.1 * p.z); });
  f.setTransfer(0.0, 1.0, {0.2f, 0.4f, 0.9f}, {1, 0.6f, 0.1f}, 0.002f, 0.004f);
  f.scene.volumeShading.enabled = true;
  f.scene.lighting.lights = {{normalize(Vec3{1, 2, 3}), {1, 1, 1}}};
  Material opaque;
  opaque.color = {0.9f, 0.6f, 0.3f};
  // A solid the rays miss: its bricks hold triangles, the others not.
  f.surfaces.addObject(sphereMesh({60.0, 13.0, 13.0}, 1.5, 8, 12), opaque, true, "aside");
  struct Ray {
    Vec3 o, dir;
  };
  const std::vector<Ray> rays = {{{-3.3, 7.9, 3.45}, {1, 0, 0}},
                                 {{-3.3, 7.9, 3.45}, {1, 0.13, 0.07}},
                                 {{-3.3, 7.9, 3.45}, {1, -0.11, 0.17}},
                                 {{-3.3, 8.0, 8.0}, {1, 0, 0}},
                                 {{-3.3, 5.0, 11.0}, {1, 0, 0}}};
  const std::vector<double> steps = {1.0, 0.37, 2.9};
  std::vector<Rgba> first(rays.size() * steps.size());
  bool firstVariant = true;
  for (const IndexBuilder builder : {IndexBuilder::Exact, IndexBuilder::None}) {
    f.finish(builder);
    for (const bool runs : {true, false}) {
      RenderSettings settings = f.settings;
      settings.brickRuns = runs;
      for (std::size_t si = 0; si < steps.size(); ++si) {
        const double step = steps[si];
        settings.step = step;
        const RayIntegrator integrator(f.scene, settings);
        for (std::size_t ri = 0; ri < rays.size(); ++ri) {
          const Vec3 o = rays[ri].o, dir = rays[ri].dir, d = normalize(dir);
          // The span in the volume box [0, 64] x [0, 16]^2, and the lattice intervals it overlaps.
          double t0 = 0, t1 = 1e300;
          const double lo[3] = {0, 0, 0}, hi[3] = {64, 16, 16};
          for (std::size_t a = 0; a < 3; ++a) {
            if (d[a] == 0) continue;
            double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
            if (ta > tb) std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
          }
          ASSERT_LT(t0, t1);
          std::uint64_t pieces = 0;
          for (double k = std::floor(t0 / step); k * step < t1; k += 1) pieces += (k + 1) * step > t0 ? 1 : 0;
          RayScratch scratch;
          const RayResult r = integrator.trace(o, d, 0, scratch);
          EXPECT_GT(r.color.a, 0.05f);
          EXPECT_LT(r.color.a, 0.99f);  // not terminated early: every piece is taken
          EXPECT_EQ(scratch.samples, pieces)
              << "step " << step << " dir " << dir.x << " " << dir.y << " " << dir.z << " runs " << runs
              << " index " << (builder == IndexBuilder::Exact ? "exact" : "none");
          Rgba& ref = first[si * rays.size() + ri];
          if (firstVariant) ref = r.color;
          EXPECT_EQ(std::memcmp(&ref, &r.color, sizeof ref), 0)
              << "ray " << ri << " step " << step << " runs " << runs << " index "
              << (builder == IndexBuilder::Exact ? "exact" : "none");
        }
      }
      firstVariant = false;
    }
  }
}

TEST(Invariants, TheBrickSamplerSkipsInvisibleCellsOfVisibleBricksExactly) {
  for (int variant = 0; variant < 3; ++variant) {
    SceneFixture f;
    std::vector<double> c;
    for (int i = 0; i <= 32; ++i) c.push_back(0.125 * i);
    f.setField(Lattice(c, c, c), [](const Vec3& p) {
      const double r = length(p - Vec3{2, 2, 2});
      return std::exp(-std::pow((r - 1.3) / 0.15, 2));
    });
    TransferFunctionDesc d;
    d.points = {{0.0, {0, 0, 1}, 0.0f}, {0.3, {0, 0, 1}, 0.0f}, {1.0, {1, 0.5, 0}, 0.6f}};
    if (variant == 2) d.isoContours = {{0.8, {1, 1, 0}, 0.7f, 0.05}};
    d.unitLength = 0.125;
    f.scene.transferFunction = TransferFunction(d);
    f.scene.volumeShading.enabled = variant >= 1;
    f.scene.lighting.lights = {{normalize(Vec3{1, 2, 3}), {1, 1, 1}}};
    f.settings.width = 40;
    f.settings.height = 30;
    f.finish(IndexBuilder::Exact);
    CameraDesc cam;
    cam.position = {-1, -1.5, 4};
    cam.lookAt = {2, 2, 2};
    cam.up = {0, 0, 1};
    cam.fovYDegrees = 40;
    // Four pieces a cell, one, and one every other cell: the cells are skipped by the bits of
    // BrickNodes::visibleCells where the sampler has them (shaded: from the node cache), by
    // the corner test at the first step otherwise.
    for (const double step : {0.125 / 4, 0.125, 0.25}) {
      f.settings.step = step;
      RenderStats all, skipped;
      f.settings.skipEmpty = false;
      const Image full = renderImage(f.scene, cam, f.settings, &all);
      f.settings.skipEmpty = true;
      const Image skip = renderImage(f.scene, cam, f.settings, &skipped);
      EXPECT_GT(coverage(full), 0.2) << "variant " << variant;
      EXPECT_TRUE(bitIdentical(full, skip)) << "variant " << variant << " step " << step;
    }
  }
}

}  // namespace
}  // namespace voxsurf::test
