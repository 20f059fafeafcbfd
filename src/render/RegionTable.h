#pragma once
// Empty-space skipping for lattices without a brick table (over BrickTable::kMaxBricks bricks,
// or CellPieces sampling): regions of kSize^3 volume cells, each closed when no sample in it can
// be visible, with the reach of the cube of closed regions around it, so that a ray through a
// huge sparse box crosses its empty space a cube at a time, as OpenVDB's HDDA crosses empty
// internal nodes, not cell by cell or one tile at a time.
//
// A region is closed when no triangle of the voxel-polygon index overlaps it, and the volume
// knows every node of its cells (and, with iso contours, every node of their gradient stencils)
// without reading voxels (Volume::constantNodesRange: OpenVDB tiles and missing nodes) and the
// range of those values cannot be visible under the transfer function (no data at all counts
// as invisible). Trilinear samples lie within their
// cell's corner values, so every sample in a closed region adds nothing, and the cell walk would
// skip each of its cells: crossing them in one step gives the same image and sample counts
// (RayIntegrator::crossRegions). With iso contours a region must hold one value, so that its
// gradients are 0. Built once per (volume, transfer function) in parallel: a byte per region.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "field/Volume.h"
#include "shading/TransferFunction.h"
#include "surface/IndexGrid.h"
#include "surface/SurfaceIndex.h"

namespace voxsurf {

class RegionTable {
 public:
  static constexpr int kSize = 64;  ///< cells a side: the brick table's coarse blocks
  static constexpr int kMaxReach = 32;
  /// Lattices needing more regions than this get no table (over ~8200^3 cells, where the table
  /// would take over 0.1 s to build): the constant boxes alone then cross their empty space.
  static constexpr std::size_t kMaxRegions = std::size_t(1) << 21;
  static std::size_t regionsFor(const Lattice& lattice);

  /// `skipEmpty` false: only regions without data are closed (the walk samples every cell with
  /// data, visible or not). `grid` and `index`: the scene's voxel-polygon index; a region that
  /// holds one of its occupied cells stays open.
  RegionTable(const Volume& volume, const TransferFunction& tf, bool skipEmpty, const IndexGrid& grid,
              const SurfaceIndex& index);

  static CellIndex regionOf(const CellIndex& volumeCell) {
    return {volumeCell[0] / kSize, volumeCell[1] / kSize, volumeCell[2] / kSize};
  }
  std::size_t id(const CellIndex& region) const {
    return std::size_t(region[0]) +
           std::size_t(m_count[0]) *
               (std::size_t(region[1]) + std::size_t(m_count[1]) * std::size_t(region[2]));
  }
  int count(int axis) const { return m_count[axis]; }
  std::size_t size() const { return m_reach.size(); }
  bool closed(std::size_t id) const { return m_reach[id] != kOpen; }
  /// For a closed region: every region within chessboard distance reach() of it, inside the
  /// lattice, is closed too (at most kMaxReach).
  int reach(std::size_t id) const { return m_reach[id]; }
  std::size_t closedCount() const { return m_closed; }

 private:
  static constexpr std::uint8_t kOpen = 255;
  int m_count[3] = {0, 0, 0};
  std::vector<std::uint8_t> m_reach;  ///< per region: kOpen, or the reach of a closed one
  std::size_t m_closed = 0;
};

/// The table for a scene without a brick table (null where it has one, or none applies). Kept
/// in RenderScene::regions even with no region closed, so that the views and the error
/// estimate's integrators do not each build it again to find that out.
struct RenderScene;
struct RenderSettings;
std::shared_ptr<const RegionTable> makeRegionTable(const RenderScene& scene, const RenderSettings& settings);

}  // namespace voxsurf
