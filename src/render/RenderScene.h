#pragma once
// Everything a frame needs that does not depend on the camera: the volume, the transfer
// function, the surfaces and their prebuilt voxel-polygon index. Built once and shared by every
// frame / view that uses the same volume lattice and surfaces.
#include <memory>

#include "field/ScalarField.h"
#include "render/ActiveCells.h"
#include "render/BrickTable.h"
#include "render/RegionTable.h"
#include "shading/Lighting.h"
#include "shading/Material.h"
#include "shading/TransferFunction.h"
#include "surface/IndexGrid.h"
#include "surface/SurfaceIndex.h"
#include "surface/SurfaceSet.h"

namespace voxsurf {

/// The walk lattice plus the index over it, in the volume's space (surfaces are added to the
/// SurfaceSet with the volume's worldToVolume map). Depends only on the volume's lattice and
/// map and the surfaces, so it can be reused across time steps that share them.
struct SurfaceAccel {
  IndexGrid grid;
  SurfaceIndex index;

  static SurfaceAccel build(const Lattice* volumeLattice, const SurfaceSet& surfaces, IndexBuilder builder) {
    SurfaceAccel a;
    a.grid = makeIndexGrid(volumeLattice, surfaces.bounds(), surfaces.size());
    a.index = SurfaceIndex::build(surfaces, a.grid, builder);
    return a;
  }
};

struct RenderScene {
  const Volume* volume = nullptr;  ///< may be null (meshes only)
  TransferFunction transferFunction;
  VolumeShading volumeShading;
  const SurfaceSet* surfaces = nullptr;  ///< never null (may be empty)
  const SurfaceAccel* accel = nullptr;   ///< built for `volume`'s lattice and `surfaces`
  Lighting lighting;
  /// Empty-space skipping for `volume` under `transferFunction`; empty = sample every cell.
  /// Rebuild it whenever either changes (see ActiveCells.h).
  ActiveCells activeCells;
  /// Bricks for `volume` under `transferFunction` and `accel` (render/BrickTable.h); null: the
  /// renderer builds them per image. Share one per frame between views.
  std::shared_ptr<const BrickTable> bricks;
  /// Without bricks: the closed regions of `volume` under `transferFunction`
  /// (render/RegionTable.h); null: the renderer builds them per image where they apply.
  std::shared_ptr<const RegionTable> regions;
};

}  // namespace voxsurf
