#include "render/BrickNodeCache.h"

#include <cstdlib>
#include <new>

#include "base/HugePages.h"

namespace voxsurf {

namespace {
// Storage for `bytes` that is never initialised, in 2 MiB-aligned huge pages where the kernel
// gives them (transparent huge pages on madvise): the slots a render fills are scattered over
// 12 MB of values and 48 MB of shaded nodes per thread, and with 4 KiB pages their first touch
// cost a page fault each, 9 % of a shaded shell render on this virtual machine.
void* allocateSlots(std::size_t bytes) {
  constexpr std::size_t kHuge = std::size_t(1) << 21;
  bytes = (bytes + kHuge - 1) / kHuge * kHuge;  // aligned_alloc wants a multiple of the alignment
  void* p = std::aligned_alloc(kHuge, bytes);
  if (!p) throw std::bad_alloc();
  adviseHugePages(p, bytes);
  return p;
}
}  // namespace

BrickNodeCache& BrickNodeCache::forThisThread() {
  static thread_local BrickNodeCache cache;
  return cache;
}

bool BrickNodeCache::get(const Volume& volume, VolumeAccessor* accessor, std::size_t brickId,
                         const CellIndex& first, const CellIndex& cells, bool withGradient, BrickNodes& out) {
  if (volume.uid() != m_owner) {  // another volume: every slot is stale
    for (Slot& slot : m_slots) slot = Slot{};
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
    m_fillGradients.resize(kNodes);
  }
  // Fibonacci hashing: brick ids of a ray's neighbours differ by powers of two (the brick
  // counts), which a plain modulo would send to one slot.
  const std::size_t s = std::size_t((std::uint64_t(brickId) * 0x9E3779B97F4A7C15ull) >> (64 - 12));
  static_assert(kSlots == 4096, "the hash takes 12 bits");
  Slot& slot = m_slots[s];
  if (slot.brick != brickId) slot = Slot{brickId};
  float* values = m_values.get() + s * kNodes;
  ShadedNode* shaded = withGradient ? m_shaded.get() + s * kNodes : nullptr;
  if (withGradient ? !slot.shaded : !slot.values) {
    // Only the layout asked for is filled: a shaded render touches no page of the values.
    ++fills;
    const CellIndex count{cells[0] + 1, cells[1] + 1, cells[2] + 1};
    if (withGradient) {
      slot.data = volume.loadNodes(first, count, m_fillValues.data(), m_fillGradients.data(), accessor);
      if (slot.data) {
        const float* v = m_fillValues.data();
        const Vec3f* g = m_fillGradients.data();
        const int n = count[0] * count[1] * count[2];
        for (int i = 0; i < n; ++i) shaded[i] = ShadedNode{g[i].x, g[i].y, g[i].z, v[i]};
      }
      slot.shaded = true;
    } else {
      slot.data = volume.loadNodes(first, count, values, nullptr, accessor);
      slot.values = true;
    }
  }
  if (!slot.data) return false;
  out.values = withGradient ? nullptr : values;
  out.shaded = shaded;
  out.strideY = cells[0] + 1;
  out.strideZ = out.strideY * (cells[1] + 1);
  out.base = first;
  return true;
}

}  // namespace voxsurf
