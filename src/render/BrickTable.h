#pragma once
// Empty-space skipping in bricks (macrocells) of kSize^3 volume cells. Per brick, from the
// volume's block range under the transfer function and from the voxel-polygon index:
//  - Empty:   no sample in the brick can have sigma > 0 (exact: the TF test of ActiveCells.h on
//             the brick's range); with no triangles either, a ray crosses it in one step;
//  - Full:    every cell has data, so the trilinear field is continuous across the brick;
//  - Partial: some cells may have no data (NaN nodes, inactive VDB voxels): the sampler cuts at
//             every cell face there and at the brick's faces, so no sample straddles a jump.
// A ray is cut at the face between two bricks unless both are seamless (every node has data,
// and some sample may be visible): the faces of Empty and Partial bricks are cuts.
// Built once per (volume, transfer function, index), in parallel; a few bytes per brick.
#include <cstdint>
#include <vector>

#include "field/Volume.h"
#include "shading/TransferFunction.h"
#include "surface/IndexGrid.h"
#include "surface/SurfaceIndex.h"

namespace voxsurf {

class BrickTable {
 public:
  static constexpr int kSize = 8;
  /// Lattices needing more bricks than this (a few huge sparse VDB index boxes) get no table;
  /// the integrator then cuts at every cell face and skips cell by cell.
  static constexpr std::size_t kMaxBricks = std::size_t(1) << 24;
  static std::size_t bricksFor(const Lattice& lattice);
  enum class State : std::uint8_t { Empty, Full, Partial };
  enum class EmptyBox : std::uint8_t { None, Block, Cube };
  struct Brick {
    State state = State::Partial;
    bool triangles = true;  ///< some index cell of the brick lists a triangle
    /// Every node has data and some sample may be visible, whether or not empty space is
    /// skipped: the ray is not cut at a face between two such bricks (seamlessFace).
    bool seamless = false;
    /// For an Empty brick without triangles: every brick within chessboard (L-infinity)
    /// distance `reach` of it, inside the lattice, is one too, so a ray in it may cross the
    /// cube of (2 reach + 1)^3 bricks around it in one step (RayIntegrator::crossEmptyBricks;
    /// the proximity clouds of Cohen and Sheffer, 1994). 0 for every other brick; at most
    /// kMaxReach.
    std::uint8_t reach = 0;
    /// The box a ray crosses from this brick in one step (RayIntegrator::crossEmptyBricks):
    /// its coarse block when that is empty and the cube within the reach is smaller (a cube of
    /// 9 or more bricks a side reaches further than the block of 8 in which the brick lies
    /// anywhere; a smaller one only on some rays, and both exits cost more than the
    /// difference), else that cube when the reach is kMinJumpReach or more (below, the steps
    /// brick by brick cost less than the cube's bisections), else none.
    EmptyBox emptyBox = EmptyBox::None;
  };
  static constexpr int kMaxReach = 32;
  static constexpr int kMinJumpReach = 3;

  BrickTable() = default;
  /// `skipEmpty` false: no brick is Empty (the reference for the bit-identity test).
  BrickTable(const Volume& volume, const TransferFunction& tf, bool skipEmpty, const IndexGrid& grid,
             const SurfaceIndex& index);

  bool empty() const { return m_bricks.empty(); }
  /// Brick coordinates of a volume cell.
  static CellIndex brickOf(const CellIndex& volumeCell) {
    return {volumeCell[0] / kSize, volumeCell[1] / kSize, volumeCell[2] / kSize};
  }
  std::size_t id(const CellIndex& brick) const {
    return std::size_t(brick[0]) +
           std::size_t(m_count[0]) *
               (std::size_t(brick[1]) + std::size_t(m_count[1]) * std::size_t(brick[2]));
  }
  const Brick& at(std::size_t brickId) const { return m_bricks[brickId]; }
  /// Whether the ray goes on uncut from brick a into brick b (ids; SIZE_MAX, outside the
  /// volume, is never): both seamless. The rule depends only on the data and the transfer
  /// function, not on the index, the skipping or the route that samples a brick, so that
  /// every route cuts a ray at the same points (RayIntegrator.h).
  bool seamlessFace(std::size_t a, std::size_t b) const {
    return a != SIZE_MAX && b != SIZE_MAX && m_bricks[a].seamless && m_bricks[b].seamless;
  }
  int count(int axis) const { return m_count[axis]; }
  std::size_t emptyCount() const;
  std::size_t size() const { return m_bricks.size(); }
  /// The box, in volume space, of the bricks some sample of which may be visible (skipped or
  /// not): a ray that misses it samples nothing visible, whatever the step. Empty when none is.
  const Box3& visibleBounds() const { return m_visibleBounds; }
  /// The same per coarse block (below) that holds such a brick: the box of its bricks that may
  /// be visible, in the blocks' order. Their union holds every visible sample; the error
  /// estimate projects them to find where the volume can show (render/VolumeFootprint.h).
  const std::vector<Box3>& visibleBoxes() const { return m_visibleBoxes; }

  /// The coarse level: blocks of kSize^3 bricks (kSize^2 = 64 cells a side). A block whose
  /// bricks are all Empty without triangles is crossed in one walk step, as OpenVDB's HDDA
  /// crosses an empty internal node: a ray through sparse space costs O(blocks), not O(bricks).
  static CellIndex blockOf(const CellIndex& volumeCell) {
    constexpr int s = kSize * kSize;
    return {volumeCell[0] / s, volumeCell[1] / s, volumeCell[2] / s};
  }
  bool blockEmpty(const CellIndex& block) const {
    return m_blockEmpty[std::size_t(block[0]) + std::size_t(m_blockCount[0]) *
                                                    (std::size_t(block[1]) + std::size_t(m_blockCount[1]) *
                                                                                 std::size_t(block[2]))] != 0;
  }

 private:
  void computeReach();
  int m_count[3] = {0, 0, 0};
  std::vector<Brick> m_bricks;
  int m_blockCount[3] = {0, 0, 0};
  std::vector<std::uint8_t> m_blockEmpty;  ///< per coarse block: all bricks Empty, no triangles
  Box3 m_visibleBounds;
  std::vector<Box3> m_visibleBoxes;
};

}  // namespace voxsurf
