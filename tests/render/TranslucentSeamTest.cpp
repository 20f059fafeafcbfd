// Hard case 2 at the image level: a translucent closed mesh seen along rays aimed exactly at its
// vertices and edges. A watertight test hits at least one of the triangles that share the point
// and the hit history merges the duplicates, so such a ray composites the surface exactly once
// where it enters and once where it leaves: no bright seam (counted twice) and no dark one
// (missed). Each layer has the constant alpha a = 1 - kt (kt0 = kt1), so the count is read off the
// ray's alpha: 1 - (1 - a)^n. A ray that only touches the mesh (through a silhouette vertex or
// edge, or lying in a face) meets both facings in one cluster: an enter/exit pair, shaded once
// and leaving the inside state as it was (HitHistory.h), or no hit at all: 0 or 1 layer, and 2
// where rounding puts the two in separate clusters, never more.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "TestScene.h"

namespace voxsurf::test {
namespace {

constexpr float kKt = 0.6f;  // transmittance of one layer: a = 0.4
constexpr double kLayer = 1.0 - kKt;

double alphaOf(int layers) { return 1.0 - std::pow(1.0 - kLayer, layers); }

// The points rays are aimed at: every vertex, and the points at 1/2 and 1/3 along every edge.
std::vector<Vec3> verticesAndEdgePoints(const TriangleMesh& m) {
  std::vector<Vec3> out(m.positions.begin(), m.positions.end());
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) {
      const Vec3 a = m.positions[t[std::size_t(e)]], b = m.positions[t[std::size_t((e + 1) % 3)]];
      out.push_back(a + (b - a) * 0.5);
      out.push_back(a + (b - a) * (1.0 / 3.0));
    }
  return out;
}

// `mesh` (convex, closed, around the origin) as a translucent solid, alone (the index over a
// lattice fitted to it) or in a volume of no opacity whose lattice planes pass through the
// origin and the box's faces (cell faces through vertices and edges).
SceneFixture translucentSolid(const TriangleMesh& mesh, bool withVolume) {
  SceneFixture f;
  if (withVolume) {
    f.setField(Lattice(stretched(-2, 2, 4, 1.0), stretched(-2, 2, 8, 1.0), stretched(-2, 2, 4, 1.0)),
               [](const Vec3&) { return 0.5; });
    f.setTransfer(0.0, 1.0, {1, 1, 1}, {1, 1, 1}, 0.0f, 0.0f);
  }
  f.surfaces.addObject(mesh, flatMaterial({1.0f, 0.5f, 0.25f}, true, kKt), true, mesh.name);
  f.finish();
  return f;
}

void expectLayers(const SceneFixture& f, const Vec3& o, const Vec3& d, int layers, const std::string& what) {
  const RayResult r = f.trace(o, d);
  const double a = alphaOf(layers);
  EXPECT_NEAR(r.color.a, a, 1e-6) << what << ": " << layers << " layer(s) expected";
  EXPECT_NEAR(r.color.r, a, 1e-6) << what;  // colour 1 * alpha per layer
  EXPECT_NEAR(r.color.g, 0.5 * a, 1e-6) << what;
}

// A touch: 0, 1 or 2 whole layers (never a fraction of one, never 3).
void expectAtMostTwoLayers(const RayResult& r, const std::string& what) {
  bool whole = false;
  for (int n = 0; n <= 2; ++n) whole |= std::abs(r.color.a - alphaOf(n)) < 1e-6;
  EXPECT_TRUE(whole) << what << ": alpha " << r.color.a;
}

TEST(TranslucentSeams, RaysThroughVerticesAndEdgesCompositeEachSurfaceOnce) {
  const std::vector<TriangleMesh> meshes = {boxMesh({-1, -1, -1}, {1, 1, 1}),
                                            sphereMesh({0, 0, 0}, 1.0, 8, 12)};
  for (const TriangleMesh& mesh : meshes)
    for (const bool withVolume : {false, true}) {
      const SceneFixture f = translucentSolid(mesh, withVolume);
      const std::string scene = mesh.name + (withVolume ? " in a volume" : " alone");
      int aimed = 0;
      for (const Vec3& p : verticesAndEdgePoints(mesh)) {
        // Through p and the centre: from outside, in at p and out on the far side (2 layers);
        // from the centre, out at p (1 layer); from outside the far side, in there and out at p.
        const Vec3 out = normalize(p);
        expectLayers(f, out * 4.0, out * -1.0, 2,
                     scene + ", from outside in through " + std::to_string(aimed));
        expectLayers(f, {0, 0, 0}, out, 1, scene + ", from the centre out through " + std::to_string(aimed));
        expectLayers(f, out * -4.0, out, 2, scene + ", from outside out through " + std::to_string(aimed));
        // Along a skew direction through p from outside, not through the centre: 2 layers where
        // it passes through the inside, at most 2 where it only touches the mesh at p.
        const Vec3 skew = normalize(Vec3{0.3, -0.7, 0.65});
        expectAtMostTwoLayers(f.trace(p - skew * 4.0, skew),
                              scene + ", skew ray through " + std::to_string(aimed));
        ++aimed;
        if (HasFailure()) return;
      }
      // Axis-parallel rays in the box's face planes and along its edges (x, y on -1, -0.5, ... 1):
      // inside, through the faces' diagonals too, exactly 2 layers; on the box's boundary a
      // touch (above).
      if (mesh.name != "box") continue;
      for (int i = -2; i <= 2; ++i)
        for (int j = -2; j <= 2; ++j) {
          const double x = 0.5 * i, y = 0.5 * j;
          const std::string what =
              scene + ", along z at (" + std::to_string(x) + ", " + std::to_string(y) + ")";
          if (std::abs(i) < 2 && std::abs(j) < 2)
            expectLayers(f, {x, y, -4}, {0, 0, 1}, 2, what);
          else
            expectAtMostTwoLayers(f.trace({x, y, -4}, {0, 0, 1}), what);
        }
    }
}

}  // namespace
}  // namespace voxsurf::test
