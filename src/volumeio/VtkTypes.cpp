#include "volumeio/VtkTypes.h"

#include <array>
#include <charconv>

#include "volumeio/VtkText.h"

namespace voxsurf::detail {
namespace {

struct TypeEntry {
  const char* name;
  VtkType type;
};
// Legacy names, case-insensitive; the first entry of each type is its canonical name.
constexpr std::array<TypeEntry, 18> kTypes{{
    {"bit", VtkType::Bit},
    {"char", VtkType::Char},
    {"signed_char", VtkType::Char},
    {"unsigned_char", VtkType::UChar},
    {"short", VtkType::Short},
    {"unsigned_short", VtkType::UShort},
    {"int", VtkType::Int},
    {"unsigned_int", VtkType::UInt},
    {"long", VtkType::Long},
    {"unsigned_long", VtkType::ULong},
    {"vtktypeint64", VtkType::Int64},
    {"vtktypeuint64", VtkType::UInt64},
    {"vtkIdType", VtkType::IdType},
    {"float", VtkType::Float},
    {"double", VtkType::Double},
    {"string", VtkType::String},
    {"utf8_string", VtkType::String},
    {"variant", VtkType::Variant},
}};
// VTK XML names, case-sensitive.
constexpr std::array<TypeEntry, 10> kXmlTypes{{
    {"Int8", VtkType::Char},
    {"UInt8", VtkType::UChar},
    {"Int16", VtkType::Short},
    {"UInt16", VtkType::UShort},
    {"Int32", VtkType::Int},
    {"UInt32", VtkType::UInt},
    {"Int64", VtkType::Int64},
    {"UInt64", VtkType::UInt64},
    {"Float32", VtkType::Float},
    {"Float64", VtkType::Double},
}};

template <std::size_t N, class Equal>
bool findType(const std::array<TypeEntry, N>& table, std::string_view name, Equal equal, VtkType& type) {
  for (const auto& e : table) {
    if (equal(name, e.name)) {
      type = e.type;
      return true;
    }
  }
  return false;
}

template <std::size_t N>
const char* nameOf(const std::array<TypeEntry, N>& table, VtkType type) {
  for (const auto& e : table)
    if (e.type == type) return e.name;
  return "?";
}

}  // namespace

// vtkIdType is written as a 32-bit int by VTK's legacy writer; long is taken as 8 bytes (LP64,
// what VTK on Linux writes).
std::size_t vtkBinarySize(VtkType t) {
  switch (t) {
    case VtkType::Char:
    case VtkType::UChar:
      return 1;
    case VtkType::Short:
    case VtkType::UShort:
      return 2;
    case VtkType::Int:
    case VtkType::UInt:
    case VtkType::IdType:
    case VtkType::Float:
      return 4;
    case VtkType::Long:
    case VtkType::ULong:
    case VtkType::Int64:
    case VtkType::UInt64:
    case VtkType::Double:
      return 8;
    default:
      return 0;
  }
}

bool parseVtkType(std::string_view name, VtkType& type) {
  return findType(
      kTypes, name, [](std::string_view a, std::string_view b) { return iequals(a, b); }, type);
}

const char* vtkTypeName(VtkType type) { return nameOf(kTypes, type); }

bool parseVtrType(std::string_view name, VtkType& type) {
  return findType(
      kXmlTypes, name, [](std::string_view a, std::string_view b) { return a == b; }, type);
}

const char* vtrTypeName(VtkType type) { return nameOf(kXmlTypes, type); }

const char* vtrTypeNames() {
  return "Float32, Float64, Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64";
}

bool isNumericVtkType(VtkType t) {
  return t != VtkType::Bit && t != VtkType::String && t != VtkType::Variant;
}

const char* numericVtkTypeNames() {
  return "float, double, char, unsigned_char, short, unsigned_short, int, unsigned_int, long, "
         "unsigned_long, vtktypeint64, vtktypeuint64, vtkIdType";
}

std::string decodeVtkName(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    unsigned code = 0;
    if (s[i] == '%' && i + 2 < s.size() &&
        std::from_chars(s.data() + i + 1, s.data() + i + 3, code, 16).ptr == s.data() + i + 3) {
      out.push_back(char(code));
      i += 2;
    } else {
      out.push_back(s[i]);
    }
  }
  return out;
}

}  // namespace voxsurf::detail
