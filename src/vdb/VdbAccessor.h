#pragma once
// VdbVolume's per-thread accessor and the one for calls without it, shared by the files that
// implement VdbVolume (VdbVolume.cpp, VdbConstantBox.cpp). Not part of the interface.
#include <cstdint>
#include <limits>
#include <vector>

#include <openvdb/openvdb.h>

#include "base/Vec3.h"
#include "field/Volume.h"

namespace voxsurf::vdb_detail {

// A node's value and world gradient, as loadCell computes them (cached per thread).
struct NodeEntry {
  openvdb::Coord ijk{std::numeric_limits<openvdb::Int32>::min()};
  float value = 0;
  Vec3f gradient{};
  bool data = false;
};

class VdbAccessor : public VolumeAccessor {
 public:
  explicit VdbAccessor(const openvdb::FloatGrid& grid) : acc(grid.getConstAccessor()), nodes(kNodeCache) {}
  openvdb::FloatGrid::ConstAccessor acc;
  // Direct-mapped cache of node gradients: neighbouring cells share corners, along a ray and
  // between the rays of a tile, so most corners' 6-probe gradients are computed once.
  static constexpr std::size_t kNodeCache = 4096;
  std::vector<NodeEntry> nodes;
  NodeEntry& slot(const openvdb::Coord& c) {
    const std::uint32_t h = std::uint32_t(c.x()) * 73856093u ^ std::uint32_t(c.y()) * 19349663u ^
                            std::uint32_t(c.z()) * 83492791u;
    return nodes[h & (kNodeCache - 1)];
  }
};

// Registration-free accessor for calls without a per-thread one (the tree is not modified).
using TemporaryAccessor = openvdb::tree::ValueAccessor<const openvdb::FloatTree, false>;

}  // namespace voxsurf::vdb_detail
