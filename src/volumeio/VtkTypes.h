#pragma once
// Internal to volumeio: VTK data type names and sizes, and the %XX escapes of legacy array
// names. Text scanning is in VtkText.h, binary conversion in VtkBinary.h.
#include <cstddef>
#include <string>
#include <string_view>

namespace voxsurf::detail {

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
/// Parses a VTK XML numeric type name (Int8, UInt8, ..., UInt64, Float32, Float64; case-sensitive,
/// as VTK writes them). False for anything else (String, Bit, legacy names like "float").
bool parseVtrType(std::string_view name, VtkType& type);
/// The VTK XML name of a numeric type ("Float32").
const char* vtrTypeName(VtkType type);
/// Comma-separated list of the VTK XML numeric type names, for error messages.
const char* vtrTypeNames();
/// Types that can become numbers (everything but bit, string and variant).
bool isNumericVtkType(VtkType type);
/// Comma-separated list of the numeric type names, for error messages.
const char* numericVtkTypeNames();
/// Bytes per value in BINARY files; 0 where the size is not fixed (bit, string, variant).
std::size_t vtkBinarySize(VtkType type);

/// Decodes VTK's %XX escapes in array names.
std::string decodeVtkName(std::string_view encoded);

}  // namespace voxsurf::detail
