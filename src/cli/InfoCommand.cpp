#include "cli/InfoCommand.h"

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>

#include "base/Error.h"
#include "cli/RenderCommand.h"
#include "pipeline/MeshTrack.h"
#include "pipeline/StepFileCheck.h"
#include "render/WorkEstimate.h"
#include "scene/VolumeFile.h"
#include "surface/IndexEstimate.h"
#include "surface/IndexGrid.h"

namespace voxsurf::cli {

namespace {

/// The first step the plan needs, loaded (the only volume data info reads); null without a
/// volume or when it does not load (printed).
std::shared_ptr<const Volume> loadFirstStep(const Scene& scene, const AnimationPlan& plan) {
  if (plan.neededSteps.empty() || !scene.animation.volume) return nullptr;
  const StepFile& f = plan.steps.at(std::size_t(plan.neededSteps.front()));
  try {
    return loadVolumeFile(f.file, *scene.animation.volume);
  } catch (const InputError& e) {
    std::printf("work: unknown, the first step does not load (%s)\n", e.what());
    return nullptr;
  }
}

/// The work bound: prints the first step's estimate and warns on stderr where `render` would
/// refuse the frames.
void describeWork(const Scene& scene, const AnimationPlan& plan, const Volume& volume) {
  const WorkEstimate w = estimateWork(volume, scene.settings, plan.stereo ? 2 : 1);
  std::printf("work (step [%d]): %s\n", plan.neededSteps.front(), describeWork(w, scene.settings).c_str());
  const std::string tooMuch = workBoundViolation(w, scene.settings);
  if (!tooMuch.empty())
    std::fprintf(stderr, "voxsurf: warning: %s: render would refuse these frames: %s\n",
                 scene.sourceFile.string().c_str(), tooMuch.c_str());
}

std::string bytesText(double b) {
  char buf[32];
  if (b >= 1024.0 * 1024 * 1024)
    std::snprintf(buf, sizeof buf, "%.3g GiB", b / (1024.0 * 1024 * 1024));
  else
    std::snprintf(buf, sizeof buf, "%.3g MiB", b / (1024.0 * 1024));
  return buf;
}

/// The voxel-polygon index of the first frame, estimated (surface/IndexEstimate.h) over the
/// lattice it is built on, with the frame's triangles; a warning when its build would take
/// more than half of this machine's memory. Without meshes nothing is printed.
void describeIndex(const Scene& scene, const AnimationPlan& plan, const Volume* volume) {
  if (plan.jobs.empty() || scene.objects.empty()) return;
  const FrameJob& job = plan.jobs.front();
  SurfaceSet surfaces;
  try {
    MeshTrack(scene).build(job.frame, volume ? volume->worldToVolume() : Affine3::identity(), surfaces);
  } catch (const InputError& e) {
    std::printf("index: unknown, the meshes of frame %d do not load (%s)\n", job.frame, e.what());
    return;
  }
  if (surfaces.size() == 0) return;
  const IndexGrid grid =
      makeIndexGrid(volume ? &volume->lattice() : nullptr, surfaces.bounds(), surfaces.size());
  const IndexBuilder builder = scene.settings.indexBuilder;
  const SurfaceIndexEstimate e = estimateSurfaceIndex(surfaces, grid, builder);
  const Lattice& L = grid.lattice;
  std::printf(
      "index (frame %d): %s over %dx%dx%d cells, %zu triangles (%s): about %.3g cells listed, %.3g entries, "
      "%s (%s while building)\n",
      job.frame, toString(builder), L.cellCount(0), L.cellCount(1), L.cellCount(2), surfaces.size(),
      bytesText(double(surfaces.size() * sizeof(SurfaceTriangle))).c_str(), e.occupiedCells, e.entries,
      bytesText(e.bytes).c_str(), bytesText(e.peakBytes).c_str());
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  const double memory = pages > 0 && pageSize > 0 ? double(pages) * double(pageSize) : 0;
  if (memory > 0 && e.peakBytes > 0.5 * memory)
    std::fprintf(stderr,
                 "voxsurf: warning: %s: the index of frame %d needs about %s while building, more than half "
                 "of this machine's %s: its triangles span many cells of the lattice\n",
                 scene.sourceFile.string().c_str(), job.frame, bytesText(e.peakBytes).c_str(),
                 bytesText(memory).c_str());
}

}  // namespace

void runInfo(const RenderArgs& args) {
  Scene scene;
  const AnimationPlan plan = planScene(args, scene);
  const std::size_t checked = checkStepFiles(scene, plan);
  std::fputs(describePlan(scene, plan).c_str(), stdout);
  std::printf("files checked: %zu step and mesh file%s exist with readable headers\n", checked,
              checked == 1 ? "" : "s");
  const std::shared_ptr<const Volume> volume = loadFirstStep(scene, plan);
  if (volume) describeWork(scene, plan, *volume);
  // A volume that does not load leaves the index's lattice unknown.
  if (volume || plan.neededSteps.empty() || !scene.animation.volume) describeIndex(scene, plan, volume.get());
}

}  // namespace voxsurf::cli
