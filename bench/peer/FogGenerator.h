#pragma once
// The two seeded test volumes of the peer bench, made with OpenVDB (voxel size 1, so index
// space = world space and one step unit = one voxel for vdb_render and voxsurf alike):
//  - a DENSE fog: five smooth Gaussian blobs in a 256^3 index box, clipped to 0 (inactive)
//    below kThreshold, so about two thirds (~11 M) of the voxels are active;
//  - a SPARSE shell: a thin spherical shell of radius ~200 voxels in a 512^3 index box (~4 % of
//    its active bounding box active) with three small dense blobs inside.
// `scale` shrinks the boxes, radii and thickness together (the shell's thickness is kept at
// >= 1.5 voxels so it stays resolvable).
#include <cstdint>
#include <string>

#include <openvdb/openvdb.h>

#include "peer/DenseGrid.h"
#include "field/ScalarField.h"

namespace voxsurf::peer {

/// Densities below this are clipped to 0 and left inactive. It equals vdb_render's default
/// -cutoff (0.005), below which vdb_render ignores a density, so the active voxels are exactly
/// the ones both renderers can see.
inline constexpr float kThreshold = 0.005f;

struct PeerVolume {
  std::string name;              ///< "fog" or "shell"
  openvdb::FloatGrid::Ptr grid;  ///< grid "density", fog-volume class, voxel size 1
  int boxSize = 0;               ///< edge of the index box the values were generated in
  std::uint64_t activeVoxels = 0;
  openvdb::CoordBBox activeBox;  ///< active-voxel bounding box (inclusive)
  float maxValue = 0;
  /// Active voxels over the voxels of the active bounding box.
  double activeFraction() const;
  /// Centre of the active bounding box (index = world here), what vdb_render looks at by default.
  openvdb::Vec3d activeCentre() const;
};

struct DenseFog {
  DenseGrid dense;  ///< every node of the box, 0 where the grid is inactive
  PeerVolume vdb;   ///< the same values as a sparse grid
};

DenseFog makeDenseFog(double scale, std::uint32_t seed);
PeerVolume makeSparseShell(double scale, std::uint32_t seed);

/// The dense array as a rectilinear ScalarField with node coordinates 0, 1, ..., n-1 (the
/// same world positions as the grid's voxel centres).
ScalarField rectilinearCopy(const DenseGrid& dense);

}  // namespace voxsurf::peer
