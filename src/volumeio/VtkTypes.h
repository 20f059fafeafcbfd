#pragma once
// Internal to volumeio: legacy VTK data type names and small text helpers for parsing and
// error messages.
#include <cstddef>
#include <string>
#include <string_view>

namespace voxsurf::detail {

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

enum class VtkType {
  Bit,
  Char,
  UChar,
  Short,
  UShort,
  Int,
  UInt,
  Long,
  ULong,
  Int64,
  UInt64,
  IdType,
  Float,
  Double,
  String,
  Variant
};

/// Case-insensitive VTK type name ("float", "unsigned_char", "vtktypeint64", ...). False if unknown.
bool parseVtkType(std::string_view name, VtkType& type);
const char* vtkTypeName(VtkType type);
/// Types that can become numbers (everything but bit, string and variant).
bool isNumericVtkType(VtkType type);
/// Comma-separated list of the numeric type names, for error messages.
const char* numericVtkTypeNames();
/// Bytes per value in BINARY files; 0 where the size is not fixed (bit, string, variant).
std::size_t vtkBinarySize(VtkType type);

bool iequals(std::string_view a, std::string_view b);
/// Decodes VTK's %XX escapes in array names.
std::string decodeVtkName(std::string_view encoded);
/// `text` quoted for a message: at most 40 characters, non-printable bytes as \xNN.
std::string quoteForMessage(std::string_view text);
/// Shortest text that reads back to exactly `v`.
std::string formatNumber(double v);
/// Parses a whole token as a signed integer; false if it is not one.
bool parseInteger(std::string_view token, long long& value);

}  // namespace voxsurf::detail
