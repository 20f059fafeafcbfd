#include "scene/PresetParser.h"

#include <fstream>
#include <sstream>

#include "base/Error.h"

namespace voxsurf::detail::scene {
namespace {

namespace fs = std::filesystem;

std::string notFound(const std::string& what, const std::string& name, PresetKind kind,
                     const PresetLookup& lookup) {
  std::string message = what + ": no " + presetFolder(kind) + " preset '" + name + "'";
  if (auto guess = closestMatch(name, lookup.knownNames)) message += "; did you mean '" + *guess + "'?";
  message += " (";
  if (!lookup.knownNames.empty()) message += "known: " + joinNames(lookup.knownNames) + "; ";
  message += "looked in:";
  for (const fs::path& p : lookup.searched) message += " " + p.string();
  return message + ")";
}

LoadedPreset parseFile(const fs::path& file) {
  LoadedPreset p;
  p.ctx = std::make_unique<ParseContext>(file.string());
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError("cannot read preset file '" + file.string() + "'");
  YAML::Node node;
  try {
    node = YAML::Load(text.str());
  } catch (const YAML::ParserException& e) {
    p.ctx->fail(toSourceLoc(e.mark), "YAML syntax error: " + e.msg);
  }
  const SourceLoc loc = toSourceLoc(node.Mark());
  if (!node.IsMap()) p.ctx->fail(loc, "a preset file must be a map of keys, got " + describeNode(node));
  p.root = YamlValue{node, "", loc, loc};
  return p;
}

}  // namespace

LoadedPreset loadPreset(const ParseContext& ctx, const YamlValue& value, PresetKind kind,
                        const fs::path& sceneDir) {
  const std::string name = readString(ctx, value);
  if (name.empty())
    ctx.fail(value.loc, value.path + " must name a preset or a preset file, got an empty value");
  const PresetLookup lookup = findPreset(kind, name, sceneDir);
  if (!lookup.file) ctx.fail(value.loc, notFound(value.path, name, kind, lookup));
  return parseFile(*lookup.file);
}

LoadedPreset loadPresetNamed(const std::string& flag, const std::string& name, PresetKind kind,
                             const fs::path& sceneDir) {
  // A file named on the command line is relative to the working directory.
  const std::string value =
      looksLikePresetPath(name) && fs::path(name).is_relative() ? fs::absolute(name).string() : name;
  const PresetLookup lookup = findPreset(kind, value, sceneDir);
  if (!lookup.file) throw InputError(notFound(flag, name, kind, lookup));
  return parseFile(*lookup.file);
}

void refuseNestedPreset(MapReader& r) {
  if (auto p = r.find("preset"))
    r.context().fail(p->keyLoc, "a preset file cannot name another preset; copy its keys instead");
}

}  // namespace voxsurf::detail::scene
