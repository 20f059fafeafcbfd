// OBJ pre-check. OpenMesh's OBJ reader makes two passes: the first adds a vertex for every
// `v` line whose first three values it can read as floats and silently skips the others
// ("nan", "inf", "1,5", too few values), so every later index points one vertex further on; the
// second builds faces, reading each corner index with `>> int`, so a non-numeric index becomes 0
// (vertex -1) and an out-of-range one is handed on as is. Both cases are refused here, with the line.
// A '#' ends the values of `v`, `vn` and `vt` lines, but not of a face line: OpenMesh reads every
// token of an `f` line, skipping only those without a '/' that are not numbers, so a corner after
// a '#' is checked like any other ("f # /2/0 ..." made OpenMesh set a texture coordinate on the
// last vertex of an empty list: an assertion, or without assertions a write out of bounds).
#include <fstream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "base/Error.h"
#include "meshio/MeshFileChecks.h"
#include "meshio/TextTokens.h"

namespace voxsurf::detail {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& file, std::size_t line, const std::string& what) {
  throw InputError(quotedMeshFile(file) + ": line " + std::to_string(line) + ": " + what);
}

/// The keyword and the values of a line as OpenMesh's OBJ reader splits it: the line trimmed
/// of " \t\r\n", empty and '#' lines skipped (false for those). `comment`: the number of values
/// before the first one that starts with '#' (values.size() when none does).
bool splitLine(const std::string& line, std::string_view& keyword, std::vector<std::string_view>& values,
               std::size_t& comment) {
  values.clear();
  comment = std::string_view::npos;
  std::string_view rest(line);
  std::size_t i = 0;
  while (i < rest.size() && isBlank(rest[i])) ++i;
  if (i == rest.size() || rest[i] == '#') return false;
  bool first = true;
  while (i < rest.size()) {
    std::size_t j = i;
    while (j < rest.size() && !isBlank(rest[j])) ++j;
    if (!first && rest[i] == '#' && comment == std::string_view::npos) comment = values.size();
    (first ? keyword : values.emplace_back()) = rest.substr(i, j - i);
    first = false;
    i = j;
    while (i < rest.size() && isBlank(rest[i])) ++i;
  }
  if (comment == std::string_view::npos) comment = values.size();
  return true;
}

/// `>> int` reads something from `token`: an optional sign, then a digit.
bool startsLikeInteger(std::string_view token) {
  const std::size_t i = !token.empty() && (token[0] == '+' || token[0] == '-') ? 1 : 0;
  return i < token.size() && token[i] >= '0' && token[i] <= '9';
}

struct Counts {
  long long v = 0, vt = 0, vn = 0;
};

/// Checks the first `needed` values of a `v`/`vn`/`vt` line; "" when they are finite numbers.
std::string badValues(std::span<const std::string_view> values, std::size_t needed) {
  for (std::size_t k = 0; k < needed; ++k) {
    if (k >= values.size()) return "has " + std::to_string(values.size()) + " value(s)";
    if (!parseFloatToken(values[k])) return "has '" + excerpt(values[k], 20) + "'";
  }
  return {};
}

/// Why `part` is not a usable 1-based or negative OBJ index of `kind`, "" when it is.
std::string badIndex(std::string_view part, long long current, long long total, const std::string& kind,
                     const std::string& keyword) {
  const auto value = parseIntegerToken(part);
  if (!value) return "'" + excerpt(part, 20) + "' is not a " + kind + " index (a whole number)";
  if (*value == 0) return kind + " index 0 is invalid: OBJ indices start at 1 (negative ones count back)";
  if (*value > total) {
    return kind + " index " + std::to_string(*value) + " is past the file's " + std::to_string(total) + " '" +
           keyword + "' line(s)";
  }
  if (*value < 0 && current + *value < 0) {
    return "relative " + kind + " index " + std::to_string(*value) + " reaches before the first '" + keyword +
           "' line (" + std::to_string(current) + " so far)";
  }
  return {};
}

Counts checkAttributeLines(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  Counts total;
  std::string line;
  std::string_view keyword;
  std::vector<std::string_view> all;
  std::size_t comment = 0;
  for (std::size_t lineNo = 1; std::getline(in, line); ++lineNo) {
    if (!splitLine(line, keyword, all, comment)) continue;
    // The values of a `v`, `vn` or `vt` line: OpenMesh reads them up to a '#'.
    const std::span<const std::string_view> values(all.data(), comment);
    std::string problem;
    if (keyword == "v") {
      ++total.v;
      problem = badValues(values, 3);
      if (!problem.empty()) {
        fail(file, lineNo,
             "vertex '" + excerpt(line) + "' " + problem +
                 " where three finite numbers x y z are needed; OpenMesh would skip the line and every later "
                 "vertex index would point at the wrong vertex. Write finite coordinates");
      }
    } else if (keyword == "vn") {
      ++total.vn;
      problem = badValues(values, 3);
      if (!problem.empty()) {
        fail(
            file, lineNo,
            "normal '" + excerpt(line) + "' " + problem +
                " where three finite numbers are needed; OpenMesh would skip the line and every later normal "
                "index would shift. Write a finite normal");
      }
    } else if (keyword == "vt") {
      ++total.vt;
      problem = badValues(values, 2);
      if (!problem.empty()) {
        fail(
            file, lineNo,
            "texture coordinate '" + excerpt(line) + "' " + problem + " where two finite numbers are needed");
      }
    }
  }
  return total;
}

}  // namespace

std::optional<std::size_t> checkObjFile(const fs::path& file) {
  const Counts total = checkAttributeLines(file);
  std::ifstream in(file, std::ios::binary);
  Counts seen;
  std::size_t faces = 0;
  std::string line;
  std::string_view keyword;
  std::vector<std::string_view> values;
  std::size_t comment = 0;
  const std::string fix = "; every corner must be v, v/vt, v//vn or v/vt/vn with indices of lines that exist";
  for (std::size_t lineNo = 1; std::getline(in, line); ++lineNo) {
    if (!splitLine(line, keyword, values, comment)) continue;
    if (keyword == "v") ++seen.v;
    if (keyword == "vt") ++seen.vt;
    if (keyword == "vn") ++seen.vn;
    if (keyword != "f") continue;
    ++faces;
    for (std::size_t c = 0; c < values.size(); ++c) {
      const std::string_view corner = values[c];
      // Past a '#' OpenMesh still reads the corners; it skips a word without a '/' that `>> int`
      // cannot start reading (a comment's words), as it skips one anywhere on the line.
      const bool afterHash = c >= comment;
      if (afterHash && corner.find('/') == std::string_view::npos && !startsLikeInteger(corner)) continue;
      const std::string where =
          afterHash ? " (after the '#': OpenMesh reads the corners of a face line past it)" : "";
      std::string_view parts[3];
      std::size_t count = 0;
      std::size_t start = 0;
      for (;;) {
        const std::size_t slash = corner.find('/', start);
        if (count == 3)
          fail(file, lineNo, "face corner '" + excerpt(corner, 30) + "' has more than 3 parts" + where + fix);
        parts[count++] = corner.substr(start, slash == std::string_view::npos ? slash : slash - start);
        if (slash == std::string_view::npos) break;
        start = slash + 1;
      }
      std::string problem =
          parts[0].empty() ? "no vertex index" : badIndex(parts[0], seen.v, total.v, "vertex", "v");
      if (problem.empty() && count > 1 && !parts[1].empty())
        problem = badIndex(parts[1], seen.vt, total.vt, "texture coordinate", "vt");
      if (problem.empty() && count > 2 && !parts[2].empty())
        problem = badIndex(parts[2], seen.vn, total.vn, "normal", "vn");
      if (!problem.empty())
        fail(file, lineNo, "face corner '" + excerpt(corner, 30) + "': " + problem + where + fix);
    }
  }
  return faces;
}

}  // namespace voxsurf::detail
