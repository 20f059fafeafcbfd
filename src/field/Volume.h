#pragma once
// The volume interface the ray caster samples: a lattice to walk (in the volume's own space),
// the map from world to that space, and per-cell corner data. Concrete kinds:
//  - ScalarField (rectilinear, dense, lattice in world units, identity map);
//  - VdbVolume (OpenVDB, sparse, index-space lattice, the grid's affine transform).
// Cells are the boxes between 8 neighbouring lattice nodes; corner order is di + 2 dj + 4 dk.
#include <cstddef>
#include <limits>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "base/Affine.h"
#include "lattice/Lattice.h"

namespace voxsurf {

/// The 8 corner values and world-space gradients of one cell.
struct CellData {
  float value[8];
  Vec3f gradient[8];
};

/// A node's gradient and value in one 16-byte record: the brick sampler's layout
/// (render/CornerBlend.h blends four lanes of it at once).
struct alignas(16) ShadedNode {
  float gx, gy, gz, value;
};

/// The value range of a block of cells, for empty-space skipping (render/BrickTable.h).
/// Conservative: every sample a cell of the block with data can produce has a value in
/// [lo, hi] and a gradient magnitude <= maxGradient.
struct BlockRange {
  float lo = std::numeric_limits<float>::infinity();
  float hi = -std::numeric_limits<float>::infinity();
  float maxGradient = 0;  ///< only when asked for (withGradient); else 0
  bool anyData = false;   ///< some cell of the block may have data
  bool allData = true;    ///< every cell of the block has data (no data boundary inside)
};

/// Per-thread state of a volume (e.g. an OpenVDB value accessor). Created by makeAccessor(),
/// owned by the thread's RayScratch, never shared between threads.
class VolumeAccessor {
 public:
  virtual ~VolumeAccessor() = default;
};

/// The node arrays of a dense volume, for samplers that index them directly: node (i, j, k) is
/// at i + strideY j + strideZ k. `gradients` is null unless asked for.
struct DenseNodes {
  const float* values = nullptr;
  const Vec3f* gradients = nullptr;
  std::ptrdiff_t strideY = 0, strideZ = 0;
};

class Volume {
 public:
  Volume() : m_uid(nextUid()) {}
  /// A copy is another volume: it gets its own uid (its data may change independently).
  Volume(const Volume&) : m_uid(nextUid()) {}
  Volume& operator=(const Volume&) {
    m_uid = nextUid();
    return *this;
  }
  virtual ~Volume() = default;
  /// Unique for the process's lifetime, never reused (unlike an address): per-thread caches of
  /// node data that outlive a render (BrickNodeCache) key their contents by it.
  std::uint64_t uid() const { return m_uid; }
  /// The lattice rays walk, in volume space.
  virtual const Lattice& lattice() const = 0;
  /// World -> volume-space map (identity for rectilinear volumes).
  virtual const Affine3& worldToVolume() const = 0;
  virtual std::unique_ptr<VolumeAccessor> makeAccessor() const = 0;
  /// Corner data of cell c; false when the cell has no data (sparse inactive space, or a corner
  /// without data) and must not be sampled.
  virtual bool loadCell(const CellIndex& c, CellData& out, VolumeAccessor* accessor) const = 0;
  /// The corner values only: cheaper where no gradient is needed. Same data rule as loadCell.
  virtual bool loadCellValues(const CellIndex& c, float value[8], VolumeAccessor* accessor) const;
  /// The values (and, when `gradients` is not null, the node gradients loadCell gives) of the
  /// nodes [first, first + count) per axis, x fastest, into count[0] count[1] count[2] entries;
  /// false when one of them has no data (the arrays are then unspecified). The default goes
  /// through loadCell (so it also says false where a cell it reads a node through has none); volumes override
  /// it with something faster. Thread-safe with per-thread accessors.
  virtual bool loadNodes(const CellIndex& first, const CellIndex& count, float* values, Vec3f* gradients,
                         VolumeAccessor* accessor) const;
  /// loadNodes with gradients, each node's also written as one ShadedNode record into `nodes`
  /// (and its value into `values`). The default goes through loadNodes and interleaves.
  virtual bool loadShadedNodes(const CellIndex& first, const CellIndex& count, float* values,
                               ShadedNode* nodes, VolumeAccessor* accessor) const;
  /// Dense volumes: their node arrays (gradients when `withGradient`), valid while the volume
  /// lives; false for the others (which are read through loadNodes). Thread-safe.
  virtual bool denseNodes(bool /*withGradient*/, DenseNodes& /*out*/) const { return false; }
  /// The range of the cells [first, end) (per axis, end exclusive). The default loads every
  /// cell; volumes override it with something faster. Thread-safe with per-thread accessors.
  virtual BlockRange blockRange(const CellIndex& first, const CellIndex& end, bool withGradient,
                                VolumeAccessor* accessor) const;
  /// blockRange of every block of `size` cells per axis, handed to `take(b, range)` once per
  /// block, from several threads at once: block b = bx + nx (by + ny bz) (nx, ny blocks per
  /// axis) spans the cells [first, min(first + size, cellCount)), first = size (bx, by, bz). The
  /// same ranges as blockRange. The default calls blockRange per block in parallel; sparse
  /// volumes override it with one pass over their data.
  virtual void forEachBlockRange(int size, bool withGradient,
                                 const std::function<void(std::size_t, const BlockRange&)>& take) const;
  /// forEachBlockRange into a vector (index b).
  void blockRanges(int size, bool withGradient, std::vector<BlockRange>& out) const;
  /// True when the field is constant over each cell (cell-centred data read with
  /// `volume.cell_data: constant`, field/CellConstantField.h). The integrator then cuts every
  /// ray at every cell face, so each piece lies in one cell and integrates its value exactly,
  /// and never samples it from node arrays (the brick sampler): the 8 corners loadCell gives
  /// belong to that cell only.
  virtual bool piecewiseConstant() const { return false; }
  /// A box of cells holding cell `c` in which the field is one constant `value`: every corner of
  /// every cell in [first, end) (per axis, end exclusive, within the lattice) lies in one region
  /// of that value and, with `stencils`, so do the corners' gradient neighbours (the gradients
  /// are then 0). `hasData`: those corners have data. For sparse volumes whose empty space a ray
  /// crosses without a brick table (lattices over BrickTable::kMaxBricks, CellPieces sampling):
  /// OpenVDB's tiles and missing nodes (VdbVolume). False, the default: no such box is known.
  virtual bool constantBox(const CellIndex& /*c*/, bool /*stencils*/, CellIndex& /*first*/,
                           CellIndex& /*end*/, float& /*value*/, bool& /*hasData*/,
                           VolumeAccessor* /*accessor*/) const {
    return false;
  }
  /// The values of the nodes [first, end) (per axis, end exclusive; they may reach past the
  /// lattice by a node or two, for gradient stencils) when every one of them lies in a region
  /// known whole without reading voxels, as constantBox's regions are: `lo`, `hi` the range of
  /// those with data (`anyData` false: none has data). False where a node lies in a leaf of the
  /// tree, or the box meets more than a few thousand regions; the default: no such region is
  /// known. For the region table (render/RegionTable.h) of lattices without a brick table.
  virtual bool constantNodesRange(const CellIndex& /*first*/, const CellIndex& /*end*/, float& /*lo*/,
                                  float& /*hi*/, bool& /*anyData*/, VolumeAccessor* /*accessor*/) const {
    return false;
  }
  /// Trilinear value at a volume-space point (NaN outside the data).
  virtual float valueAt(const Vec3& volumePoint, VolumeAccessor* accessor) const = 0;
  virtual const std::string& name() const = 0;
  /// Resident memory of the volume's data, bytes (for plans and the pipeline's resident limit).
  virtual std::size_t memoryBytes() const { return 0; }

 private:
  static std::uint64_t nextUid();
  std::uint64_t m_uid;
};

}  // namespace voxsurf
