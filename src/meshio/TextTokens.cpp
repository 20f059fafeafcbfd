#include "meshio/TextTokens.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace voxsurf::detail {

bool TokenReader::nextLine() {
  if (m_started) m_lineStart += m_line.size() + (m_newline ? 1 : 0);
  m_started = true;
  m_pos = 0;
  m_tokenStart = 0;
  m_skipped = false;
  if (!std::getline(m_in, m_line)) {
    m_line.clear();
    m_newline = false;
    return false;
  }
  m_newline = !m_in.eof();
  ++m_lineNo;
  return true;
}

bool TokenReader::nextOnLine(std::string_view& token) {
  while (m_pos < m_line.size() && isBlank(m_line[m_pos])) ++m_pos;
  if (m_pos >= m_line.size()) return false;
  m_tokenStart = m_pos;
  while (m_pos < m_line.size() && !isBlank(m_line[m_pos])) ++m_pos;
  token = std::string_view(m_line).substr(m_tokenStart, m_pos - m_tokenStart);
  return true;
}

bool TokenReader::next(std::string_view& token) {
  if (!m_started && !nextLine()) return false;
  while (!nextOnLine(token)) {
    if (!nextLine()) return false;
  }
  return true;
}

void TokenReader::skipRestOfLine() {
  if (!m_started) nextLine();
  m_pos = m_line.size();
  m_skipped = true;  // the next read starts a new line; offset() counts the newline
}

bool TokenReader::lineHasMore() {
  std::size_t p = m_pos;
  while (p < m_line.size() && isBlank(m_line[p])) ++p;
  return p < m_line.size();
}

namespace {

std::size_t digitsAt(std::string_view s, std::size_t i) {
  std::size_t n = 0;
  while (i + n < s.size() && s[i + n] >= '0' && s[i + n] <= '9') ++n;
  return n;
}

}  // namespace

std::optional<float> parseFloatToken(std::string_view t) {
  std::size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  const std::size_t whole = digitsAt(t, i);
  i += whole;
  std::size_t fraction = 0;
  if (i < t.size() && t[i] == '.') {
    fraction = digitsAt(t, i + 1);
    i += 1 + fraction;
  }
  if (whole + fraction == 0) return std::nullopt;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < t.size() && (t[j] == '+' || t[j] == '-')) ++j;
    const std::size_t exponent = digitsAt(t, j);
    if (exponent == 0) return std::nullopt;
    i = j + exponent;
  }
  if (i != t.size()) return std::nullopt;
  const std::string copy(t);
  const double v = std::strtod(copy.c_str(), nullptr);  // the grammar above is locale-free
  if (!(std::fabs(v) <= double(std::numeric_limits<float>::max()))) return std::nullopt;
  return float(v);
}

std::optional<long long> parseIntegerToken(std::string_view t) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  if (t.empty() || t[0] == '+') return std::nullopt;
  long long v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return v;
}

std::string excerpt(std::string_view text, std::size_t max) {
  while (!text.empty() && isBlank(text.back())) text.remove_suffix(1);
  while (!text.empty() && isBlank(text.front())) text.remove_prefix(1);
  if (text.size() <= max) return std::string(text);
  return std::string(text.substr(0, max)) + "...";
}

}  // namespace voxsurf::detail
