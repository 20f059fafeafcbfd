// The frame graph against an in-memory FrameSource: exactly the requested frames, each
// bit-identical to rendering it alone; one index build for a static scene; the resident-step
// limit; loads counted; cancellation and errors.
#include "pipeline/FrameGraph.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>

#include "base/Error.h"
#include "field/ScalarField.h"
#include "render/TestScene.h"
#include "surface/TriangleMesh.h"

namespace voxsurf {
namespace {

class MemorySource : public FrameSource {
 public:
  explicit MemorySource(int steps, bool sameLattice = true) {
    for (int s = 0; s < steps; ++s) {
      const double shift = sameLattice ? 0.0 : 0.01 * s;
      Lattice L({0 + shift, 0.5, 1.3, 2}, {0, 1, 2}, {0, 0.7, 2});
      std::vector<float> v(L.totalNodes());
      for (std::size_t i = 0; i < v.size(); ++i) v[i] = float(0.2 + 0.1 * s + 0.01 * double(i % 7));
      m_steps.push_back(std::make_shared<ScalarField>(std::move(L), std::move(v)));
    }
    TransferFunctionDesc d;
    d.points = {{0.0, {0.2f, 0.5f, 1.0f}, 0.1f}, {1.0, {1.0f, 0.3f, 0.1f}, 0.8f}};
    m_template.transferFunction = TransferFunction(d);
    m_template.lighting.lights = {{normalize(Vec3{1, 1, 2}), {1, 1, 1}}};
    m_settings.width = 24;
    m_settings.height = 16;
    m_settings.threads = 2;
  }
  std::shared_ptr<const Volume> loadStep(int step) override {
    ++loads;
    if (step == failStep) throw InputError("step " + std::to_string(step) + " is unreadable");
    return m_steps.at(std::size_t(step));
  }
  void buildSurfaces(const FrameJob& job, const Affine3& map, SurfaceSet& out) override {
    ++surfaceBuilds;
    Material m;
    m.color = {0.9f, 0.8f, 0.2f};
    const double dx = job.meshStateKey == "moved" ? 0.3 : 0.0;
    out.addObject(test::boxMesh({0.8 + dx, 0.8, 0.5}, {1.2 + dx, 1.2, 0.9}), m, true, "box", map);
  }
  const RenderScene& sceneTemplate() const override { return m_template; }
  const RenderSettings& settings() const override { return m_settings; }
  RenderSettings& editSettings() { return m_settings; }
  void setTileSize(int pixels) { m_settings.tileSize = pixels; }
  void writeFrame(const FrameJob& job, const std::vector<Image>& views,
                  const std::vector<ErrorEstimate>& errs) override {
    std::lock_guard lock(m_mutex);
    ASSERT_EQ(written.count(job.frame), 0u) << "frame written twice";
    written[job.frame] = views;
    errors[job.frame] = errs;
    order.push_back(job.frame);
  }

  std::atomic<int> loads{0};
  int surfaceBuilds = 0;
  int failStep = -1;
  std::map<int, std::vector<Image>> written;
  std::map<int, std::vector<ErrorEstimate>> errors;
  std::vector<int> order;

 private:
  std::vector<std::shared_ptr<const Volume>> m_steps;
  RenderScene m_template;
  RenderSettings m_settings;
  std::mutex m_mutex;
};

std::vector<FrameJob> jobs(const std::vector<int>& frames, int framesPerStep, bool linear = false,
                           bool stereo = false) {
  std::vector<FrameJob> out;
  for (int f : frames) {
    FrameJob j;
    j.frame = f;
    const int s = (f - 1) / framesPerStep;
    if (linear && (f - 1) % framesPerStep != 0)
      j.steps.steps = {{s, 0.5}, {s + 1, 0.5}};
    else
      j.steps.steps = {{s, 1.0}};
    j.meshStateKey = "static";
    CameraDesc c;
    c.position = {1 + 0.05 * f, -3, 1.5};
    c.lookAt = {1, 1, 1};
    j.views.push_back({stereo ? "left" : "", c, {}, {}});
    if (stereo) {
      c.position.x += 0.1;
      j.views.push_back({"right", c, {}, {}});
    }
    out.push_back(j);
  }
  return out;
}

bool identical(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Rgba)) == 0 &&
         std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0;
}

TEST(FrameGraph, WritesExactlyTheRequestedFramesEachBitIdenticalToRenderingItAlone) {
  MemorySource src(6);
  const std::vector<int> frames = {1, 2, 3, 5, 8, 9, 13, 17};
  const auto js = jobs(frames, 3, false, true);
  FrameGraphOptions opt;
  opt.residentFrames = 3;
  const FrameGraphStats st = runFrameGraph(js, src, opt);
  EXPECT_EQ(st.framesWritten, int(frames.size()));
  EXPECT_EQ(src.order, frames) << "written in frame order";
  for (std::size_t i = 0; i < js.size(); ++i) {
    MemorySource alone(6);
    runFramesSequentially({js[i]}, alone);
    ASSERT_EQ(alone.written.at(js[i].frame).size(), 2u);
    for (int v = 0; v < 2; ++v)
      EXPECT_TRUE(identical(src.written.at(js[i].frame)[std::size_t(v)],
                            alone.written.at(js[i].frame)[std::size_t(v)]))
          << "frame " << js[i].frame << " view " << v;
  }
}

TEST(FrameGraph, StaticSceneBuildsItsIndexOnceAndLoadsEachNeededStepOnce) {
  MemorySource src(6);
  const auto js = jobs({1, 2, 3, 4, 5, 6, 7, 8, 9}, 3);  // steps 0, 1, 2
  FrameGraphOptions opt;
  opt.residentFrames = 1;
  const FrameGraphStats st = runFrameGraph(js, src, opt);
  EXPECT_EQ(st.indexBuilds, 1);
  EXPECT_EQ(src.surfaceBuilds, 1);
  EXPECT_EQ(st.stepLoads, 3);
  EXPECT_EQ(src.loads.load(), 3) << "steps 3..5 are never needed and never loaded";
}

TEST(FrameGraph, IndexIsRebuiltWhenLatticeOrSurfacesChange) {
  {
    MemorySource src(3, /*sameLattice=*/false);
    const FrameGraphStats st = runFrameGraph(jobs({1, 2, 3, 4, 5, 6}, 2), src, {});
    EXPECT_EQ(st.indexBuilds, 3) << "one per distinct lattice";
  }
  {
    MemorySource src(3);
    auto js = jobs({1, 2, 3, 4}, 4);
    js[2].meshStateKey = js[3].meshStateKey = "moved";
    const FrameGraphStats st = runFrameGraph(js, src, {});
    EXPECT_EQ(st.indexBuilds, 2);
  }
}

TEST(FrameGraph, ResidentStepLimitHolds) {
  for (int limit : {1, 2, 4}) {
    MemorySource src(12);
    std::vector<int> frames;
    for (int f = 1; f <= 24; ++f) frames.push_back(f);
    FrameGraphOptions opt;
    opt.residentFrames = limit;
    const FrameGraphStats hold = runFrameGraph(jobs(frames, 2), src, opt);
    EXPECT_LE(hold.peakResidentSteps, limit) << "hold, limit " << limit;
    EXPECT_EQ(hold.stepLoads, 12);
    MemorySource src2(13);
    const FrameGraphStats lin = runFrameGraph(jobs(frames, 2, true), src2, opt);
    EXPECT_LE(lin.peakResidentSteps, limit + 1) << "linear, limit " << limit;
    EXPECT_EQ(lin.framesWritten, 24);
    std::printf("[ FrameGraph ] limit %d: peak resident steps %d (hold), %d (linear); %.1f KiB peak\n", limit,
                hold.peakResidentSteps, lin.peakResidentSteps, double(lin.peakResidentBytes) / 1024);
  }
}

TEST(FrameGraph, CancelStopsStartingNewFrames) {
  MemorySource src(12);
  std::vector<int> frames;
  for (int f = 1; f <= 24; ++f) frames.push_back(f);
  std::atomic<bool> cancel{false};
  FrameGraphOptions opt;
  opt.residentFrames = 1;
  opt.cancel = &cancel;
  opt.onFrameWritten = [&](const FrameJob& j, const FrameReport&) {
    if (j.frame == 3) cancel = true;
  };
  const FrameGraphStats st = runFrameGraph(jobs(frames, 2), src, opt);
  EXPECT_TRUE(st.cancelled);
  EXPECT_GE(st.framesWritten, 3);
  EXPECT_LT(st.framesWritten, 24);
  for (int f = 1; f <= st.framesWritten; ++f)
    EXPECT_EQ(src.written.count(f), 1u) << "frames written are a prefix";
}

// Regression: a stop only kept new frames from starting, so a long frame in flight ran to its end
// (and a time limit's SIGKILL came first). Now the frame is abandoned at its next tile.
TEST(FrameGraph, CancelDuringARenderAbandonsThatFrame) {
  for (const bool sequential : {false, true}) {
    MemorySource src(4);
    src.setTileSize(2);  // 96 tiles a frame, two threads
    std::atomic<bool> cancel{false};
    std::atomic<int> tilesAfterCancel{0};
    FrameGraphOptions opt;
    opt.cancel = &cancel;
    opt.renderProgress = [&](double) {
      if (cancel) ++tilesAfterCancel;
      cancel = true;  // during frame 1's first tile
    };
    const auto js = jobs({1, 2, 3, 4}, 2);
    const FrameGraphStats st = sequential ? runFramesSequentially(js, src, opt) : runFrameGraph(js, src, opt);
    EXPECT_TRUE(st.cancelled) << sequential;
    EXPECT_EQ(st.framesWritten, 0) << sequential;
    EXPECT_TRUE(src.written.empty()) << "an abandoned frame was written";
    // The other thread's tile may already be past its check when the flag is set; no more.
    EXPECT_LE(tilesAfterCancel.load(), 1) << "tiles went on being reported after the stop";
  }
}

TEST(FrameGraph, ALoadErrorStopsTheGraphAndIsRethrown) {
  MemorySource src(6);
  src.failStep = 2;
  EXPECT_THROW(runFrameGraph(jobs({1, 2, 3, 4, 5, 6, 7, 8}, 2), src, {}), InputError);
  EXPECT_EQ(src.written.count(1), 1u);
  EXPECT_EQ(src.written.count(4), 1u) << "every frame before the failing one is written";
  EXPECT_EQ(src.written.size(), 4u);
  EXPECT_EQ(src.written.count(5), 0u) << "frame 5 needs step 2";
}

TEST(FrameGraph, EveryViewCarriesItsErrorEstimateAndStep) {
  MemorySource src(2);
  std::map<int, FrameReport> reports;
  FrameGraphOptions opt;
  opt.onFrameWritten = [&](const FrameJob& j, const FrameReport& r) { reports[j.frame] = r; };
  runFrameGraph(jobs({1, 2}, 1, false, true), src, opt);
  for (int f : {1, 2}) {
    ASSERT_EQ(src.errors.at(f).size(), 2u);
    for (const ErrorEstimate& e : src.errors.at(f)) {
      EXPECT_TRUE(e.valid);
      EXPECT_GT(e.rmse, 0);
      EXPECT_GT(e.pixels, 0);
      EXPECT_EQ(e.step, reports.at(f).render.step);
    }
    EXPECT_EQ(reports.at(f).stepChoice.trials, 0) << "no target: no search";
  }
  MemorySource off(2);
  off.editSettings().error.estimate = false;
  runFrameGraph(jobs({1}, 1), off, {});
  ASSERT_EQ(off.errors.at(1).size(), 1u);
  EXPECT_FALSE(off.errors.at(1)[0].valid);
  EXPECT_GT(off.errors.at(1)[0].step, 0) << "the step is known without the estimate";
}

TEST(FrameGraph, TargetErrorChoosesTheStepOncePerShotOrPerFrame) {
  for (StepChoice choice : {StepChoice::Shot, StepChoice::Frame}) {
    MemorySource src(4, true);
    src.editSettings().error.targetError = 2e-4;
    src.editSettings().error.choice = choice;
    std::map<int, FrameReport> reports;
    FrameGraphOptions opt;
    opt.onFrameWritten = [&](const FrameJob& j, const FrameReport& r) { reports[j.frame] = r; };
    runFrameGraph(jobs({1, 2, 3, 4}, 1), src, opt);
    ASSERT_EQ(reports.size(), 4u);
    for (int f = 1; f <= 4; ++f) {
      const FrameReport& r = reports.at(f);
      const bool searched = r.stepChoice.trials > 0;
      EXPECT_EQ(searched, f == 1 || choice == StepChoice::Frame) << "frame " << f;
      if (searched) {
        EXPECT_EQ(r.stepChoice.step, r.render.step);
      }
      EXPECT_LE(src.errors.at(f)[0].rmse, 2e-4 * (choice == StepChoice::Shot ? 4 : 1)) << "frame " << f;
    }
    if (choice == StepChoice::Shot) {
      for (int f = 2; f <= 4; ++f) EXPECT_EQ(reports.at(f).render.step, reports.at(1).render.step);
    }
  }
}

}  // namespace
}  // namespace voxsurf
