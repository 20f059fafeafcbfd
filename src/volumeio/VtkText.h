#pragma once
// Internal to volumeio: the text scanning shared by the legacy VTK reader and the VTK XML
// readers (.vtr, .pvd): which bytes separate tokens, tokens, whole-token numbers, and quoting
// of file text in messages. Each rule is here once so the formats cannot drift apart.
#include <cstddef>
#include <string>
#include <string_view>

namespace voxsurf::detail {

/// Token separators: ' ', '\t', '\n', '\v', '\f', '\r' (isspace in the "C" locale). VTK reads
/// legacy files with C++ streams, which skip all six. XML's white space is the first, second,
/// third and sixth; '\v' and '\f' may not appear in an XML document at all, so on every
/// well-formed XML file this set and XML's agree, and one rule serves both formats.
constexpr bool isSpace(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }
/// The same set as a string, for find_first_not_of.
inline constexpr std::string_view kSpaceChars = " \t\n\v\f\r";

/// `s` without leading and trailing separators.
std::string_view trimmed(std::string_view s);
/// The next run of non-separators in `s` at or after `pos`; `pos` moves past it. Empty when
/// only separators are left.
std::string_view nextToken(std::string_view s, std::size_t& pos);

/// Parses the whole `token` as a number at the precision of the result, so a float written with
/// its shortest digits reads back exactly. A leading '+' is allowed; a value beyond the range
/// becomes +-inf (overflow) or 0 / a denormal (underflow). False unless the token is exactly one
/// number.
bool parseNumber(std::string_view token, float& value);
bool parseNumber(std::string_view token, double& value);
/// parseNumber at float precision when `asFloat` (values declared float / Float32), else at
/// double precision; the result is stored as T (also when the token is not a number).
template <class T>
bool parseNumberAs(bool asFloat, std::string_view token, T& value) {
  if (asFloat) {
    float v;
    const bool ok = parseNumber(token, v);
    value = static_cast<T>(v);
    return ok;
  }
  double v;
  const bool ok = parseNumber(token, v);
  value = static_cast<T>(v);
  return ok;
}
/// Parses the whole `token` as a signed integer (a leading '+' is allowed); false if it is not one.
bool parseInteger(std::string_view token, long long& value);

/// ASCII case-insensitive equality (VTK keywords and type names).
bool iequals(std::string_view a, std::string_view b);
/// `text` quoted for a message: at most 40 characters, non-printable bytes as \xNN.
std::string quoteForMessage(std::string_view text);

}  // namespace voxsurf::detail
