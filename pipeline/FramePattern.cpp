#include "pipeline/FramePattern.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <regex>
#include <system_error>

#include "base/Error.h"
#include "scene/FilePattern.h"

namespace voxsurf {
namespace {

using Token = PatternToken;

FilePatternInfo scanOrThrow(std::string_view pattern) {
  FilePatternInfo info = scanFilePattern(pattern);
  if (!info.error.empty())
    throw InputError("file pattern '" + std::string(pattern) + "': " + info.error +
                     "; use #### or %04d (padded frame), %d, %V / %v (stereo view) or %% (a literal %)");
  return info;
}

std::string formatFrame(int frame, int width) {
  const bool negative = frame < 0;
  const std::int64_t magnitude = negative ? -std::int64_t(frame) : std::int64_t(frame);
  std::string digits = std::to_string(magnitude);
  const int pad = width - int(digits.size()) - (negative ? 1 : 0);
  if (pad > 0) digits.insert(0, std::size_t(pad), '0');
  return negative ? "-" + digits : digits;
}

std::string expandTokens(const std::vector<Token>& tokens, std::string_view pattern, int frame,
                         std::string_view view) {
  std::string out;
  for (const Token& t : tokens) {
    switch (t.kind) {
      case Token::Kind::Literal:
        out += t.text;
        break;
      case Token::Kind::Frame:
        out += formatFrame(frame, t.width);
        break;
      case Token::Kind::View:
      case Token::Kind::ViewInitial:
        if (view.empty())
          throw InputError("file pattern '" + std::string(pattern) +
                           "' has %V / %v but no stereo view is being rendered");
        if (t.kind == Token::Kind::View)
          out += view;
        else
          out += view.front();
        break;
    }
  }
  return out;
}

std::string regexEscape(std::string_view s) {
  static const std::string special = R"(\^$.|?*+()[]{})";
  std::string out;
  for (char c : s) {
    if (special.find(c) != std::string::npos) out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

bool hasFramePlaceholder(std::string_view pattern) { return scanFilePattern(pattern).frame; }

bool hasViewPlaceholder(std::string_view pattern) { return scanFilePattern(pattern).view; }

std::string expandPattern(std::string_view pattern, int frame, std::string_view view) {
  return expandTokens(scanOrThrow(pattern).tokens, pattern, frame, view);
}

void validateOutputPattern(std::string_view pattern, std::size_t frameCount, bool stereo,
                           std::string_view what, std::string_view whyOneFile) {
  const FilePatternInfo info = scanOrThrow(pattern);
  const std::string head = std::string(what) + ": '" + std::string(pattern) + "'";
  if (frameCount > 1 && !info.frame)
    throw InputError(head + " has no frame placeholder, so all " + std::to_string(frameCount) +
                     " frames would write one file; add #### or %04d (e.g. frame_####.exr)");
  const bool view = info.view;
  if (stereo && !view)
    throw InputError(head +
                     " has no view placeholder, so both stereo views would write one file; add %V or %v");
  if (!stereo && view) throw InputError(head + " has %V / %v but " + std::string(whyOneFile));
}

std::vector<std::pair<int, std::filesystem::path>> findSequence(const std::filesystem::path& pattern,
                                                                std::string_view view) {
  namespace fs = std::filesystem;
  const std::string name = pattern.filename().string();
  const fs::path dir = pattern.parent_path();
  const FilePatternInfo info = scanOrThrow(name);
  const std::vector<Token>& tokens = info.tokens;
  if (hasFramePlaceholder(dir.string()))
    throw InputError("sequence '" + pattern.string() +
                     "': a frame placeholder may only be in the file name, not in the directory");
  if (!info.frame)
    throw InputError("sequence '" + pattern.string() +
                     "' has no frame placeholder; use e.g. density_####.vdb");
  std::string re;
  for (const Token& t : tokens) {
    if (t.kind == Token::Kind::Frame)
      re += "(-?[0-9]+)";
    else
      re += regexEscape(expandTokens({t}, name, 0, view));
  }
  const std::regex matcher(re);
  const fs::path where = dir.empty() ? fs::path(".") : dir;
  std::error_code ec;
  if (!fs::is_directory(where, ec))
    throw InputError("sequence '" + pattern.string() + "': directory '" + where.string() +
                     "' does not exist");
  std::vector<std::pair<int, fs::path>> found;
  for (const fs::directory_entry& e : fs::directory_iterator(where, ec)) {
    if (!e.is_regular_file(ec)) continue;
    const std::string candidate = e.path().filename().string();
    std::smatch m;
    if (!std::regex_match(candidate, m, matcher)) continue;
    int frame = 0;
    const std::string digits = m[1].str();
    if (std::from_chars(digits.data(), digits.data() + digits.size(), frame).ec != std::errc()) continue;
    if (expandTokens(tokens, name, frame, view) != candidate) continue;
    found.emplace_back(frame, dir.empty() ? fs::path(candidate) : dir / candidate);
  }
  if (ec)
    throw InputError("sequence '" + pattern.string() + "': cannot list '" + where.string() +
                     "': " + ec.message());
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace voxsurf
