// A volume whose lattice lives in its own space under a rotated, scaled, mirrored affine map
// (as an OpenVDB grid's index space does): rays, triangles and samples are handled in volume
// space, t stays a world distance.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "TestScene.h"
#include "render/VolumeFootprint.h"

namespace voxsurf::test {
namespace {

// Wraps a ScalarField defined in volume space with a non-identity world -> volume map.
class MappedField : public Volume {
 public:
  MappedField(const ScalarField& f, const Affine3& worldToVolume) : m_f(f), m_map(worldToVolume) {
    // Gradients: world gradient = A^T (volume gradient).
  }
  const Lattice& lattice() const override { return m_f.lattice(); }
  const Affine3& worldToVolume() const override { return m_map; }
  std::unique_ptr<VolumeAccessor> makeAccessor() const override { return nullptr; }
  bool loadCell(const CellIndex& c, CellData& out, VolumeAccessor* a) const override {
    const bool ok = m_f.loadCell(c, out, a);
    for (auto& g : out.gradient) g = Vec3f(m_map.linearTransposed(Vec3(g)));
    return ok;
  }
  float valueAt(const Vec3& p, VolumeAccessor* a) const override { return m_f.valueAt(p, a); }
  const std::string& name() const override { return m_f.name(); }

 private:
  const ScalarField& m_f;
  Affine3 m_map;
};

Affine3 rotationScaleMirror() {
  // world -> volume: rotate 30 degrees about z, 20 about x, scale (2, 0.5, 1.5), mirror y, shift.
  const double a = std::numbers::pi / 6, b = std::numbers::pi / 9;
  const double Rz[3][3] = {{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}};
  const double Rx[3][3] = {{1, 0, 0}, {0, std::cos(b), -std::sin(b)}, {0, std::sin(b), std::cos(b)}};
  const double S[3] = {2.0, -0.5, 1.5};
  Affine3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double v = 0;
      for (int k = 0; k < 3; ++k) v += Rx[i][k] * Rz[k][j];
      m.a[i][j] = S[i] * v;
    }
  m.b = {3.0, -1.0, 0.5};
  return m;
}

TEST(TransformedVolume, ConstantFieldInARotatedMirroredBoxMatchesBeerLambert) {
  const double sigma = -std::log(1 - 0.3);
  const ScalarField field(Lattice(stretched(0, 4, 7, 5.0), stretched(0, 3, 5, 0.3), stretched(0, 2, 4, 2.0)),
                          std::vector<float>(8 * 6 * 5, 0.5f));
  const Affine3 map = rotationScaleMirror();
  ASSERT_LT(map.determinant(), 0) << "the map mirrors";
  const MappedField volume(field, map);
  SceneFixture f;
  f.setTransfer(0.0, 1.0, {1, 1, 1}, {1, 1, 1}, 0.3f, 0.3f);
  // A transparent solid cube in WORLD coordinates; the volume is hidden inside it.
  const Affine3 inv = map.inverse();
  const Vec3 centreWorld = inv.apply({2.0, 1.5, 1.0});
  const Vec3 h{0.3, 0.3, 0.3};
  f.surfaces.addObject(boxMesh(centreWorld - h, centreWorld + h), flatMaterial({1, 0, 0}, true, 1.0f), true,
                       "cube", map);
  f.scene.volume = &volume;
  f.scene.surfaces = &f.surfaces;
  f.accel = SurfaceAccel::build(&field.lattice(), f.surfaces, IndexBuilder::Exact);
  f.scene.accel = &f.accel;
  RayIntegrator integ(f.scene, f.settings);
  RayScratch scratch;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  int through = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 o = centreWorld + Vec3{4 * u(rng), 4 * u(rng), 4 * u(rng)};
    const Vec3 d = normalize(centreWorld + Vec3{0.4 * u(rng), 0.4 * u(rng), 0.4 * u(rng)} - o);
    // Chord through the volume's box: clip in volume space (t is shared).
    const Vec3 ov = map.apply(o), dv = map.linear(d);
    const double Lbox = chord({0, 0, 0}, {4, 3, 2}, ov, dv);
    const double Lcube = chord(centreWorld - h, centreWorld + h, o, d);
    through += Lcube > 0;
    const RayResult r = integ.trace(o, d, 0, scratch);
    ASSERT_NEAR(r.color.a, 1 - std::exp(-sigma * (Lbox - Lcube)), 3e-6) << i;
  }
  EXPECT_GT(through, 1000);
}

// The error estimate's footprint (render/VolumeFootprint.h) of a mapped volume: the visible
// bricks' box is projected through the map, so every pixel whose value changes with the step
// lies inside it, and it is a small part of the image.
TEST(TransformedVolume, FootprintHoldsEveryPixelWhoseValueDependsOnTheStep) {
  const Lattice lattice(stretched(0, 4, 33, 4.0), stretched(0, 3, 25, 0.3), stretched(0, 2, 17, 2.0));
  std::vector<float> v;
  for (int k = 0; k < lattice.nodeCount(2); ++k)
    for (int j = 0; j < lattice.nodeCount(1); ++j)
      for (int i = 0; i < lattice.nodeCount(0); ++i) {
        const Vec3 p{lattice.coord(0, i), lattice.coord(1, j), lattice.coord(2, k)};
        v.push_back(float(std::max(0.0, 1.0 - length(p - Vec3{3.3, 0.6, 1.5}) / 0.45)));
      }
  const ScalarField field(lattice, std::move(v));
  const Affine3 map = rotationScaleMirror();
  const MappedField volume(field, map);
  SceneFixture f;
  f.setTransfer(0.0, 1.0, {1, 0.8f, 0.5f}, {0.5f, 0.8f, 1}, 0.0f, 0.9f, 0.3);
  f.scene.volume = &volume;
  f.scene.surfaces = &f.surfaces;
  f.accel = SurfaceAccel::build(&field.lattice(), f.surfaces, IndexBuilder::Exact);
  f.scene.accel = &f.accel;
  f.scene.bricks = makeBrickTable(f.scene, f.settings);
  ASSERT_TRUE(f.scene.bricks);
  const Vec3 centre = map.inverse().apply({2.0, 1.5, 1.0});
  CameraDesc cam;
  cam.position = centre + Vec3{-7, -9, 5};
  cam.lookAt = centre;
  cam.fovYDegrees = 35;
  const int W = 96, H = 72;
  const Footprint fp = volumeFootprint(f.scene, Camera(cam, W, H), W, H);
  ASSERT_FALSE(fp.empty());
  EXPECT_LT(fp.area(), 0.5 * W * H);
  const std::vector<PixelXY> changed = stepDependentPixels(f.scene, cam, f.settings, W, H, 0.04, 0.04 * 0.41);
  for (const PixelXY& p : changed) EXPECT_TRUE(fp.contains(p.x, p.y)) << p.x << "," << p.y;
  EXPECT_GT(changed.size(), 10u);
}

}  // namespace
}  // namespace voxsurf::test
