#pragma once
// A sparse OpenVDB float grid as a ray-castable Volume, sampled in the grid's index space.
//
// Lattice: one node per voxel centre (integer index coordinates) over the active-voxel bounding
// box, so cell (i,j,k) spans the voxels (i0+i+di, j0+j+dj, k0+k+dk), di,dj,dk in {0,1}. An axis
// one voxel thick is extended by one node (a cell needs two). The lattice stores only its three
// coordinate arrays; nothing is densified, and resident memory is the grid's own (proportional
// to its active voxels) plus those arrays.
//
// Map: worldToVolume() is the inverse of the grid's index->world affine map, so rotated,
// sheared, non-uniformly scaled and mirrored transforms are honoured. Non-linear (frustum)
// maps are rejected.
//
// Inactive voxels (VdbInactive, scene key volume.inactive): under Value (the default) they hold
// their stored value, the background or an inactive tile's value, as OpenVDB's own samplers and
// vdb_render read them, so the field is defined everywhere in the lattice. Under NoData they are
// "no data": loadCell() returns false unless all 8 corner voxels are active, and inactive space
// is never sampled. Either way non-finite values are "no data" (ScalarField's policy). Node
// gradients are central differences in index space over the 6 neighbours, one-sided where a
// neighbour has no data, 0 on an axis where neither has; world gradient = A^T g, with A the
// linear part of worldToVolume().
//
// An empty grid (no active voxels) gives an empty volume: a one-cell lattice at the index
// origin whose cell has no data, so it renders nothing (loadVdbVolume rejects empty grids
// unless asked not to, see VdbIo.h).
//
// The grid is shared, not copied; it must not be modified while the volume exists (the
// per-thread accessors cache its nodes).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <openvdb/openvdb.h>

#include "field/Volume.h"

namespace voxsurf {

struct VdbVolumeStats {
  std::uint64_t activeVoxels = 0;
  std::size_t gridBytes = 0;     ///< openvdb Grid::memUsage(): tree, transform and metadata
  std::size_t latticeBytes = 0;  ///< the lattice's three coordinate arrays
  std::size_t bytes() const { return gridBytes + latticeBytes; }
};

/// What an inactive voxel holds (scene key volume.inactive, docs/formats/openvdb.md).
enum class VdbInactive {
  Value,   ///< its stored value: the grid's background or the inactive tile's value (OpenVDB's meaning)
  NoData,  ///< nothing: cells touching an inactive voxel are not sampled
};

class VdbVolume : public Volume {
 public:
  /// `source` names where the grid came from (a file path) for error messages. Throws
  /// InputError for a null grid, a non-linear or singular transform.
  explicit VdbVolume(openvdb::FloatGrid::ConstPtr grid, const std::string& source = "",
                     VdbInactive inactive = VdbInactive::Value);

  const Lattice& lattice() const override { return m_lattice; }
  const Affine3& worldToVolume() const override { return m_worldToIndex; }
  /// A per-thread accessor (wraps a FloatGrid::ConstAccessor). Pass it to loadCell/valueAt;
  /// nullptr works too but builds a temporary accessor per call (slow).
  std::unique_ptr<VolumeAccessor> makeAccessor() const override;
  bool loadCell(const CellIndex& c, CellData& out, VolumeAccessor* accessor) const override;
  bool loadCellValues(const CellIndex& c, float value[8], VolumeAccessor* accessor) const override;
  /// From the tree's leaves and tiles, 8^3 voxels at a time (no per-voxel probes). The gradient
  /// bound is |A| sqrt(3) (max - min) over the block grown by one voxel (every central or
  /// one-sided difference is at most max - min), A the linear part of worldToVolume().
  BlockRange blockRange(const CellIndex& first, const CellIndex& end, bool withGradient,
                        VolumeAccessor* accessor) const override;
  /// Bricks of one leaf's size without gradients, inactive voxels holding values: one pass over
  /// the leaves, each voxel read once or, on the planes the bricks share, twice, and where the
  /// grid has tiles one probe per leaf-sized region without a leaf (VdbBlockRanges.cpp).
  /// blockRange per brick read each leaf once per brick it meets, up to 8 times, and probed the
  /// tree 8 times a brick. Otherwise (gradient bounds, inactive as no data) the default.
  /// The pass keeps 12 bytes per brick while it runs, so lattices over kOnePassBricks bricks
  /// (a huge sparse box: 4 M bricks is a 1270^3-cell box) go brick by brick instead.
  void forEachBlockRange(int size, bool withGradient,
                         const std::function<void(std::size_t, const BlockRange&)>& take) const override;
  static constexpr std::size_t kOnePassBricks = std::size_t(1) << 22;
  /// From the leaves (and tiles) around the block, the block grown by one voxel when gradients
  /// are asked for; the same values and gradients as loadCell.
  bool loadNodes(const CellIndex& first, const CellIndex& count, float* values, Vec3f* gradients,
                 VolumeAccessor* accessor) const override;
  /// The same, the gradients written straight into the records (no second pass).
  bool loadShadedNodes(const CellIndex& first, const CellIndex& count, float* values, ShadedNode* nodes,
                       VolumeAccessor* accessor) const override;
  /// The tile (or missing node) of the tree that holds cell c's first corner voxel: a box of
  /// 8^3, 128^3 or 4096^3 voxels of one value, shrunk by one voxel per side with `stencils`.
  /// False where that voxel lies in a leaf, or c is at the region's edge.
  bool constantBox(const CellIndex& c, bool stencils, CellIndex& first, CellIndex& end, float& value,
                   bool& hasData, VolumeAccessor* accessor) const override;
  /// The tiles and missing nodes of the tree that hold the nodes [first, end), one probe each,
  /// their values' range; false where a node lies in a leaf.
  bool constantNodesRange(const CellIndex& first, const CellIndex& end, float& lo, float& hi, bool& anyData,
                          VolumeAccessor* accessor) const override;
  /// Trilinear in the 8 voxels around the index-space point; NaN unless all have data.
  float valueAt(const Vec3& indexPoint, VolumeAccessor* accessor) const override;
  const std::string& name() const override { return m_name; }

  bool empty() const { return m_stats.activeVoxels == 0; }
  /// Index coordinate of lattice node 0 on each axis (the active bbox's minimum).
  const openvdb::Coord& origin() const { return m_origin; }
  const VdbVolumeStats& stats() const { return m_stats; }
  std::size_t memoryBytes() const override { return m_stats.bytes(); }
  const openvdb::FloatGrid& grid() const { return *m_grid; }
  VdbInactive inactive() const { return m_inactive; }
  /// Index -> world (the grid transform's affine map).
  const Affine3& volumeToWorld() const { return m_indexToWorld; }

 private:
  /// The voxel's value if it has data: finite, and active unless inactive voxels hold values.
  template <typename Acc>
  bool probe(Acc& acc, const openvdb::Coord& ijk, float& v) const {
    const bool on = acc.probeValue(ijk, v);
    return (on || m_inactive == VdbInactive::Value) && std::isfinite(v);
  }
  bool hasData(bool on, float v) const {
    return (on || m_inactive == VdbInactive::Value) && std::isfinite(v);
  }
  /// An index-space gradient in world space, A^T g, A the linear part of worldToVolume(); on a
  /// diagonal A (an axis-aligned, scaled grid: most VDB files) the three products alone. Every
  /// route that makes a node gradient (loadCell, nodeGradient, loadNodes) goes through here, so
  /// their gradients agree bit for bit.
  Vec3f worldGradient(const Vec3& g) const {
    if (m_diagonalMap)
      return Vec3f(
          Vec3{m_worldToIndex.a[0][0] * g.x, m_worldToIndex.a[1][1] * g.y, m_worldToIndex.a[2][2] * g.z});
    return Vec3f(m_worldToIndex.linearTransposed(g));
  }
  template <typename Acc>
  bool loadCellWith(const CellIndex& c, CellData& out, Acc& acc) const;
  template <typename Acc>
  float valueAtWith(const Vec3& p, Acc& acc) const;
  template <typename Acc>
  Vec3f nodeGradient(Acc& acc, const openvdb::Coord& ijk, float value) const;
  template <typename Acc>
  bool loadNodesWith(const CellIndex& first, const CellIndex& count, float* values, Vec3f* gradients,
                     ShadedNode* shaded, Acc& acc) const;
  template <typename Acc>
  BlockRange blockRangeWith(const CellIndex& first, const CellIndex& end, bool withGradient, Acc& acc) const;
  /// One pass of blockRangeWith: `tight` visits the leaves' voxels without tests, and sets the
  /// sign bit of `carry` where one is not finite (the pass is then not exact).
  template <typename Acc>
  BlockRange blockRangeWith(const CellIndex& first, const CellIndex& end, bool withGradient, Acc& acc,
                            bool tight, std::uint32_t& carry) const;

  /// Which leaf-sized blocks of index space hold a leaf, and whether every other part of the
  /// tree is the background, inactive (no tile of another value or state): then a block
  /// without a leaf reads as the background without a probe. blockRange visits ~8 leaf-sized
  /// parts per brick, and on a sparse grid most hold no leaf (the shell: 262 K bricks, 9 K
  /// leaves), where the two probes were most of the brick table's time.
  void indexLeaves();
  /// False only where no leaf can be (from indexLeaves); true without the index.
  bool mayHoldLeaf(const openvdb::Coord& leafOrigin) const {
    if (m_leafBits.empty()) return true;
    int at[3];
    for (int a = 0; a < 3; ++a) {
      at[a] = (leafOrigin[a] - m_leafLo[a]) >> 3;
      if (at[a] < 0 || at[a] >= m_leafCount[a]) return false;
    }
    const std::size_t i =
        std::size_t(at[0]) +
        std::size_t(m_leafCount[0]) * (std::size_t(at[1]) + std::size_t(m_leafCount[1]) * std::size_t(at[2]));
    return (m_leafBits[i >> 6] >> (i & 63)) & 1;
  }
  /// The value and state a probe gives in a leaf-sized block without a leaf, when the tree has
  /// nothing but leaves and the background (m_backgroundOnly); else from the accessor.
  template <typename Acc>
  bool tileProbe(Acc& acc, const openvdb::Coord& origin, float& value) const {
    if (m_backgroundOnly) {
      value = m_background;
      return false;
    }
    return acc.probeValue(origin, value);
  }

  openvdb::FloatGrid::ConstPtr m_grid;
  std::vector<std::uint64_t> m_leafBits;  ///< per leaf-sized block of the leaves' box: holds a leaf
  openvdb::Coord m_leafLo;                ///< origin of the leaves' box (a leaf origin)
  int m_leafCount[3] = {0, 0, 0};
  bool m_backgroundOnly = false;  ///< every tile is the background, inactive
  float m_background = 0;
  Lattice m_lattice;
  Affine3 m_worldToIndex, m_indexToWorld;
  openvdb::Coord m_origin;
  std::string m_name;
  VdbVolumeStats m_stats;
  VdbInactive m_inactive = VdbInactive::Value;
  bool m_diagonalMap = false;  ///< worldToVolume's linear part is diagonal (worldGradient)
};

}  // namespace voxsurf
