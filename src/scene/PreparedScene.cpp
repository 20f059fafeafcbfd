#include "scene/PreparedScene.h"

namespace voxsurf {

std::unique_ptr<PreparedScene> prepareScene(const Scene& scene) {
  auto p = std::make_unique<PreparedScene>();
  for (const SceneObject& o : scene.objects) p->surfaces.addObject(o.mesh, o.material, o.solid, o.name);
  const Lattice* lattice = scene.volume ? &scene.volume->lattice() : nullptr;
  p->accel = SurfaceAccel::build(lattice, p->surfaces, scene.settings.indexBuilder);
  RenderScene& rs = p->renderScene;
  rs.volume = scene.volume ? &*scene.volume : nullptr;
  rs.transferFunction = TransferFunction(scene.transferFunction);
  rs.volumeShading = scene.volumeShading;
  rs.surfaces = &p->surfaces;
  rs.accel = &p->accel;
  rs.lighting = scene.lighting;
  if (rs.volume && scene.settings.skipEmpty) rs.activeCells = ActiveCells(*rs.volume, rs.transferFunction);
  return p;
}

}  // namespace voxsurf
