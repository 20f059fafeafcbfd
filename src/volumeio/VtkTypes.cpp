#include "volumeio/VtkTypes.h"

#include <array>
#include <charconv>

namespace voxsurf::detail {
namespace {

struct TypeEntry {
  const char* name;
  VtkType type;
};
// First entry of each type is its canonical name.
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
  for (const auto& e : kTypes) {
    if (iequals(name, e.name)) {
      type = e.type;
      return true;
    }
  }
  return false;
}

const char* vtkTypeName(VtkType type) {
  for (const auto& e : kTypes)
    if (e.type == type) return e.name;
  return "?";
}

bool isNumericVtkType(VtkType t) {
  return t != VtkType::Bit && t != VtkType::String && t != VtkType::Variant;
}

const char* numericVtkTypeNames() {
  return "float, double, char, unsigned_char, short, unsigned_short, int, unsigned_int, long, "
         "unsigned_long, vtktypeint64, vtktypeuint64, vtkIdType";
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = char(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = char(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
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

std::string quoteForMessage(std::string_view text) {
  std::string out = "'";
  const std::size_t n = std::min<std::size_t>(text.size(), 40);
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 32 && c < 127) {
      out.push_back(char(c));
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out.push_back(hex[c >> 4]);
      out.push_back(hex[c & 15]);
    }
  }
  if (text.size() > n) out += "...";
  return out + "'";
}

std::string formatNumber(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

bool parseInteger(std::string_view token, long long& value) {
  const char* first = token.data();
  const char* last = first + token.size();
  if (first != last && *first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && ptr == last && first != last;
}

}  // namespace voxsurf::detail
