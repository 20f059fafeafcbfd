// VdbVolume::constantBox: the tile or missing node of the tree around a cell, for the walk
// without a brick table (RayIntegrator::crossConstantBox, docs/algorithm.md).
#include <algorithm>
#include <cmath>

#include "vdb/VdbAccessor.h"
#include "vdb/VdbVolume.h"

namespace voxsurf {

bool VdbVolume::constantBox(const CellIndex& c, bool stencils, CellIndex& first, CellIndex& end, float& value,
                            bool& hasData, VolumeAccessor* accessor) const {
  if (empty()) return false;
  using Tree = openvdb::FloatTree;
  using Upper = Tree::RootNodeType::ChildNodeType;  // 4096^3
  using Lower = Upper::ChildNodeType;               // 128^3
  const openvdb::Coord p = m_origin + openvdb::Coord(c[0], c[1], c[2]);
  const auto query = [&](auto& acc) {
    // The depth of the node that holds p's value: -1 the background (no root child there), 0 a
    // root tile, 1 and 2 tiles of the two internal levels, 3 a leaf's voxel.
    const int depth = acc.getValueDepth(p);
    if (depth >= int(Tree::DEPTH) - 1) return false;
    const int size = depth <= 0   ? int(Upper::DIM)
                     : depth == 1 ? int(Lower::DIM)
                                  : int(Tree::LeafNodeType::DIM);
    const bool on = acc.probeValue(p, value);
    hasData = (on || m_inactive == VdbInactive::Value) && std::isfinite(value);
    const int m = stencils ? 1 : 0;
    for (int a = 0; a < 3; ++a) {
      const int lo = p[a] & ~(size - 1), hi = lo + size - 1;  // the region's voxels (aligned)
      // Cells whose corners (o + i, o + i + 1) lie in [lo + m, hi - m].
      const int f = std::max(0, lo + m - m_origin[a]),
                e = std::min(m_lattice.cellCount(a), hi - m - m_origin[a]);
      if (!(c[std::size_t(a)] >= f && c[std::size_t(a)] < e)) return false;
      first[std::size_t(a)] = f;
      end[std::size_t(a)] = e;
    }
    return true;
  };
  if (accessor) return query(static_cast<vdb_detail::VdbAccessor*>(accessor)->acc);
  vdb_detail::TemporaryAccessor acc(m_grid->constTree());
  return query(acc);
}

}  // namespace voxsurf
