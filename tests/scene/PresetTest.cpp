// Presets (configs/): quality, transfer-function and stereo presets apply under the scene's own
// keys; their files get the scene's schema checks with their own file:line:col; names are found
// in the documented order and a missing one is reported with a suggestion. Colour-map keys of
// the transfer function.
#include <gtest/gtest.h>

#include <cstdlib>

#include "scene/ConfigSearch.h"
#include "scene/SceneLoader.h"
#include "scene/SceneTestFiles.h"
#include "shading/ColorMap.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;

const char* const kBase =
    "volume: {file: grid.vtk}\n"
    "camera: {position: [0, -5, 0], look_at: [0, 0, 0]}\n";

class Presets : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = test::testDir();
    test::writeTinyVtk(m_dir / "grid.vtk");
    test::writeFile(m_dir / "configs/quality/quick.yaml",
                    "image_scale: 0.5\nstep_scale: 3\ntermination_opacity: 0.9\npreviews: true\n");
  }
  Scene parse(const std::string& yaml, const SceneLoadOptions& options = {}) {
    return parseScene(std::string(kBase) + yaml, m_dir, "scene.yaml", options);
  }
  std::string errorOf(const std::string& yaml, const SceneLoadOptions& options = {}) {
    return test::inputErrorOf([&] { parse(yaml, options); });
  }
  fs::path m_dir;
};

TEST_F(Presets, QualityPresetScalesTheImageAndStepAndTurnsPreviewsOn) {
  const Scene s =
      parse("image: {width: 640, height: 360}\nrender: {preset: quick}\noutput: {exr: out/a.exr}\n");
  EXPECT_EQ(s.settings.width, 320);
  EXPECT_EQ(s.settings.height, 180);
  EXPECT_EQ(s.settings.stepScale, 3.0);
  EXPECT_FLOAT_EQ(s.settings.terminationOpacity, 0.9f);
  ASSERT_TRUE(s.output.png);
  EXPECT_EQ(s.output.png->filename(), "a.png");
}

TEST_F(Presets, ExplicitKeysWinOverThePreset) {
  const Scene s = parse("render: {preset: quick, termination_opacity: 0.5}\n");
  EXPECT_FLOAT_EQ(s.settings.terminationOpacity, 0.5f);
  EXPECT_EQ(s.settings.stepScale, 3.0);
}

TEST_F(Presets, CommandLinePresetReplacesTheScenesAndNeedsNoRenderSection) {
  test::writeFile(m_dir / "configs/quality/off.yaml", "previews: false\nimage_scale: 2\n");
  SceneLoadOptions o;
  o.qualityPreset = "off";
  const Scene a = parse("output: {png: out/p.png}\n", o);
  EXPECT_FALSE(a.output.png);
  EXPECT_EQ(a.settings.width, 1280);
  const Scene b = parse("render: {preset: quick}\noutput: {png: out/p.png}\n", o);
  EXPECT_EQ(b.settings.stepScale, 1.0);  // off's, not quick's
}

TEST_F(Presets, ShippedQualityPresetsAreFoundFromAnyScene) {
  for (const char* name : {"draft", "preview", "final"}) {
    const PresetLookup l = findPreset(PresetKind::Quality, name, m_dir);
    ASSERT_TRUE(l.file) << name;
    EXPECT_EQ(l.file->filename(), std::string(name) + ".yaml");
  }
  const Scene s = parse("image: {width: 640, height: 360}\nrender: {preset: draft}\n");
  EXPECT_EQ(s.settings.width, 160);
  EXPECT_EQ(s.settings.stepScale, 4.0);
}

TEST_F(Presets, TheScenesConfigsFolderComesFirst) {
  test::writeFile(m_dir / "configs/quality/draft.yaml", "image_scale: 0.125\n");
  const Scene s = parse("image: {width: 640, height: 360}\nrender: {preset: draft}\n");
  EXPECT_EQ(s.settings.width, 80);
  const std::vector<fs::path> roots = configRoots(m_dir);
  ASSERT_FALSE(roots.empty());
  EXPECT_EQ(roots.front(), (m_dir / "configs").lexically_normal());
}

TEST_F(Presets, ConfigPathEnvironmentIsSearchedBeforeTheShippedPresets) {
  const fs::path extra = m_dir / "site";
  test::writeFile(extra / "quality/final.yaml", "image_scale: 0.25\n");
  ::setenv("VOXSURF_CONFIG_PATH", extra.c_str(), 1);
  const Scene s = parse("image: {width: 640, height: 360}\nrender: {preset: final}\n");
  ::unsetenv("VOXSURF_CONFIG_PATH");
  EXPECT_EQ(s.settings.width, 160);
}

TEST_F(Presets, APathIsRelativeToTheScene) {
  test::writeFile(m_dir / "mine/q.yaml", "image_scale: 0.5\n");
  EXPECT_EQ(parse("image: {width: 100, height: 10}\nrender: {preset: mine/q.yaml}\n").settings.width, 50);
}

TEST_F(Presets, UnknownPresetNamesWhereItLookedAndSuggests) {
  const std::string e = errorOf("render: {preset: quik}\n");
  EXPECT_STARTS_WITH(e, "scene.yaml:3:18: render.preset: no quality preset 'quik'; did you mean 'quick'?");
  EXPECT_CONTAINS(e, (m_dir / "configs/quality/quik.yaml").lexically_normal().string());
  SceneLoadOptions o;
  o.qualityPreset = "drafty";
  EXPECT_STARTS_WITH(errorOf("", o), "--preset: no quality preset 'drafty'; did you mean 'draft'?");
}

TEST_F(Presets, PresetFilesGetTheSchemaChecksWithTheirOwnLocation) {
  test::writeFile(m_dir / "configs/quality/bad.yaml", "image_scale: 0.5\nstep_scal: 2\n");
  EXPECT_EQ(errorOf("render: {preset: bad}\n"),
            (m_dir / "configs/quality/bad.yaml").string() +
                ":2:1: unknown key 'step_scal' at the top level; did you mean 'step_scale'?");
  test::writeFile(m_dir / "configs/quality/range.yaml", "termination_opacity: 2\n");
  EXPECT_CONTAINS(errorOf("render: {preset: range}\n"),
                  "range.yaml:1:22: termination_opacity must be a number in (0, 1]");
  test::writeFile(m_dir / "configs/transfer_functions/nested.yaml", "preset: other\n");
  EXPECT_CONTAINS(errorOf("transfer_function: {preset: nested}\n"),
                  "nested.yaml:1:1: a preset file cannot name another preset");
}

TEST_F(Presets, TransferFunctionPresetUnderTheScenesKeys) {
  test::writeFile(m_dir / "configs/transfer_functions/tf.yaml",
                  "colormap: magma\nrange: [0, 7]\nunit_length: 2\n"
                  "points: [{value: 0, opacity: 0}, {value: 7, opacity: 0.5}]\n");
  const Scene s = parse("transfer_function: {preset: tf, unit_length: 3}\n");
  ASSERT_TRUE(s.transferFunction.colormap);
  EXPECT_EQ(s.transferFunction.colormap->name, "magma");
  EXPECT_EQ(s.transferFunction.colormap->hi, 7);
  EXPECT_EQ(s.transferFunction.unitLength, 3);
  EXPECT_EQ(s.transferFunction.points.size(), 2u);
  const Scene t = parse("transfer_function: {preset: tf, points: [{value: 1, opacity: 1}]}\n");
  ASSERT_EQ(t.transferFunction.points.size(), 1u);  // the scene's list replaces the preset's
  EXPECT_EQ(t.transferFunction.points[0].value, 1);
}

TEST_F(Presets, ColourMapOverAPresetWithColouredPointsNeedsItsOwnPoints) {
  // dust_iso's points carry colours: a colour map here would silently drop them.
  EXPECT_EQ(
      errorOf("transfer_function: {preset: dust_iso, colormap: viridis, range: [0, 1]}\n"),
      "scene.yaml:3:49: transfer_function.colormap cannot be combined with preset 'dust_iso', whose points "
      "give colours; give 'points' with opacity only here as well");
  const Scene s = parse(
      "transfer_function: {preset: dust_iso, colormap: viridis, points: [{value: 0, opacity: 0}, "
      "{value: 1, opacity: 0.2}]}\n");
  EXPECT_EQ(s.transferFunction.colormap->name, "viridis");
  EXPECT_EQ(s.transferFunction.isoContours.size(), 3u);  // the preset's contours stay
}

TEST_F(Presets, ShippedTransferFunctionAndStereoPresets) {
  const Scene s =
      parse("transfer_function: {preset: dust_viridis}\nstereo: {preset: booth_rig, convergence: 4}\n");
  ASSERT_TRUE(s.transferFunction.colormap);
  EXPECT_EQ(s.transferFunction.colormap->name, "viridis");
  ASSERT_TRUE(s.animation.stereo);
  EXPECT_EQ(s.animation.stereo->interaxial, 0.065);
  EXPECT_EQ(s.animation.stereo->convergence, 4);
}

TEST_F(Presets, ColorMapKeys) {
  const Scene s = parse(
      "transfer_function:\n  colormap: cividis\n  points: [{value: 2, opacity: 0}, {value: 6, opacity: "
      "1}]\n");
  ASSERT_TRUE(s.transferFunction.colormap);
  EXPECT_EQ(s.transferFunction.colormap->lo, 2);  // the points' range by default
  EXPECT_EQ(s.transferFunction.colormap->hi, 6);
  EXPECT_EQ(
      errorOf("transfer_function: {colormap: virdis, range: [0, 1]}\n"),
      "scene.yaml:3:31: transfer_function.colormap must be one of viridis, magma, inferno, plasma, cividis, "
      "turbo, cool_warm, rainbow; got 'virdis'; did you mean 'viridis'?");
  EXPECT_CONTAINS(errorOf("transfer_function: {range: [0, 1]}\n"),
                  "is the value range of a colour map; add 'colormap'");
  EXPECT_CONTAINS(errorOf("transfer_function: {colormap: turbo, range: [1, 0]}\n"),
                  "transfer_function.range must have low < high, got [1, 0]");
  EXPECT_CONTAINS(errorOf("transfer_function: {colormap: turbo}\n"),
                  "transfer_function.range is needed with a colour map");
  EXPECT_EQ(
      errorOf("transfer_function:\n  colormap: turbo\n  range: [0, 1]\n  points: [{value: 0, color: 1}]\n"),
      "scene.yaml:6:23: transfer_function.points[0].color cannot be combined with a colour map: the map "
      "gives the "
      "colour, the points give opacity only; remove 'color' here or 'colormap'");
}

TEST_F(Presets, LegendAndBurnInKeys) {
  const Scene s = parse("output: {legend: {units: kg/m3}, burn_in: {frame: true}}\n");
  ASSERT_TRUE(s.output.legend);
  EXPECT_EQ(s.output.legend->title, "value");  // no array named: the generic title
  EXPECT_EQ(s.output.legend->units, "kg/m3");
  EXPECT_EQ(s.output.legend->ticks, 5);
  EXPECT_TRUE(s.output.burnInFrame);
  EXPECT_FALSE(s.output.burnInTime);
  const Scene named = parseScene(
      "volume: {file: grid.vtk, array: density}\ncamera: {position: [0, -5, 0], look_at: [0, 0, 0]}\n"
      "output: {legend: {}}\n",
      m_dir, "scene.yaml");
  EXPECT_EQ(named.output.legend->title, "density");
  EXPECT_CONTAINS(errorOf("output: {legend: {ticks: 1}}\n"),
                  "output.legend.ticks must be an integer in 2..11");
  EXPECT_CONTAINS(errorOf("output: {burn_in: {frmae: true}}\n"),
                  "unknown key 'frmae' in 'output.burn_in'; did you mean 'frame'?");
}

}  // namespace
}  // namespace voxsurf
