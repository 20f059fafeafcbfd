#pragma once
// The node data of whole bricks (BrickTable.h) for the brick sampler of RayIntegrator: a ray in a
// Full brick without triangles samples the brick's nodes directly instead of walking its cells.
// Dense volumes hand out their own arrays (Volume::denseNodes); the others fill a per-thread,
// direct-mapped cache of bricks through Volume::loadNodes, so the rays of a tile, which cross
// the same bricks, load each brick once.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "field/Volume.h"

namespace voxsurf {

/// Node (i, j, k) of the volume is at values[(i - base0) + strideY (j - base1) + strideZ (k - base2)].
struct BrickNodes {
  const float* values = nullptr;
  const Vec3f* gradients = nullptr;  ///< null unless asked for
  std::ptrdiff_t strideY = 0, strideZ = 0;
  CellIndex base{};
};

class BrickNodeCache {
 public:
  /// A tile's rays cross ~50-150 bricks of a dense volume, and the next tile most of them again:
  /// 1024 slots (2.9 KB of values each, 8.7 KB more with gradients) keep them.
  static constexpr int kSlots = 1024;
  static constexpr int kNodesPerAxis = 9;  // BrickTable::kSize + 1
  static constexpr int kNodes = kNodesPerAxis * kNodesPerAxis * kNodesPerAxis;

  /// The nodes of the cells [first, first + cells) (cells <= 8 per axis) of brick `brickId`;
  /// false when the volume has no data at one of them.
  bool get(const Volume& volume, VolumeAccessor* accessor, std::size_t brickId, const CellIndex& first,
           const CellIndex& cells, bool withGradient, BrickNodes& out);

  std::uint64_t fills = 0;  ///< statistics: bricks loaded
 private:
  struct Slot {
    std::size_t brick = SIZE_MAX;
    bool data = false;
    bool gradients = false;
  };
  std::vector<Slot> m_slots;
  std::vector<float> m_values;
  std::vector<Vec3f> m_gradients;
};

}  // namespace voxsurf
