#include "scene/YamlReader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "base/Error.h"

namespace voxsurf::detail::scene {
namespace {

std::string inContainer(const std::string& path) {
  return path.empty() ? std::string("at the top level") : "in '" + path + "'";
}

std::string lowered(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// "lookAt" -> "look_at", so camelCase spellings find their snake_case key.
std::string snakeCase(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (std::isupper(static_cast<unsigned char>(c))) {
      if (!out.empty()) out += '_';
      out += char(std::tolower(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out;
}

SourceLoc valueLoc(const YAML::Node& node, SourceLoc fallback) {
  if (!node.IsDefined() || node.IsNull()) return fallback;
  const SourceLoc loc = toSourceLoc(node.Mark());
  return loc.known() ? loc : fallback;
}

YamlValue childValue(const YAML::Node& node, std::string path, SourceLoc keyLoc) {
  return YamlValue{node, std::move(path), valueLoc(node, keyLoc), keyLoc};
}

bool decodeNumber(const YAML::Node& node, double& out) {
  return node.IsScalar() && YAML::convert<double>::decode(node, out);
}

}  // namespace

std::string formatVec3(const Vec3& v) {
  return "[" + formatNumber(v.x) + ", " + formatNumber(v.y) + ", " + formatNumber(v.z) + "]";
}

SourceLoc toSourceLoc(const YAML::Mark& mark) {
  if (mark.is_null() || mark.line < 0) return {};
  return {mark.line + 1, mark.column + 1};
}

std::string ParseContext::where(SourceLoc loc) const {
  if (!loc.known()) return m_displayName;
  return m_displayName + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.column);
}

void ParseContext::fail(SourceLoc loc, const std::string& message) const {
  throw InputError(where(loc) + ": " + message);
}

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  const bool loOk = loOpen ? v > lo : v >= lo;
  const bool hiOk = hiOpen ? v < hi : v <= hi;
  return loOk && hiOk;
}

std::string Range::describe(bool integer) const {
  const bool hasLo = std::isfinite(lo), hasHi = std::isfinite(hi);
  if (hasLo && hasHi) {
    if (integer && !loOpen && !hiOpen) return "in " + formatNumber(lo) + ".." + formatNumber(hi);
    return std::string("in ") + (loOpen ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
           (hiOpen ? ")" : "]");
  }
  if (hasLo) return (loOpen ? "> " : ">= ") + formatNumber(lo);
  if (hasHi) return (hiOpen ? "< " : "<= ") + formatNumber(hi);
  return {};
}

std::string describeNode(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "an empty value";
  }
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::optional<std::string> closestMatch(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string snake = snakeCase(word);
  const std::string low = lowered(word);
  std::optional<std::string> best;
  std::size_t bestDistance = std::max<std::size_t>(1, std::min<std::size_t>(3, low.size() / 3 + 1)) + 1;
  for (const std::string& c : candidates) {
    const std::size_t dist = c == snake ? 0 : editDistance(low, lowered(c));
    if (dist < bestDistance) {
      bestDistance = dist;
      best = c;
    }
  }
  if (best || low.size() < 3) return best;
  // A truncated key ("rotate" for "rotate_degrees") is far in edit distance but obvious.
  for (const std::string& c : candidates) {
    if (lowered(c).rfind(low, 0) == 0) return c;
  }
  return std::nullopt;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

double readNumber(const ParseContext& ctx, const YamlValue& value, Range range) {
  double v = 0;
  const std::string bound = range.describe(false);
  const std::string expected = "a number" + (bound.empty() ? std::string() : " " + bound);
  if (!decodeNumber(value.node, v)) {
    ctx.fail(value.loc, value.path + " must be " + expected + ", got " + describeNode(value.node));
  }
  if (!std::isfinite(v)) {
    ctx.fail(value.loc, value.path + " must be a finite number, got " + describeNode(value.node));
  }
  if (!range.contains(v)) {
    ctx.fail(value.loc, value.path + " must be " + expected + ", got " + describeNode(value.node));
  }
  return v;
}

long long readInteger(const ParseContext& ctx, const YamlValue& value, Range range) {
  long long v = 0;
  const std::string bound = range.describe(true);
  const std::string expected = "an integer" + (bound.empty() ? std::string() : " " + bound);
  if (!value.node.IsScalar() || !YAML::convert<long long>::decode(value.node, v) ||
      !range.contains(double(v))) {
    ctx.fail(value.loc, value.path + " must be " + expected + ", got " + describeNode(value.node));
  }
  return v;
}

bool readBool(const ParseContext& ctx, const YamlValue& value) {
  bool v = false;
  if (!value.node.IsScalar() || !YAML::convert<bool>::decode(value.node, v)) {
    ctx.fail(value.loc, value.path + " must be true or false, got " + describeNode(value.node));
  }
  return v;
}

std::string readString(const ParseContext& ctx, const YamlValue& value) {
  if (value.node.IsNull()) return {};
  if (!value.node.IsScalar()) {
    ctx.fail(value.loc, value.path + " must be a string, got " + describeNode(value.node));
  }
  return value.node.Scalar();
}

std::vector<YamlValue> readList(const ParseContext& ctx, const YamlValue& value) {
  std::vector<YamlValue> items;
  if (value.node.IsNull()) return items;
  if (!value.node.IsSequence()) {
    ctx.fail(value.loc, value.path + " must be a list, got " + describeNode(value.node));
  }
  for (std::size_t i = 0; i < value.node.size(); ++i) {
    items.push_back(childValue(value.node[i], value.path + "[" + std::to_string(i) + "]", value.loc));
  }
  return items;
}

Vec3 readVec3(const ParseContext& ctx, const YamlValue& value, Range range) {
  if (!value.node.IsSequence() || value.node.size() != 3) {
    const std::string got = value.node.IsSequence()
                                ? "a list of " + std::to_string(value.node.size()) + " items"
                                : describeNode(value.node);
    ctx.fail(value.loc, value.path + " must be a list of 3 numbers [x, y, z], got " + got);
  }
  const std::vector<YamlValue> items = readList(ctx, value);
  return {readNumber(ctx, items[0], range), readNumber(ctx, items[1], range),
          readNumber(ctx, items[2], range)};
}

Vec3 readScalarOrVec3(const ParseContext& ctx, const YamlValue& value, Range range) {
  if (value.node.IsSequence()) return readVec3(ctx, value, range);
  double s = 0;
  if (!decodeNumber(value.node, s)) {
    ctx.fail(value.loc, value.path + " must be a number or a list of 3 numbers [x, y, z], got " +
                            describeNode(value.node));
  }
  s = readNumber(ctx, value, range);
  return {s, s, s};
}

Rgb readColor(const ParseContext& ctx, const YamlValue& value) {
  const Range nonNegative = Range::atLeast(0);
  if (value.node.IsSequence()) {
    const Vec3 c = readVec3(ctx, value, nonNegative);
    return {float(c.x), float(c.y), float(c.z)};
  }
  double grey = 0;
  if (!decodeNumber(value.node, grey)) {
    ctx.fail(value.loc, value.path +
                            " must be a colour: [r, g, b] or a single grey level, "
                            "each a number >= 0; got " +
                            describeNode(value.node));
  }
  grey = readNumber(ctx, value, nonNegative);
  return {float(grey), float(grey), float(grey)};
}

std::size_t readEnumIndex(const ParseContext& ctx, const YamlValue& value,
                          const std::vector<std::string>& names) {
  if (value.node.IsScalar()) {
    const auto it = std::find(names.begin(), names.end(), value.node.Scalar());
    if (it != names.end()) return std::size_t(it - names.begin());
  }
  std::string message =
      value.path + " must be one of " + joinNames(names) + "; got " + describeNode(value.node);
  if (value.node.IsScalar()) {
    if (auto guess = closestMatch(value.node.Scalar(), names)) message += "; did you mean '" + *guess + "'?";
  }
  ctx.fail(value.loc, message);
}

std::vector<std::pair<std::string, YamlValue>> readNamedEntries(const ParseContext& ctx,
                                                                const YamlValue& value) {
  std::vector<std::pair<std::string, YamlValue>> entries;
  if (value.node.IsNull()) return entries;
  if (!value.node.IsMap()) {
    ctx.fail(value.loc,
             value.path + " must be a map of name: value entries, got " + describeNode(value.node));
  }
  for (auto it = value.node.begin(); it != value.node.end(); ++it) {
    const SourceLoc keyLoc = toSourceLoc(it->first.Mark());
    if (!it->first.IsScalar()) ctx.fail(keyLoc, "names " + inContainer(value.path) + " must be plain text");
    const std::string name = it->first.Scalar();
    for (const auto& [other, otherValue] : entries) {
      if (other == name) {
        ctx.fail(keyLoc, "duplicate name '" + name + "' " + inContainer(value.path) +
                             " (first given at line " + std::to_string(otherValue.keyLoc.line) + ")");
      }
    }
    entries.emplace_back(name, childValue(it->second, value.path + "." + name, keyLoc));
  }
  return entries;
}

MapReader::MapReader(const ParseContext& ctx, YamlValue value, const KeyTable& table)
    : m_ctx(ctx), m_value(std::move(value)), m_table(table) {
  const YAML::Node& node = m_value.node;
  if (!node.IsDefined() || node.IsNull()) return;
  if (!node.IsMap()) {
    if (m_value.path.empty()) {
      ctx.fail(m_value.loc, "a scene file must be a map of sections (volume, meshes, camera, ...), got " +
                                describeNode(node));
    }
    ctx.fail(m_value.loc, m_value.path + " must be a map of keys, got " + describeNode(node));
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    const SourceLoc keyLoc = toSourceLoc(it->first.Mark());
    if (!it->first.IsScalar()) ctx.fail(keyLoc, "keys " + inContainer(m_value.path) + " must be plain names");
    std::string key = it->first.Scalar();
    if (const Entry* first = entry(key)) {
      ctx.fail(keyLoc, "duplicate key '" + key + "' " + inContainer(m_value.path) + " (first given at line " +
                           std::to_string(first->value.keyLoc.line) + ")");
    }
    std::string childPath = m_value.path.empty() ? key : m_value.path + "." + key;
    m_entries.push_back(Entry{std::move(key), childValue(it->second, std::move(childPath), keyLoc)});
  }
}

MapReader::Entry* MapReader::entry(std::string_view key) {
  for (Entry& e : m_entries) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

void MapReader::checkInTable(std::string_view key) const {
  if (!m_table.contains(key)) {
    throw std::logic_error("scene schema: key '" + std::string(key) + "' is read from '" +
                           std::string(m_table.path) + "' but is not in its KeyTable");
  }
}

std::optional<YamlValue> MapReader::find(std::string_view key) {
  checkInTable(key);
  Entry* e = entry(key);
  if (!e) return std::nullopt;
  e->used = true;
  return e->value;
}

YamlValue MapReader::require(std::string_view key) {
  if (std::optional<YamlValue> v = find(key)) return *v;
  // A misspelt key is the likelier cause of a missing one: report that first.
  failOnUnknownKeys();
  if (m_value.path.empty()) m_ctx.fail(m_value.loc, "missing required section '" + std::string(key) + "'");
  m_ctx.fail(m_value.loc, "missing required key '" + std::string(key) + "' in '" + m_value.path + "'");
}

std::optional<std::pair<std::size_t, YamlValue>> MapReader::findOneOf(
    std::initializer_list<std::string_view> keys, OneOf rule) {
  std::vector<std::string> names;
  for (std::string_view k : keys) {
    checkInTable(k);
    names.emplace_back(k);
  }
  std::optional<std::pair<std::size_t, YamlValue>> chosen;
  for (Entry& e : m_entries) {
    const auto it = std::find(names.begin(), names.end(), e.key);
    if (it == names.end()) continue;
    e.used = true;
    if (chosen) {
      m_ctx.fail(e.value.keyLoc, e.value.path + " cannot be combined with " + chosen->second.path +
                                     "; give " + (rule == OneOf::AtMost ? "at most" : "exactly") +
                                     " one of " + joinNames(names));
    }
    chosen.emplace(std::size_t(it - names.begin()), e.value);
  }
  if (chosen || rule == OneOf::AtMost) return chosen;
  if (rule == OneOf::ExactlyOrFirst) return std::pair<std::size_t, YamlValue>{0, require(names.front())};
  failOnUnknownKeys();
  std::string alternatives;
  for (std::size_t i = 0; i < names.size(); ++i) {
    alternatives += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + ("'" + names[i] + "'");
  }
  m_ctx.fail(m_value.loc, "missing required key " + alternatives + " in '" + m_value.path + "'");
}

Vec3 MapReader::getVec3(std::string_view key, Vec3 fallback, Range range) {
  const std::optional<YamlValue> v = find(key);
  return v ? readVec3(m_ctx, *v, range) : fallback;
}

Rgb MapReader::getColor(std::string_view key, Rgb fallback) {
  const std::optional<YamlValue> v = find(key);
  return v ? readColor(m_ctx, *v) : fallback;
}

void MapReader::failOnUnknownKeys() const {
  for (const Entry& e : m_entries) {
    if (!m_table.contains(e.key)) failUnknown(e);
  }
}

void MapReader::failUnknown(const Entry& e) const {
  std::vector<std::string> valid(m_table.keys.begin(), m_table.keys.end());
  std::string message = "unknown key '" + e.key + "' " + inContainer(m_value.path);
  if (auto guess = closestMatch(e.key, valid)) {
    message += "; did you mean '" + *guess + "'?";
  } else {
    message += "; valid keys are " + joinNames(valid);
  }
  m_ctx.fail(e.value.keyLoc, message);
}

void MapReader::finish() const {
  for (const Entry& e : m_entries) {
    if (e.used) continue;
    if (!m_table.contains(e.key)) failUnknown(e);
    m_ctx.fail(e.value.keyLoc, "key '" + e.key + "' " + inContainer(m_value.path) + " is not used");
  }
}

}  // namespace voxsurf::detail::scene
