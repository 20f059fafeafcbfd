// VdbVolume::constantBox: the tile or missing node of the tree around a cell, for the walk
// without a brick table (RayIntegrator::crossConstantBox, docs/algorithm.md); and
// VdbVolume::constantNodesRange, the tiles and missing nodes that cover a box of nodes, for the
// region table (render/RegionTable.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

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

bool VdbVolume::constantNodesRange(const CellIndex& first, const CellIndex& end, float& lo, float& hi,
                                   bool& anyData, VolumeAccessor* accessor) const {
  using Tree = openvdb::FloatTree;
  using Upper = Tree::RootNodeType::ChildNodeType;  // 4096^3
  using Lower = Upper::ChildNodeType;               // 128^3
  lo = std::numeric_limits<float>::infinity();
  hi = -lo;
  anyData = false;
  for (int a = 0; a < 3; ++a)
    if (end[std::size_t(a)] <= first[std::size_t(a)]) return true;  // no node
  const openvdb::CoordBBox box(m_origin + openvdb::Coord(first[0], first[1], first[2]),
                               m_origin + openvdb::Coord(end[0] - 1, end[1] - 1, end[2] - 1));
  const auto query = [&](auto& acc) {
    // The box less the node that holds its first voxel, again and again: the node is a tile or
    // missing node of 8^3, 128^3 or 4096^3 voxels (as constantBox finds it), taken whole with the
    // value it holds; what is left of the box beyond it on x, then on y, then on z, is up to three
    // boxes that start past it. Each node is met once, so the work is the number of nodes.
    thread_local std::vector<openvdb::CoordBBox> todo;
    todo.assign(1, box);
    for (int budget = 4096; !todo.empty(); --budget) {
      if (budget == 0) return false;
      const openvdb::CoordBBox b = todo.back();
      todo.pop_back();
      const openvdb::Coord p = b.min();
      const int depth = acc.getValueDepth(p);
      if (depth >= int(Tree::DEPTH) - 1) return false;  // a leaf's voxel: values unknown here
      const int size = depth <= 0   ? int(Upper::DIM)
                       : depth == 1 ? int(Lower::DIM)
                                    : int(Tree::LeafNodeType::DIM);
      float value = 0;
      const bool on = acc.probeValue(p, value);
      if (hasData(on, value)) {
        anyData = true;
        lo = std::min(lo, value);
        hi = std::max(hi, value);
      }
      openvdb::Coord last;  // the node's last voxel (nodes are aligned to their size)
      for (int a = 0; a < 3; ++a) last[a] = (p[a] & ~(size - 1)) + size - 1;
      const int x1 = std::min(b.max().x(), last.x()), y1 = std::min(b.max().y(), last.y());
      if (b.max().x() > last.x()) todo.emplace_back(openvdb::Coord(last.x() + 1, p.y(), p.z()), b.max());
      if (b.max().y() > last.y())
        todo.emplace_back(openvdb::Coord(p.x(), last.y() + 1, p.z()),
                          openvdb::Coord(x1, b.max().y(), b.max().z()));
      if (b.max().z() > last.z())
        todo.emplace_back(openvdb::Coord(p.x(), p.y(), last.z() + 1), openvdb::Coord(x1, y1, b.max().z()));
    }
    return true;
  };
  if (accessor) return query(static_cast<vdb_detail::VdbAccessor*>(accessor)->acc);
  vdb_detail::TemporaryAccessor acc(m_grid->constTree());
  return query(acc);
}

}  // namespace voxsurf
