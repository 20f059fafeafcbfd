#include "render/BrickNodeCache.h"

#include <new>

namespace voxsurf {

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
    m_values.reset(static_cast<float*>(std::malloc(sizeof(float) * std::size_t(kSlots) * kNodes)));
    if (!m_values) throw std::bad_alloc();
  }
  if (withGradient && !m_gradients) {
    m_gradients.reset(static_cast<Vec3f*>(std::malloc(sizeof(Vec3f) * std::size_t(kSlots) * kNodes)));
    if (!m_gradients) throw std::bad_alloc();
  }
  // Fibonacci hashing: brick ids of a ray's neighbours differ by powers of two (the brick
  // counts), which a plain modulo would send to one slot.
  const std::size_t s = std::size_t((std::uint64_t(brickId) * 0x9E3779B97F4A7C15ull) >> (64 - 12));
  static_assert(kSlots == 4096, "the hash takes 12 bits");
  Slot& slot = m_slots[s];
  float* values = m_values.get() + s * kNodes;
  Vec3f* gradients = withGradient ? m_gradients.get() + s * kNodes : nullptr;
  if (slot.brick != brickId || (withGradient && !slot.gradients)) {
    ++fills;
    const CellIndex count{cells[0] + 1, cells[1] + 1, cells[2] + 1};
    slot.brick = brickId;
    slot.gradients = withGradient;
    slot.data = volume.loadNodes(first, count, values, gradients, accessor);
  }
  if (!slot.data) return false;
  out.values = values;
  out.gradients = gradients;
  out.strideY = cells[0] + 1;
  out.strideZ = out.strideY * (cells[1] + 1);
  out.base = first;
  return true;
}

}  // namespace voxsurf
