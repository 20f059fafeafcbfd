#pragma once
// The node data of whole bricks (BrickTable.h) for the brick sampler of RayIntegrator: a ray in a
// Full brick without triangles samples the brick's nodes directly instead of walking its cells.
// Dense volumes hand out their own value array (Volume::denseNodes) where no gradient is needed;
// otherwise a per-thread, direct-mapped cache of bricks is filled through Volume::loadNodes (or
// Volume::loadShadedNodes with gradients), so the rays of a tile, which cross the same bricks,
// load each brick once. With each brick the cache keeps a visibility bit per cell under the
// transfer function's visible hull (BrickNodes::visibleCells), computed at the fill.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

#include "field/Volume.h"
#include "render/CornerBlend.h"
#include "shading/TransferFunction.h"

namespace voxsurf {

/// Node (i, j, k) of the volume is at index (i - base0) + strideY (j - base1) + strideZ (k - base2)
/// of `values` or, when gradients were asked for, of `shaded` (with its gradient).
struct BrickNodes {
  const float* values = nullptr;       ///< null when gradients were asked for
  const ShadedNode* shaded = nullptr;  ///< null unless gradients were asked for
  std::ptrdiff_t strideY = 0, strideZ = 0;
  CellIndex base{};
  /// Per cell of the brick, bit i + 8 j + 64 k of cell base + (i, j, k): the range of its 8
  /// corner values meets the transfer function's visible hull (TransferFunction::visibleHull),
  /// so a sample in a cell whose bit is clear adds nothing. Null: every cell may be visible
  /// (no bits, or every bit set: a brick inside the visible data skips the per-sample test).
  const std::uint64_t* visibleCells = nullptr;
  bool cellsKnown = false;  ///< the cells were tested against the hull (their bits, or all set)
};

/// The bits of BrickNodes::visibleCells for the nodes v[i + nx (j + ny k)] of `cells` (<= 8 per
/// axis) cells, nx = cells[0] + 1, ny = cells[1] + 1: a separable min and max over the cells'
/// corners, then two comparisons a cell. A cell with a NaN corner (no data, or a NaN value) may
/// get either bit: its samples are NaN, which adds nothing.
void cellVisibility(const float* v, const CellIndex& cells, TransferFunction::ValueHull hull,
                    std::uint64_t bits[8]);

class BrickNodeCache {
 public:
  /// A tile's rays cross ~50-150 bricks of a dense volume, and the tiles after it (in Hilbert
  /// order, Renderer.cpp) most of them again, a thin shell's grazing rays many more. 4096
  /// slots (2.9 KB of values each, or 11.7 KB of ShadedNode with gradients) keep them: on the
  /// peer bench's shell, 1024 direct-mapped slots loaded each brick 4 times, 4096 slots 1.1
  /// times. The storage is left uninitialised, so only the slots a render fills take memory,
  /// and it is in 2 MiB transparent huge pages where the kernel gives them
  /// (BrickNodeCache.cpp), so memory is taken 2 MiB at a time: at most 12 MB of values and
  /// 48 MB of shaded nodes per thread (a render touches one of the two).
  static constexpr int kSlots = 4096;
  static constexpr int kNodesPerAxis = 9;  // BrickTable::kSize + 1
  static constexpr int kNodes = kNodesPerAxis * kNodesPerAxis * kNodesPerAxis;

  /// The calling thread's cache. It outlives renders, so the next render of the same volume
  /// (the error estimate's pixels, the next frame of a static volume, the other stereo eye)
  /// finds its bricks loaded and its pages touched. Contents are keyed by Volume::uid().
  static BrickNodeCache& forThisThread();

  /// The nodes of the cells [first, first + cells) (cells <= 8 per axis) of brick `brickId`;
  /// false when the volume has no data at one of them. With `hull`, also the cells' visibility
  /// bits under it (kept with the slot and recomputed when the hull changes). The pointers in
  /// `out` stay valid until the next get() on this cache.
  /// Inline where the brick is held in the layout asked for with its bits current (the usual
  /// case: a brick is filled once and visited ~80 times); the rest in getSlow.
  bool get(const Volume& volume, VolumeAccessor* accessor, std::size_t brickId, const CellIndex& first,
           const CellIndex& cells, bool withGradient, const TransferFunction::ValueHull* hull,
           BrickNodes& out) {
    if (volume.uid() == m_owner && !m_slots.empty()) {
      const std::size_t s = slotOf(brickId);
      const Slot& slot = m_slots[s];
      if (slot.brick == brickId && (withGradient ? slot.shaded : slot.values)) {
        if (!slot.data) return false;
        if (!hull || slot.bitsFor(*hull)) {
          hand(slot.storage, cells, first, withGradient, hull ? &slot : nullptr, out);
          return true;
        }
      }
    }
    return getSlow(volume, accessor, brickId, first, cells, withGradient, hull, out);
  }

  std::uint64_t fills = 0;  ///< statistics: bricks loaded
 private:
  struct Slot {
    std::size_t brick = SIZE_MAX;
    /// Where the slot's nodes are kept: storage index `storage` of m_values / m_shaded, handed
    /// out in the order slots are first filled, so a frame that fills n slots touches the first
    /// n of the storage, not pages all over it (the slots are hashed: the first few hundred
    /// fills touched nearly every 2 MiB page, and zeroing those was 30 % of a small frame's
    /// process). Kept when the slot takes another brick.
    std::uint32_t storage = kNoStorage;
    bool data = false;        ///< every node of the brick has data (the same for both layouts)
    bool values = false;      ///< m_values holds the brick
    bool shaded = false;      ///< m_shaded holds it
    bool bits = false;        ///< `visible` holds the cells' bits under the hull [bitsLo, bitsHi]
    bool allVisible = false;  ///< every cell's bit is set
    float bitsLo = 0, bitsHi = 0;
    std::uint64_t visible[8] = {};
    bool bitsFor(const TransferFunction::ValueHull& h) const {
      return bits && bitsLo == h.lo && bitsHi == h.hi;
    }
  };
  struct Free {
    void operator()(void* p) const { std::free(p); }
  };
  // Fibonacci hashing: brick ids of a ray's neighbours differ by powers of two (the brick
  // counts), which a plain modulo would send to one slot.
  static std::size_t slotOf(std::size_t brickId) {
    static_assert(kSlots == 4096, "the hash takes 12 bits");
    return std::size_t((std::uint64_t(brickId) * 0x9E3779B97F4A7C15ull) >> (64 - 12));
  }
  /// `out` for the brick kept at `storage`; `bits`: its slot, when its bits are asked for.
  void hand(std::size_t storage, const CellIndex& cells, const CellIndex& first, bool withGradient,
            const Slot* bits, BrickNodes& out) const {
    out.values = withGradient ? nullptr : m_values.get() + storage * kNodes;
    out.shaded = withGradient ? m_shaded.get() + storage * kNodes : nullptr;
    out.strideY = cells[0] + 1;
    out.strideZ = out.strideY * (cells[1] + 1);
    out.base = first;
    out.visibleCells = bits && !bits->allVisible ? bits->visible : nullptr;
    out.cellsKnown = bits != nullptr;
  }
  bool getSlow(const Volume& volume, VolumeAccessor* accessor, std::size_t brickId, const CellIndex& first,
               const CellIndex& cells, bool withGradient, const TransferFunction::ValueHull* hull,
               BrickNodes& out);
  static constexpr std::uint32_t kNoStorage = UINT32_MAX;
  std::uint64_t m_owner = 0;        ///< Volume::uid() of the volume the slots hold (0: none)
  std::uint32_t m_storageUsed = 0;  ///< storage indices handed out (Slot::storage)
  std::vector<Slot> m_slots;
  // kSlots * kNodes each, from aligned_alloc so nothing is written before a fill (float and
  // ShadedNode are implicit-lifetime types); the shaded nodes are allocated on the first
  // gradient fill.
  std::unique_ptr<float[], Free> m_values;
  std::unique_ptr<ShadedNode[], Free> m_shaded;
  std::vector<float> m_fillValues;  ///< one brick's values as a plain array (cellVisibility's input)
};

}  // namespace voxsurf
