#pragma once
// The volume interface the ray caster samples: a lattice to walk (in the volume's own space),
// the map from world to that space, and per-cell corner data. Concrete kinds:
//  - ScalarField (rectilinear, dense, lattice in world units, identity map);
//  - VdbVolume (OpenVDB, sparse, index-space lattice, the grid's affine transform).
// Cells are the boxes between 8 neighbouring lattice nodes; corner order is di + 2 dj + 4 dk.
#include <memory>
#include <string>

#include "base/Affine.h"
#include "lattice/Lattice.h"

namespace voxsurf {

/// The 8 corner values and world-space gradients of one cell.
struct CellData {
  float value[8];
  Vec3f gradient[8];
};

/// Per-thread state of a volume (e.g. an OpenVDB value accessor). Created by makeAccessor(),
/// owned by the thread's RayScratch, never shared between threads.
class VolumeAccessor {
 public:
  virtual ~VolumeAccessor() = default;
};

class Volume {
 public:
  virtual ~Volume() = default;
  /// The lattice rays walk, in volume space.
  virtual const Lattice& lattice() const = 0;
  /// World -> volume-space map (identity for rectilinear volumes).
  virtual const Affine3& worldToVolume() const = 0;
  virtual std::unique_ptr<VolumeAccessor> makeAccessor() const = 0;
  /// Corner data of cell c; false when the cell has no data (sparse inactive space, or a corner
  /// without data) and must not be sampled.
  virtual bool loadCell(const CellIndex& c, CellData& out, VolumeAccessor* accessor) const = 0;
  /// Trilinear value at a volume-space point (NaN outside the data).
  virtual float valueAt(const Vec3& volumePoint, VolumeAccessor* accessor) const = 0;
  virtual const std::string& name() const = 0;
  /// Resident memory of the volume's data, bytes (for plans and the pipeline's resident limit).
  virtual std::size_t memoryBytes() const { return 0; }
};

}  // namespace voxsurf
