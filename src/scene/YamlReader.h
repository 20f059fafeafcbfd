#pragma once
// Typed accessors over yaml-cpp for scene files. Every key is read through a MapReader that
// records it; MapReader::finish() turns the first key nobody read into an InputError with a
// "did you mean" from the map's KeyTable. Errors carry `file:line:column` (1-based) of the
// offending key or value and say what would fix them; the first error throws.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "base/Color.h"
#include "base/FormatNumber.h"
#include "base/Vec3.h"
#include "scene/SceneSchema.h"

namespace voxsurf::detail::scene {

/// Position in the scene file, 1-based; line 0 means unknown.
struct SourceLoc {
  int line = 0;
  int column = 0;
  bool known() const { return line > 0; }
};

SourceLoc toSourceLoc(const YAML::Mark& mark);

/// The scene file being read: its display name prefixes every message.
class ParseContext {
 public:
  explicit ParseContext(std::string displayName) : m_displayName(std::move(displayName)) {}
  const std::string& displayName() const { return m_displayName; }
  /// "scene.yaml:12:9" (or "scene.yaml" when the location is unknown).
  std::string where(SourceLoc loc) const;
  /// Throws InputError "where(loc): message".
  [[noreturn]] void fail(SourceLoc loc, const std::string& message) const;

 private:
  std::string m_displayName;
};

/// One value of the scene with where it came from.
struct YamlValue {
  YAML::Node node;
  std::string path;  ///< concrete dotted path for messages: "render.step", "meshes[1].file"
  SourceLoc loc;     ///< of the value; the key's location when the value is empty
  SourceLoc keyLoc;  ///< of the key (== loc for list items and the document)
};

/// Numeric range; bounds may be open or closed, infinite bounds mean unbounded.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool loOpen = false;
  bool hiOpen = false;

  static Range any() { return {}; }
  static Range atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
  static Range above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range openClosed(double lo, double hi) { return {lo, hi, true, false}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }

  bool contains(double v) const;
  /// ">= 0", "> 0", "in [0, 1]", "in (0, 180)"; integers as "in 1..1024". Empty when unbounded.
  std::string describe(bool integer) const;
};

/// "[x, y, z]" with formatNumber (base/FormatNumber.h).
std::string formatVec3(const Vec3& v);
/// How the value looks in a message: 'abc' for a scalar, "a list", "a map", "an empty value".
std::string describeNode(const YAML::Node& node);
/// Optimal-string-alignment edit distance (adjacent transpositions cost 1).
std::size_t editDistance(std::string_view a, std::string_view b);
/// The closest candidate if it is close enough to be a likely typo (case-insensitive edit
/// distance, camelCase spelt as snake_case, or a candidate that starts with `word`).
std::optional<std::string> closestMatch(std::string_view word, const std::vector<std::string>& candidates);
/// "a, b, c"
std::string joinNames(const std::vector<std::string>& names);

// Conversions of one value; each throws InputError naming value.path and value.loc.
double readNumber(const ParseContext& ctx, const YamlValue& value, Range range = Range::any());
long long readInteger(const ParseContext& ctx, const YamlValue& value, Range range = Range::any());
bool readBool(const ParseContext& ctx, const YamlValue& value);
/// Any scalar as text; an empty value (`key:` or `~`) is the empty string.
std::string readString(const ParseContext& ctx, const YamlValue& value);
/// [x, y, z], each component in `range`.
Vec3 readVec3(const ParseContext& ctx, const YamlValue& value, Range range = Range::any());
/// A number s (meaning [s, s, s]) or [x, y, z].
Vec3 readScalarOrVec3(const ParseContext& ctx, const YamlValue& value, Range range = Range::any());
/// [r, g, b] or a single grey level; components >= 0 and finite.
Rgb readColor(const ParseContext& ctx, const YamlValue& value);
/// Index into `names` of the value; error lists the valid names.
std::size_t readEnumIndex(const ParseContext& ctx, const YamlValue& value,
                          const std::vector<std::string>& names);
/// Items of a list, each with its path "x[i]" and location.
std::vector<YamlValue> readList(const ParseContext& ctx, const YamlValue& value);
/// Entries of a map whose keys are user-chosen names (e.g. `materials`); duplicates are errors.
std::vector<std::pair<std::string, YamlValue>> readNamedEntries(const ParseContext& ctx,
                                                                const YamlValue& value);

/// Reads one YAML map against its KeyTable. Every accessor records the key as used; reading a
/// key that is not in the table is a programming error (std::logic_error).
class MapReader {
 public:
  /// `value` must hold a map (an empty value counts as an empty map); otherwise InputError.
  MapReader(const ParseContext& ctx, YamlValue value, const KeyTable& table);

  const std::string& path() const { return m_value.path; }
  SourceLoc loc() const { return m_value.loc; }
  const ParseContext& context() const { return m_ctx; }

  /// The value under `key`, marking it used; nullopt when absent.
  std::optional<YamlValue> find(std::string_view key);
  /// As find(), but a missing key is an InputError at the map's location.
  YamlValue require(std::string_view key);

  /// How many of a set of alternative keys a map must hold.
  enum class OneOf {
    AtMost,          ///< none or one
    Exactly,         ///< none: "missing required key 'frame' or 'time' in 'camera.path.keys[0]'"
    ExactlyOrFirst,  ///< none: reported as the first key missing, "missing required key 'file' in 'volume'"
  };
  /// Alternatives: the index in `keys` of the one given, with its value (every given one is
  /// marked used); nullopt when none is given (AtMost only). Two given is an InputError at the
  /// later one, "volume.sequence cannot be combined with volume.file; give exactly one of file,
  /// sequence, pvd". A missing required key is reported as require() does.
  std::optional<std::pair<std::size_t, YamlValue>> findOneOf(std::initializer_list<std::string_view> keys,
                                                             OneOf rule);

  /// get<double|float|int|bool|std::string>(key, fallback, range): the value or the fallback
  /// when absent. `range` applies to numbers only.
  template <typename T>
  T get(std::string_view key, T fallback, Range range = Range::any());
  Vec3 getVec3(std::string_view key, Vec3 fallback, Range range = Range::any());
  Rgb getColor(std::string_view key, Rgb fallback);
  /// `names` pairs each valid spelling with its value.
  template <typename E>
  E getEnum(std::string_view key, E fallback, std::initializer_list<std::pair<const char*, E>> names);

  /// Throws for the first key (in file order) nobody read: "unknown key 'stpe' in 'render';
  /// did you mean 'step'?". Call once every key of the map has been read.
  void finish() const;

 private:
  struct Entry {
    std::string key;
    YamlValue value;
    bool used = false;
  };
  Entry* entry(std::string_view key);
  void checkInTable(std::string_view key) const;
  /// Throws for the first key that is not in the table at all (used before "missing key").
  void failOnUnknownKeys() const;
  [[noreturn]] void failUnknown(const Entry& e) const;

  const ParseContext& m_ctx;
  YamlValue m_value;
  const KeyTable& m_table;
  std::vector<Entry> m_entries;
};

template <typename T>
T MapReader::get(std::string_view key, T fallback, Range range) {
  const std::optional<YamlValue> v = find(key);
  if (!v) return fallback;
  if constexpr (std::is_same_v<T, bool>) {
    return readBool(m_ctx, *v);
  } else if constexpr (std::is_same_v<T, std::string>) {
    return readString(m_ctx, *v);
  } else if constexpr (std::is_integral_v<T>) {
    const long long n = readInteger(m_ctx, *v, range);
    if (n < (long long)std::numeric_limits<T>::min() || n > (long long)std::numeric_limits<T>::max()) {
      m_ctx.fail(v->loc, v->path + " is too large, got " + describeNode(v->node));
    }
    return T(n);
  } else {
    static_assert(std::is_floating_point_v<T>, "MapReader::get: unsupported type");
    return T(readNumber(m_ctx, *v, range));
  }
}

template <typename E>
E MapReader::getEnum(std::string_view key, E fallback,
                     std::initializer_list<std::pair<const char*, E>> names) {
  const std::optional<YamlValue> v = find(key);
  if (!v) return fallback;
  std::vector<std::string> spellings;
  for (const auto& n : names) spellings.emplace_back(n.first);
  return (names.begin() + readEnumIndex(m_ctx, *v, spellings))->second;
}

}  // namespace voxsurf::detail::scene
