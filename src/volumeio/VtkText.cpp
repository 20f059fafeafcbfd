#include "volumeio/VtkText.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>

namespace voxsurf::detail {
namespace {

/// Strips the '+' that from_chars does not accept; false for a bare sign or "+-".
bool stripPlus(const char*& first, const char* last) {
  if (first == last) return false;
  if (*first != '+') return true;
  ++first;
  return first != last && *first != '-';
}

template <class T>
bool parseReal(std::string_view token, T& value) {
  const char* first = token.data();
  const char* const last = first + token.size();
  if (!stripPlus(first, last)) return false;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ptr != last) return false;
  if (ec == std::errc::result_out_of_range) {  // overflow -> inf, underflow -> 0/denormal
    value = T(std::strtod(std::string(first, last).c_str(), nullptr));
    return true;
  }
  return ec == std::errc();
}

}  // namespace

std::string_view trimmed(std::string_view s) {
  const std::size_t b = s.find_first_not_of(kSpaceChars);
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(kSpaceChars) - b + 1);
}

std::string_view nextToken(std::string_view s, std::size_t& pos) {
  while (pos < s.size() && isSpace(s[pos])) ++pos;
  const std::size_t b = pos;
  while (pos < s.size() && !isSpace(s[pos])) ++pos;
  return s.substr(b, pos - b);
}

bool parseNumber(std::string_view token, float& value) { return parseReal(token, value); }
bool parseNumber(std::string_view token, double& value) { return parseReal(token, value); }

bool parseInteger(std::string_view token, long long& value) {
  const char* first = token.data();
  const char* const last = first + token.size();
  if (!stripPlus(first, last)) return false;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && ptr == last;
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

}  // namespace voxsurf::detail
