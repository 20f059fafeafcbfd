#include "scene/FilePattern.h"

#include <algorithm>
#include <utility>

namespace voxsurf::detail::scene {

FilePatternInfo scanFilePattern(std::string_view p) {
  constexpr std::size_t kMaxPad = 32;
  FilePatternInfo info;
  auto malformed = [&](std::string message) {
    if (info.error.empty()) info.error = std::move(message);
  };
  std::size_t i = 0;
  while (i < p.size()) {
    if (p[i] == '#') {
      const std::size_t j = std::min(p.find_first_not_of('#', i), p.size());
      if (j - i > kMaxPad) malformed("a run of more than " + std::to_string(kMaxPad) + " '#'");
      info.frame = true;
      i = j;
      continue;
    }
    if (p[i] != '%') {
      ++i;
      continue;
    }
    const std::string_view rest = p.substr(i + 1);
    if (rest.starts_with('%')) {
      i += 2;
    } else if (rest.starts_with('V') || rest.starts_with('v')) {
      info.view = true;
      i += 2;
    } else if (rest.starts_with('d')) {
      info.frame = true;
      i += 2;
    } else {
      // %0Nd: a '0' flag, then digits, then 'd', the width at most kMaxPad.
      std::size_t j = 0, width = 0;
      while (j < rest.size() && rest[j] >= '0' && rest[j] <= '9') {
        width = std::min<std::size_t>(width * 10 + std::size_t(rest[j] - '0'), kMaxPad + 1);
        ++j;
      }
      const bool ok = j >= 2 && rest[0] == '0' && j < rest.size() && rest[j] == 'd' && width <= kMaxPad;
      if (ok) {
        info.frame = true;
        i += j + 2;
      } else {
        malformed("'%" + std::string(rest.substr(0, j < rest.size() ? j + 1 : j)) + "' is not a placeholder");
        ++i;
      }
    }
  }
  return info;
}

}  // namespace voxsurf::detail::scene
