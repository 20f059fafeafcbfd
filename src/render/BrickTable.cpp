#include "render/BrickTable.h"

#include <algorithm>
#include <climits>

#include <tbb/enumerable_thread_specific.h>

#include "render/ChessboardReach.h"

namespace voxsurf {

BrickTable::BrickTable(const Volume& volume, const TransferFunction& tf, bool skipEmpty,
                       const IndexGrid& grid, const SurfaceIndex& index) {
  const Lattice& L = volume.lattice();
  for (int a = 0; a < 3; ++a) m_count[a] = (L.cellCount(a) + kSize - 1) / kSize;
  m_bricks.assign(std::size_t(m_count[0]) * std::size_t(m_count[1]) * std::size_t(m_count[2]), Brick{});
  const bool withGradient = tf.hasIsoContours();

  // Per coarse block (kSize^3 bricks), the range of brick coordinates holding a visible brick:
  // per thread, merged below.
  struct BrickRange {
    CellIndex lo{INT_MAX, INT_MAX, INT_MAX}, hi{-1, -1, -1};
    bool any() const { return hi[0] >= 0; }
    void add(const CellIndex& b) {
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], b[a]), hi[a] = std::max(hi[a], b[a]);
    }
  };
  for (int a = 0; a < 3; ++a) m_blockCount[a] = (m_count[a] + kSize - 1) / kSize;
  const std::size_t blocks =
      std::size_t(m_blockCount[0]) * std::size_t(m_blockCount[1]) * std::size_t(m_blockCount[2]);
  auto blockId = [&](int bx, int by, int bz) {
    return std::size_t(bx / kSize) +
           std::size_t(m_blockCount[0]) *
               (std::size_t(by / kSize) + std::size_t(m_blockCount[1]) * std::size_t(bz / kSize));
  };
  tbb::enumerable_thread_specific<std::vector<BrickRange>> visibleRanges;
  // Every brick's value range, in one call: a sparse volume computes them in one pass over its
  // data (VdbVolume::forEachBlockRange), not brick by brick. Called from several threads.
  volume.forEachBlockRange(kSize, withGradient, [&](std::size_t b, const BlockRange& range) {
    const int bx = int(b % std::size_t(m_count[0]));
    const int by = int((b / std::size_t(m_count[0])) % std::size_t(m_count[1]));
    const int bz = int(b / (std::size_t(m_count[0]) * std::size_t(m_count[1])));
    Brick& brick = m_bricks[b];
    brick.triangles = false;
    const bool visible = range.anyData && tf.mayBeVisible(range.lo, range.hi, range.maxGradient);
    brick.seamless = visible && range.allData;
    if (visible) {
      std::vector<BrickRange>& mine = visibleRanges.local();
      if (mine.empty()) mine.resize(blocks);
      mine[blockId(bx, by, bz)].add(CellIndex{bx, by, bz});
    }
    if (skipEmpty && !visible)
      brick.state = State::Empty;
    else
      brick.state = range.allData ? State::Full : State::Partial;
  });

  std::vector<BrickRange> visible(blocks);
  for (const std::vector<BrickRange>& mine : visibleRanges)
    for (std::size_t k = 0; k < mine.size(); ++k)
      if (mine[k].any()) visible[k].add(mine[k].lo), visible[k].add(mine[k].hi);
  for (const BrickRange& r : visible) {
    if (!r.any()) continue;
    Vec3 lo, hi;
    for (int a = 0; a < 3; ++a) {
      lo[std::size_t(a)] = L.coord(a, r.lo[std::size_t(a)] * kSize);
      hi[std::size_t(a)] = L.coord(a, std::min((r.hi[std::size_t(a)] + 1) * kSize, L.cellCount(a)));
    }
    Box3 box;
    box.extend(lo);
    box.extend(hi);
    m_visibleBoxes.push_back(box);
    m_visibleBounds.extend(lo);
    m_visibleBounds.extend(hi);
  }

  // Triangles: every occupied index cell marks its volume brick (padding cells have none).
  const Lattice& IL = grid.lattice;
  auto mark = [&](const CellIndex& indexCell) {
    CellIndex vc;
    if (grid.toVolumeCell(indexCell, vc)) m_bricks[id(brickOf(vc))].triangles = true;
  };
  if (index.everywhereCount() > 0) {
    for (Brick& b : m_bricks) b.triangles = true;
  } else {
    const std::size_t nx = std::size_t(IL.cellCount(0)), ny = std::size_t(IL.cellCount(1));
    for (const std::uint64_t cellId : index.occupiedCells())
      mark({int(cellId % nx), int((cellId / nx) % ny), int(cellId / (nx * ny))});
  }

  computeReach();

  // The coarse level, from the bricks.
  m_blockEmpty.assign(
      std::size_t(m_blockCount[0]) * std::size_t(m_blockCount[1]) * std::size_t(m_blockCount[2]), 1);
  for (int bz = 0; bz < m_count[2]; ++bz)
    for (int by = 0; by < m_count[1]; ++by)
      for (int bx = 0; bx < m_count[0]; ++bx) {
        const Brick& b = m_bricks[id({bx, by, bz})];
        if (b.state == State::Empty && !b.triangles) continue;
        m_blockEmpty[std::size_t(bx / kSize) +
                     std::size_t(m_blockCount[0]) *
                         (std::size_t(by / kSize) + std::size_t(m_blockCount[1]) * std::size_t(bz / kSize))] =
            0;
      }
  for (int bz = 0; bz < m_count[2]; ++bz)
    for (int by = 0; by < m_count[1]; ++by)
      for (int bx = 0; bx < m_count[0]; ++bx) {
        Brick& b = m_bricks[id({bx, by, bz})];
        if (b.reach <= kSize / 2 - 1 && blockEmpty({bx / kSize, by / kSize, bz / kSize}))
          b.emptyBox = EmptyBox::Block;
        else if (b.reach >= kMinJumpReach)
          b.emptyBox = EmptyBox::Cube;
      }
}

// The chessboard distance transform of the bricks that end an empty crossing (not Empty, or
// with triangles): render/ChessboardReach.h.
void BrickTable::computeReach() {
  std::vector<std::uint8_t> blocking(m_bricks.size());
  for (std::size_t b = 0; b < m_bricks.size(); ++b)
    blocking[b] = m_bricks[b].state == State::Empty && !m_bricks[b].triangles ? 0 : 1;
  const std::vector<std::uint8_t> reach = chessboardReach(m_count, blocking, kMaxReach);
  for (std::size_t b = 0; b < m_bricks.size(); ++b) m_bricks[b].reach = reach[b];
}

std::size_t BrickTable::bricksFor(const Lattice& L) {
  std::size_t n = 1;
  for (int a = 0; a < 3; ++a) n *= std::size_t((L.cellCount(a) + kSize - 1) / kSize);
  return n;
}

std::size_t BrickTable::emptyCount() const {
  return std::size_t(std::count_if(m_bricks.begin(), m_bricks.end(),
                                   [](const Brick& b) { return b.state == State::Empty; }));
}

}  // namespace voxsurf
