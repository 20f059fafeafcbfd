#include "pipeline/FramePreparation.h"

#include <cstring>

#include "pipeline/InterpolatedVolume.h"
#include "render/RayIntegrator.h"

namespace voxsurf {

bool PreparedSurfaces::fits(const std::string& frameMeshKey, const Volume* v) const {
  if (meshKey != frameMeshKey) return false;
  if (!hasVolume || !v) return !hasVolume && !v;
  for (int a = 0; a < 3; ++a)
    if (lattice.coords(a) != v->lattice().coords(a)) return false;
  return std::memcmp(&map, &v->worldToVolume(), sizeof(Affine3)) == 0;
}

std::shared_ptr<PreparedSurfaces> prepareSurfaces(FrameSource& source, const FrameJob& job,
                                                  const Volume* volume) {
  auto p = std::make_shared<PreparedSurfaces>();
  p->hasVolume = volume != nullptr;
  if (volume) {
    p->lattice = volume->lattice();
    p->map = volume->worldToVolume();
  }
  p->meshKey = job.meshStateKey;
  source.buildSurfaces(job, volume ? volume->worldToVolume() : Affine3::identity(), p->surfaces);
  p->accel =
      SurfaceAccel::build(volume ? &volume->lattice() : nullptr, p->surfaces, source.settings().indexBuilder);
  return p;
}

RenderScene frameRenderScene(const FrameSource& source, const Volume* volume, const PreparedSurfaces& p) {
  RenderScene scene = source.sceneTemplate();
  scene.volume = volume;
  scene.surfaces = &p.surfaces;
  scene.accel = &p.accel;
  scene.activeCells = ActiveCells();                          // per-visit exact skipping (RayIntegrator)
  scene.bricks = makeBrickTable(scene, source.settings());    // once per frame, for every view
  scene.regions = makeRegionTable(scene, source.settings());  // without bricks, likewise
  return scene;
}

std::unique_ptr<PreparedFrame> prepareFrame(FrameSource& source, const FrameJob& job) {
  auto f = std::make_unique<PreparedFrame>();
  const auto& steps = job.steps.steps;
  if (steps.size() == 1) {
    f->volume = source.loadStep(steps[0].first);
  } else if (steps.size() == 2) {
    f->volume = std::make_shared<InterpolatedVolume>(source.loadStep(steps[0].first),
                                                     source.loadStep(steps[1].first), steps[1].second);
  }
  f->surfaces = prepareSurfaces(source, job, f->volume.get());
  f->scene = frameRenderScene(source, f->volume.get(), *f->surfaces);
  return f;
}

}  // namespace voxsurf
