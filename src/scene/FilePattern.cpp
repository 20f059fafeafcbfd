#include "scene/FilePattern.h"

#include <algorithm>

namespace voxsurf {

FilePatternInfo scanFilePattern(std::string_view p) {
  constexpr std::size_t kMaxPad = 32;
  FilePatternInfo info;
  auto malformed = [&](std::string message) {
    if (info.error.empty()) info.error = std::move(message);
  };
  auto literal = [&](std::string_view s) {
    if (info.tokens.empty() || info.tokens.back().kind != PatternToken::Kind::Literal)
      info.tokens.emplace_back();
    info.tokens.back().text += s;
  };
  auto placeholder = [&](PatternToken::Kind kind, std::size_t width) {
    info.tokens.push_back({kind, "", int(width)});
    (kind == PatternToken::Kind::Frame ? info.frame : info.view) = true;
  };
  std::size_t i = 0;
  while (i < p.size()) {
    if (p[i] == '#') {
      const std::size_t j = std::min(p.find_first_not_of('#', i), p.size());
      if (j - i > kMaxPad) malformed("a run of more than " + std::to_string(kMaxPad) + " '#'");
      placeholder(PatternToken::Kind::Frame, std::min(j - i, kMaxPad));
      i = j;
      continue;
    }
    if (p[i] != '%') {
      literal(p.substr(i, 1));
      ++i;
      continue;
    }
    const std::string_view rest = p.substr(i + 1);
    if (rest.starts_with('%')) {
      literal("%");
      i += 2;
    } else if (rest.starts_with('V') || rest.starts_with('v')) {
      placeholder(rest[0] == 'V' ? PatternToken::Kind::View : PatternToken::Kind::ViewInitial, 0);
      i += 2;
    } else if (rest.starts_with('d')) {
      placeholder(PatternToken::Kind::Frame, 0);
      i += 2;
    } else {
      // %0Nd: a '0' flag, then digits, then 'd', the width at most kMaxPad.
      std::size_t j = 0, width = 0;
      while (j < rest.size() && rest[j] >= '0' && rest[j] <= '9') {
        width = std::min<std::size_t>(width * 10 + std::size_t(rest[j] - '0'), kMaxPad + 1);
        ++j;
      }
      if (j >= 2 && rest[0] == '0' && j < rest.size() && rest[j] == 'd' && width <= kMaxPad) {
        placeholder(PatternToken::Kind::Frame, width);
        i += j + 2;
      } else {
        malformed("'%" + std::string(rest.substr(0, j < rest.size() ? j + 1 : j)) + "' is not a placeholder");
        literal("%");
        ++i;
      }
    }
  }
  return info;
}

}  // namespace voxsurf
