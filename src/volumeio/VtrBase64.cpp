#include "volumeio/VtrBase64.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

#include "volumeio/VtkText.h"

namespace voxsurf::detail {
namespace {

constexpr signed char kInvalid = -1, kSpaceChar = -2, kPad = -3;
constexpr std::array<signed char, 256> kDecode = [] {
  std::array<signed char, 256> t{};
  t.fill(kInvalid);
  for (int i = 0; i < 26; ++i) {
    t[std::size_t('A' + i)] = static_cast<signed char>(i);
    t[std::size_t('a' + i)] = static_cast<signed char>(26 + i);
  }
  for (int i = 0; i < 10; ++i) t[std::size_t('0' + i)] = static_cast<signed char>(52 + i);
  t['+'] = 62;
  t['/'] = 63;
  t['='] = kPad;
  for (int c = 0; c < 256; ++c)
    if (isSpace(char(c))) t[std::size_t(c)] = kSpaceChar;
  return t;
}();
constexpr const char* kEncode = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int code(char c) { return kDecode[static_cast<unsigned char>(c)]; }

int emit(const int v[4], int bytes, unsigned char out[3]) {
  const std::uint32_t w = std::uint32_t(v[0]) << 18 | std::uint32_t(v[1]) << 12 |
                          (bytes > 1 ? std::uint32_t(v[2]) << 6 : 0u) |
                          (bytes > 2 ? std::uint32_t(v[3]) : 0u);
  out[0] = static_cast<unsigned char>(w >> 16);
  out[1] = static_cast<unsigned char>(w >> 8);
  out[2] = static_cast<unsigned char>(w);
  return bytes;
}

}  // namespace

std::string_view Base64Reader::read(std::size_t n) {
  m_buf.resize(std::min(n, available()));
  std::size_t got = 0;
  while (got < n && m_carryLen > 0) {
    m_buf[got++] = char(m_carry[m_carryAt++]);
    --m_carryLen;
  }
  unsigned char q[3];
  const char* text = m_text.data();
  while (got < n) {
    // Bulk path: whole groups of four data characters straight into the buffer.
    while (got + 3 <= n && m_pos + 4 <= m_text.size()) {
      const int a = code(text[m_pos]), b = code(text[m_pos + 1]), c = code(text[m_pos + 2]),
                d = code(text[m_pos + 3]);
      if ((a | b | c | d) < 0) break;  // whitespace, padding or a bad character
      const std::uint32_t w =
          std::uint32_t(a) << 18 | std::uint32_t(b) << 12 | std::uint32_t(c) << 6 | std::uint32_t(d);
      m_buf[got] = char(w >> 16);
      m_buf[got + 1] = char(w >> 8);
      m_buf[got + 2] = char(w);
      got += 3;
      m_pos += 4;
    }
    if (got >= n) break;
    const int k = nextGroup(q);
    if (k == 0) break;
    const std::size_t take = std::min<std::size_t>(std::size_t(k), n - got);
    std::memcpy(&m_buf[got], q, take);
    got += take;
    m_carryLen = std::size_t(k) - take;
    m_carryAt = 0;
    std::memcpy(m_carry, q + take, m_carryLen);
  }
  return std::string_view(m_buf.data(), got);
}

bool Base64Reader::atEnd() {
  if (m_carryLen > 0) return false;
  while (m_pos < m_text.size() && code(m_text[m_pos]) == kSpaceChar) ++m_pos;
  return m_pos == m_text.size();
}

/// Decodes the next 4-character group into `out`; returns its byte count (0 at the end).
int Base64Reader::nextGroup(unsigned char out[3]) {
  int v[4];
  if (m_pos + 4 <= m_text.size()) {  // fast path: four data characters
    bool plain = true;
    for (int i = 0; i < 4; ++i) {
      v[i] = code(m_text[m_pos + std::size_t(i)]);
      plain = plain && v[i] >= 0;
    }
    if (plain) {
      m_pos += 4;
      return emit(v, 3, out);
    }
  }
  int n = 0;
  while (n < 4 && m_pos < m_text.size()) {
    const int c = code(m_text[m_pos]);
    if (c == kSpaceChar) {
      ++m_pos;
    } else if (c == kPad) {
      if (n < 2) throw Base64Error(m_pos, "misplaced '=' padding");
      ++m_pos;
      if (n == 2) {  // "xx==": the second '=' must follow
        while (m_pos < m_text.size() && code(m_text[m_pos]) == kSpaceChar) ++m_pos;
        if (m_pos >= m_text.size() || m_text[m_pos] != '=') throw Base64Error(m_pos, "misplaced '=' padding");
        ++m_pos;
      }
      return emit(v, n - 1, out);
    } else if (c == kInvalid) {
      throw Base64Error(m_pos, "invalid base64 character " + quoteForMessage(m_text.substr(m_pos, 1)));
    } else {
      v[n++] = c;
      ++m_pos;
    }
  }
  if (n == 1) throw Base64Error(m_pos, "the text ends in the middle of a 4-character group");
  return n == 0 ? 0 : emit(v, n == 4 ? 3 : n - 1, out);
}

std::string encodeBase64(std::string_view in) {
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, in.size() - i);
    std::uint32_t w = 0;
    for (std::size_t k = 0; k < 3; ++k) w = w << 8 | (k < n ? static_cast<unsigned char>(in[i + k]) : 0u);
    out.push_back(kEncode[(w >> 18) & 63]);
    out.push_back(kEncode[(w >> 12) & 63]);
    out.push_back(n > 1 ? kEncode[(w >> 6) & 63] : '=');
    out.push_back(n > 2 ? kEncode[w & 63] : '=');
  }
  return out;
}

}  // namespace voxsurf::detail
