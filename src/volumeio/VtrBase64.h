#pragma once
// Internal to volumeio: base64 as VTK XML files use it (RFC 4648 alphabet, '=' padding).
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace voxsurf::detail {

/// Bad base64 text; what() says what is wrong, position() is the character offset in the text.
class Base64Error : public std::runtime_error {
 public:
  Base64Error(std::size_t position, const std::string& problem)
      : std::runtime_error(problem), m_position(position) {}
  std::size_t position() const { return m_position; }

 private:
  std::size_t m_position;
};

/// Decodes base64 text as a stream of bytes. '=' padding may end a group in the middle of the
/// text (VTK encodes a compression header and its blocks as two streams), whitespace is
/// skipped anywhere and an unpadded end is accepted. Throws Base64Error on a character outside
/// the alphabet or misplaced padding.
class Base64Reader {
 public:
  explicit Base64Reader(std::string_view text) : m_text(text) {}

  /// An upper bound on the bytes left.
  std::size_t available() const { return m_carryLen + (m_text.size() - m_pos) / 4 * 3 + 3; }
  /// Up to `n` bytes; fewer only at the end of the text. The view is valid until the next read.
  std::string_view read(std::size_t n);
  /// True when only whitespace is left.
  bool atEnd();

 private:
  int nextGroup(unsigned char out[3]);

  std::string_view m_text;
  std::size_t m_pos = 0;
  std::string m_buf;
  unsigned char m_carry[3] = {};  ///< bytes of the last group that the previous read did not take
  std::size_t m_carryLen = 0, m_carryAt = 0;
};

/// Encodes `bytes` with '=' padding.
std::string encodeBase64(std::string_view bytes);

}  // namespace voxsurf::detail
