#include "render/BrickNodeCache.h"

namespace voxsurf {

bool BrickNodeCache::get(const Volume& volume, VolumeAccessor* accessor, std::size_t brickId,
                         const CellIndex& first, const CellIndex& cells, bool withGradient, BrickNodes& out) {
  if (m_slots.empty()) {
    m_slots.resize(kSlots);
    m_values.resize(std::size_t(kSlots) * kNodes);
  }
  if (withGradient && m_gradients.empty()) m_gradients.resize(std::size_t(kSlots) * kNodes);
  // Fibonacci hashing: brick ids of a ray's neighbours differ by powers of two (the brick
  // counts), which a plain modulo would send to one slot.
  const std::size_t s = std::size_t((std::uint64_t(brickId) * 0x9E3779B97F4A7C15ull) >> (64 - 10));
  static_assert(kSlots == 1024, "the hash takes 10 bits");
  Slot& slot = m_slots[s];
  float* values = m_values.data() + s * kNodes;
  Vec3f* gradients = withGradient ? m_gradients.data() + s * kNodes : nullptr;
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
