#pragma once
// Internal to volumeio: binary VTK values to numbers, shared by the legacy reader (always
// big-endian) and the XML reader (either byte order, per file).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "volumeio/VtkTypes.h"

namespace voxsurf::detail {

/// The unsigned integer of N bytes (1, 2, 4 or 8).
template <std::size_t N>
using UIntOf = std::conditional_t<
    N == 1, std::uint8_t,
    std::conditional_t<N == 2, std::uint16_t, std::conditional_t<N == 4, std::uint32_t, std::uint64_t>>>;

/// Reverses the byte order of an unsigned integer of 1, 2, 4 or 8 bytes.
template <class U>
U byteSwap(U u) {
  if constexpr (sizeof(U) == 1)
    return u;
  else if constexpr (sizeof(U) == 2)
    return __builtin_bswap16(u);
  else if constexpr (sizeof(U) == 4)
    return __builtin_bswap32(u);
  else
    return __builtin_bswap64(u);
}

/// Converts `n` packed values of type Src at `src` (unaligned; byte-swapped first when `swap`)
/// to Dst.
template <class Src, class Dst>
void convertWords(const char* src, std::size_t n, bool swap, Dst* out) {
  if constexpr (std::is_same_v<Src, Dst>) {
    if (!swap) {
      std::memcpy(out, src, n * sizeof(Dst));
      return;
    }
  }
  using Bits = UIntOf<sizeof(Src)>;
  for (std::size_t i = 0; i < n; ++i) {
    Bits b;
    std::memcpy(&b, src + i * sizeof(Src), sizeof(Src));
    if (swap) b = byteSwap(b);
    Src s;
    std::memcpy(&s, &b, sizeof(Src));
    out[i] = static_cast<Dst>(s);
  }
}

/// Converts `n` values stored as `type` (vtkBinarySize(type) bytes each) to T. `type` must be
/// numeric (isNumericVtkType).
template <class T>
void convertValues(VtkType type, const char* src, std::size_t n, bool swap, T* out) {
  switch (type) {
    case VtkType::Char:
      return convertWords<std::int8_t>(src, n, swap, out);
    case VtkType::UChar:
      return convertWords<std::uint8_t>(src, n, swap, out);
    case VtkType::Short:
      return convertWords<std::int16_t>(src, n, swap, out);
    case VtkType::UShort:
      return convertWords<std::uint16_t>(src, n, swap, out);
    case VtkType::Int:
    case VtkType::IdType:  // written as 32 bits (see vtkBinarySize)
      return convertWords<std::int32_t>(src, n, swap, out);
    case VtkType::UInt:
      return convertWords<std::uint32_t>(src, n, swap, out);
    case VtkType::Long:
    case VtkType::Int64:
      return convertWords<std::int64_t>(src, n, swap, out);
    case VtkType::ULong:
    case VtkType::UInt64:
      return convertWords<std::uint64_t>(src, n, swap, out);
    case VtkType::Float:
      return convertWords<float>(src, n, swap, out);
    default:
      return convertWords<double>(src, n, swap, out);
  }
}

}  // namespace voxsurf::detail
