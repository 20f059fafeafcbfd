#include "field/Volume.h"

#include <atomic>

#include <algorithm>
#include <cmath>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace voxsurf {

std::uint64_t Volume::nextUid() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

bool Volume::loadCellValues(const CellIndex& c, float value[8], VolumeAccessor* accessor) const {
  CellData d;
  const bool ok = loadCell(c, d, accessor);
  std::copy(d.value, d.value + 8, value);
  return ok;
}

bool Volume::loadNodes(const CellIndex& first, const CellIndex& count, float* values, Vec3f* gradients,
                       VolumeAccessor* accessor) const {
  // Each node through the cell that holds it as its lowest corner (or the cell below at the
  // lattice's upper faces).
  const Lattice& L = lattice();
  CellData d;
  std::size_t id = 0;
  for (int k = 0; k < count[2]; ++k)
    for (int j = 0; j < count[1]; ++j)
      for (int i = 0; i < count[0]; ++i, ++id) {
        const int node[3] = {first[0] + i, first[1] + j, first[2] + k};
        CellIndex c{};
        int corner = 0;
        for (int a = 0; a < 3; ++a) {
          const bool top = node[a] >= L.cellCount(a);
          c[std::size_t(a)] = top ? node[a] - 1 : node[a];
          if (top) corner |= 1 << a;
        }
        if (!loadCell(c, d, accessor)) return false;
        values[id] = d.value[corner];
        if (gradients) gradients[id] = d.gradient[corner];
      }
  return true;
}

bool Volume::loadShadedNodes(const CellIndex& first, const CellIndex& count, float* values, ShadedNode* nodes,
                             VolumeAccessor* accessor) const {
  const std::size_t n = std::size_t(count[0]) * std::size_t(count[1]) * std::size_t(count[2]);
  thread_local std::vector<Vec3f> gradients;
  gradients.resize(n);
  if (!loadNodes(first, count, values, gradients.data(), accessor)) return false;
  for (std::size_t i = 0; i < n; ++i)
    nodes[i] = ShadedNode{gradients[i].x, gradients[i].y, gradients[i].z, values[i]};
  return true;
}

void Volume::forEachBlockRange(int size, bool withGradient,
                               const std::function<void(std::size_t, const BlockRange&)>& take) const {
  const Lattice& L = lattice();
  int count[3];
  for (int a = 0; a < 3; ++a) count[a] = (L.cellCount(a) + size - 1) / size;
  const std::size_t n = std::size_t(count[0]) * std::size_t(count[1]) * std::size_t(count[2]);
  tbb::enumerable_thread_specific<std::unique_ptr<VolumeAccessor>> accessors([&] { return makeAccessor(); });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 64), [&](const auto& r) {
    VolumeAccessor* acc = accessors.local().get();
    for (std::size_t b = r.begin(); b != r.end(); ++b) {
      const int bx = int(b % std::size_t(count[0]));
      const int by = int((b / std::size_t(count[0])) % std::size_t(count[1]));
      const int bz = int(b / (std::size_t(count[0]) * std::size_t(count[1])));
      const CellIndex first{bx * size, by * size, bz * size};
      const CellIndex end{std::min(first[0] + size, L.cellCount(0)),
                          std::min(first[1] + size, L.cellCount(1)),
                          std::min(first[2] + size, L.cellCount(2))};
      take(b, blockRange(first, end, withGradient, acc));
    }
  });
}

void Volume::blockRanges(int size, bool withGradient, std::vector<BlockRange>& out) const {
  const Lattice& L = lattice();
  std::size_t n = 1;
  for (int a = 0; a < 3; ++a) n *= std::size_t((L.cellCount(a) + size - 1) / size);
  out.assign(n, BlockRange{});
  forEachBlockRange(size, withGradient, [&](std::size_t b, const BlockRange& r) { out[b] = r; });
}

BlockRange Volume::blockRange(const CellIndex& first, const CellIndex& end, bool withGradient,
                              VolumeAccessor* accessor) const {
  BlockRange r;
  CellData d;
  for (int k = first[2]; k < end[2]; ++k)
    for (int j = first[1]; j < end[1]; ++j)
      for (int i = first[0]; i < end[0]; ++i) {
        if (!loadCell({i, j, k}, d, accessor)) {
          r.allData = false;
          continue;
        }
        r.anyData = true;
        for (int n = 0; n < 8; ++n) {
          r.lo = std::min(r.lo, d.value[n]);
          r.hi = std::max(r.hi, d.value[n]);
          if (withGradient) r.maxGradient = std::max(r.maxGradient, length(d.gradient[n]));
        }
      }
  return r;
}

}  // namespace voxsurf
