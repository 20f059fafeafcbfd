#include "render/BrickNodeCache.h"

#include <algorithm>
#include <cstdlib>
#include <new>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "base/HugePages.h"
#include "render/BrickTable.h"

namespace voxsurf {

namespace {
// Storage for `bytes` that is never initialised, in 2 MiB-aligned huge pages where the kernel
// gives them (transparent huge pages on madvise): up to 12 MB of values and 48 MB of shaded
// nodes per thread, and with 4 KiB pages their first touch cost a page fault each, 9 % of a
// shaded shell render on this virtual machine. Slots take their storage in the order they are
// first filled (Slot::storage), so only the pages a frame fills are touched and zeroed.
void* allocateSlots(std::size_t bytes) {
  constexpr std::size_t kHuge = std::size_t(1) << 21;
  bytes = (bytes + kHuge - 1) / kHuge * kHuge;  // aligned_alloc wants a multiple of the alignment
  void* p = std::aligned_alloc(kHuge, bytes);
  if (!p) throw std::bad_alloc();
  adviseHugePages(p, bytes);
  return p;
}
}  // namespace

void cellVisibility(const float* v, const CellIndex& cells, TransferFunction::ValueHull hull,
                    std::uint64_t bits[8]) {
  constexpr int K = BrickTable::kSize, N = K + 1;
  const int cx = cells[0], cy = cells[1], cz = cells[2];
  for (int w = 0; w < 8; ++w) bits[w] = 0;
#if defined(__SSE2__)
  if (cx == K && cy == K && cz == K) {
    // A whole brick, eight cells a row in two registers: about 5 000 instructions, a quarter
    // of the scalar loops'. cmpnlt / cmpngt are true on NaN, as the scalar test below is.
    const __m128 hullLo = _mm_set1_ps(hull.lo), hullHi = _mm_set1_ps(hull.hi);
    __m128 loY[2][K][2], hiY[2][K][2];  // y pairs of x pairs, planes k and k + 1
    __m128 loX[N][2], hiX[N][2];
    for (int k = 0; k < N; ++k) {
      const int plane = k & 1;
      for (int j = 0; j < N; ++j) {
        const float* r = v + N * (j + N * k);
        const __m128 a0 = _mm_loadu_ps(r), a1 = _mm_loadu_ps(r + 4);
        const __m128 b0 = _mm_loadu_ps(r + 1), b1 = _mm_loadu_ps(r + 5);
        loX[j][0] = _mm_min_ps(a0, b0), loX[j][1] = _mm_min_ps(a1, b1);
        hiX[j][0] = _mm_max_ps(a0, b0), hiX[j][1] = _mm_max_ps(a1, b1);
      }
      for (int j = 0; j < K; ++j)
        for (int h = 0; h < 2; ++h) {
          loY[plane][j][h] = _mm_min_ps(loX[j][h], loX[j + 1][h]);
          hiY[plane][j][h] = _mm_max_ps(hiX[j][h], hiX[j + 1][h]);
        }
      if (k == 0) continue;
      std::uint64_t word = 0;
      for (int j = 0; j < K; ++j) {
        unsigned row = 0;
        for (int h = 0; h < 2; ++h) {
          const __m128 lo = _mm_min_ps(loY[0][j][h], loY[1][j][h]);
          const __m128 hi = _mm_max_ps(hiY[0][j][h], hiY[1][j][h]);
          const __m128 in = _mm_and_ps(_mm_cmpnlt_ps(hi, hullLo), _mm_cmpngt_ps(lo, hullHi));
          row |= unsigned(_mm_movemask_ps(in)) << (4 * h);
        }
        word |= std::uint64_t(row) << (8 * j);
      }
      bits[k - 1] = word;
    }
    return;
  }
#endif
  // Along x: the pairs of each node row; then y: pairs of those rows; then z, into the bits.
  const std::ptrdiff_t nx = cx + 1, ny = cy + 1;
  float loX[N][N][K], hiX[N][N][K];
  for (int k = 0; k <= cz; ++k)
    for (int j = 0; j <= cy; ++j) {
      const float* row = v + nx * (j + ny * k);
      for (int i = 0; i < cx; ++i) {
        loX[k][j][i] = std::min(row[i], row[i + 1]);
        hiX[k][j][i] = std::max(row[i], row[i + 1]);
      }
    }
  float loY[N][K][K], hiY[N][K][K];
  for (int k = 0; k <= cz; ++k)
    for (int j = 0; j < cy; ++j)
      for (int i = 0; i < cx; ++i) {
        loY[k][j][i] = std::min(loX[k][j][i], loX[k][j + 1][i]);
        hiY[k][j][i] = std::max(hiX[k][j][i], hiX[k][j + 1][i]);
      }
  for (int k = 0; k < cz; ++k)
    for (int j = 0; j < cy; ++j) {
      std::uint64_t row = 0;
      for (int i = 0; i < cx; ++i) {
        const float lo = std::min(loY[k][j][i], loY[k + 1][j][i]);
        const float hi = std::max(hiY[k][j][i], hiY[k + 1][j][i]);
        row |= std::uint64_t(!(hi < hull.lo) && !(lo > hull.hi)) << i;
      }
      bits[k] |= row << (8 * j);  // cell (i, j, k) is bit i + 8 j + 64 k
    }
}

BrickNodeCache& BrickNodeCache::forThisThread() {
  static thread_local BrickNodeCache cache;
  return cache;
}

bool BrickNodeCache::getSlow(const Volume& volume, VolumeAccessor* accessor, std::size_t brickId,
                             const CellIndex& first, const CellIndex& cells, bool withGradient,
                             const TransferFunction::ValueHull* hull, BrickNodes& out) {
  if (volume.uid() != m_owner) {  // another volume: every slot is stale
    for (Slot& slot : m_slots) slot = Slot{SIZE_MAX, slot.storage};
    m_owner = volume.uid();
  }
  if (m_slots.empty()) {
    m_slots.resize(kSlots);
    m_values.reset(static_cast<float*>(allocateSlots(sizeof(float) * std::size_t(kSlots) * kNodes)));
  }
  if (withGradient && !m_shaded) {
    m_shaded.reset(
        static_cast<ShadedNode*>(allocateSlots(sizeof(ShadedNode) * std::size_t(kSlots) * kNodes)));
    m_fillValues.resize(kNodes);
  }
  const std::size_t s = slotOf(brickId);
  Slot& slot = m_slots[s];
  if (slot.brick != brickId) slot = Slot{brickId, slot.storage};
  if (slot.storage == kNoStorage) slot.storage = m_storageUsed++;  // at most kSlots
  float* values = m_values.get() + std::size_t(slot.storage) * kNodes;
  ShadedNode* shaded = withGradient ? m_shaded.get() + std::size_t(slot.storage) * kNodes : nullptr;
  const bool filled = withGradient ? !slot.shaded : !slot.values;
  if (filled) {
    // Only the layout asked for is filled: a shaded render touches no page of the values.
    ++fills;
    const CellIndex count{cells[0] + 1, cells[1] + 1, cells[2] + 1};
    if (withGradient) {
      // The values also as a plain array, for the visibility bits below.
      slot.data = volume.loadShadedNodes(first, count, m_fillValues.data(), shaded, accessor);
      slot.shaded = true;
    } else {
      slot.data = volume.loadNodes(first, count, values, nullptr, accessor);
      slot.values = true;
    }
  }
  if (!slot.data) return false;
  if (hull) {
    if (!slot.bitsFor(*hull)) {
      const float* v = values;
      if (withGradient) {  // the values as a plain array: the fill's, or gathered from the slot
        if (!filled) {
          const int n = (cells[0] + 1) * (cells[1] + 1) * (cells[2] + 1);
          for (int i = 0; i < n; ++i) m_fillValues[std::size_t(i)] = shaded[i].value;
        }
        v = m_fillValues.data();
      }
      cellVisibility(v, cells, *hull, slot.visible);
      int set = 0;
      for (const std::uint64_t w : slot.visible) set += __builtin_popcountll(w);
      slot.allVisible = set == cells[0] * cells[1] * cells[2];
      slot.bits = true;
      slot.bitsLo = hull->lo;
      slot.bitsHi = hull->hi;
    }
  }
  hand(slot.storage, cells, first, withGradient, hull ? &slot : nullptr, out);
  return true;
}

}  // namespace voxsurf
