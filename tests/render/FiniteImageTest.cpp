// Issue 9, "bad input never hurts", for valid scenes: every pixel has finite RGB and A in
// [0, 1]. A regression scene for the denormal-field case, then a randomised property test over
// valid scenes built from the hard cases (opacity exactly 0 / 1 / just outside [0, 1] in the
// table, iso contours on flat and zero data, zero gradients with shading on, translucent and
// colour-mapped surfaces, the camera inside a solid or the volume). Seeds are fixed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "TestScene.h"

namespace voxsurf::test {
namespace {

/// "" when every pixel is finite with 0 <= A <= 1 and RGB >= 0 (all inputs are non-negative)
/// and no depth is NaN; else the first offending pixel.
std::string badPixel(const Image& img) {
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgba& p = img.at(x, y);
      const bool ok = std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b) && p.r >= 0 &&
                      p.g >= 0 && p.b >= 0 && p.a >= 0 && p.a <= 1 &&
                      !std::isnan(img.depth[std::size_t(y * img.width + x)]);
      if (!ok) {
        std::ostringstream s;
        s << "pixel " << x << "," << y << ": " << p.r << " " << p.g << " " << p.b << " " << p.a;
        return s.str();
      }
    }
  return {};
}

TEST(FiniteImage, DenormalFieldWithAnIsoContourGivesFinitePixels) {
  // The booth scene of issue 9 in miniature: a field that decays into float denormals, the
  // table 0 -> 0.3, an iso contour of opacity 0, volume shading on. It gave RGB = inf, A = 0.
  for (const bool shading : {true, false}) {
    SceneFixture f;
    f.setField(Lattice(stretched(0, 2, 8, 1), stretched(0, 2, 8, 1), stretched(0, 2, 8, 1)),
               [](const Vec3& p) { return std::exp(-40.0 * dot(p, p)) * 0.9 + 1e-44 * (1 + p.x); });
    TransferFunctionDesc d;
    d.points = {{0.0, {1, 1, 1}, 0.0f}, {1.0, {1, 1, 1}, 0.3f}};
    d.isoContours = {{0.4, {1, 1, 1}, 0.0f, 1.0}};
    f.scene.transferFunction = TransferFunction(d);
    f.scene.volumeShading.enabled = shading;
    f.scene.lighting.lights.push_back({normalize(Vec3{1, -1, 2}), {1, 1, 1}});
    f.settings.width = 48;
    f.settings.height = 32;
    f.finish();
    CameraDesc cam;
    cam.position = {-1.0, -2.5, 3.0};
    cam.lookAt = {1.0, 1.0, 1.0};
    const Image img = renderImage(f.scene, cam, f.settings);
    EXPECT_EQ(badPixel(img), "") << "shading " << shading;
  }
}

// --- randomised valid scenes -------------------------------------------------------------------

struct Random {
  std::mt19937 rng;
  explicit Random(unsigned seed) : rng(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  int pick(int n) { return int(rng() % unsigned(n)); }
  bool coin() { return pick(2) == 0; }
  Rgb color() { return {float(uniform(0, 1)), float(uniform(0, 1)), float(uniform(0, 1))}; }
  template <typename T>
  T of(std::initializer_list<T> values) {
    return values.begin()[pick(int(values.size()))];
  }
};

/// The field kinds of the hard-case catalogue over the box [0, 2]^3.
std::function<double(const Vec3&)> fieldOfKind(int kind, Random& r) {
  const double c = r.uniform(0, 1);
  switch (kind) {
    case 0:
      return [](const Vec3&) { return 0.0; };  // zero field
    case 1:
      return [c](const Vec3&) { return c; };  // flat
    case 2:
      return [](const Vec3& p) { return std::floor(p.x * 2) / 2; };  // plateaus
    case 3:
      return [](const Vec3& p) { return (p.x + p.y) / 4; };  // linear
    case 4:
      return [](const Vec3& p) { return 1e-44 * (1 + p.x + p.y * p.z); };  // denormals
    case 5:
      return [](const Vec3& p) { return std::exp(-30.0 * dot(p - Vec3{1, 1, 1}, p - Vec3{1, 1, 1})); };
    case 6:
      return [](const Vec3& p) { return p.x < 1 ? 0.5 : 0.25; };  // exactly an iso value
    default:
      return [](const Vec3& p) {  // huge values and missing data
        if (p.x == 0 && p.y > 1) return std::nan("");
        return p.z > 1 ? 1e30 : -1e30;
      };
  }
}

float tableOpacity(Random& r) {
  return r.of<float>({0.0f, 1.0f, 0.3f, 1.0001f, -0.0001f, float(r.uniform(0, 1))});
}

Material randomMaterial(Random& r) {
  Material m;
  m.color = r.color();
  m.ambient = float(r.uniform(0, 1));
  m.diffuse = float(r.uniform(0, 1));
  m.specular = float(r.uniform(0, 1));
  m.shininess = r.of<float>({0.0f, 20.0f, 1000.0f});
  m.translucent = r.coin();
  m.kt0 = r.of<float>({0.0f, 1.0f, float(r.uniform(0, 1))});
  m.kt1 = r.of<float>({0.0f, 1.0f, float(r.uniform(0, 1))});
  m.ktPower = r.of<float>({0.5f, 2.0f, 50.0f});
  m.colorMapped = r.coin();
  return m;
}

/// A valid scene and camera from `seed`; `what` describes it for failure messages.
Image renderRandomScene(unsigned seed, std::string& what) {
  Random r(seed);
  SceneFixture f;
  std::ostringstream w;
  const int kind = r.pick(8);
  const int nodes = 3 + r.pick(5);
  f.setField(Lattice(stretched(0, 2, nodes, r.of<double>({1.0, 10.0})), stretched(0, 2, nodes + 1, 1.0),
                     stretched(0, 2, nodes, r.of<double>({1.0, 0.1}))),
             fieldOfKind(kind, r));
  TransferFunctionDesc d;
  const int points = 1 + r.pick(4);
  double v = r.of<double>({0.0, -1.0, 1e-45});
  for (int i = 0; i < points; ++i) {
    d.points.push_back({v, r.color(), tableOpacity(r)});
    v += r.of<double>({1e-3, 0.25, 1.0});
  }
  for (int i = r.pick(3); i > 0; --i)
    d.isoContours.push_back({r.of<double>({0.5, 0.25, 0.0, r.uniform(0, 1)}), r.color(),
                             r.of<float>({0.0f, 1.0f, float(r.uniform(0, 1))}),
                             r.of<double>({1e-3, 0.1, 10.0})});
  d.unitLength = r.of<double>({1.0, 0.01, 100.0});
  d.tableSize = r.of<int>({2, 16, 1024});
  f.scene.transferFunction = TransferFunction(d);
  VolumeShading& vs = f.scene.volumeShading;
  vs.enabled = r.coin();
  vs.emission = float(r.uniform(0, 1));
  vs.specular = float(r.uniform(0, 1));
  vs.shininess = r.of<float>({0.0f, 20.0f, 1000.0f});
  for (int i = r.pick(3); i > 0; --i)
    f.scene.lighting.lights.push_back(
        {normalize(Vec3{r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)}), r.color()});
  f.scene.lighting.headlight = r.coin();
  if (r.coin()) {
    f.scene.lighting.depthCueK1 = r.of<double>({0.0, 0.5});
    f.scene.lighting.depthCueK2 = r.of<double>({1.0, 2.0});
  }
  const int solids = r.pick(4);
  for (int i = 0; i < solids; ++i) {
    const int shape = r.pick(3);
    const Material m = randomMaterial(r);
    if (shape == 0) f.surfaces.addObject(boxMesh({0.5, 0.5, 0.5}, {1.5, 1.5, 1.5}), m, true, "box");
    if (shape == 1) f.surfaces.addObject(sphereMesh({1, 1, 1}, 0.6, 8, 12), m, true, "sphere");
    if (shape == 2) f.surfaces.addObject(sheetX(r.uniform(0, 2), -0.5, 2.5, -0.5, 2.5), m, false, "sheet");
  }
  f.settings.width = 20;
  f.settings.height = 14;
  f.settings.step = r.of<double>({0.0, 0.02, 0.5, 3.0});
  f.settings.terminationOpacity = r.of<float>({0.999f, 1.0f});
  f.settings.showVolumeInside = r.coin();
  f.settings.skipEmpty = r.coin();
  f.finish();
  if (r.coin()) f.scene.activeCells = ActiveCells(*f.field, f.scene.transferFunction);
  CameraDesc cam;
  const int where = r.pick(4);
  if (where == 0) cam.position = {-1.5, -2.0, 2.5};                                    // outside
  if (where == 1) cam.position = {r.uniform(0, 2), r.uniform(0, 2), r.uniform(0, 2)};  // in the volume
  if (where == 2) cam.position = {1.0, 1.0, 1.0};                                      // in the solids
  if (where == 3) cam.position = {f.field->lattice().coord(0, 1), 1.0, 0.3};           // on a grid plane
  cam.lookAt = cam.position + Vec3{r.uniform(-1, 1), r.uniform(0.2, 1), r.uniform(-1, 1)};
  if (where == 0) cam.lookAt = {1, 1, 1};
  cam.nearClip = r.of<double>({0.0, 0.0, 0.3});
  w << "seed " << seed << ": field kind " << kind << ", " << points << " point(s), " << d.isoContours.size()
    << " iso, shading " << vs.enabled << ", " << solids << " surface(s), camera " << where << ", step "
    << f.settings.step;
  what = w.str();
  return renderImage(f.scene, cam, f.settings);
}

TEST(FiniteImage, RandomValidScenesGiveFinitePixelsWithAlphaInZeroOne) {
  int failures = 0;
  for (unsigned seed = 1; seed <= 1000; ++seed) {
    std::string what;
    const Image img = renderRandomScene(seed, what);
    const std::string bad = badPixel(img);
    if (!bad.empty() && ++failures <= 10) ADD_FAILURE() << what << ": " << bad;
  }
  EXPECT_EQ(failures, 0);
}

}  // namespace
}  // namespace voxsurf::test
