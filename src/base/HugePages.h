#pragma once
// Large load-time arrays: reserve a vector's storage and ask the kernel for transparent huge pages
// on it before it is first touched. On a virtual machine a 4 KiB page fault costs microseconds,
// and the loader and the index build touch hundreds of MB of fresh memory for 1 M triangles;
// 2 MiB pages cut the faults 512-fold. Only a hint: where the kernel (or the platform) does not
// do it, nothing changes.
#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace voxsurf {

/// Advises huge pages for the whole 2 MiB pages inside [data, data + bytes).
inline void adviseHugePages([[maybe_unused]] void* data, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t(1) << 21;
  if (bytes < 2 * kHuge) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

/// v.reserve(n) on an empty vector, with huge pages advised for the new storage.
template <typename Vector>
void reserveHuge(Vector& v, std::size_t n) {
  if (!v.empty() || v.capacity() >= n) {
    v.reserve(n);
    return;
  }
  v.reserve(n);
  adviseHugePages(v.data(), v.capacity() * sizeof(typename Vector::value_type));
}

/// v.resize(n) on an empty vector, with huge pages advised before the elements are written.
template <typename Vector>
void resizeHuge(Vector& v, std::size_t n) {
  reserveHuge(v, n);
  v.resize(n);
}

}  // namespace voxsurf
