#include "volumeio/VtkCursor.h"

#include <algorithm>
#include <bit>
#include <cassert>

#include "base/Error.h"
#include "volumeio/VtkBinary.h"
#include "volumeio/VtkText.h"
#include "volumeio/VtkTypes.h"

namespace voxsurf::detail {

// --- VtkCursor -----------------------------------------------------------------------------

bool VtkCursor::nextRawLine(std::string_view& line) {
  if (m_pos >= m_text.size()) return false;
  const std::size_t nl = m_text.find('\n', m_pos);
  const std::size_t end = nl == std::string_view::npos ? m_text.size() : nl;
  line = m_text.substr(m_pos, end - m_pos);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  m_pos = nl == std::string_view::npos ? m_text.size() : nl + 1;
  return true;
}

std::vector<std::string_view> VtkCursor::nextLineTokens() {
  std::vector<std::string_view> tokens;
  std::string_view line;
  while (tokens.empty()) {
    const std::size_t start = m_pos;
    if (!nextRawLine(line)) break;
    m_lineStart = start;
    std::size_t i = 0;
    for (std::string_view token = nextToken(line, i); !token.empty(); token = nextToken(line, i))
      tokens.push_back(token);
  }
  return tokens;
}

std::string_view VtkCursor::peekToken() const {
  std::size_t i = m_pos;
  while (i < m_text.size() && isSpace(m_text[i])) ++i;
  std::size_t e = i;
  while (e < m_text.size() && e - i < 64 && !isSpace(m_text[e])) ++e;
  return m_text.substr(i, e - i);
}

void VtkCursor::readValues(VtkType type, std::size_t count, float* out, const std::string& what) {
  m_binary ? readBinary(type, count, out, what) : readAscii(type, count, out, what);
}

void VtkCursor::readValues(VtkType type, std::size_t count, double* out, const std::string& what) {
  m_binary ? readBinary(type, count, out, what) : readAscii(type, count, out, what);
}

template <class T>
void VtkCursor::readAscii(VtkType type, std::size_t count, T* out, const std::string& what) {
  for (std::size_t i = 0; i < count; ++i) {
    const std::string_view token = nextToken(m_text, m_pos);
    if (token.empty()) failTruncated(what, count, i, "the end of the file");
    // Parse at the declared precision so a float written with shortest digits reads back exactly.
    T v;
    const bool ok = parseNumberAs(type == VtkType::Float, token, v);
    if (out) out[i] = v;
    if (!ok) failTruncated(what, count, i, quoteForMessage(token) + ", which is not a number");
  }
}

template <class T>
void VtkCursor::readBinary(VtkType type, std::size_t count, T* out, const std::string& what) {
  if (!isNumericVtkType(type))
    fail(what + ": cannot read values of type " + vtkTypeName(type) + " as numbers");
  const std::size_t size = vtkBinarySize(type);
  if (count > remaining() / size) failTruncated(what, count, remaining() / size, "the end of the file");
  if (m_firstBinary == std::string::npos) m_firstBinary = m_pos;
  convertValues(type, m_text.data() + m_pos, count, std::endian::native == std::endian::little, out);
  m_pos += count * size;
}

void VtkCursor::skipValues(VtkType type, std::size_t count, const std::string& what) {
  switch (type) {
    case VtkType::String:
      if (m_binary) {
        skipBinaryStrings(count, what);
      } else {  // one %-encoded string per line
        std::string_view line;
        for (std::size_t i = 0; i < count; ++i)
          if (!nextRawLine(line)) failTruncated(what, count, i, "the end of the file");
      }
      return;
    case VtkType::Variant:  // "typeCode text" pairs, whitespace separated in both encodings
      if (count > SIZE_MAX / 2) fail(what + ": value count " + std::to_string(count) + " is too large");
      skipAsciiTokens(2 * count, what);
      return;
    case VtkType::Bit:
      if (m_binary) {
        skipBytes(count / 8 + (count % 8 != 0), what);
      } else {
        readAscii<double>(VtkType::Int, count, nullptr, what);
      }
      return;
    default:
      if (m_binary) {
        const std::size_t size = vtkBinarySize(type);
        if (count > remaining() / size) failTruncated(what, count, remaining() / size, "the end of the file");
        if (m_firstBinary == std::string::npos) m_firstBinary = m_pos;
        m_pos += count * size;
      } else {
        readAscii<double>(type, count, nullptr, what);
      }
  }
}

void VtkCursor::skipBytes(std::size_t count, const std::string& what) {
  if (count > remaining()) failTruncated(what, count, remaining(), "the end of the file");
  if (m_firstBinary == std::string::npos) m_firstBinary = m_pos;
  m_pos += count;
}

void VtkCursor::skipAsciiTokens(std::size_t count, const std::string& what) {
  for (std::size_t i = 0; i < count; ++i)
    if (nextToken(m_text, m_pos).empty()) failTruncated(what, count, i, "the end of the file");
}

// VTK's binary string arrays: each string has a big-endian length header whose top two bits
// give its size (11: 1 byte, 10: 2 bytes, 01: 4 bytes, 00: 8 bytes; the length is the rest).
void VtkCursor::skipBinaryStrings(std::size_t count, const std::string& what) {
  if (m_firstBinary == std::string::npos) m_firstBinary = m_pos;
  for (std::size_t i = 0; i < count; ++i) {
    if (remaining() == 0) failTruncated(what, count, i, "the end of the file");
    const unsigned char first = static_cast<unsigned char>(m_text[m_pos]);
    const int kind = first >> 6;
    const std::size_t headerBytes = kind == 3 ? 1 : kind == 2 ? 2 : kind == 1 ? 4 : 8;
    if (headerBytes > remaining()) failTruncated(what, count, i, "the end of the file");
    std::uint64_t length = 0;
    for (std::size_t b = 0; b < headerBytes; ++b)
      length = (length << 8) | static_cast<unsigned char>(m_text[m_pos + b]);
    if (kind != 0) length &= (std::uint64_t(1) << (8 * headerBytes - 2)) - 1;
    m_pos += headerBytes;
    if (length > remaining()) failTruncated(what, count, i, "the end of the file");
    m_pos += std::size_t(length);
  }
}

void VtkCursor::requireRoom(VtkType type, std::size_t count, const std::string& what) {
  assert(isNumericVtkType(type));
  if (m_binary) {
    const std::size_t size = vtkBinarySize(type);
    if (count > remaining() / size) failTruncated(what, count, remaining() / size, "the end of the file");
  } else if (count > (remaining() + 1) / 2) {
    // k numbers need at least 2k-1 bytes; counting them throws with the number found.
    const std::size_t saved = m_pos;
    skipValues(type, count, what);
    m_pos = saved;
  }
}

void VtkCursor::failTruncated(const std::string& what, std::size_t expected, std::size_t found,
                              const std::string& next) const {
  fail(what + ": truncated data: expected " + std::to_string(expected) + " values, found " +
       std::to_string(found) + " before " + next +
       ". The file is cut short or a count in its header is wrong; re-export it");
}

std::string VtkCursor::location() const {
  if (m_firstBinary != std::string::npos && m_lineStart > m_firstBinary)
    return "byte " + std::to_string(m_lineStart);
  const auto line = std::count(m_text.begin(), m_text.begin() + std::ptrdiff_t(m_lineStart), '\n') + 1;
  return "line " + std::to_string(line);
}

void VtkCursor::fail(const std::string& problem) const {
  throw InputError(m_file.string() + ": " + location() + ": " + problem);
}

}  // namespace voxsurf::detail
