// Hard case 8, "tested once": a triangle the index lists in many of the cells a ray walks is
// tested against that ray once (the per-ray mailbox of RayScratch), also across the mailbox
// stamp's wrap, and the ray still hits it. Rays run nearly in the plane of a large tilted
// triangle, so that dozens of the cells they visit list it.
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>

#include "TestScene.h"

namespace voxsurf::test {
namespace {

const Vec3 kV0{0.1, 0.1, 0.5}, kV1{3.9, 0.2, 1.0}, kV2{0.3, 3.9, 1.5};

TriangleMesh tiltedTriangle() {
  TriangleMesh m;
  m.name = "tilted";
  m.positions = {kV0, kV1, kV2};
  m.triangles = {{0, 1, 2}};
  setFlatNormals(m);
  m.closed = false;
  return m;
}

// The distinct index cells listing a triangle that points of the ray o + d t, t in [0, 10],
// lie in (sampled every 1e-3: the ray's cells that hold the triangle, or nearly all of them).
std::size_t listingCellsAlong(const SceneFixture& f, const Vec3& o, const Vec3& d) {
  const Lattice& L = f.accel.grid.lattice;
  std::set<std::size_t> cells;
  for (double t = 0; t <= 10; t += 1e-3) {
    const Vec3 p = o + d * t;
    CellIndex c{};
    bool in = true;
    for (int a = 0; a < 3; ++a) {
      c[std::size_t(a)] = L.locate(a, p[std::size_t(a)]);
      in &= c[std::size_t(a)] >= 0 && c[std::size_t(a)] < L.cellCount(a);
    }
    if (in && !f.accel.index.trianglesIn(L.cellId(c)).empty()) cells.insert(L.cellId(c));
  }
  return cells.size();
}

TEST(Mailbox, ATriangleListedInManyCellsIsTestedOncePerRay) {
  SceneFixture f;
  f.setField(Lattice(stretched(0, 4, 16, 1.0), stretched(0, 4, 16, 3.0), stretched(0, 4, 16, 1.0)),
             [](const Vec3&) { return 0.5; });
  f.setTransfer(0.0, 1.0, {1, 1, 1}, {1, 1, 1}, 0.0f, 0.0f);
  f.surfaces.addObject(tiltedTriangle(), flatMaterial({1.0f, 1.0f, 1.0f}, true, 0.5f), false, "tilted");
  f.finish();
  const Vec3 n = normalize(cross(kV1 - kV0, kV2 - kV0));
  const Vec3 centroid = (kV0 + kV1 + kV2) * (1.0 / 3.0);
  RayIntegrator integ(f.scene, f.settings);
  RayScratch scratch;
  int rays = 0;
  for (const std::uint32_t stampBefore : {0u, 0xFFFFFFFDu}) {
    scratch.prepare(1, 1, f.scene.volume);
    scratch.stamp = stampBefore;  // the second pass wraps the stamp to 0 on its third ray
    for (int k = 0; k < 8; ++k) {
      // In-plane directions around the centroid; the ray crosses the plane at a grazing angle
      // (a rise of 0.02 per unit), from below to above, at the centroid.
      const double phi = 0.785398 * k;
      const Vec3 u = normalize((kV1 - kV0) * std::cos(phi) + (kV2 - kV0) * std::sin(phi));
      const Vec3 d = normalize(u + n * 0.02);
      const Vec3 o = centroid - d * 3.0;
      const std::uint64_t before = scratch.triangleTests;
      const RayResult r = integ.trace(o, d, 0.0, scratch);
      const std::string what =
          "ray " + std::to_string(rays++) + " (stamp " + std::to_string(scratch.stamp) + ")";
      EXPECT_EQ(scratch.triangleTests - before, 1u) << what;
      EXPECT_NEAR(r.color.a, 0.5, 1e-6) << what << ": the one hit composited";
      EXPECT_GE(listingCellsAlong(f, o, d), 10u) << what << ": the ray must visit many cells listing it";
    }
  }
  EXPECT_LT(scratch.stamp, 8u) << "the stamp wrapped";
}

}  // namespace
}  // namespace voxsurf::test
