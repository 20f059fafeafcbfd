// Scene files parsed into the runtime structs: every key round-trips, defaults, paths.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "scene/AnimationTestScenes.h"
#include "scene/SceneLoader.h"
#include "field/ScalarField.h"
#include "scene/VolumeFile.h"
#include "scene/SceneTestFiles.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;
using test::testDir;

// Every key the loader knows appears here with a non-default value where it has one
// (FullSceneUsesEveryKnownKey checks the coverage).
const char* const kFullScene = R"(volume:
  file: data/booth.vtk
  array: dust
  cell_data: constant
transfer_function:
  unit_length: 2.5
  table_size: 256
  points:
    - {value: 0.0, color: [0, 0, 1], opacity: 0.0}
    - {value: 0.5, color: 0.25, opacity: 0.5}
    - {value: 7.0, color: [1, 0.5, 0], opacity: 1}
  iso_contours:
    - {value: 3.5, color: [1, 1, 0], opacity: 0.8, thickness: 0.05}
volume_shading: {enabled: false, emission: 0.4, diffuse: 0.6, specular: 0.1, shininess: 12}
materials:
  steel: {color: [0.7, 0.7, 0.75], ambient: 0.15, diffuse: 0.65, specular: 0.35, shininess: 30,
          translucent: true, kt0: 0.6, kt1: 0.05, kt_power: 3, color_mapped: true}
meshes:
  - file: tetra.obj
    name: table
    material: steel
    solid: sheet
    crease_angle: 45
    transform: {scale: [2, 3, 4], rotate_degrees: [0, 0, 90], translate: [10, 20, 30]}
lighting:
  lights:
    - {direction: [0, 0, -2], intensity: 0.5}
    - {direction: [3, 0, 0], intensity: [0.1, 0.2, 0.3]}
  headlight: {intensity: [0.4, 0.5, 0.6]}
  depth_cue: {k1: 0.5, k2: 0.25}
camera:
  projection: orthographic
  position: [1, -10, 2]
  look_at: [1, 0, 2]
  up: [0, 0, 1]
  fov_y: 55
  ortho_height: 4.5
  near: 0.125
image: {width: 320, height: 200, background: [0.1, 0.2, 0.3]}
render:
  step: 0.05
  show_volume_inside: true
  termination_opacity: 0.95
  tile_size: 8
  index: minmax
  threads: 3
  sampling: cell_pieces
  max_samples: 2.5e9
  error_estimate: false
  target_error: 0.001
  error_metric: max
  step_choice: frame
  sample_budget: 64
output:
  exr: renders/full.exr
  pixel_type: float
  compression: piz
  depth: false
  png: renders/full.png
)";

/// The look keys that cannot share kFullScene (a colour map excludes point colours): presets of
/// every kind (the shipped ones), a colour map with its range, the preview's legend and burn-in.
const char* const kLookScene = R"(volume: {file: data/booth.vtk}
transfer_function: {preset: dust_viridis, colormap: plasma, range: [0, 7]}
camera: {position: [1, -10, 2], look_at: [1, 0, 2]}
stereo: {preset: booth_rig}
render: {preset: draft}
output:
  png: out/look.png
  legend: {title: dust, units: mg/m3, ticks: 3}
  burn_in: {frame: true, time: true}
)";

void expectRgb(const Rgb& c, float r, float g, float b) {
  EXPECT_FLOAT_EQ(c.r, r);
  EXPECT_FLOAT_EQ(c.g, g);
  EXPECT_FLOAT_EQ(c.b, b);
}

void expectVec(const Vec3& v, double x, double y, double z) {
  EXPECT_NEAR(v.x, x, 1e-12);
  EXPECT_NEAR(v.y, y, 1e-12);
  EXPECT_NEAR(v.z, z, 1e-12);
}

/// Generic key paths of a YAML tree, spelt as knownSceneKeys() spells them.
void collectKeys(const YAML::Node& node, const std::string& prefix, std::set<std::string>& out) {
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (prefix == "materials") {  // user-chosen names, not keys
        collectKeys(it->second, "materials.<name>", out);
        continue;
      }
      const std::string path = prefix.empty() ? it->first.Scalar() : prefix + "." + it->first.Scalar();
      out.insert(path);
      collectKeys(it->second, path, out);
    }
  } else if (node.IsSequence()) {
    for (const YAML::Node& item : node) collectKeys(item, prefix + "[]", out);
  }
}

TEST(SceneLoader, FullSceneUsesEveryKnownKey) {
  // Alternatives (volume.file | sequence | pvd, camera.path | orbit, ...) cannot share one scene:
  // the animation test scenes cover the others.
  std::set<std::string> used;
  collectKeys(YAML::Load(kFullScene), "", used);
  collectKeys(YAML::Load(kLookScene), "", used);
  for (const char* scene : test::kAnimationScenes) collectKeys(YAML::Load(scene), "", used);
  const std::vector<std::string> known = knownSceneKeys();
  EXPECT_EQ(used, std::set<std::string>(known.begin(), known.end()));
}

TEST(SceneLoader, LookSceneRoundTripsEveryValue) {
  const fs::path dir = testDir();
  test::writeTinyVtk(dir / "data/booth.vtk", "dust");
  const Scene s = parseScene(kLookScene, dir, "look.yaml");
  ASSERT_TRUE(s.transferFunction.colormap);
  EXPECT_EQ(s.transferFunction.colormap->name, "plasma");  // the scene's key over the preset's viridis
  EXPECT_EQ(s.transferFunction.colormap->hi, 7);
  EXPECT_EQ(s.transferFunction.unitLength, 0.1);  // from the preset
  EXPECT_EQ(s.animation.stereo->convergence, 2.8);
  EXPECT_EQ(s.settings.width, 160);  // draft: a quarter of the default 640
  EXPECT_EQ(s.output.legend->title, "dust");
  EXPECT_EQ(s.output.legend->units, "mg/m3");
  EXPECT_EQ(s.output.legend->ticks, 3);
  EXPECT_TRUE(s.output.burnInFrame && s.output.burnInTime);
}

TEST(SceneLoader, FullSceneRoundTripsEveryValue) {
  const fs::path dir = testDir();
  test::writeTinyVtk(dir / "data/booth.vtk", "dust");
  test::writeTetraObj(dir / "tetra.obj");
  const Scene s = parseScene(kFullScene, dir, "full.yaml");

  EXPECT_EQ(s.sourceFile, dir / "full.yaml");
  ASSERT_TRUE(s.animation.volume.has_value());
  EXPECT_EQ(s.animation.volume->path, dir / "data/booth.vtk");
  EXPECT_EQ(s.animation.volume->cellData, CellDataMode::Constant);
  EXPECT_TRUE(s.animation.volume->cellDataGiven);
  EXPECT_EQ(s.animation.volume->cellDataLoc.line, 4);
  const auto loaded =
      loadVolumeFile(s.animation.volume->path, s.animation.volume->grid, s.animation.volume->arrayName);
  const auto* volume = dynamic_cast<const ScalarField*>(loaded.get());
  ASSERT_NE(volume, nullptr);
  EXPECT_EQ(volume->name(), "dust");
  EXPECT_EQ(volume->lattice().nodeCount(0), 2);
  EXPECT_FLOAT_EQ(volume->value(1, 1, 1), 7.0f);

  const TransferFunctionDesc& tf = s.transferFunction;
  EXPECT_DOUBLE_EQ(tf.unitLength, 2.5);
  EXPECT_EQ(tf.tableSize, 256);
  ASSERT_EQ(tf.points.size(), 3u);
  EXPECT_DOUBLE_EQ(tf.points[0].value, 0.0);
  expectRgb(tf.points[0].color, 0, 0, 1);
  EXPECT_FLOAT_EQ(tf.points[0].opacity, 0.0f);
  EXPECT_DOUBLE_EQ(tf.points[1].value, 0.5);
  expectRgb(tf.points[1].color, 0.25f, 0.25f, 0.25f);  // scalar grey
  EXPECT_FLOAT_EQ(tf.points[1].opacity, 0.5f);
  EXPECT_DOUBLE_EQ(tf.points[2].value, 7.0);
  expectRgb(tf.points[2].color, 1, 0.5f, 0);
  EXPECT_FLOAT_EQ(tf.points[2].opacity, 1.0f);
  ASSERT_EQ(tf.isoContours.size(), 1u);
  EXPECT_DOUBLE_EQ(tf.isoContours[0].value, 3.5);
  expectRgb(tf.isoContours[0].color, 1, 1, 0);
  EXPECT_FLOAT_EQ(tf.isoContours[0].opacity, 0.8f);
  EXPECT_DOUBLE_EQ(tf.isoContours[0].thickness, 0.05);

  EXPECT_FALSE(s.volumeShading.enabled);
  EXPECT_FLOAT_EQ(s.volumeShading.emission, 0.4f);
  EXPECT_FLOAT_EQ(s.volumeShading.diffuse, 0.6f);
  EXPECT_FLOAT_EQ(s.volumeShading.specular, 0.1f);
  EXPECT_FLOAT_EQ(s.volumeShading.shininess, 12.0f);

  ASSERT_EQ(s.objects.size(), 1u);
  const SceneObject& table = s.objects[0];
  EXPECT_EQ(table.name, "table");
  EXPECT_FALSE(table.solid);  // closed, but `solid: sheet`
  EXPECT_TRUE(table.mesh.closed);
  EXPECT_EQ(table.mesh.triangleCount(), 4u);
  // Scale [2,3,4], rotate 90 degrees about +z ((x,y) -> (-y,x)), translate [10,20,30]:
  // corners (0,0,0) (0,2,0) (-3,0,0) (0,0,4) + offset.
  Box3 box;
  for (const Vec3& p : table.mesh.positions) box.extend(p);
  expectVec(box.lo, 7, 20, 30);
  expectVec(box.hi, 10, 22, 34);
  const Material& m = table.material;
  expectRgb(m.color, 0.7f, 0.7f, 0.75f);
  EXPECT_FLOAT_EQ(m.ambient, 0.15f);
  EXPECT_FLOAT_EQ(m.diffuse, 0.65f);
  EXPECT_FLOAT_EQ(m.specular, 0.35f);
  EXPECT_FLOAT_EQ(m.shininess, 30.0f);
  EXPECT_TRUE(m.translucent);
  EXPECT_FLOAT_EQ(m.kt0, 0.6f);
  EXPECT_FLOAT_EQ(m.kt1, 0.05f);
  EXPECT_FLOAT_EQ(m.ktPower, 3.0f);
  EXPECT_TRUE(m.colorMapped);

  const Lighting& lit = s.lighting;
  ASSERT_EQ(lit.lights.size(), 2u);
  expectVec(lit.lights[0].toLight, 0, 0, 1);  // travels down: the light is above
  expectRgb(lit.lights[0].intensity, 0.5f, 0.5f, 0.5f);
  expectVec(lit.lights[1].toLight, -1, 0, 0);
  expectRgb(lit.lights[1].intensity, 0.1f, 0.2f, 0.3f);
  EXPECT_TRUE(lit.headlight);
  expectRgb(lit.headlightIntensity, 0.4f, 0.5f, 0.6f);
  EXPECT_DOUBLE_EQ(lit.depthCueK1, 0.5);
  EXPECT_DOUBLE_EQ(lit.depthCueK2, 0.25);

  const CameraDesc& c = s.camera;
  EXPECT_EQ(c.projection, CameraDesc::Projection::Orthographic);
  expectVec(c.position, 1, -10, 2);
  expectVec(c.lookAt, 1, 0, 2);
  expectVec(c.up, 0, 0, 1);
  EXPECT_DOUBLE_EQ(c.fovYDegrees, 55);
  EXPECT_DOUBLE_EQ(c.orthoHeight, 4.5);
  EXPECT_DOUBLE_EQ(c.nearClip, 0.125);

  const RenderSettings& r = s.settings;
  EXPECT_EQ(r.width, 320);
  EXPECT_EQ(r.height, 200);
  expectRgb(r.background, 0.1f, 0.2f, 0.3f);
  EXPECT_DOUBLE_EQ(r.step, 0.05);
  EXPECT_TRUE(r.showVolumeInside);
  EXPECT_FLOAT_EQ(r.terminationOpacity, 0.95f);
  EXPECT_EQ(r.tileSize, 8);
  EXPECT_EQ(r.indexBuilder, IndexBuilder::MinMax);
  EXPECT_EQ(r.threads, 3);
  EXPECT_EQ(r.sampling, Sampling::CellPieces);
  EXPECT_EQ(r.maxSamples, 2.5e9);
  EXPECT_FALSE(r.error.estimate);
  EXPECT_DOUBLE_EQ(r.error.targetError, 0.001);
  EXPECT_EQ(r.error.metric, ErrorMetric::Max);
  EXPECT_EQ(r.error.choice, StepChoice::Frame);
  EXPECT_DOUBLE_EQ(r.error.sampleBudget, 64);

  EXPECT_EQ(s.output.exr, dir / "renders/full.exr");
  EXPECT_EQ(s.output.exrOptions.pixelType, ExrPixelType::Float);
  EXPECT_EQ(s.output.exrOptions.compression, ExrCompression::PIZ);
  EXPECT_FALSE(s.output.exrOptions.writeDepth);
  ASSERT_TRUE(s.output.png.has_value());
  EXPECT_EQ(*s.output.png, dir / "renders/full.png");
}

TEST(SceneLoader, MinimalSceneGetsTheDocumentedDefaults) {
  const fs::path dir = testDir();
  test::writeTetraObj(dir / "tetra.obj");
  const Scene s =
      parseScene("meshes:\n  - file: tetra.obj\ncamera: {position: [0, -5, 0], look_at: [0, 0, 0]}\n", dir,
                 "minimal.yaml");
  EXPECT_FALSE(s.animation.volume.has_value());

  const TransferFunctionDesc tf0;
  EXPECT_TRUE(s.transferFunction.points.empty());
  EXPECT_TRUE(s.transferFunction.isoContours.empty());
  EXPECT_DOUBLE_EQ(s.transferFunction.unitLength, tf0.unitLength);
  EXPECT_EQ(s.transferFunction.tableSize, 1024);

  EXPECT_TRUE(s.volumeShading.enabled);
  EXPECT_FLOAT_EQ(s.volumeShading.emission, 0.3f);

  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].name, "tetra");  // file stem
  EXPECT_TRUE(s.objects[0].solid);        // closed and `solid: auto`
  const Material m0;
  expectRgb(s.objects[0].material.color, m0.color.r, m0.color.g, m0.color.b);
  EXPECT_EQ(s.objects[0].material.translucent, m0.translucent);
  Box3 box;
  for (const Vec3& p : s.objects[0].mesh.positions) box.extend(p);
  expectVec(box.lo, 0, 0, 0);  // identity transform
  expectVec(box.hi, 1, 1, 1);

  ASSERT_EQ(s.lighting.lights.size(), 1u);
  const double n = std::sqrt(6.0);
  expectVec(s.lighting.lights[0].toLight, 1 / n, 1 / n, 2 / n);  // -normalize([-1, -1, -2])
  expectRgb(s.lighting.lights[0].intensity, 1, 1, 1);
  EXPECT_FALSE(s.lighting.headlight);
  EXPECT_DOUBLE_EQ(s.lighting.depthCueK1, 1.0);
  EXPECT_DOUBLE_EQ(s.lighting.depthCueK2, 0.0);

  EXPECT_EQ(s.camera.projection, CameraDesc::Projection::Perspective);
  expectVec(s.camera.up, 0, 0, 1);
  EXPECT_DOUBLE_EQ(s.camera.fovYDegrees, 40);
  EXPECT_DOUBLE_EQ(s.camera.orthoHeight, 10);
  EXPECT_DOUBLE_EQ(s.camera.nearClip, 0);

  const RenderSettings r0;
  EXPECT_EQ(s.settings.width, 640);
  EXPECT_EQ(s.settings.height, 360);
  EXPECT_DOUBLE_EQ(s.settings.step, 0);
  EXPECT_FALSE(s.settings.showVolumeInside);
  EXPECT_FLOAT_EQ(s.settings.terminationOpacity, r0.terminationOpacity);
  EXPECT_EQ(s.settings.tileSize, 16);
  EXPECT_EQ(s.settings.indexBuilder, IndexBuilder::Exact);
  EXPECT_EQ(s.settings.sampling, Sampling::Lattice);
  EXPECT_EQ(s.settings.maxSamples, 1e11);
  EXPECT_EQ(s.settings.threads, 0);
  EXPECT_TRUE(s.settings.error.estimate);
  EXPECT_EQ(s.settings.error.targetError, 0);
  EXPECT_EQ(s.settings.error.metric, ErrorMetric::Rmse);
  EXPECT_EQ(s.settings.error.choice, StepChoice::Shot);
  EXPECT_EQ(s.settings.error.sampleBudget, 256);

  EXPECT_EQ(s.output.exr, dir / "out/minimal.exr");
  EXPECT_EQ(s.output.exrOptions.pixelType, ExrPixelType::Half);
  EXPECT_EQ(s.output.exrOptions.compression, ExrCompression::ZIP);
  EXPECT_TRUE(s.output.exrOptions.writeDepth);
  EXPECT_FALSE(s.output.png.has_value());
}

TEST(SceneLoader, LightingWithoutLightsKeepsTheDefaultLightAndEmptyListMeansNone) {
  const fs::path dir = testDir();
  test::writeTetraObj(dir / "tetra.obj");
  const std::string base =
      "meshes: [{file: tetra.obj}]\ncamera: {position: [0, -5, 0], look_at: [0, 0, 0]}\n";
  const Scene a = parseScene(base + "lighting: {headlight: true}\n", dir, "a.yaml");
  EXPECT_EQ(a.lighting.lights.size(), 1u);
  EXPECT_TRUE(a.lighting.headlight);
  expectRgb(a.lighting.headlightIntensity, 1, 1, 1);
  const Scene b = parseScene(base + "lighting: {lights: []}\n", dir, "b.yaml");
  EXPECT_TRUE(b.lighting.lights.empty());
}

TEST(SceneLoader, OpenMeshIsASheetAndInlineMaterialIsRead) {
  const fs::path dir = testDir();
  test::writeTriangleObj(dir / "tri.obj");
  const Scene s = parseScene(
      "meshes:\n  - file: tri.obj\n    material: {color: 0.5, kt0: 0.9}\n"
      "camera: {position: [0, 0, 5], look_at: [0, 0, 0], up: [0, 1, 0]}\n",
      dir, "sheet.yaml");
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_FALSE(s.objects[0].solid);
  expectRgb(s.objects[0].material.color, 0.5f, 0.5f, 0.5f);
  EXPECT_FLOAT_EQ(s.objects[0].material.kt0, 0.9f);
  EXPECT_FLOAT_EQ(s.objects[0].material.kt1, Material{}.kt1);
}

TEST(SceneLoader, LoadSceneResolvesPathsAgainstTheSceneFileDirectory) {
  const fs::path dir = testDir();
  test::writeTinyVtk(dir / "vol/grid.vtk");
  test::writeFile(dir / "scenes/booth.yaml",
                  "volume: {file: ../vol/grid.vtk}\n"
                  "camera: {position: [0.5, -5, 0.25], look_at: [0.5, 1, 0.25]}\n"
                  "output: {png: preview.png}\n");
  const Scene s = loadScene(dir / "scenes/booth.yaml");
  EXPECT_EQ(s.sourceFile, dir / "scenes/booth.yaml");
  ASSERT_TRUE(s.animation.volume.has_value());
  EXPECT_EQ(s.animation.volume->path, dir / "vol/grid.vtk");
  const auto loaded = loadVolumeFile(s.animation.volume->path, "", s.animation.volume->arrayName);
  const auto* volume = dynamic_cast<const ScalarField*>(loaded.get());
  ASSERT_NE(volume, nullptr);
  EXPECT_EQ(volume->name(), "density");
  EXPECT_FLOAT_EQ(volume->maxValue(), 7.0f);
  EXPECT_TRUE(s.objects.empty());
  EXPECT_EQ(s.output.exr, dir / "scenes/out/booth.exr");
  EXPECT_EQ(s.output.png, dir / "scenes/preview.png");
}

TEST(SceneLoader, KnownSceneKeysAreUniqueAndSorted) {
  const std::vector<std::string> keys = knownSceneKeys();
  EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end()));
  EXPECT_EQ(std::set<std::string>(keys.begin(), keys.end()).size(), keys.size());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "render.step"), keys.end());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "meshes[].transform.scale"), keys.end());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "materials.<name>.kt_power"), keys.end());
}

}  // namespace
}  // namespace voxsurf
