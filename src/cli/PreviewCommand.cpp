#include "cli/PreviewCommand.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "base/Error.h"
#include "base/FormatNumber.h"
#include "cli/SceneSetup.h"
#include "imageio/ContactSheet.h"
#include "imageio/PathPlot.h"
#include "imageio/PngWriter.h"
#include "pipeline/FrameGraph.h"
#include "pipeline/SceneFrameSource.h"

namespace voxsurf::cli {

namespace {
namespace fs = std::filesystem;

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Box3 volumeBox(const Volume& volume) {
  const Box3 inVolume = volume.lattice().bounds();
  const Affine3 toWorld = volume.worldToVolume().inverse();
  Box3 world;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p{corner & 1 ? inVolume.hi.x : inVolume.lo.x, corner & 2 ? inVolume.hi.y : inVolume.lo.y,
                 corner & 4 ? inVolume.hi.z : inVolume.lo.z};
    world.extend(toWorld.apply(p));
  }
  return world;
}

/// The scene's boxes: the volume of the plan's first frame (one step loaded), every mesh.
std::vector<PlotBox> sceneBoxes(const Scene& scene, const AnimationPlan& plan) {
  std::vector<PlotBox> boxes;
  for (const FrameJob& job : plan.jobs) {
    if (job.steps.steps.empty()) continue;
    SceneFrameSource source(scene, plan, FrameSink::Discard);
    boxes.push_back({volumeBox(*source.loadStep(job.steps.steps.front().first)), true});
    break;
  }
  for (const SceneObject& o : scene.objects) {
    PlotBox b;
    for (const Vec3& p : o.mesh.positions) b.box.extend(p);
    if (!o.mesh.positions.empty()) boxes.push_back(b);
  }
  return boxes;
}

/// The eye and look-at of each frame: the mean of its views (a stereo rig's centre).
PathPlotInput cameraPath(const AnimationPlan& plan, int labelEvery) {
  PathPlotInput in;
  in.labelEvery = labelEvery;
  for (const FrameJob& job : plan.jobs) {
    Vec3 eye{0, 0, 0}, look{0, 0, 0};
    for (const ViewJob& v : job.views) {
      eye = eye + v.camera.position;
      look = look + v.camera.lookAt;
    }
    const double n = double(job.views.size());
    in.frames.push_back(job.frame);
    in.positions.push_back(eye * (1.0 / n));
    in.lookAts.push_back(look * (1.0 / n));
  }
  return in;
}

fs::path defaultOutput(const RenderArgs& args, const std::string& suffix) {
  const fs::path dir = args.scene.parent_path().empty() ? fs::path(".") : args.scene.parent_path();
  return dir / "out" / (args.scene.stem().string() + suffix);
}

/// Renders `frames` of the scene at thumbnail size with the draft preset (or --preset).
std::vector<Thumbnail> renderThumbnails(const RenderArgs& args, const std::vector<int>& frames) {
  RenderArgs draft = args;
  draft.preset = args.preset ? args.preset : std::optional<std::string>("draft");
  draft.out.reset();
  draft.frames.reset();
  draft.chunk.reset();
  Scene scene = loadSceneFor(draft);
  const double aspect = double(scene.settings.height) / double(scene.settings.width);
  scene.settings.width = args.thumbWidth.value_or(192);
  scene.settings.height =
      args.thumbHeight.value_or(std::max(1, int(std::lround(scene.settings.width * aspect))));
  std::string spec;
  for (int f : frames) spec += (spec.empty() ? "" : ",") + std::to_string(f);
  PlanOptions options;
  options.frames = spec;
  const AnimationPlan plan = makePlan(scene, options);
  SceneFrameSource source(scene, plan, FrameSink::Keep);
  FrameGraphOptions graph;
  graph.residentFrames = plan.residentSteps;
  runFrameGraph(plan.jobs, source, graph);
  std::vector<Thumbnail> thumbnails;
  for (const FrameJob& job : plan.jobs) {
    std::vector<Image> views = source.takeImages(job.frame);
    if (views.empty()) throw RenderError("preview: frame " + std::to_string(job.frame) + " was not rendered");
    char label[64];
    std::snprintf(label, sizeof label, "frame %d  t = %.3g s", job.frame, job.time);
    thumbnails.push_back({toPreviewPixels(views.front(), scene.settings.background), label});
  }
  return thumbnails;
}
}  // namespace

void runPreview(const RenderArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scene scene = loadSceneFor(args);
  const AnimationPlan plan = makePlan(scene, planOptions(args));
  if (plan.jobs.empty()) throw InputError("preview: the frames asked for are empty");
  const int count = int(plan.jobs.size());
  const int every = args.every > 0 ? args.every : std::max(1, (count + 11) / 12);
  const fs::path pathPng = args.pathPng.value_or(defaultOutput(args, "-path.png"));
  const fs::path sheetPng = args.sheetPng.value_or(defaultOutput(args, "-sheet.png"));
  checkWritable(pathPng);
  checkWritable(sheetPng);

  PathPlotInput path = cameraPath(plan, every);
  path.boxes = sceneBoxes(scene, plan);
  path.title = args.scene.filename().string() + ": frames " + std::to_string(plan.jobs.front().frame) + "-" +
               std::to_string(plan.jobs.back().frame) + " at " + formatNumber(plan.fps) + " fps";
  writePng(pathPng, drawPathPlot(path));

  std::vector<int> frames;
  for (int i = 0; i < count; i += every) frames.push_back(plan.jobs[std::size_t(i)].frame);
  const std::vector<Thumbnail> thumbnails = renderThumbnails(args, frames);
  const std::string title = args.scene.filename().string() + ": one frame in " + std::to_string(every) +
                            ", " + (args.preset ? *args.preset : "draft") + " quality";
  const int columns = std::min(int(thumbnails.size()), 4);
  writePng(sheetPng, makeContactSheet(thumbnails, columns, title));
  if (!args.quiet)
    std::fprintf(stderr, "voxsurf: path plot %s, contact sheet %s (%zu frames), %.2f s\n", pathPng.c_str(),
                 sheetPng.c_str(), thumbnails.size(), secondsSince(t0));
}

}  // namespace voxsurf::cli
