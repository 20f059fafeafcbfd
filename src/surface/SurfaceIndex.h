#pragma once
// The voxel-polygon index of paper 4.1: for each cell of an IndexGrid, the triangles that may
// lie in it. Compressed storage costs nothing per empty cell: a sorted array of occupied cell
// ids, an offset per occupied cell and the concatenated triangle ids (CSR over occupied cells).
//
// Builders (both conservative, so both give identical images):
//  - MinMax: the paper's test, a triangle's bounding box against the non-uniform coordinates
//    (binary search per axis); every cell in the box range gets the triangle.
//  - Exact: the cells of that range that the triangle really overlaps (separating axes), with
//    cell boxes grown by a tiny relative margin so a triangle on a cell face is in both cells.
//  - None: no index; every cell lists every triangle (the brute-force reference).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "surface/IndexBuilder.h"
#include "surface/IndexGrid.h"
#include "surface/SurfaceSet.h"

namespace voxsurf {

struct SurfaceIndexStats {
  std::size_t occupiedCells = 0;
  std::size_t entries = 0;  ///< sum of list sizes
  std::size_t maxListSize = 0;
  std::size_t bytes = 0;  ///< memory of the index arrays (the CSR over occupied cells)
  /// Memory of the occupancy bits (one per cell, lattices up to 2^25 cells; 0 above)
  std::size_t occupancyBytes = 0;
  double buildSeconds = 0;
};

/// The margin the builders grow a triangle's bounding box [lo, hi] by (1e-9 of its largest
/// extent plus 4e-16 of its largest coordinate), so a triangle in a node plane is listed in the
/// cells on both sides of it.
double indexBoxMargin(const Vec3& lo, const Vec3& hi);

/// True when a (cell, triangle) pair of a lattice of `cells` cells and `triangles` triangles
/// packs into 64 bits, so the build sorts 8-byte keys instead of 16-byte pairs.
bool indexPairsPack(std::uint64_t cells, std::uint64_t triangles);

class SurfaceIndex {
 public:
  static SurfaceIndex build(const SurfaceSet& surfaces, const IndexGrid& grid, IndexBuilder builder);

  /// Triangles that may lie in `cellId` (IndexGrid lattice id); empty when none.
  std::span<const std::uint32_t> trianglesIn(std::size_t cellId) const;
  const SurfaceIndexStats& stats() const { return m_stats; }
  IndexBuilder builder() const { return m_builder; }
  /// Ids of the cells with a non-empty list, sorted (empty for IndexBuilder::None, where every
  /// cell lists every triangle).
  std::span<const std::uint64_t> occupiedCells() const { return m_cells; }
  /// Triangles listed per cell with IndexBuilder::None (all of them), else 0.
  std::size_t everywhereCount() const { return m_builder == IndexBuilder::None ? m_triangles.size() : 0; }

 private:
  IndexBuilder m_builder = IndexBuilder::Exact;
  std::vector<std::uint64_t> m_cells;      ///< occupied cell ids, sorted
  std::vector<std::uint32_t> m_offsets;    ///< m_cells.size() + 1
  std::vector<std::uint32_t> m_triangles;  ///< concatenated lists
  /// One bit per cell of lattices up to kOccupancyBitsCells cells: set where the cell is
  /// occupied. trianglesIn answers an empty cell from it without the binary search (a ray inside
  /// a large mesh, walking the index's cells around the volume, spent most of its time there).
  std::vector<std::uint64_t> m_occupiedBits;
  static constexpr std::uint64_t kOccupancyBitsCells = std::uint64_t(1) << 25;  ///< 4 MiB of bits
  SurfaceIndexStats m_stats;
};

}  // namespace voxsurf
