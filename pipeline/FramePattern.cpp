#include "pipeline/FramePattern.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <regex>
#include <system_error>

#include "base/Error.h"

namespace voxsurf {
namespace {

constexpr int kMaxPad = 32;

struct Token {
  enum class Kind { Literal, Frame, View, ViewInitial };
  Kind kind = Kind::Literal;
  std::string text;  ///< Literal
  int width = 0;     ///< Frame: minimum characters, 0 = unpadded
};

/// Splits a pattern into tokens. A malformed '%' sequence is kept as a literal and described in
/// `error` (the first one only), so callers choose whether to throw.
std::vector<Token> tokenize(std::string_view p, std::string& error) {
  std::vector<Token> out;
  auto literal = [&](std::string_view s) {
    if (out.empty() || out.back().kind != Token::Kind::Literal) out.push_back({});
    out.back().text += s;
  };
  std::size_t i = 0;
  while (i < p.size()) {
    if (p[i] == '#') {
      const std::size_t j = std::min(p.find_first_not_of('#', i), p.size());
      out.push_back({Token::Kind::Frame, "", int(std::min<std::size_t>(j - i, kMaxPad))});
      if (j - i > std::size_t(kMaxPad) && error.empty())
        error = "a run of more than " + std::to_string(kMaxPad) + " '#'";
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
      out.push_back({rest[0] == 'V' ? Token::Kind::View : Token::Kind::ViewInitial, "", 0});
      i += 2;
    } else if (rest.starts_with('d')) {
      out.push_back({Token::Kind::Frame, "", 0});
      i += 2;
    } else {
      // %0Nd: a '0' flag, then digits, then 'd'.
      std::size_t j = 0;
      while (j < rest.size() && rest[j] >= '0' && rest[j] <= '9') ++j;
      int width = 0;
      const bool ok = j >= 2 && rest[0] == '0' && j < rest.size() && rest[j] == 'd' &&
                      std::from_chars(rest.data(), rest.data() + j, width).ec == std::errc() &&
                      width <= kMaxPad;
      if (ok) {
        out.push_back({Token::Kind::Frame, "", width});
        i += 1 + j + 1;
      } else {
        if (error.empty()) {
          const std::size_t len = std::min<std::size_t>(rest.size(), j < rest.size() ? j + 1 : j);
          error = "'%" + std::string(rest.substr(0, len)) + "' is not a placeholder";
        }
        literal("%");
        ++i;
      }
    }
  }
  return out;
}

std::vector<Token> tokenizeOrThrow(std::string_view pattern) {
  std::string error;
  std::vector<Token> t = tokenize(pattern, error);
  if (!error.empty())
    throw InputError("file pattern '" + std::string(pattern) + "': " + error +
                     "; use #### or %04d (padded frame), %d, %V / %v (stereo view) or %% (a literal %)");
  return t;
}

bool hasKind(const std::vector<Token>& tokens, Token::Kind a, Token::Kind b) {
  return std::any_of(tokens.begin(), tokens.end(),
                     [&](const Token& t) { return t.kind == a || t.kind == b; });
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

bool hasFramePlaceholder(std::string_view pattern) {
  std::string error;
  return hasKind(tokenize(pattern, error), Token::Kind::Frame, Token::Kind::Frame);
}

bool hasViewPlaceholder(std::string_view pattern) {
  std::string error;
  return hasKind(tokenize(pattern, error), Token::Kind::View, Token::Kind::ViewInitial);
}

std::string expandPattern(std::string_view pattern, int frame, std::string_view view) {
  return expandTokens(tokenizeOrThrow(pattern), pattern, frame, view);
}

void validateOutputPattern(std::string_view pattern, std::size_t frameCount, bool stereo,
                           std::string_view what) {
  const std::vector<Token> tokens = tokenizeOrThrow(pattern);
  const std::string head = std::string(what) + ": '" + std::string(pattern) + "'";
  if (frameCount > 1 && !hasKind(tokens, Token::Kind::Frame, Token::Kind::Frame))
    throw InputError(head + " has no frame placeholder, so all " + std::to_string(frameCount) +
                     " frames would write one file; add #### or %04d (e.g. frame_####.exr)");
  const bool view = hasKind(tokens, Token::Kind::View, Token::Kind::ViewInitial);
  if (stereo && !view)
    throw InputError(head +
                     " has no view placeholder, so both stereo views would write one file; add %V or %v");
  if (!stereo && view) throw InputError(head + " has %V / %v but the render is not stereo");
}

std::vector<std::pair<int, std::filesystem::path>> findSequence(const std::filesystem::path& pattern,
                                                                std::string_view view) {
  namespace fs = std::filesystem;
  const std::string name = pattern.filename().string();
  const fs::path dir = pattern.parent_path();
  const std::vector<Token> tokens = tokenizeOrThrow(name);
  if (hasFramePlaceholder(dir.string()))
    throw InputError("sequence '" + pattern.string() +
                     "': a frame placeholder may only be in the file name, not in the directory");
  if (!hasKind(tokens, Token::Kind::Frame, Token::Kind::Frame))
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
