#include "render/RegionTable.h"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "render/ChessboardReach.h"
#include "render/RayIntegrator.h"
#include "render/RenderScene.h"

namespace voxsurf {

std::size_t RegionTable::regionsFor(const Lattice& L) {
  std::size_t n = 1;
  for (int a = 0; a < 3; ++a) n *= std::size_t((L.cellCount(a) + kSize - 1) / kSize);
  return n;
}

RegionTable::RegionTable(const Volume& volume, const TransferFunction& tf, bool skipEmpty,
                         const IndexGrid& grid, const SurfaceIndex& index) {
  const Lattice& L = volume.lattice();
  for (int a = 0; a < 3; ++a) m_count[a] = (L.cellCount(a) + kSize - 1) / kSize;
  const std::size_t n = std::size_t(m_count[0]) * std::size_t(m_count[1]) * std::size_t(m_count[2]);
  // 1: open; 2: open for its triangles (the volume is not read there).
  std::vector<std::uint8_t> open(n, 1);
  if (index.everywhereCount() > 0) {  // no index: any triangle may lie anywhere
    m_reach.assign(n, kOpen);
    return;
  }
  const std::size_t nx = std::size_t(grid.lattice.cellCount(0)), ny = std::size_t(grid.lattice.cellCount(1));
  for (const std::uint64_t cellId : index.occupiedCells()) {
    CellIndex vc;
    if (grid.toVolumeCell({int(cellId % nx), int((cellId / nx) % ny), int(cellId / (nx * ny))}, vc))
      open[id(regionOf(vc))] = 2;
  }
  // With iso contours a sample's opacity depends on its gradient too: the region's nodes and
  // their stencils (one node further) must hold one value, so every gradient is 0.
  const bool iso = tf.hasIsoContours();
  const int margin = iso ? 1 : 0;
  // One accessor per thread, not per task: a VDB accessor carries a 128 KB node cache.
  tbb::enumerable_thread_specific<std::unique_ptr<VolumeAccessor>> accessors(
      [&] { return volume.makeAccessor(); });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 64), [&](const tbb::blocked_range<std::size_t>& r) {
    VolumeAccessor* accessor = accessors.local().get();
    for (std::size_t id = r.begin(); id != r.end(); ++id) {
      if (open[id] == 2) continue;
      const CellIndex region{int(id % std::size_t(m_count[0])),
                             int((id / std::size_t(m_count[0])) % std::size_t(m_count[1])),
                             int(id / (std::size_t(m_count[0]) * std::size_t(m_count[1])))};
      // The region's cells [c0, c1) have the corners [c0, c1]: the nodes [first, end), with the
      // stencils' margin.
      CellIndex first{}, end{};
      for (int a = 0; a < 3; ++a) {
        const std::size_t ax = std::size_t(a);
        first[ax] = region[ax] * kSize - margin;
        end[ax] = std::min((region[ax] + 1) * kSize, L.cellCount(a)) + 1 + margin;
      }
      float lo = 0, hi = 0;
      bool anyData = false;
      if (!volume.constantNodesRange(first, end, lo, hi, anyData, accessor)) continue;
      const bool invisible = !anyData || (skipEmpty && (!iso || lo == hi) && !tf.mayBeVisible(lo, hi, 0.0f));
      if (invisible) open[id] = 0;
    }
  });
  m_closed = std::size_t(std::count(open.begin(), open.end(), std::uint8_t(0)));
  if (m_closed == 0) {
    m_reach.assign(n, kOpen);
    return;
  }
  m_reach = chessboardReach(m_count, open, kMaxReach);
  for (std::size_t id = 0; id < n; ++id)
    if (open[id]) m_reach[id] = kOpen;
}

std::shared_ptr<const RegionTable> makeRegionTable(const RenderScene& scene, const RenderSettings& settings) {
  if (!scene.volume || !scene.transferFunction.anyOpacity() || !settings.constantBoxes ||
      !settings.emptyRegions || !scene.accel || makesBrickTable(scene, settings) ||
      RegionTable::regionsFor(scene.volume->lattice()) > RegionTable::kMaxRegions)
    return nullptr;
  return std::make_shared<RegionTable>(*scene.volume, scene.transferFunction, settings.skipEmpty,
                                       scene.accel->grid, scene.accel->index);
}

}  // namespace voxsurf
