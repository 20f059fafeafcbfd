#pragma once
// Internal to meshio: whitespace-separated tokens of a text mesh file with line numbers and byte
// offsets, and strict number parsing. The pre-checks (MeshFileChecks.h) use them to walk a file
// the way OpenMesh's `stream >> value` readers do, but stop with the line where those would fail.
#include <cstddef>
#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <string_view>

namespace voxsurf::detail {

class TokenReader {
 public:
  explicit TokenReader(std::istream& in) : m_in(in) {}

  /// Next token, across line ends (as `stream >> s`); false at the end of the input.
  bool next(std::string_view& token);
  /// Next token on the current line only; false when the line has no more.
  bool nextOnLine(std::string_view& token);
  /// Drops the rest of the current line, newline included (as std::getline).
  void skipRestOfLine();
  /// Whether the current line has tokens left.
  bool lineHasMore();

  /// 1-based line of the last token read (or of the line being read).
  std::size_t line() const { return m_lineNo; }
  /// Byte offset just past the last token read, or past the newline of a skipped line.
  std::uint64_t offset() const { return m_lineStart + m_pos + (m_skipped && m_newline ? 1 : 0); }
  /// Byte offset of the last token read.
  std::uint64_t tokenOffset() const { return m_lineStart + m_tokenStart; }
  /// Whether the current line is the file's last (no newline after it).
  bool lastLine() const { return m_started && !m_newline; }
  /// The current line, for messages.
  const std::string& text() const { return m_line; }

 private:
  bool nextLine();

  std::istream& m_in;
  std::string m_line;
  bool m_started = false;
  bool m_newline = false;  ///< the current line ended in '\n' (not the end of the file)
  bool m_skipped = false;  ///< skipRestOfLine consumed the current line's newline
  std::size_t m_pos = 0;
  std::size_t m_tokenStart = 0;
  std::size_t m_lineNo = 0;
  std::uint64_t m_lineStart = 0;
};

/// Whitespace as `>>` sees it in the C locale.
inline bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/// A whole token that is a decimal number, [+-]digits[.digits][(e|E)[+-]digits] (digits on at
/// least one side of the point), whose value is finite as a 32-bit float: what OpenMesh's readers
/// store. "nan", "inf", "1,5" and out-of-range values give nullopt.
std::optional<float> parseFloatToken(std::string_view token);
/// A whole token that is [+-]digits, in long long range.
std::optional<long long> parseIntegerToken(std::string_view token);

/// `text` cut to `max` characters, with "..." when cut, for quoting input in messages.
std::string excerpt(std::string_view text, std::size_t max = 60);

}  // namespace voxsurf::detail
