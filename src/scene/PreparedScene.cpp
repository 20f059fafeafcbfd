#include "scene/PreparedScene.h"

namespace voxsurf {

std::unique_ptr<PreparedScene> prepareScene(const Scene& scene) {
  auto p = std::make_unique<PreparedScene>();
  const Affine3 toVolume = scene.volume ? scene.volume->worldToVolume() : Affine3::identity();
  for (const SceneObject& o : scene.objects)
    p->surfaces.addObject(o.mesh, o.material, o.solid, o.name, toVolume);
  const Lattice* lattice = scene.volume ? &scene.volume->lattice() : nullptr;
  p->accel = SurfaceAccel::build(lattice, p->surfaces, scene.settings.indexBuilder);
  RenderScene& rs = p->renderScene;
  rs.volume = scene.volume ? &*scene.volume : nullptr;
  rs.transferFunction = TransferFunction(scene.transferFunction);
  rs.volumeShading = scene.volumeShading;
  rs.surfaces = &p->surfaces;
  rs.accel = &p->accel;
  rs.lighting = scene.lighting;
  if (rs.volume && scene.settings.skipEmpty) rs.activeCells = ActiveCells(*scene.volume, rs.transferFunction);
  return p;
}

}  // namespace voxsurf
