// Every kind of scene error: the first one throws InputError "file:line:col: message" that
// names the key, says what was wrong and what would fix it.
#include <gtest/gtest.h>

#include "scene/SceneLoader.h"
#include "scene/SceneTestFiles.h"
#include "scene/YamlReader.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;

const char* const kCamera = "camera: {position: [0, -5, 0], look_at: [0, 0, 0]}\n";

/// Scene text with a tetrahedron mesh file available (and a volume file when asked).
class SceneErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = test::testDir();
    test::writeTetraObj(m_dir / "tetra.obj");
    test::writeTinyVtk(m_dir / "grid.vtk");
  }
  std::string errorOf(const std::string& yaml) {
    return test::inputErrorOf([&] { parseScene(yaml, m_dir, "scene.yaml"); });
  }
  fs::path m_dir;
};

TEST_F(SceneErrors, UnknownKeyGivesLineColumnAndSuggestion) {
  EXPECT_EQ(errorOf(std::string("meshes: [{file: tetra.obj}]\n") + kCamera +
                    "render:\n"
                    "  tile_size: 8\n"
                    "  stpe: 0.1\n"),
            "scene.yaml:5:3: unknown key 'stpe' in 'render'; did you mean 'step'?");
}

TEST_F(SceneErrors, UnknownKeyInAListItemNamesTheItem) {
  EXPECT_EQ(errorOf(std::string("meshes:\n  - fiel: tetra.obj\n") + kCamera),
            "scene.yaml:2:5: unknown key 'fiel' in 'meshes[0]'; did you mean 'file'?");
}

TEST_F(SceneErrors, UnknownTopLevelKeyAndCamelCase) {
  EXPECT_EQ(errorOf(std::string("meshes: [{file: tetra.obj}]\n") + kCamera + "rendr: {}\n"),
            "scene.yaml:3:1: unknown key 'rendr' at the top level; did you mean 'render'?");
  EXPECT_CONTAINS(errorOf("meshes: [{file: tetra.obj}]\ncamera: {position: [0, -5, 0], lookAt: [0, 0, 0]}\n"),
                  "unknown key 'lookAt' in 'camera'; did you mean 'look_at'?");
}

TEST_F(SceneErrors, UnknownKeyFarFromAnyListsTheValidKeys) {
  EXPECT_EQ(
      errorOf(std::string("meshes: [{file: tetra.obj}]\n") + kCamera + "image: {colour_space: srgb}\n"),
      "scene.yaml:3:9: unknown key 'colour_space' in 'image'; valid keys are width, height, background");
}

TEST_F(SceneErrors, DuplicateKeyIsAnError) {
  EXPECT_EQ(
      errorOf(std::string("meshes: [{file: tetra.obj}]\n") + kCamera + "render:\n  step: 0.1\n  step: 0.2\n"),
      "scene.yaml:5:3: duplicate key 'step' in 'render' (first given at line 4)");
}

TEST_F(SceneErrors, WrongTypeNamesKeyRangeAndValue) {
  EXPECT_EQ(errorOf(std::string("meshes: [{file: tetra.obj}]\n") + kCamera +
                    "render:\n"
                    "  step: abc\n"),
            "scene.yaml:4:9: render.step must be a number >= 0, got 'abc'");
  EXPECT_EQ(
      errorOf(std::string("meshes: [{file: tetra.obj}]\n") + kCamera + "render: {show_volume_inside: 2}\n"),
      "scene.yaml:3:30: render.show_volume_inside must be true or false, got '2'");
  EXPECT_EQ(errorOf(std::string("meshes: [{file: tetra.obj}]\n") + kCamera + "render: {tile_size: 1.5}\n"),
            "scene.yaml:3:21: render.tile_size must be an integer in 1..1024, got '1.5'");
  EXPECT_EQ(errorOf(std::string("meshes: [{file: tetra.obj}]\n") + kCamera + "image: {background: red}\n"),
            "scene.yaml:3:21: image.background must be a colour: [r, g, b] or a single grey level, "
            "each a number >= 0; got 'red'");
  EXPECT_EQ(errorOf("meshes: [{file: tetra.obj}]\ncamera: {position: [0, -5], look_at: [0, 0, 0]}\n"),
            "scene.yaml:2:20: camera.position must be a list of 3 numbers [x, y, z], got a list of 2 items");
  EXPECT_EQ(errorOf("meshes: [{file: tetra.obj}]\ncamera: {position: [0, x, 0], look_at: [0, 0, 0]}\n"),
            "scene.yaml:2:24: camera.position[1] must be a number, got 'x'");
  EXPECT_EQ(errorOf(std::string("meshes: [{file: tetra.obj}]\n") + kCamera + "render: [1, 2]\n"),
            "scene.yaml:3:9: render must be a map of keys, got a list");
  EXPECT_CONTAINS(errorOf(std::string("meshes: [{file: tetra.obj, material: [1]}]\n") + kCamera),
                  "meshes[0].material must be the name of an entry in 'materials' or a map");
  EXPECT_CONTAINS(
      errorOf(std::string("meshes: [{file: tetra.obj}]\n") + kCamera + "lighting: {headlight: 3}\n"),
      "lighting.headlight must be true, false or a map {intensity: ...}, got '3'");
  EXPECT_CONTAINS(errorOf(std::string("meshes: [{file: tetra.obj}]\n") + kCamera + "render: {step: .nan}\n"),
                  "render.step must be a finite number, got '.nan'");
}

TEST_F(SceneErrors, OutOfRangeValues) {
  const std::string base = std::string("meshes: [{file: tetra.obj}]\n") + kCamera;
  EXPECT_EQ(errorOf(base + "image: {width: 0}\n"),
            "scene.yaml:3:16: image.width must be an integer in 1..16384, got '0'");
  EXPECT_EQ(errorOf(base + "image: {height: 16385}\n"),
            "scene.yaml:3:17: image.height must be an integer in 1..16384, got '16385'");
  EXPECT_EQ(errorOf(base + "render: {step: -1}\n"),
            "scene.yaml:3:16: render.step must be a number >= 0, got '-1'");
  EXPECT_CONTAINS(errorOf(base + "render: {termination_opacity: 0}\n"),
                  "render.termination_opacity must be a number in (0, 1], got '0'");
  EXPECT_CONTAINS(errorOf(base + "render: {threads: 99999999999}\n"),
                  "render.threads must be an integer in 0..4096, got '99999999999'");
  EXPECT_CONTAINS(errorOf(base + "render: {threads: 70000}\n"),  // oneTBB crashed past 65 535
                  "render.threads must be an integer in 0..4096, got '70000'");
  EXPECT_CONTAINS(
      errorOf(
          "meshes: [{file: tetra.obj}]\ncamera: {position: [0, -5, 0], look_at: [0, 0, 0], fov_y: 180}\n"),
      "camera.fov_y must be a number in (0, 180), got '180'");
  EXPECT_CONTAINS(errorOf(base + "transfer_function: {table_size: 1}\n"),
                  "transfer_function.table_size must be an integer in 2..65536, got '1'");
  EXPECT_CONTAINS(errorOf(base + "transfer_function: {unit_length: 0}\n"),
                  "transfer_function.unit_length must be a number > 0, got '0'");
  EXPECT_CONTAINS(errorOf(base + "transfer_function: {points: [{value: 0, opacity: 1.5}]}\n"),
                  "transfer_function.points[0].opacity must be a number in [0, 1], got '1.5'");
  EXPECT_CONTAINS(errorOf(base + "transfer_function: {iso_contours: [{value: 0, thickness: 0}]}\n"),
                  "transfer_function.iso_contours[0].thickness must be a number > 0, got '0'");
  EXPECT_CONTAINS(errorOf(base + "transfer_function: {points: [{value: 0, color: [1, -1, 0]}]}\n"),
                  "transfer_function.points[0].color[1] must be a number >= 0, got '-1'");
  EXPECT_CONTAINS(errorOf(base + "materials: {m: {kt0: 2}}\n"),
                  "materials.m.kt0 must be a number in [0, 1], got '2'");
  EXPECT_CONTAINS(
      errorOf("meshes: [{file: tetra.obj, transform: {scale: [1, 0, 1]}}]\n" + std::string(kCamera)),
      "meshes[0].transform.scale must not be zero on any axis");
  EXPECT_CONTAINS(errorOf("meshes: [{file: tetra.obj, crease_angle: 200}]\n" + std::string(kCamera)),
                  "meshes[0].crease_angle must be a number in [0, 180], got '200'");
}

TEST_F(SceneErrors, UnknownEnumListsValidNames) {
  const std::string base = std::string("meshes: [{file: tetra.obj}]\n") + kCamera;
  EXPECT_EQ(errorOf(base + "render: {index: fast}\n"),
            "scene.yaml:3:17: render.index must be one of exact, minmax, none; got 'fast'");
  EXPECT_EQ(
      errorOf(base + "render: {index: exakt}\n"),
      "scene.yaml:3:17: render.index must be one of exact, minmax, none; got 'exakt'; did you mean 'exact'?");
  EXPECT_CONTAINS(errorOf(base + "output: {pixel_type: double}\n"),
                  "output.pixel_type must be one of half, float; got 'double'");
  EXPECT_CONTAINS(errorOf("meshes: [{file: tetra.obj, solid: yes}]\n" + std::string(kCamera)),
                  "meshes[0].solid must be one of auto, sheet; got 'yes'");
  EXPECT_CONTAINS(errorOf("meshes: [{file: tetra.obj}]\ncamera: {projection: ortho, position: [0, -5, 0], "
                          "look_at: [0, 0, 0]}\n"),
                  "camera.projection must be one of perspective, orthographic; got 'ortho'");
  const std::string compression = errorOf(base + "output:\n  compression: lzw\n");
  EXPECT_STARTS_WITH(compression, "scene.yaml:4:16: output.compression: ");
  EXPECT_CONTAINS(compression, "'lzw'");
  EXPECT_CONTAINS(compression, "piz");
}

TEST_F(SceneErrors, UnknownMaterialNameSuggestsTheClosest) {
  EXPECT_EQ(errorOf("materials:\n  steel: {color: 0.5}\n  glass: {translucent: true}\n"
                    "meshes:\n  - {file: tetra.obj, material: steal}\n" +
                    std::string(kCamera)),
            "scene.yaml:5:33: meshes[0].material: unknown material 'steal'; did you mean 'steel'? "
            "(defined: steel, glass)");
  EXPECT_CONTAINS(errorOf("meshes:\n  - {file: tetra.obj, material: steel}\n" + std::string(kCamera)),
                  "unknown material 'steel'; no materials are defined");
}

TEST_F(SceneErrors, UnsortedTransferFunctionPoints) {
  EXPECT_EQ(errorOf(std::string("meshes: [{file: tetra.obj}]\n") + kCamera +
                    "transfer_function:\n"
                    "  points:\n"
                    "    - {value: 0.0}\n"
                    "    - {value: 0.5}\n"
                    "    - {value: 0.3}\n"),
            "scene.yaml:7:15: transfer_function.points[2].value (0.3) must be greater than the previous "
            "point's value (0.5): points must be sorted by value, strictly increasing");
  EXPECT_CONTAINS(errorOf(std::string("meshes: [{file: tetra.obj}]\n") + kCamera +
                          "transfer_function: {points: [{value: 1}, {value: 1}]}\n"),
                  "transfer_function.points[1].value (1) must be greater than");
  EXPECT_CONTAINS(errorOf(std::string("meshes: [{file: tetra.obj}]\n") + kCamera +
                          "transfer_function: {points: [{color: 1}]}\n"),
                  "missing required key 'value' in 'transfer_function.points[0]'");
}

TEST_F(SceneErrors, MissingFilesNameTheKeyLine) {
  const std::string volume = errorOf(std::string("# booth\nvolume:\n  file: nowhere.vtk\n") + kCamera);
  EXPECT_STARTS_WITH(volume, "scene.yaml:3:9: volume.file: file not found: '");
  EXPECT_CONTAINS(volume, (m_dir / "nowhere.vtk").string());
  EXPECT_STARTS_WITH(
      errorOf("meshes:\n  - file: tetra.obj\n  - file: missing/t.obj\n" + std::string(kCamera)),
      "scene.yaml:3:11: meshes[1].file: file not found: '");
  EXPECT_CONTAINS(errorOf(std::string("volume: {file: ''}\n") + kCamera),
                  "volume.file must be a file path, got an empty value");
}

TEST_F(SceneErrors, MissingRequiredKeys) {
  EXPECT_EQ(errorOf(std::string("volume: {array: x}\n") + kCamera),
            "scene.yaml:1:9: missing required key 'file' in 'volume'");
  EXPECT_EQ(errorOf("meshes: [{file: tetra.obj}]\ncamera:\n  look_at: [0, 0, 0]\n"),
            "scene.yaml:3:3: missing required key 'position' in 'camera'");
  EXPECT_EQ(errorOf("meshes: [{file: tetra.obj}]\n"), "scene.yaml:1:1: missing required section 'camera'");
  // A misspelt key is reported rather than the "missing" one it hides.
  EXPECT_EQ(errorOf("meshes: [{file: tetra.obj}]\ncamra: {position: [0, -5, 0], look_at: [0, 0, 0]}\n"),
            "scene.yaml:2:1: unknown key 'camra' at the top level; did you mean 'camera'?");
  EXPECT_CONTAINS(
      errorOf("meshes: [{file: tetra.obj}]\nlighting: {lights: [{intensity: 1}]}\n" + std::string(kCamera)),
      "missing required key 'direction' in 'lighting.lights[0]'");
}

TEST_F(SceneErrors, CameraGeometry) {
  EXPECT_EQ(errorOf("meshes: [{file: tetra.obj}]\n"
                    "camera:\n"
                    "  position: [0, 0, 5]\n"
                    "  look_at: [0, 0, 0]\n"
                    "  up: [0, 0, 2]\n"),
            "scene.yaml:5:7: camera.up [0, 0, 2] is parallel to the view direction [0, 0, -5] (from "
            "camera.position to camera.look_at); choose an up vector that is not, e.g. [0, 1, 0]");
  EXPECT_EQ(
      errorOf("meshes: [{file: tetra.obj}]\ncamera: {position: [0, 0, 5], look_at: [0, 0, 0]}\n"),
      "scene.yaml:2:9: camera.up (default [0, 0, 1]) is parallel to the view direction [0, 0, -5] (from "
      "camera.position to camera.look_at); choose an up vector that is not, e.g. [0, 1, 0]");
  EXPECT_EQ(errorOf("meshes: [{file: tetra.obj}]\ncamera: {position: [1, 2, 3], look_at: [1, 2, 3]}\n"),
            "scene.yaml:2:40: camera.look_at must differ from camera.position (both are [1, 2, 3])");
  EXPECT_CONTAINS(
      errorOf(
          "meshes: [{file: tetra.obj}]\ncamera: {position: [0, -5, 0], look_at: [0, 0, 0], up: [0, 0, 0]}\n"),
      "camera.up must not be the zero vector");
}

TEST_F(SceneErrors, LightingRules) {
  const std::string base = std::string("meshes: [{file: tetra.obj}]\n") + kCamera;
  EXPECT_CONTAINS(errorOf(base + "lighting: {lights: [{direction: [0, 0, 0]}]}\n"),
                  "scene.yaml:3:33: lighting.lights[0].direction must not be the zero vector");
  EXPECT_CONTAINS(errorOf(base + "lighting: {depth_cue: {k1: 0, k2: 0}}\n"),
                  "lighting.depth_cue: k1 + k2 must be > 0");
  EXPECT_CONTAINS(errorOf(base + "lighting: {depth_cue: {k1: -1}}\n"),
                  "lighting.depth_cue.k1 must be a number >= 0, got '-1'");
}

TEST_F(SceneErrors, NothingToRender) {
  EXPECT_EQ(errorOf(kCamera),
            "scene.yaml: nothing to render: the scene has no volume and no meshes; add a "
            "'volume' section or a 'meshes' list");
  EXPECT_CONTAINS(errorOf(std::string("meshes: []\n") + kCamera), "nothing to render");
  EXPECT_CONTAINS(errorOf("# only a comment\n"), "scene.yaml: the scene file is empty: nothing to render");
}

TEST_F(SceneErrors, SyntaxAndShapeErrors) {
  EXPECT_STARTS_WITH(errorOf("meshes: [{file: tetra.obj}\n"), "scene.yaml:2:1: YAML syntax error: ");
  EXPECT_CONTAINS(errorOf("just a string\n"), "a scene file must be a map of sections");
  EXPECT_CONTAINS(errorOf("meshes: {file: tetra.obj}\n" + std::string(kCamera)),
                  "scene.yaml:1:9: meshes must be a list, got a map");
  EXPECT_CONTAINS(errorOf("materials: [a]\nmeshes: [{file: tetra.obj}]\n" + std::string(kCamera)),
                  "materials must be a map of name: value entries, got a list");
  EXPECT_CONTAINS(errorOf("materials: {a: {}, a: {}}\nmeshes: [{file: tetra.obj}]\n" + std::string(kCamera)),
                  "duplicate name 'a' in 'materials'");
}

// Errors in the volume's data surface when the pipeline loads it (the scene only describes the
// volume): AnimationPlan's VolumeLoadErrorsNameTheKeyAndItsLocation.

TEST(SceneLoadErrors, MissingSceneFile) {
  const fs::path missing = test::testDir() / "does-not-exist.yaml";
  EXPECT_CONTAINS(test::inputErrorOf([&] { loadScene(missing); }),
                  "cannot open scene file '" + missing.string() + "'");
}

TEST(YamlReader, EditDistanceCountsTranspositionsOnce) {
  using detail::scene::editDistance;
  EXPECT_EQ(editDistance("stpe", "step"), 1u);
  EXPECT_EQ(editDistance("step", "step"), 0u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(detail::scene::closestMatch("fov", {"fov_y", "near"}), std::optional<std::string>("fov_y"));
  EXPECT_EQ(detail::scene::closestMatch("Step", {"step", "tile_size"}), std::optional<std::string>("step"));
  EXPECT_EQ(detail::scene::closestMatch("rotate", {"scale", "rotate_degrees"}),
            std::optional<std::string>("rotate_degrees"));
  EXPECT_FALSE(detail::scene::closestMatch("colour_space", {"width", "height", "background"}).has_value());
}

TEST(YamlReader, RangeDescriptions) {
  using detail::scene::Range;
  EXPECT_EQ(Range::atLeast(0).describe(false), ">= 0");
  EXPECT_EQ(Range::above(0).describe(false), "> 0");
  EXPECT_EQ(Range::closed(0, 1).describe(false), "in [0, 1]");
  EXPECT_EQ(Range::openClosed(0, 1).describe(false), "in (0, 1]");
  EXPECT_EQ(Range::closed(2, 65536).describe(true), "in 2..65536");
  EXPECT_EQ(Range::any().describe(false), "");
  EXPECT_FALSE(Range::open(0, 180).contains(180));
  EXPECT_FALSE(Range::any().contains(std::nan("")));
}

TEST(YamlReader, ReadingAKeyOutsideItsTableIsAProgrammingError) {
  const detail::scene::ParseContext ctx("t.yaml");
  detail::scene::MapReader r(ctx, detail::scene::YamlValue{YAML::Load("{step: 1}"), "render", {1, 1}, {1, 1}},
                             detail::scene::schema::render);
  EXPECT_THROW(r.get<double>("stepp", 0.0), std::logic_error);
  EXPECT_DOUBLE_EQ(r.get<double>("step", 0.0), 1.0);
  EXPECT_NO_THROW(r.finish());
}

}  // namespace
}  // namespace voxsurf
