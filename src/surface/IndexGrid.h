#pragma once
// The lattice the voxel-polygon index and the ray walk use: the volume's own lattice, padded
// with extra cells where geometry lies outside the volume's box (so geometry outside the grid
// still renders), or a uniform lattice over the geometry when there is no volume.
#include <cstddef>

#include "lattice/Lattice.h"

namespace voxsurf {

struct IndexGrid {
  Lattice lattice;
  bool hasVolume = false;
  CellIndex volumeOffset{};  ///< index cell = volume cell + offset
  CellIndex volumeCells{};   ///< volume cell counts per axis

  /// Maps an index cell to its volume cell; false for padding cells.
  bool toVolumeCell(const CellIndex& c, CellIndex& vc) const {
    if (!hasVolume) return false;
    for (std::size_t a = 0; a < 3; ++a) {
      vc[a] = c[a] - volumeOffset[a];
      if (vc[a] < 0 || vc[a] >= volumeCells[a]) return false;
    }
    return true;
  }
};

/// `volume` may be null. `geometry` may be empty. Throws InputError when both are absent.
IndexGrid makeIndexGrid(const Lattice* volume, const Box3& geometry, std::size_t triangleCount);

}  // namespace voxsurf
