// AnimationPlan end to end at library level: scenes written as YAML plus tiny VTK sequences,
// loaded with loadScene, planned with makePlan and run through runFrameGraph with a
// SceneFrameSource. "Model only what a scene needs": the plan names exactly the steps the frames
// use and the graph loads exactly those; interpolation, sequence ends, index reuse, stereo views
// and chunks checked against values worked out by hand or an independent single-frame render.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "base/Error.h"
#include "field/ScalarField.h"
#include "pipeline/AnimationPlan.h"
#include "pipeline/FrameGraph.h"
#include "pipeline/SceneFrameSource.h"
#include "render/Renderer.h"
#include "scene/VolumeFile.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"
#include "volumeio/PvdReader.h"
#include "volumeio/VtkRectilinear.h"
#include "volumeio/VtrWriter.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;
using Steps = std::vector<std::pair<int, double>>;

/// The 3x3x3 non-uniform lattice every step shares: x {0, 0.5, 2}, y {0, 1, 2}, z {0, 1, 1.5}.
Lattice gridLattice() { return Lattice({0, 0.5, 2}, {0, 1, 2}, {0, 1, 1.5}); }

/// Node n (x fastest) of the field holds value(n).
template <typename F>
ScalarField gridField(F value) {
  Lattice L = gridLattice();
  std::vector<float> v(L.totalNodes());
  for (std::size_t n = 0; n < v.size(); ++n) v[n] = float(value(n));
  return ScalarField(std::move(L), std::move(v), "density");
}

ScalarField constantField(double value) {
  return gridField([&](std::size_t) { return value; });
}

/// Steps 0..count-1 as dir/seq/d.0000.vtk ...; step s holds the constant 0.05 (s + 1).
void writeConstantSequence(const fs::path& dir, int count) {
  for (int s = 0; s < count; ++s) {
    char name[32];
    std::snprintf(name, sizeof name, "seq/d.%04d.vtk", s);
    fs::create_directories(dir / "seq");
    writeVtkRectilinear(dir / name, constantField(0.05 * (s + 1)));
  }
}

fs::path stepFile(const fs::path& dir, int s) {
  char name[32];
  std::snprintf(name, sizeof name, "seq/d.%04d.vtk", s);
  return dir / name;
}

const char* const kClosedCubeObj =
    "v 0.5 0.5 0.25\nv 1.5 0.5 0.25\nv 1.5 1.5 0.25\nv 0.5 1.5 0.25\n"
    "v 0.5 0.5 1.25\nv 1.5 0.5 1.25\nv 1.5 1.5 1.25\nv 0.5 1.5 1.25\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 1 5 8 4\nf 2 3 7 6\n";

/// Transfer function, lighting, image and render settings shared by every scene (32x24).
const char* const kLook =
    "transfer_function:\n"
    "  points:\n"
    "    - {value: 0, color: [0, 0, 1], opacity: 0.3}\n"
    "    - {value: 1, color: [1, 0.5, 0], opacity: 0.9}\n"
    "image: {width: 32, height: 24}\n"
    "render: {tile_size: 8, threads: 2}\n";
const char* const kStaticCamera = "camera: {position: [1, -5, 0.75], look_at: [1, 1, 0.75]}\n";

Scene sceneFrom(const fs::path& dir, const std::string& yaml) {
  test::writeFile(dir / "scene.yaml", yaml + kLook);
  return loadScene(dir / "scene.yaml");
}

/// A SceneFrameSource that keeps the rendered views instead of writing files.
class CapturingSource : public SceneFrameSource {
 public:
  using SceneFrameSource::SceneFrameSource;
  void writeFrame(const FrameJob& job, const std::vector<Image>& views,
                  const std::vector<ErrorEstimate>&) override {
    std::lock_guard lock(m_mutex);
    EXPECT_EQ(frames.count(job.frame), 0u) << "frame " << job.frame << " written twice";
    frames[job.frame] = views;
  }
  std::map<int, std::vector<Image>> frames;

 private:
  std::mutex m_mutex;
};

FrameGraphStats runPlan(const AnimationPlan& plan, FrameSource& source) {
  FrameGraphOptions options;
  options.residentFrames = plan.residentSteps;
  return runFrameGraph(plan.jobs, source, options);
}

/// The reference for the graph: the core alone, assembled by hand (volume file, surfaces, index,
/// precomputed empty-space table for a dense volume, renderImage with the scene's camera).
Image renderAlone(const Scene& scene) {
  std::shared_ptr<const Volume> volume;
  if (scene.animation.volume)
    volume = loadVolumeFile(scene.animation.volume->path, scene.animation.volume->grid,
                            scene.animation.volume->arrayName);
  const Affine3 toVolume = volume ? volume->worldToVolume() : Affine3::identity();
  SurfaceSet surfaces;
  for (const SceneObject& o : scene.objects)
    surfaces.addObject(o.mesh, o.material, o.solid, o.name, toVolume);
  const SurfaceAccel accel =
      SurfaceAccel::build(volume ? &volume->lattice() : nullptr, surfaces, scene.settings.indexBuilder);
  RenderScene rs;
  rs.volume = volume.get();
  rs.transferFunction = TransferFunction(scene.transferFunction);
  rs.volumeShading = scene.volumeShading;
  rs.surfaces = &surfaces;
  rs.accel = &accel;
  rs.lighting = scene.lighting;
  if (const auto* dense = dynamic_cast<const ScalarField*>(volume.get()))
    rs.activeCells = ActiveCells(*dense, rs.transferFunction);
  return renderImage(rs, scene.camera, scene.settings);
}

/// Largest difference over R, G, B, A and depth (equal infinities count as 0).
double maxDifference(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return INFINITY;
  double d = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const Rgba& p = a.pixels[i];
    const Rgba& q = b.pixels[i];
    const float channels[4][2] = {{p.r, q.r}, {p.g, q.g}, {p.b, q.b}, {p.a, q.a}};
    for (const auto& c : channels) d = std::max(d, double(std::fabs(c[0] - c[1])));
    if (a.depth[i] != b.depth[i]) d = std::max(d, double(std::fabs(a.depth[i] - b.depth[i])));
  }
  return d;
}

bool sameBits(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Rgba)) == 0 &&
         std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0;
}

std::vector<int> framesOf(const AnimationPlan& plan) {
  std::vector<int> frames;
  for (const FrameJob& j : plan.jobs) frames.push_back(j.frame);
  return frames;
}

PlanOptions framesOption(const std::string& spec) {
  PlanOptions o;
  o.frames = spec;
  return o;
}

template <typename Fn>
std::string inputErrorText(Fn&& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError thrown)";
}

// The scene describes its volume and the pipeline loads it, for a still image too: a data error
// there names the scene key and its location, and a time step only where there are several.
TEST(AnimationPlan, VolumeLoadErrorsNameTheKeyAndItsLocation) {
  const fs::path dir = test::testDir();
  writeVtkRectilinear(dir / "grid.vtk", constantField(0.5));
  const Scene still =
      sceneFrom(dir, std::string("volume:\n  file: grid.vtk\n  array: nope\n") + kStaticCamera);
  const AnimationPlan plan = makePlan(still, {});
  ASSERT_EQ(plan.jobs.size(), 1u);
  EXPECT_FALSE(plan.animated);
  SceneFrameSource source(still, plan, FrameSink::Discard);
  const std::string message = inputErrorText([&] { runFramesSequentially(plan.jobs, source); });
  EXPECT_EQ(message.rfind((dir / "scene.yaml").string() + ":2:9: volume.file: ", 0), 0u) << message;
  EXPECT_EQ(message.find("time step"), std::string::npos) << message;

  test::writeFile(dir / "bad.vtk", "# vtk DataFile Version 3.0\nnot a grid\nASCII\nDATASET POLYDATA\n");
  const Scene bad = sceneFrom(dir, std::string("volume:\n  file: bad.vtk\n") + kStaticCamera);
  const AnimationPlan badPlan = makePlan(bad, {});
  SceneFrameSource badSource(bad, badPlan, FrameSink::Discard);
  const std::string badMessage = inputErrorText([&] { runFramesSequentially(badPlan.jobs, badSource); });
  EXPECT_EQ(badMessage.rfind((dir / "scene.yaml").string() + ":2:9: volume.file: ", 0), 0u) << badMessage;

  writeConstantSequence(dir, 2);
  const Scene series =
      sceneFrom(dir, std::string("volume:\n  sequence: seq/d.####.vtk\n  array: nope\n") + kStaticCamera);
  const AnimationPlan seriesPlan = makePlan(series, framesOption("1-2"));
  SceneFrameSource seriesSource(series, seriesPlan, FrameSink::Discard);
  const std::string seriesMessage =
      inputErrorText([&] { runFramesSequentially(seriesPlan.jobs, seriesSource); });
  EXPECT_EQ(seriesMessage.rfind((dir / "scene.yaml").string() + ":2:13: volume.sequence: time step 0: ", 0),
            0u)
      << seriesMessage;
}

// --- model only what a scene needs -----------------------------------------------------------

// 10 steps half a second apart at 4 fps: frames 3, 4, 5 are at 0.5, 0.75 and 1.0 s, so with
// hold they show steps 1, 1 and 2. The eight other step files are not VTK at all: reading any
// of them would throw.
TEST(AnimationPlan, ModelOnlyWhatASceneNeeds) {
  const fs::path dir = test::testDir();
  writeConstantSequence(dir, 10);
  for (int s : {0, 3, 4, 5, 6, 7, 8, 9}) test::writeFile(stepFile(dir, s), "not a VTK file\n");
  const Scene scene =
      sceneFrom(dir,
                "animation: {fps: 4}\n"
                "volume: {sequence: seq/d.####.vtk, step_interval: 0.5, interpolation: hold}\n"
                "output: {exr: out/f.####.exr}\n" +
                    std::string(kStaticCamera));
  const AnimationPlan plan = makePlan(scene, framesOption("3-5"));
  ASSERT_EQ(plan.steps.size(), 10u);
  for (int s = 0; s < 10; ++s) {
    EXPECT_EQ(plan.steps[std::size_t(s)].file, stepFile(dir, s));
    EXPECT_DOUBLE_EQ(plan.steps[std::size_t(s)].time, 0.5 * s);
  }
  EXPECT_EQ(plan.neededSteps, (std::vector<int>{1, 2}));
  ASSERT_EQ(framesOf(plan), (std::vector<int>{3, 4, 5}));
  EXPECT_EQ(plan.jobs[0].steps.steps, (Steps{{1, 1.0}}));
  EXPECT_EQ(plan.jobs[1].steps.steps, (Steps{{1, 1.0}}));
  EXPECT_EQ(plan.jobs[2].steps.steps, (Steps{{2, 1.0}}));

  SceneFrameSource source(scene, plan);
  const FrameGraphStats stats = runPlan(plan, source);
  EXPECT_EQ(source.volumeLoads(), int(plan.neededSteps.size()));
  EXPECT_EQ(stats.stepLoads, 2);
  EXPECT_EQ(stats.framesWritten, 3);
  std::set<std::string> written;
  for (const auto& e : fs::directory_iterator(dir / "out")) written.insert(e.path().filename().string());
  EXPECT_EQ(written, (std::set<std::string>{"f.0003.exr", "f.0004.exr", "f.0005.exr"}));

  const std::string text = describePlan(scene, plan);
  EXPECT_NE(text.find("volume steps needed: 2 of 10\n"), std::string::npos) << text;
  for (int s = 0; s < 10; ++s) {
    const bool listed = text.find(stepFile(dir, s).string()) != std::string::npos;
    EXPECT_EQ(listed, s == 1 || s == 2) << "step " << s << "\n" << text;
  }
}

// --- linear interpolation --------------------------------------------------------------------

// Two steps 1 s apart at 4 fps: frame 2 is a quarter of the way from step 0 to step 1, frame 4
// three quarters. Each must match a single-frame render of the blended field written as one
// .vtk (the independent reference) within 1e-6.
TEST(AnimationPlan, LinearInterpolationMatchesARenderOfTheBlendedField) {
  const fs::path dir = test::testDir();
  const ScalarField a = gridField([](std::size_t n) { return double(n) / 26.0; });
  const ScalarField b = gridField([](std::size_t n) { return 0.9 - 0.8 * double((n * 7) % 27) / 26.0; });
  fs::create_directories(dir / "seq");
  writeVtkRectilinear(stepFile(dir, 0), a);
  writeVtkRectilinear(stepFile(dir, 1), b);
  const Scene scene =
      sceneFrom(dir,
                "animation: {fps: 4}\n"
                "volume: {sequence: seq/d.####.vtk, step_interval: 1, interpolation: linear}\n"
                "output: {exr: out/f.####.exr}\n" +
                    std::string(kStaticCamera));
  const AnimationPlan plan = makePlan(scene, framesOption("2,4"));
  ASSERT_EQ(framesOf(plan), (std::vector<int>{2, 4}));
  EXPECT_EQ(plan.jobs[0].steps.steps, (Steps{{0, 0.75}, {1, 0.25}}));
  EXPECT_EQ(plan.jobs[1].steps.steps, (Steps{{0, 0.25}, {1, 0.75}}));
  CapturingSource source(scene, plan);
  const FrameGraphStats stats = runPlan(plan, source);
  EXPECT_EQ(stats.stepLoads, 2);
  ASSERT_EQ(source.frames.size(), 2u);

  std::vector<Image> references;
  for (const auto& [frame, w] : {std::pair{2, 0.25}, {4, 0.75}}) {
    const fs::path refDir = dir / ("reference" + std::to_string(frame));
    fs::create_directories(refDir);
    std::vector<float> blend(a.values().size());
    for (std::size_t n = 0; n < blend.size(); ++n)
      blend[n] = float((1 - w) * double(a.values()[n]) + w * double(b.values()[n]));
    writeVtkRectilinear(refDir / "blend.vtk", ScalarField(gridLattice(), blend, "density"));
    const Scene reference = sceneFrom(
        refDir, "volume: {file: blend.vtk}\noutput: {exr: out/r.exr}\n" + std::string(kStaticCamera));
    references.push_back(renderAlone(reference));
    EXPECT_LE(maxDifference(source.frames.at(frame).at(0), references.back()), 1e-6) << "frame " << frame;
  }
  EXPECT_GT(maxDifference(references[0], references[1]), 1e-3) << "the two blends should look different";
}

// --- sequence ends ---------------------------------------------------------------------------

// Ten steps, step s at frame s + 1 (fps 1, one file per frame). Frames before the first and
// after the last step resolve per mode; "-" is a clipped frame (no volume).
TEST(AnimationPlan, SequenceEndModesResolveFramesOutsideTheSteps) {
  const fs::path dir = test::testDir();
  writeConstantSequence(dir, 10);
  const std::vector<int> frames = {0, 1, 10, 11, 15, 19, 20};
  const std::map<std::string, std::vector<int>> expected = {
      {"extend", {0, 0, 9, 9, 9, 9, 9}},
      {"clip", {-1, 0, 9, -1, -1, -1, -1}},
      {"repeat", {9, 0, 9, 0, 4, 8, 9}},
      {"ping_pong", {1, 0, 9, 8, 4, 0, 1}},
  };
  for (const auto& [mode, steps] : expected) {
    const Scene scene = sceneFrom(dir,
                                  "animation: {fps: 1}\n"
                                  "volume: {sequence: seq/d.####.vtk, sequence_end: " +
                                      mode + "}\noutput: {exr: out/f.####.exr}\n" + kStaticCamera);
    const AnimationPlan plan = makePlan(scene, framesOption("0-1,10-11,15,19-20"));
    ASSERT_EQ(framesOf(plan), frames) << mode;
    std::set<int> needed;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const Steps want = steps[i] < 0 ? Steps{} : Steps{{steps[i], 1.0}};
      EXPECT_EQ(plan.jobs[i].steps.steps, want) << mode << ", frame " << frames[i];
      if (steps[i] >= 0) needed.insert(steps[i]);
    }
    EXPECT_EQ(plan.neededSteps, std::vector<int>(needed.begin(), needed.end())) << mode;
  }
}

// A clipped frame is rendered without the volume: exactly what a mesh-only scene gives, and
// nothing is loaded for it.
TEST(AnimationPlan, ClippedFramesRenderWithoutTheVolume) {
  const fs::path dir = test::testDir();
  writeConstantSequence(dir, 3);
  test::writeFile(dir / "cube.obj", kClosedCubeObj);
  const Scene scene = sceneFrom(dir,
                                "animation: {fps: 1}\n"
                                "volume: {sequence: seq/d.####.vtk, sequence_end: clip}\n"
                                "meshes:\n  - {file: cube.obj}\n"
                                "output: {exr: out/f.####.exr}\n" +
                                    std::string(kStaticCamera));
  const AnimationPlan plan = makePlan(scene, framesOption("2,5"));
  ASSERT_EQ(framesOf(plan), (std::vector<int>{2, 5}));
  EXPECT_EQ(plan.jobs[0].steps.steps, (Steps{{1, 1.0}}));
  EXPECT_TRUE(plan.jobs[1].steps.empty());
  EXPECT_EQ(plan.neededSteps, (std::vector<int>{1}));
  CapturingSource source(scene, plan);
  runPlan(plan, source);
  EXPECT_EQ(source.volumeLoads(), 1);
  ASSERT_EQ(source.frames.size(), 2u);

  const fs::path refDir = dir / "meshonly";
  test::writeFile(refDir / "cube.obj", kClosedCubeObj);
  const Scene meshOnly = sceneFrom(
      refDir, "meshes:\n  - {file: cube.obj}\noutput: {exr: out/r.exr}\n" + std::string(kStaticCamera));
  const Image reference = renderAlone(meshOnly);
  EXPECT_TRUE(sameBits(source.frames.at(5).at(0), reference))
      << maxDifference(source.frames.at(5).at(0), reference);
  EXPECT_GT(maxDifference(source.frames.at(2).at(0), reference), 1e-3) << "frame 2 should show the volume";
}

// --- index reuse -----------------------------------------------------------------------------

const char* const kCameraPath =
    "camera:\n"
    "  path:\n"
    "    keys:\n"
    "      - {frame: 1, position: [1, -5, 0.75], look_at: [1, 1, 0.75]}\n"
    "      - {frame: 10, position: [3, -4, 1.5], look_at: [1, 1, 0.75]}\n";

TEST(AnimationPlan, StaticSceneBuildsItsIndexOnce) {
  const fs::path dir = test::testDir();
  writeVtkRectilinear(dir / "grid.vtk", gridField([](std::size_t n) { return double(n) / 26.0; }));
  test::writeFile(dir / "cube.obj", kClosedCubeObj);
  const Scene scene = sceneFrom(dir,
                                "volume: {file: grid.vtk}\n"
                                "meshes:\n  - {file: cube.obj}\n"
                                "output: {exr: out/f.####.exr}\n" +
                                    std::string(kCameraPath));
  const AnimationPlan plan = makePlan(scene, framesOption("1-10"));
  EXPECT_EQ(plan.steps.size(), 1u);  // one file: a one-step series
  EXPECT_EQ(plan.neededSteps, (std::vector<int>{0}));
  EXPECT_EQ(plan.meshStates, 1);
  CapturingSource source(scene, plan);
  const FrameGraphStats stats = runPlan(plan, source);
  EXPECT_EQ(stats.framesWritten, 10);
  EXPECT_EQ(stats.indexBuilds, 1);
  EXPECT_EQ(stats.stepLoads, 1);
  ASSERT_EQ(source.frames.size(), 10u);
  EXPECT_GT(maxDifference(source.frames.at(1).at(0), source.frames.at(10).at(0)), 1e-3) << "the camera moves";
}

// Keyframes at frames 1 and 4: frames 1, 2, 3, 4 have four distinct placements, 5..10 hold the
// last one, so four index builds for ten frames.
TEST(AnimationPlan, MeshKeyframesRebuildTheIndexOncePerDistinctTransform) {
  const fs::path dir = test::testDir();
  writeVtkRectilinear(dir / "grid.vtk", gridField([](std::size_t n) { return double(n) / 26.0; }));
  test::writeFile(dir / "cube.obj", kClosedCubeObj);
  const Scene scene = sceneFrom(dir,
                                "volume: {file: grid.vtk}\n"
                                "meshes:\n"
                                "  - file: cube.obj\n"
                                "    keyframes:\n"
                                "      - {frame: 1, translate: [0, 0, 0]}\n"
                                "      - {frame: 4, translate: [0.3, 0, 0]}\n"
                                "output: {exr: out/f.####.exr}\n" +
                                    std::string(kStaticCamera));
  const AnimationPlan plan = makePlan(scene, framesOption("1-10"));
  EXPECT_EQ(plan.meshStates, 4);
  CapturingSource source(scene, plan);
  const FrameGraphStats stats = runPlan(plan, source);
  EXPECT_EQ(stats.framesWritten, 10);
  EXPECT_EQ(stats.indexBuilds, 4);
  EXPECT_EQ(stats.stepLoads, 1);
  EXPECT_TRUE(sameBits(source.frames.at(4).at(0), source.frames.at(10).at(0))) << "held after the last key";
  EXPECT_GT(maxDifference(source.frames.at(1).at(0), source.frames.at(4).at(0)), 1e-3) << "the cube moves";
}

// A sequence whose steps share one lattice, with a static mesh: new values every frame, but one
// index build.
TEST(AnimationPlan, SequenceOnOneLatticeBuildsTheIndexOnce) {
  const fs::path dir = test::testDir();
  writeConstantSequence(dir, 6);
  test::writeFile(dir / "cube.obj", kClosedCubeObj);
  const Scene scene = sceneFrom(dir,
                                "animation: {fps: 1}\n"
                                "volume: {sequence: seq/d.####.vtk}\n"
                                "meshes:\n  - {file: cube.obj}\n"
                                "output: {exr: out/f.####.exr}\n" +
                                    std::string(kStaticCamera));
  const AnimationPlan plan = makePlan(scene, framesOption("1-6"));
  EXPECT_EQ(plan.neededSteps, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  CapturingSource source(scene, plan);
  const FrameGraphStats stats = runPlan(plan, source);
  EXPECT_EQ(stats.stepLoads, 6);
  EXPECT_EQ(source.volumeLoads(), 6);
  EXPECT_EQ(stats.indexBuilds, 1);
  EXPECT_LE(stats.peakResidentSteps, plan.residentSteps);
}

// --- stereo ----------------------------------------------------------------------------------

TEST(AnimationPlan, StereoMultiviewHasLeftAndRightViewsInOneFile) {
  const fs::path dir = test::testDir();
  writeVtkRectilinear(dir / "grid.vtk", constantField(0.5));
  const Scene scene = sceneFrom(dir,
                                "volume: {file: grid.vtk}\n"
                                "stereo: {interaxial: 0.1}\n"
                                "output: {exr: out/s.####.exr}\n" +
                                    std::string(kStaticCamera));
  const AnimationPlan plan = makePlan(scene, framesOption("2-3"));
  EXPECT_TRUE(plan.stereo);
  ASSERT_EQ(plan.jobs.size(), 2u);
  for (const FrameJob& job : plan.jobs) {
    ASSERT_EQ(job.views.size(), 2u);
    EXPECT_EQ(job.views[0].name, "left");
    EXPECT_EQ(job.views[1].name, "right");
    EXPECT_TRUE(job.views[0].output.empty());
    EXPECT_TRUE(job.views[1].output.empty());
    const char* name = job.frame == 2 ? "s.0002.exr" : "s.0003.exr";
    EXPECT_EQ(job.outputs(), (std::vector<fs::path>{dir / "out" / name}));
    EXPECT_NEAR(length(job.views[0].camera.position - job.views[1].camera.position), 0.1, 1e-12);
  }
}

TEST(AnimationPlan, StereoSeparateLayoutWritesOneFilePerView) {
  const fs::path dir = test::testDir();
  writeVtkRectilinear(dir / "grid.vtk", constantField(0.5));
  const Scene scene = sceneFrom(dir,
                                "volume: {file: grid.vtk}\n"
                                "stereo: {layout: separate}\n"
                                "output: {exr: out/s.%V.####.exr}\n" +
                                    std::string(kStaticCamera));
  const AnimationPlan plan = makePlan(scene, framesOption("7"));
  ASSERT_EQ(plan.jobs.size(), 1u);
  const FrameJob& job = plan.jobs[0];
  ASSERT_EQ(job.views.size(), 2u);
  EXPECT_EQ(job.views[0].name, "left");
  EXPECT_EQ(job.views[1].name, "right");
  EXPECT_TRUE(job.output.empty());
  EXPECT_EQ(job.views[0].output, dir / "out/s.left.0007.exr");
  EXPECT_EQ(job.views[1].output, dir / "out/s.right.0007.exr");
  SceneFrameSource source(scene, plan);
  runPlan(plan, source);
  std::set<std::string> written;
  for (const auto& e : fs::directory_iterator(dir / "out")) written.insert(e.path().filename().string());
  EXPECT_EQ(written, (std::set<std::string>{"s.left.0007.exr", "s.right.0007.exr"}));
}

// --- chunks ----------------------------------------------------------------------------------

TEST(AnimationPlan, ChunksCoverEachFrameExactlyOnce) {
  const fs::path dir = test::testDir();
  writeVtkRectilinear(dir / "grid.vtk", constantField(0.5));
  const Scene scene = sceneFrom(dir,
                                "animation: {frames: \"1-10\"}\n"
                                "volume: {file: grid.vtk}\n"
                                "output: {exr: out/c.####.exr}\n" +
                                    std::string(kStaticCamera));
  std::vector<std::vector<int>> chunks;
  for (int i = 1; i <= 3; ++i) {
    PlanOptions o;
    o.chunk = TaskSplit{};
    o.chunk->index = i;
    o.chunk->count = 3;
    chunks.push_back(framesOf(makePlan(scene, o)));
  }
  EXPECT_EQ(chunks[0], (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(chunks[1], (std::vector<int>{5, 6, 7}));
  EXPECT_EQ(chunks[2], (std::vector<int>{8, 9, 10}));
  std::multiset<int> all;
  for (const auto& c : chunks) all.insert(c.begin(), c.end());
  EXPECT_EQ(all, (std::multiset<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
}

// Regression: a chunk beyond the frames (3 chunks of 2 frames) planned nothing and exited 0, so
// a farm task had silently nothing to do. It is an error now, before anything is loaded.
TEST(AnimationPlan, MoreChunksThanFramesIsAnError) {
  const fs::path dir = test::testDir();
  writeVtkRectilinear(dir / "grid.vtk", constantField(0.5));
  const Scene scene = sceneFrom(
      dir, "volume: {file: grid.vtk}\noutput: {exr: out/c.####.exr}\n" + std::string(kStaticCamera));
  PlanOptions o = framesOption("1-2");
  o.chunk = TaskSplit{};
  o.chunk->index = 3;
  o.chunk->count = 3;
  test::expectInputError([&] { makePlan(scene, o); }, {"3 chunks for 2 frames", "use at most 2 chunks"});
}

}  // namespace
}  // namespace voxsurf

namespace voxsurf {
namespace {

// A ParaView collection of VTK XML (.vtr) steps with their own times, and a per-frame mesh
// sequence: the steps the frames need are loaded (and only those), each frame shows the step
// its time maps to, and every distinct mesh file is a new surface state (index build).
TEST(AnimationPlan, PvdOfVtrStepsAndAMeshSequence) {
  const fs::path dir = test::testDir();
  std::vector<PvdEntry> entries;
  const double times[4] = {0.0, 0.5, 1.5, 3.0};  // uneven on purpose
  for (int s = 0; s < 4; ++s) {
    const fs::path f = dir / "xml" / ("d_" + std::to_string(s) + ".vtr");
    fs::create_directories(f.parent_path());
    writeVtr(f, constantField(0.1 * (s + 1)), VtrEncoding::AppendedRaw, s % 2 == 1);
    entries.push_back({times[s], fs::path("d_" + std::to_string(s) + ".vtr"), 0});
  }
  writePvd(dir / "xml" / "series.pvd", entries);
  for (int f = 1; f <= 3; ++f) test::writeFile(dir / ("m" + std::to_string(f) + ".obj"), kClosedCubeObj);
  // At 1 fps: frame f shows time f - 1 -> steps 0 (t=0), 1 (t=1 holds 0.5), 2 (t=2 holds 1.5).
  const Scene scene = sceneFrom(dir,
                                "animation: {fps: 1, frames: \"1-3\"}\n"
                                "volume: {pvd: xml/series.pvd, interpolation: hold}\n"
                                "meshes: [{sequence: 'm%d.obj'}]\n" +
                                    std::string(kStaticCamera));
  const AnimationPlan plan = makePlan(scene, {});
  ASSERT_EQ(plan.steps.size(), 4u);
  EXPECT_EQ(plan.neededSteps, (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(plan.jobs.size(), 3u);
  EXPECT_EQ(plan.jobs[1].steps.steps, (Steps{{1, 1.0}}));
  EXPECT_EQ(plan.jobs[2].steps.steps, (Steps{{2, 1.0}}));
  EXPECT_EQ(plan.meshFiles.size(), 3u);
  EXPECT_EQ(plan.meshStates, 3);
  CapturingSource source(scene, plan);
  const FrameGraphStats st = runPlan(plan, source);
  EXPECT_EQ(source.volumeLoads(), 3) << "step 3 (t = 3 s) is never needed";
  EXPECT_EQ(st.indexBuilds, 3) << "one per mesh file";
  ASSERT_EQ(source.frames.size(), 3u);
  // Different steps (different constant values) give different images.
  EXPECT_NE(std::memcmp(source.frames[1][0].pixels.data(), source.frames[3][0].pixels.data(),
                        source.frames[1][0].pixels.size() * sizeof(Rgba)),
            0);
}

}  // namespace
}  // namespace voxsurf
