// The animation keys: parsed into Scene::animation with exact values and documented defaults,
// what loadScene leaves to the pipeline, and every validation error with its location.
#include <gtest/gtest.h>

#include "scene/AnimationTestScenes.h"
#include "scene/FilePattern.h"
#include "scene/SceneLoader.h"
#include "scene/SceneTestFiles.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;
using Series = AnimatedVolumeDesc;

void expectVec(const Vec3& v, double x, double y, double z) {
  EXPECT_NEAR(v.x, x, 1e-12);
  EXPECT_NEAR(v.y, y, 1e-12);
  EXPECT_NEAR(v.z, z, 1e-12);
}

void expectLoc(const SceneFileLocation& loc, const std::string& file, int line, int column) {
  EXPECT_EQ(loc.file, file);
  EXPECT_EQ(loc.line, line);
  EXPECT_EQ(loc.column, column);
}

class AnimationKeys : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = test::testDir();
    test::writeAnimationSceneFiles(m_dir);
    test::writeTinyVtk(m_dir / "grid.vtk");
  }
  Scene parse(const std::string& yaml) { return parseScene(yaml, m_dir, "scene.yaml"); }
  std::string errorOf(const std::string& yaml) {
    return test::inputErrorOf([&] { parseScene(yaml, m_dir, "scene.yaml"); });
  }
  fs::path m_dir;
};

const char* const kCamera = "camera: {position: [0, -5, 0], look_at: [0, 0, 0]}\n";
const std::string kMesh = "meshes: [{file: tetra.obj}]\n";

TEST_F(AnimationKeys, SequenceSceneParsesEveryKey) {
  const Scene s = parseScene(test::kSequenceScene, m_dir, "seq.yaml");
  const AnimationDesc& a = s.animation;
  EXPECT_DOUBLE_EQ(a.fps, 30);
  EXPECT_EQ(a.frames, "1-48x2");
  expectLoc(a.framesLoc, "seq.yaml", 3, 11);
  EXPECT_DOUBLE_EQ(a.timeOffset, 0.5);
  EXPECT_EQ(a.residentSteps, 3);
  EXPECT_DOUBLE_EQ(a.timeOfFrame(1), 0.5);
  EXPECT_DOUBLE_EQ(a.timeOfFrame(16), 1.0);

  ASSERT_TRUE(s.animation.volume.has_value());  // described; the pipeline loads it
  ASSERT_TRUE(a.volume.has_value());
  const Series& v = *a.volume;
  EXPECT_EQ(v.source, Series::Source::Sequence);
  EXPECT_EQ(v.path, m_dir / "sim/plume.####.vdb");
  expectLoc(v.pathLoc, "seq.yaml", 7, 13);
  ASSERT_TRUE(v.format.has_value());
  EXPECT_EQ(*v.format, Series::Format::Vdb);
  EXPECT_EQ(v.grid, "density");
  EXPECT_EQ(v.arrayName, "");
  EXPECT_DOUBLE_EQ(v.firstStepTime, 1.25);
  EXPECT_DOUBLE_EQ(v.stepIntervalSeconds, 0.1);
  EXPECT_EQ(v.interpolation, Series::Interpolation::Linear);
  EXPECT_EQ(v.sequenceEnd, Series::SequenceEnd::PingPong);

  // The file mesh is loaded (at its static placement) and its keyframes recorded; the
  // sequence mesh is only described.
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].name, "prop");
  ASSERT_EQ(a.meshes.size(), 2u);
  const MeshAnimationDesc& prop = a.meshes[0];
  EXPECT_EQ(prop.listIndex, 0u);
  EXPECT_EQ(prop.objectIndex, std::optional<std::size_t>(0));
  EXPECT_EQ(prop.name, "prop");
  EXPECT_TRUE(prop.sequence.empty());
  ASSERT_EQ(prop.keyframes.size(), 2u);
  EXPECT_DOUBLE_EQ(prop.keyframes[0].frame, 1);
  expectVec(prop.keyframes[0].transform.translate, 1, 2, 3);
  expectVec(prop.keyframes[0].transform.rotateDegrees, 0, 0, 90);
  expectVec(prop.keyframes[0].transform.scale, 2, 2, 2);
  expectLoc(prop.keyframes[0].loc, "seq.yaml", 19, 9);
  EXPECT_DOUBLE_EQ(prop.keyframes[1].frame, 12.5);
  expectVec(prop.keyframes[1].transform.translate, 0, 0, 0);
  expectVec(prop.keyframes[1].transform.rotateDegrees, 0, 0, 0);
  expectVec(prop.keyframes[1].transform.scale, 1, 2, 3);
  const MeshAnimationDesc& wave = a.meshes[1];
  EXPECT_EQ(wave.listIndex, 1u);
  EXPECT_FALSE(wave.objectIndex.has_value());
  EXPECT_EQ(wave.name, "wave_%04d");
  EXPECT_EQ(wave.sequence, m_dir / "meshes/wave_%04d.obj");
  expectLoc(wave.sequenceLoc, "seq.yaml", 21, 15);
  EXPECT_FLOAT_EQ(wave.material.color.g, 0.5f);  // the named material, resolved
  EXPECT_TRUE(wave.sheet);
  EXPECT_DOUBLE_EQ(wave.creaseAngleDegrees, 60);
  expectVec(wave.transform.translate, 0, 0, 1);
  EXPECT_TRUE(wave.keyframes.empty());

  EXPECT_FALSE(a.cameraOrbit.has_value());
  ASSERT_TRUE(a.cameraPath.has_value());
  const CameraPathDesc& path = *a.cameraPath;
  EXPECT_TRUE(path.constantSpeed);
  expectLoc(path.loc, "seq.yaml", 30, 5);
  ASSERT_EQ(path.keys.size(), 2u);
  const CameraPathKeyDesc& k0 = path.keys[0];
  EXPECT_EQ(k0.frame, std::optional<double>(1));
  EXPECT_FALSE(k0.time.has_value());
  expectVec(k0.position, 0, 0, 10);
  expectVec(k0.lookAt, 0, 0, 0);
  expectVec(k0.up, 0, 1, 0);             // camera.up
  EXPECT_DOUBLE_EQ(k0.fovYDegrees, 50);  // camera.fov_y
  expectLoc(k0.loc, "seq.yaml", 32, 9);
  const CameraPathKeyDesc& k1 = path.keys[1];
  EXPECT_FALSE(k1.frame.has_value());
  EXPECT_EQ(k1.time, std::optional<double>(2));
  expectVec(k1.position, 10, 0, 0);
  expectVec(k1.lookAt, 0, 0, 1);
  expectVec(k1.up, 0, 0, 1);
  EXPECT_DOUBLE_EQ(k1.fovYDegrees, 30);
  // No static position: a single-frame render uses the first key.
  expectVec(s.camera.position, 0, 0, 10);
  expectVec(s.camera.lookAt, 0, 0, 0);
  expectVec(s.camera.up, 0, 1, 0);
  EXPECT_DOUBLE_EQ(s.camera.fovYDegrees, 50);

  ASSERT_TRUE(a.stereo.has_value());
  EXPECT_DOUBLE_EQ(a.stereo->interaxial, 0.1);
  EXPECT_DOUBLE_EQ(a.stereo->convergence, 5);
  EXPECT_EQ(a.stereo->layout, StereoDesc::Layout::Separate);
  expectLoc(a.stereo->loc, "seq.yaml", 35, 3);

  EXPECT_EQ(s.output.exr, m_dir / "out/a.%V.####.exr");  // kept as written, resolved
  EXPECT_EQ(s.output.png, m_dir / "out/a_%v_%04d.png");
}

TEST_F(AnimationKeys, PvdSceneWithOrbitAndDefaultStereo) {
  const Scene s = parseScene(test::kPvdOrbitScene, m_dir, "pvd.yaml");
  const AnimationDesc& a = s.animation;
  EXPECT_DOUBLE_EQ(a.fps, 12);
  EXPECT_EQ(a.frames, "");
  EXPECT_FALSE(a.framesLoc.known());
  ASSERT_TRUE(s.animation.volume.has_value());
  ASSERT_TRUE(a.volume.has_value());
  EXPECT_EQ(a.volume->source, Series::Source::Pvd);
  EXPECT_EQ(a.volume->path, m_dir / "series/run.pvd");
  EXPECT_FALSE(a.volume->format.has_value());  // the collection's files decide
  EXPECT_EQ(a.volume->arrayName, "pressure");
  EXPECT_EQ(a.volume->grid, "");
  EXPECT_EQ(a.volume->interpolation, Series::Interpolation::Nearest);
  EXPECT_EQ(a.volume->sequenceEnd, Series::SequenceEnd::Repeat);

  EXPECT_FALSE(a.cameraPath.has_value());
  ASSERT_TRUE(a.cameraOrbit.has_value());
  const CameraOrbitDesc& o = *a.cameraOrbit;
  expectVec(o.center, 1, 2, 3);
  EXPECT_DOUBLE_EQ(o.radius, 4);
  EXPECT_DOUBLE_EQ(o.height, 5);
  EXPECT_DOUBLE_EQ(o.targetHeight, 2.5);
  EXPECT_DOUBLE_EQ(o.startDegrees, 90);
  EXPECT_EQ(o.degreesPerSecond, std::optional<double>(15));
  EXPECT_FALSE(o.turns.has_value());
  expectLoc(o.loc, "pvd.yaml", 9, 5);  // the map starts at its first key
  // Single frame: the orbit camera at start_degrees (90: on the +y side of the center).
  expectVec(s.camera.position, 1, 6, 5);
  expectVec(s.camera.lookAt, 1, 2, 2.5);
  expectVec(s.camera.up, 0, 0, 1);

  ASSERT_TRUE(a.stereo.has_value());
  EXPECT_DOUBLE_EQ(a.stereo->interaxial, 0.065);
  EXPECT_DOUBLE_EQ(a.stereo->convergence, 3.0);
  EXPECT_EQ(a.stereo->layout, StereoDesc::Layout::Multiview);
  EXPECT_EQ(s.output.exr, m_dir / "out/pvd.exr");
}

TEST_F(AnimationKeys, VdbFileIsAOneStepSeriesAndStaticCameraStays) {
  const Scene s = parseScene(test::kVdbTurnsScene, m_dir, "vdb.yaml");
  ASSERT_TRUE(s.animation.volume.has_value());
  const Series& v = *s.animation.volume;
  EXPECT_EQ(v.source, Series::Source::File);
  EXPECT_EQ(v.format, std::optional<Series::Format>(Series::Format::Vdb));
  EXPECT_EQ(v.path, m_dir / "grids/smoke.vdb");
  EXPECT_EQ(v.grid, "temperature");
  EXPECT_EQ(v.inactive, Series::Inactive::NoData);
  EXPECT_EQ(v.interpolation, Series::Interpolation::Hold);
  EXPECT_EQ(v.sequenceEnd, Series::SequenceEnd::Extend);
  ASSERT_TRUE(s.animation.cameraOrbit.has_value());
  const CameraOrbitDesc& o = *s.animation.cameraOrbit;
  EXPECT_EQ(o.turns, std::optional<double>(-1.5));
  EXPECT_FALSE(o.degreesPerSecond.has_value());
  EXPECT_DOUBLE_EQ(o.height, 0);  // center.z
  EXPECT_DOUBLE_EQ(o.targetHeight, 0);
  EXPECT_DOUBLE_EQ(o.startDegrees, 0);
  expectVec(s.camera.position, 0, -5, 0);  // the static camera wins for a single frame
}

TEST_F(AnimationKeys, VtrFileAndUppercaseExtensionsAreDescribed) {
  test::writeFile(m_dir / "grid.vtr", "not read\n");
  test::writeFile(m_dir / "GRID.VDB", "not read\n");
  const Scene vtr = parse(std::string("volume: {file: grid.vtr, array: rho}\n") + kCamera);
  ASSERT_TRUE(vtr.animation.volume.has_value());
  EXPECT_EQ(vtr.animation.volume->format, std::optional<Series::Format>(Series::Format::Vtr));
  EXPECT_EQ(vtr.animation.volume->arrayName, "rho");
  const Scene vdb = parse(std::string("volume: {file: GRID.VDB, grid: g}\n") + kCamera);
  EXPECT_EQ(vdb.animation.volume->format, std::optional<Series::Format>(Series::Format::Vdb));
  const Scene vtkSeq = parse(std::string("volume: {sequence: 'steps/g_%d.vtk'}\n") + kCamera);
  EXPECT_EQ(vtkSeq.animation.volume->format, std::optional<Series::Format>(Series::Format::LegacyVtk));
}

TEST_F(AnimationKeys, SceneWithoutAnimationKeysHasAnEmptyAnimation) {
  const Scene s = parse(std::string("volume: {file: grid.vtk}\n") + kMesh + kCamera);
  ASSERT_TRUE(s.animation.volume.has_value());  // one file: a one-step series like any other
  EXPECT_EQ(s.animation.volume->source, AnimatedVolumeDesc::Source::File);
  const AnimationDesc& a = s.animation;
  EXPECT_DOUBLE_EQ(a.fps, 24);
  EXPECT_EQ(a.frames, "");
  EXPECT_DOUBLE_EQ(a.timeOffset, 0);
  EXPECT_EQ(a.residentSteps, 2);
  EXPECT_TRUE(a.meshes.empty());
  EXPECT_FALSE(a.cameraPath.has_value());
  EXPECT_FALSE(a.cameraOrbit.has_value());
  EXPECT_FALSE(a.stereo.has_value());
  EXPECT_EQ(s.objects.size(), 1u);
}

TEST_F(AnimationKeys, Defaults) {
  const Scene s = parse(
      "animation: {}\n"
      "volume: {sequence: 'v.####.vtk'}\n"
      "meshes:\n"
      "  - file: tetra.obj\n"
      "    keyframes: [{frame: 3}]\n"
      "camera:\n"
      "  path: {keys: [{time: 0, position: [0, -5, 0], look_at: [0, 0, 0]}]}\n"
      "stereo:\n");
  const AnimationDesc& a = s.animation;
  EXPECT_DOUBLE_EQ(a.fps, 24);
  EXPECT_EQ(a.frames, "");
  EXPECT_DOUBLE_EQ(a.timeOffset, 0);
  EXPECT_EQ(a.residentSteps, 2);
  ASSERT_TRUE(a.volume.has_value());
  EXPECT_EQ(a.volume->grid, "");
  EXPECT_EQ(a.volume->arrayName, "");
  EXPECT_DOUBLE_EQ(a.volume->firstStepTime, 0);
  EXPECT_DOUBLE_EQ(a.volume->stepIntervalSeconds, 0);
  EXPECT_EQ(a.volume->interpolation, Series::Interpolation::Hold);
  EXPECT_EQ(a.volume->sequenceEnd, Series::SequenceEnd::Extend);
  ASSERT_EQ(a.meshes.size(), 1u);
  EXPECT_EQ(a.meshes[0].name, "tetra");
  ASSERT_EQ(a.meshes[0].keyframes.size(), 1u);
  const Transform& k = a.meshes[0].keyframes[0].transform;
  expectVec(k.scale, 1, 1, 1);
  expectVec(k.rotateDegrees, 0, 0, 0);
  expectVec(k.translate, 0, 0, 0);
  ASSERT_TRUE(a.cameraPath.has_value());
  EXPECT_FALSE(a.cameraPath->constantSpeed);
  expectVec(a.cameraPath->keys[0].up, 0, 0, 1);
  EXPECT_DOUBLE_EQ(a.cameraPath->keys[0].fovYDegrees, 40);
  ASSERT_TRUE(a.stereo.has_value());  // an empty section turns stereo on with the defaults
  EXPECT_DOUBLE_EQ(a.stereo->interaxial, 0.065);
  EXPECT_DOUBLE_EQ(a.stereo->convergence, 3.0);
  EXPECT_EQ(a.stereo->layout, StereoDesc::Layout::Multiview);
}

TEST_F(AnimationKeys, OrbitOnlySceneNeedsNoStaticPosition) {
  const Scene s = parse(kMesh + "camera: {orbit: {center: [0, 0, 1], radius: 3, degrees_per_second: 10}}\n");
  ASSERT_TRUE(s.animation.cameraOrbit.has_value());
  EXPECT_DOUBLE_EQ(s.animation.cameraOrbit->height, 1);
  EXPECT_DOUBLE_EQ(s.animation.cameraOrbit->targetHeight, 1);
  expectVec(s.camera.position, 3, 0, 1);
  expectVec(s.camera.lookAt, 0, 0, 1);
}

TEST_F(AnimationKeys, LoadSceneResolvesPatternsAgainstTheSceneDirectoryAndChecksNoSequenceFile) {
  test::writeFile(m_dir / "shots/booth.yaml",
                  "volume: {sequence: ../sim/d.%04d.vtr}\n"
                  "meshes: [{sequence: /abs/m.####.obj}, {file: ../tetra.obj}]\n"
                  "camera: {position: [0, -5, 0], look_at: [0, 0, 0]}\n"
                  "output: {exr: renders/b.####.exr}\n");
  const Scene s = loadScene(m_dir / "shots/booth.yaml");
  ASSERT_TRUE(s.animation.volume.has_value());
  EXPECT_EQ(s.animation.volume->path, m_dir / "sim/d.%04d.vtr");
  expectLoc(s.animation.volume->pathLoc, (m_dir / "shots/booth.yaml").string(), 1, 20);
  ASSERT_EQ(s.animation.meshes.size(), 1u);
  EXPECT_EQ(s.animation.meshes[0].sequence, fs::path("/abs/m.####.obj"));
  EXPECT_EQ(s.animation.meshes[0].listIndex, 0u);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.output.exr, m_dir / "shots/renders/b.####.exr");
}

TEST_F(AnimationKeys, MixedFrameAndTimeKeysAreOrderedOnTheSceneClock) {
  // frame 13 is at 0.5 s at 24 fps: a time key at 0.6 s comes after it.
  const Scene s = parse(kMesh +
                        "camera:\n"
                        "  path:\n"
                        "    keys:\n"
                        "      - {frame: 13, position: [0, -5, 0], look_at: [0, 0, 0]}\n"
                        "      - {time: 0.6, position: [0, -6, 0], look_at: [0, 0, 0]}\n");
  EXPECT_EQ(s.animation.cameraPath->keys.size(), 2u);
}

TEST(FilePattern, PlaceholdersFollowThePipelineGrammar) {
  EXPECT_TRUE(scanFilePattern("a.####.vdb").frame);
  EXPECT_TRUE(scanFilePattern("a_%d.vtr").frame);
  EXPECT_TRUE(scanFilePattern("a_%04d.vtr").frame);
  EXPECT_TRUE(scanFilePattern("a_%032d.vtr").frame);
  EXPECT_FALSE(scanFilePattern("a.vdb").frame);
  EXPECT_FALSE(scanFilePattern("a_%%d.vdb").frame);  // a literal "%d"
  EXPECT_TRUE(scanFilePattern("f.%V.exr").view);
  EXPECT_TRUE(scanFilePattern("f.%v.exr").view);
  EXPECT_FALSE(scanFilePattern("f.%%V.exr").view);
  EXPECT_FALSE(scanFilePattern("f.%V.exr").frame);
  EXPECT_EQ(scanFilePattern("a_%4d.vtr").error, "'%4d' is not a placeholder");
  EXPECT_EQ(scanFilePattern("a_%0d.vtr").error, "'%0d' is not a placeholder");
  EXPECT_EQ(scanFilePattern("a_%033d.vtr").error, "'%033d' is not a placeholder");
  EXPECT_EQ(scanFilePattern("100%").error, "'%' is not a placeholder");
  EXPECT_EQ(scanFilePattern(std::string(33, '#')).error, "a run of more than 32 '#'");
  EXPECT_EQ(scanFilePattern("a_%%_%V_####").error, "");
}

// --- errors ------------------------------------------------------------------------------------

TEST_F(AnimationKeys, AnimationSectionErrors) {
  const std::string base = kMesh + kCamera;
  EXPECT_EQ(errorOf(base + "animation: {fps: 0}\n"),
            "scene.yaml:3:18: animation.fps must be a number > 0, got '0'");
  EXPECT_EQ(errorOf(base + "animation: {resident_steps: 0}\n"),
            "scene.yaml:3:29: animation.resident_steps must be an integer >= 1, got '0'");
  EXPECT_EQ(
      errorOf(base + "animation:\n  frames: ''\n"),
      "scene.yaml:4:11: animation.frames must be a frame spec such as \"1-48\" or \"1,5,10-20x2\", got an "
      "empty value (leave the key out to render the frames given on the command line)");
  EXPECT_EQ(errorOf(base + "animation: {fsp: 25}\n"),
            "scene.yaml:3:13: unknown key 'fsp' in 'animation'; did you mean 'fps'?");
  EXPECT_EQ(errorOf(base + "animation: {frames: [1, 48]}\n"),
            "scene.yaml:3:21: animation.frames must be a string, got a list");
}

TEST_F(AnimationKeys, VolumeSourcesAreAlternatives) {
  EXPECT_EQ(errorOf(std::string("volume:\n  file: grid.vtk\n  sequence: v.####.vtk\n") + kCamera),
            "scene.yaml:3:3: volume.sequence cannot be combined with volume.file; give exactly one of file, "
            "sequence, pvd");
  EXPECT_EQ(
      errorOf(std::string("volume:\n  pvd: series/run.pvd\n  file: grid.vtk\n") + kCamera),
      "scene.yaml:3:3: volume.file cannot be combined with volume.pvd; give exactly one of file, sequence, "
      "pvd");
  EXPECT_EQ(errorOf(std::string("volume: {grid: x}\n") + kCamera),
            "scene.yaml:1:9: missing required key 'file' in 'volume'");
  EXPECT_EQ(errorOf(std::string("volume: {sequnce: 'a.####.vdb'}\n") + kCamera),
            "scene.yaml:1:10: unknown key 'sequnce' in 'volume'; did you mean 'sequence'?");
}

TEST_F(AnimationKeys, SequencePatternNeedsAFramePlaceholderInItsFileName) {
  EXPECT_EQ(errorOf(std::string("volume:\n  sequence: sim/plume.vdb\n") + kCamera),
            "scene.yaml:2:13: volume.sequence must contain a frame placeholder in its file name ('####' or "
            "%04d), e.g. plume.####.vdb; got 'sim/plume.vdb'");
  EXPECT_EQ(
      errorOf(std::string("volume:\n  sequence: sim_####/plume.vdb\n") + kCamera),
      "scene.yaml:2:13: volume.sequence 'sim_####/plume.vdb' has a frame placeholder in its directory; it "
      "may only be in the file name");
  EXPECT_EQ(errorOf(std::string("volume:\n  sequence: plume.%s.vdb\n") + kCamera),
            "scene.yaml:2:13: volume.sequence 'plume.%s.vdb': '%s' is not a placeholder; use #### or %04d "
            "(zero-padded frame number), %d (unpadded) or %% (a literal %)");
  EXPECT_EQ(errorOf(std::string("volume:\n  sequence: '100%%.vdb'\n") + kCamera),
            "scene.yaml:2:13: volume.sequence must contain a frame placeholder in its file name ('####' or "
            "%04d), e.g. plume.####.vdb; got '100%%.vdb'");
  EXPECT_EQ(errorOf(std::string("volume:\n  sequence: ''\n") + kCamera),
            "scene.yaml:2:13: volume.sequence must be a file path, got an empty value");
  EXPECT_EQ(
      errorOf("meshes:\n  - sequence: wave.obj\n" + std::string(kCamera)),
      "scene.yaml:2:15: meshes[0].sequence must contain a frame placeholder in its file name ('####' or "
      "%04d), e.g. mesh.####.obj; got 'wave.obj'");
}

TEST_F(AnimationKeys, GridAndArrayBelongToTheirFileKinds) {
  EXPECT_EQ(
      errorOf(std::string("volume:\n  file: grid.vtk\n  grid: density\n") + kCamera),
      "scene.yaml:3:3: volume.grid applies only to OpenVDB (.vdb) files, and volume.file 'grid.vtk' is a "
      "legacy VTK file; remove volume.grid (volume.array names the array of a VTK file)");
  EXPECT_EQ(
      errorOf(std::string("volume:\n  sequence: s/a.####.vtr\n  grid: density\n") + kCamera),
      "scene.yaml:3:3: volume.grid applies only to OpenVDB (.vdb) files, and volume.sequence "
      "'s/a.####.vtr' names VTK XML (.vtr) files; remove volume.grid (volume.array names the array of a "
      "VTK file)");
  EXPECT_EQ(errorOf(std::string("volume:\n  file: grids/smoke.vdb\n  array: density\n") + kCamera),
            "scene.yaml:3:3: volume.array names an array of a VTK file, and volume.file 'grids/smoke.vdb' is "
            "an OpenVDB (.vdb) file; use volume.grid for the grid name");
  // A collection's files may be of any kind: both names are accepted, the pipeline checks them.
  EXPECT_NO_THROW(parse(std::string("volume: {pvd: series/run.pvd, grid: g}\n") + kCamera));
  EXPECT_EQ(errorOf(std::string("volume:\n  file: grid.vtk\n  inactive: value\n") + kCamera),
            "scene.yaml:3:3: volume.inactive applies only to OpenVDB (.vdb) files, whose voxels can be "
            "inactive, and volume.file 'grid.vtk' is a legacy VTK file; remove volume.inactive");
  EXPECT_EQ(parse(std::string("volume: {file: grids/smoke.vdb}\n") + kCamera).animation.volume->inactive,
            Series::Inactive::Value);
  const std::string bad =
      errorOf(std::string("volume:\n  file: grids/smoke.vdb\n  inactive: zero\n") + kCamera);
  EXPECT_NE(bad.find("scene.yaml:3:13"), std::string::npos) << bad;
  EXPECT_NE(bad.find("no_data"), std::string::npos) << bad;
}

TEST_F(AnimationKeys, TimeStepKeysNeedATimeSeries) {
  EXPECT_EQ(
      errorOf(std::string("volume:\n  file: grid.vtk\n  interpolation: linear\n") + kCamera),
      "scene.yaml:3:3: volume.interpolation applies only to a time series (volume.sequence or volume.pvd); "
      "volume.file is one volume, shown in every frame");
  EXPECT_EQ(
      errorOf(std::string("volume:\n  file: grid.vtk\n  step_interval: 1\n") + kCamera),
      "scene.yaml:3:3: volume.step_interval applies only to volume.sequence; volume.file is one volume, "
      "shown in every frame");
  EXPECT_EQ(
      errorOf(std::string("volume:\n  pvd: series/run.pvd\n  first_step_time: 2\n") + kCamera),
      "scene.yaml:3:3: volume.first_step_time applies only to volume.sequence; volume.pvd gives the time "
      "of each step");
  EXPECT_EQ(errorOf(std::string("volume:\n  sequence: a.####.vdb\n  step_interval: -1\n") + kCamera),
            "scene.yaml:3:18: volume.step_interval must be a number >= 0, got '-1'");
}

TEST_F(AnimationKeys, EnumsListTheirValidNames) {
  EXPECT_EQ(errorOf(std::string("volume: {sequence: a.####.vdb, interpolation: cubic}\n") + kCamera),
            "scene.yaml:1:47: volume.interpolation must be one of hold, nearest, linear; got 'cubic'");
  EXPECT_EQ(errorOf(std::string("volume: {sequence: a.####.vdb, sequence_end: pingpong}\n") + kCamera),
            "scene.yaml:1:46: volume.sequence_end must be one of clip, extend, repeat, ping_pong; got "
            "'pingpong'; did you mean 'ping_pong'?");
  EXPECT_EQ(errorOf(kMesh + kCamera + "stereo: {layout: side_by_side}\n"),
            "scene.yaml:3:18: stereo.layout must be one of multiview, separate; got 'side_by_side'");
}

TEST_F(AnimationKeys, MeshSourcesAndKeyframes) {
  EXPECT_EQ(errorOf("meshes:\n  - {file: tetra.obj, sequence: m.####.obj}\n" + std::string(kCamera)),
            "scene.yaml:2:23: meshes[0].sequence cannot be combined with meshes[0].file; give exactly one of "
            "file, sequence");
  EXPECT_EQ(
      errorOf("meshes:\n  - file: tetra.obj\n    keyframes:\n      - {frame: 5}\n      - {frame: 5}\n" +
              std::string(kCamera)),
      "scene.yaml:5:17: meshes[0].keyframes[1].frame (5) must be greater than the previous keyframe's (5): "
      "keyframes must be sorted by frame, strictly increasing");
  EXPECT_EQ(errorOf("meshes:\n  - file: tetra.obj\n    keyframes: [{translate: [1, 0, 0]}]\n" +
                    std::string(kCamera)),
            "scene.yaml:3:17: missing required key 'frame' in 'meshes[0].keyframes[0]'");
  EXPECT_EQ(
      errorOf("meshes:\n  - file: tetra.obj\n    keyframes: [{frame: 1, scale: 0}]\n" + std::string(kCamera)),
      "scene.yaml:3:35: meshes[0].keyframes[0].scale must not be zero on any axis (it would flatten the "
      "mesh)");
  EXPECT_EQ(
      errorOf("meshes:\n  - file: tetra.obj\n    keyframes: [{frame: 1, rotate: [0, 0, 1]}]\n" +
              std::string(kCamera)),
      "scene.yaml:3:28: unknown key 'rotate' in 'meshes[0].keyframes[0]'; did you mean 'rotate_degrees'?");
}

TEST_F(AnimationKeys, PathAndOrbitAreAlternatives) {
  EXPECT_EQ(
      errorOf(kMesh + "camera:\n"
                      "  path: {keys: [{frame: 1, position: [0, -5, 0], look_at: [0, 0, 0]}]}\n"
                      "  orbit: {center: [0, 0, 0], radius: 1, turns: 1}\n"),
      "scene.yaml:4:3: camera.orbit cannot be combined with camera.path; give at most one of path, orbit");
  EXPECT_EQ(
      errorOf(kMesh + "camera:\n  position: [0, -5, 0]\n  orbit: {center: [0, 0, 0], radius: 1, turns: 1}\n"),
      "scene.yaml:3:3: missing required key 'look_at' in 'camera'");
}

TEST_F(AnimationKeys, PathKeyErrors) {
  const std::string head = kMesh + "camera:\n  path:\n    keys:\n";
  const std::string pose = "position: [0, -5, 0], look_at: [0, 0, 0]";
  EXPECT_EQ(errorOf(head + "      - {" + pose + "}\n"),
            "scene.yaml:5:9: missing required key 'frame' or 'time' in 'camera.path.keys[0]'");
  EXPECT_EQ(
      errorOf(head + "      - {frame: 1, time: 0, " + pose + "}\n"),
      "scene.yaml:5:20: camera.path.keys[0].time cannot be combined with camera.path.keys[0].frame; give "
      "exactly one of frame, time");
  EXPECT_EQ(
      errorOf(kMesh + "camera:\n  path: {keys: []}\n"),
      "scene.yaml:3:16: camera.path.keys must hold at least one key, e.g. {frame: 1, position: [0, -5, 1], "
      "look_at: [0, 0, 0]}");
  EXPECT_EQ(errorOf(kMesh + "camera:\n  path: {constant_speed: true}\n"),
            "scene.yaml:3:9: missing required key 'keys' in 'camera.path'");
  EXPECT_EQ(errorOf(head + "      - {frame: 1, look_at: [0, 0, 0]}\n"),
            "scene.yaml:5:9: missing required key 'position' in 'camera.path.keys[0]'");
  EXPECT_EQ(errorOf(head + "      - {frame: 1, " + pose + ", fov_y: 0}\n"),
            "scene.yaml:5:69: camera.path.keys[0].fov_y must be a number in (0, 180), got '0'");
  EXPECT_EQ(errorOf(head + "      - {frame: 1, " + pose + ", lookat: [0, 0, 0]}\n"),
            "scene.yaml:5:62: unknown key 'lookat' in 'camera.path.keys[0]'; did you mean 'look_at'?");
}

TEST_F(AnimationKeys, PathKeysStrictlyIncreasingInTime) {
  const std::string head = kMesh + "camera:\n  path:\n    keys:\n";
  const std::string pose = "position: [0, -5, 0], look_at: [0, 0, 0]";
  EXPECT_EQ(
      errorOf(head + "      - {frame: 5, " + pose + "}\n      - {frame: 5, " + pose + "}\n"),
      "scene.yaml:6:17: camera.path.keys[1].frame (5) must be greater than the previous key's frame (5): "
      "path keys must be strictly increasing in time");
  EXPECT_EQ(
      errorOf(head + "      - {time: 2, " + pose + "}\n      - {time: 1.5, " + pose + "}\n"),
      "scene.yaml:6:16: camera.path.keys[1].time (1.5) must be greater than the previous key's time (2): "
      "path keys must be strictly increasing in time");
  // frame 13 at 24 fps from time_offset 0 is at 0.5 s.
  EXPECT_EQ(
      errorOf(head + "      - {frame: 13, " + pose + "}\n      - {time: 0.5, " + pose + "}\n"),
      "scene.yaml:6:16: camera.path.keys[1].time (0.5) is not after the previous key's frame (13), which "
      "is at time 0.5 (frame f is at animation.time_offset + (f - 1) / animation.fps, here 0 + (f - 1) / "
      "24): path keys must be strictly increasing in time");
  EXPECT_EQ(
      errorOf("animation: {fps: 10, time_offset: 1}\n" + head + "      - {time: 2, " + pose +
              "}\n      - {frame: 11, " + pose + "}\n"),
      "scene.yaml:7:17: camera.path.keys[1].frame (11) is at time 2, not after the previous key's time (2) "
      "(frame f is at animation.time_offset + (f - 1) / animation.fps, here 1 + (f - 1) / 10): path keys "
      "must be strictly increasing in time");
}

TEST_F(AnimationKeys, PathKeyCameraGeometry) {
  const std::string head = kMesh + "camera:\n  path:\n    keys:\n";
  EXPECT_EQ(
      errorOf(head + "      - {frame: 1, position: [1, 2, 3], look_at: [1, 2, 3]}\n"),
      "scene.yaml:5:50: camera.path.keys[0].look_at must differ from camera.path.keys[0].position (both "
      "are [1, 2, 3])");
  EXPECT_EQ(
      errorOf(head + "      - {frame: 1, position: [0, 0, 5], look_at: [0, 0, 0]}\n"),
      "scene.yaml:5:9: camera.path.keys[0].up (default [0, 0, 1]) is parallel to the view direction [0, 0, "
      "-5] (from camera.path.keys[0].position to camera.path.keys[0].look_at); choose an up vector that is "
      "not, e.g. [0, 1, 0]");
  EXPECT_EQ(errorOf(head + "      - {frame: 1, position: [0, -5, 0], look_at: [0, 0, 0], up: [0, 0, 0]}\n"),
            "scene.yaml:5:66: camera.path.keys[0].up must not be the zero vector");
}

TEST_F(AnimationKeys, OrbitErrors) {
  const std::string head = kMesh + "camera:\n  orbit: ";
  EXPECT_EQ(errorOf(head + "{center: [0, 0, 0], radius: 2}\n"),
            "scene.yaml:3:10: missing required key 'degrees_per_second' or 'turns' in 'camera.orbit'");
  EXPECT_EQ(
      errorOf(head + "{center: [0, 0, 0], radius: 2, turns: 1, degrees_per_second: 5}\n"),
      "scene.yaml:3:51: camera.orbit.degrees_per_second cannot be combined with camera.orbit.turns; give "
      "exactly one of degrees_per_second, turns");
  EXPECT_EQ(errorOf(head + "{center: [0, 0, 0], radius: 0, turns: 1}\n"),
            "scene.yaml:3:38: camera.orbit.radius must be a number > 0, got '0'");
  EXPECT_EQ(errorOf(head + "{radius: 2, turns: 1}\n"),
            "scene.yaml:3:10: missing required key 'center' in 'camera.orbit'");
  EXPECT_EQ(errorOf(head + "{center: [0, 0, 0], radius: 2, degrees_per_sec: 5}\n"),
            "scene.yaml:3:41: unknown key 'degrees_per_sec' in 'camera.orbit'; did you mean "
            "'degrees_per_second'?");
}

TEST_F(AnimationKeys, StereoErrors) {
  const std::string base = kMesh + kCamera;
  EXPECT_EQ(errorOf(base + "stereo: {interaxial: 0}\n"),
            "scene.yaml:3:22: stereo.interaxial must be a number > 0, got '0'");
  EXPECT_EQ(errorOf(base + "stereo: {convergence: -3}\n"),
            "scene.yaml:3:23: stereo.convergence must be a number > 0, got '-3'");
  EXPECT_EQ(errorOf(base + "output:\n  exr: out/f.####.exr\nstereo:\n  layout: separate\n"),
            "scene.yaml:4:8: output.exr must contain %V or %v (the view name, left / right): stereo.layout "
            "separate writes each view to its own file; got 'out/f.####.exr', e.g. use out/shot.%V.####.exr");
  EXPECT_EQ(
      errorOf(base + "stereo:\n  layout: separate\n"),
      "scene.yaml:4:11: stereo.layout separate writes each view to its own file, so output.exr must contain "
      "%V or %v (the view name, left / right), and the default 'scene.exr' does not; set output.exr, e.g. "
      "out/shot.%V.####.exr");
  EXPECT_EQ(errorOf(base + "stereo: {layout: separate}\noutput: {exr: 'out/%V.exr', png: out/p.png}\n"),
            "scene.yaml:4:34: output.png must contain %V or %v (the view name, left / right): stereo.layout "
            "separate writes each view to its own file; got 'out/p.png'");
  EXPECT_EQ(errorOf(kMesh + "camera: {projection: orthographic, position: [0, -5, 0], look_at: [0, 0, 0]}\n"
                            "stereo: {}\n"),
            "scene.yaml:3:9: stereo needs a perspective camera, and camera.projection is orthographic (two "
            "parallel orthographic views show no parallax); remove stereo or use a perspective camera");
  // multiview needs no view placeholder; %% is a literal, not a view.
  EXPECT_NO_THROW(parse(base + "stereo: {layout: multiview}\n"));
  EXPECT_CONTAINS(errorOf(base + "stereo: {layout: separate}\noutput: {exr: 'out/%%V.exr'}\n"),
                  "output.exr must contain %V or %v");
}

TEST_F(AnimationKeys, FilesNamedDirectlyMustExistSequencesNeedNot) {
  const std::string pvd = errorOf(std::string("volume:\n  pvd: nowhere.pvd\n") + kCamera);
  EXPECT_STARTS_WITH(pvd, "scene.yaml:2:8: volume.pvd: file not found: '");
  const std::string vdb = errorOf(std::string("volume:\n  file: nowhere.vdb\n") + kCamera);
  EXPECT_STARTS_WITH(vdb, "scene.yaml:2:9: volume.file: file not found: '");
  const std::string numbered = errorOf(std::string("volume:\n  file: sim/plume.####.vdb\n") + kCamera);
  EXPECT_STARTS_WITH(numbered, "scene.yaml:2:9: volume.file: file not found: '");
  EXPECT_CONTAINS(numbered,
                  "plume.####.vdb' (relative paths are resolved against the scene file's directory); "
                  "for numbered files use volume.sequence");
  EXPECT_CONTAINS(errorOf("meshes: [{file: 'm.%04d.obj'}]\n" + std::string(kCamera)),
                  "; for numbered files use meshes[0].sequence");
  EXPECT_EQ(errorOf(std::string("volume:\n  file: series/run.pvd\n") + kCamera),
            "scene.yaml:2:9: volume.file 'series/run.pvd' is a ParaView collection; name it with volume.pvd "
            "instead of volume.file");
  EXPECT_NO_THROW(parse(std::string("volume: {sequence: nowhere/v.####.vdb}\n") +
                        "meshes: [{sequence: nowhere/m.####.obj}]\n" + kCamera));
}

}  // namespace
}  // namespace voxsurf
