#include "scene/SceneParser.h"

#include <yaml-cpp/depthguard.h>

#include "base/Error.h"
#include "scene/AnimationParser.h"
#include "scene/LookParser.h"

namespace voxsurf::detail::scene {
namespace {

namespace fs = std::filesystem;

struct Parser {
  const ParseContext& ctx;
  fs::path baseDir;

  fs::path resolve(const std::string& text) const { return resolveScenePath(baseDir, text); }

  Located<fs::path> filePath(const YamlValue& v) const { return readFilePath(ctx, v, baseDir); }

  VolumeShading volumeShading(const YamlValue& v) const {
    MapReader r(ctx, v, schema::volumeShading);
    VolumeShading s;
    s.enabled = r.get<bool>("enabled", s.enabled);
    s.emission = r.get<float>("emission", s.emission, Range::atLeast(0));
    s.diffuse = r.get<float>("diffuse", s.diffuse, Range::atLeast(0));
    s.specular = r.get<float>("specular", s.specular, Range::atLeast(0));
    s.shininess = r.get<float>("shininess", s.shininess, Range::atLeast(0));
    r.finish();
    return s;
  }

  Material material(const YamlValue& v) const {
    MapReader r(ctx, v, schema::material);
    Material m;
    m.color = r.getColor("color", m.color);
    m.ambient = r.get<float>("ambient", m.ambient, Range::atLeast(0));
    m.diffuse = r.get<float>("diffuse", m.diffuse, Range::atLeast(0));
    m.specular = r.get<float>("specular", m.specular, Range::atLeast(0));
    m.shininess = r.get<float>("shininess", m.shininess, Range::atLeast(0));
    m.translucent = r.get<bool>("translucent", m.translucent);
    m.kt0 = r.get<float>("kt0", m.kt0, Range::closed(0, 1));
    m.kt1 = r.get<float>("kt1", m.kt1, Range::closed(0, 1));
    m.ktPower = r.get<float>("kt_power", m.ktPower, Range::above(0));
    m.colorMapped = r.get<bool>("color_mapped", m.colorMapped);
    r.finish();
    return m;
  }

  Transform transform(const YamlValue& v) const {
    MapReader r(ctx, v, schema::transform);
    const Transform t = readPlacement(r);
    r.finish();
    return t;
  }

  MeshDesc mesh(const YamlValue& v) const {
    MapReader r(ctx, v, schema::mesh);
    MeshDesc m;
    m.path = v.path;
    const auto [index, file] = *r.findOneOf({"file", "sequence"}, MapReader::OneOf::ExactlyOrFirst);
    m.sequence = index == 1;
    m.file = m.sequence ? readSequencePattern(ctx, file, baseDir, "mesh.####.obj") : filePath(file);
    m.name = r.get<std::string>("name", "");
    if (m.name.empty()) m.name = m.file.value.stem().string();
    if (auto mat = r.find("material")) {
      if (mat->node.IsScalar()) {
        m.materialName = Located<std::string>{mat->node.Scalar(), mat->loc};
      } else if (mat->node.IsMap()) {
        m.material = material(*mat);
      } else {
        ctx.fail(mat->loc, mat->path +
                               " must be the name of an entry in 'materials' or a map of "
                               "material keys, got " +
                               describeNode(mat->node));
      }
    }
    m.sheet = r.getEnum("solid", false, {{"auto", false}, {"sheet", true}});
    m.creaseAngleDegrees = r.get<double>("crease_angle", m.creaseAngleDegrees, Range::closed(0, 180));
    if (auto t = r.find("transform")) m.transform = transform(*t);
    if (auto k = r.find("keyframes")) parseMeshKeyframes(ctx, *k, m);
    r.finish();
    return m;
  }

  static DirectionalLight defaultLight() {
    return DirectionalLight{-normalize(Vec3{-1, -1, -2}), Rgb{1, 1, 1}};
  }

  DirectionalLight light(const YamlValue& v) const {
    MapReader r(ctx, v, schema::light);
    DirectionalLight l;
    const YamlValue direction = r.require("direction");
    const Vec3 d = readVec3(ctx, direction);
    if (length(d) == 0) {
      ctx.fail(direction.loc, direction.path +
                                  " must not be the zero vector (it is the direction "
                                  "the light travels, e.g. [0, 0, -1] shines down)");
    }
    l.toLight = -normalize(d);
    l.intensity = r.getColor("intensity", l.intensity);
    r.finish();
    return l;
  }

  Lighting lighting(const std::optional<YamlValue>& v) const {
    Lighting lit;
    if (!v) {
      lit.lights = {defaultLight()};
      return lit;
    }
    MapReader r(ctx, *v, schema::lighting);
    if (auto lights = r.find("lights")) {
      for (const YamlValue& item : readList(ctx, *lights)) lit.lights.push_back(light(item));
    } else {
      lit.lights = {defaultLight()};
    }
    if (auto head = r.find("headlight")) {
      if (head->node.IsMap()) {
        MapReader h(ctx, *head, schema::headlight);
        lit.headlight = true;
        lit.headlightIntensity = h.getColor("intensity", lit.headlightIntensity);
        h.finish();
      } else {
        bool on = false;
        if (!head->node.IsScalar() || !YAML::convert<bool>::decode(head->node, on)) {
          ctx.fail(head->loc, head->path + " must be true, false or a map {intensity: ...}, got " +
                                  describeNode(head->node));
        }
        lit.headlight = on;
      }
    }
    if (auto cue = r.find("depth_cue")) {
      MapReader c(ctx, *cue, schema::depthCue);
      lit.depthCueK1 = c.get<double>("k1", lit.depthCueK1, Range::atLeast(0));
      lit.depthCueK2 = c.get<double>("k2", lit.depthCueK2, Range::atLeast(0));
      c.finish();
      if (!(lit.depthCueK1 + lit.depthCueK2 > 0)) {
        ctx.fail(cue->loc, cue->path + ": k1 + k2 must be > 0 (depth cueing divides by k1 + k2 t)");
      }
    }
    r.finish();
    return lit;
  }

  CameraSpec camera(const YamlValue& v) const {
    MapReader r(ctx, v, schema::camera);
    CameraSpec spec;
    CameraDesc& c = spec.desc;
    spec.loc = r.loc();
    c.projection = r.getEnum("projection", c.projection,
                             {{"perspective", CameraDesc::Projection::Perspective},
                              {"orthographic", CameraDesc::Projection::Orthographic}});
    // With a path or an orbit the static position / look-at are optional, but go together.
    const auto animated = r.findOneOf({"path", "orbit"}, MapReader::OneOf::AtMost);
    spec.staticGiven = !animated || r.find("position") || r.find("look_at");
    if (spec.staticGiven) {
      c.position = readVec3(ctx, r.require("position"));
      const YamlValue lookAt = r.require("look_at");
      c.lookAt = readVec3(ctx, lookAt);
      spec.lookAtLoc = lookAt.loc;
    }
    spec.upLoc = r.loc();
    if (auto up = r.find("up")) {
      c.up = readVec3(ctx, *up);
      spec.upLoc = up->loc;
      spec.upGiven = true;
    }
    c.fovYDegrees = r.get<double>("fov_y", c.fovYDegrees, Range::open(0, 180));
    c.orthoHeight = r.get<double>("ortho_height", c.orthoHeight, Range::above(0));
    c.nearClip = r.get<double>("near", c.nearClip, Range::atLeast(0));
    if (animated && animated->first == 0)
      spec.path = parseCameraPath(ctx, animated->second, c, spec.pathKeyLocs);
    if (animated && animated->first == 1) spec.orbit = parseCameraOrbit(ctx, animated->second);
    r.finish();
    return spec;
  }

  void image(const YamlValue& v, RenderSettings& s) const {
    MapReader r(ctx, v, schema::image);
    s.width = r.get<int>("width", s.width, Range::closed(1, 16384));
    s.height = r.get<int>("height", s.height, Range::closed(1, 16384));
    s.background = r.getColor("background", s.background);
    r.finish();
  }

  /// `render`, over the quality preset it (or the command line) names.
  void render(const std::optional<YamlValue>& v, const std::optional<std::string>& cliPreset,
              SceneDesc& d) const {
    RenderSettings& s = d.settings;
    std::optional<MapReader> reader;
    if (v) reader.emplace(ctx, *v, schema::render);
    d.quality = readQualityPreset(ctx, reader ? reader->find("preset") : std::nullopt, cliPreset, baseDir);
    if (d.quality && d.quality->terminationOpacity) s.terminationOpacity = *d.quality->terminationOpacity;
    if (!reader) return;
    MapReader& r = *reader;
    s.step = r.get<double>("step", s.step, Range::atLeast(0));
    s.showVolumeInside = r.get<bool>("show_volume_inside", s.showVolumeInside);
    s.terminationOpacity = r.get<float>("termination_opacity", s.terminationOpacity, Range::openClosed(0, 1));
    s.tileSize = r.get<int>("tile_size", s.tileSize, Range::closed(1, 1024));
    if (const auto index = r.find("index"))
      s.indexBuilder = kIndexBuilders[readEnumIndex(ctx, *index, indexBuilderNames())];
    s.threads = r.get<int>("threads", s.threads, Range::closed(0, kMaxThreads));
    s.sampling = r.getEnum("sampling", s.sampling,
                           {{"lattice", Sampling::Lattice}, {"cell_pieces", Sampling::CellPieces}});
    s.maxSamples = r.get<double>("max_samples", s.maxSamples, Range::atLeast(0));
    ErrorControl& e = s.error;
    e.estimate = r.get<bool>("error_estimate", e.estimate);
    e.targetError = r.get<double>("target_error", e.targetError, Range::atLeast(0));
    e.metric = r.getEnum("error_metric", e.metric, {{"rmse", ErrorMetric::Rmse}, {"max", ErrorMetric::Max}});
    e.choice = r.getEnum("step_choice", e.choice, {{"shot", StepChoice::Shot}, {"frame", StepChoice::Frame}});
    e.sampleBudget = r.get<double>("sample_budget", e.sampleBudget, Range::atLeast(1));
    r.finish();
  }

  OutputSettings output(const std::optional<YamlValue>& v, const std::string& stem, SceneDesc& d) const {
    OutputSettings o;
    o.exr = (baseDir / "out" / (stem + ".exr")).lexically_normal();
    if (!v) return o;
    MapReader r(ctx, *v, schema::output);
    if (auto exr = r.find("exr")) {
      const auto loc = filePath(*exr);
      if (loc.value.extension() != ".exr")
        ctx.fail(loc.loc, "output.exr must be a path ending in .exr, got '" + loc.value.string() + "'");
      o.exr = loc.value;
      d.outputExrText = {readString(ctx, *exr), exr->loc};
    }
    o.exrOptions.pixelType = r.getEnum("pixel_type", o.exrOptions.pixelType,
                                       {{"half", ExrPixelType::Half}, {"float", ExrPixelType::Float}});
    if (auto compression = r.find("compression")) {
      try {
        o.exrOptions.compression = parseCompression(readString(ctx, *compression));
      } catch (const InputError& e) {
        ctx.fail(compression->loc, compression->path + ": " + e.what());
      }
    }
    o.exrOptions.writeDepth = r.get<bool>("depth", o.exrOptions.writeDepth);
    parsePreviewOverlay(ctx, r, d, o);
    if (auto png = r.find("png")) {
      const std::string text = readString(ctx, *png);
      if (!text.empty()) {
        o.png = resolve(text);
        d.outputPngText = {text, png->loc};
      }
    }
    r.finish();
    return o;
  }
};

/// Line and column (1-based) of byte `offset` of `text`.
SourceLoc locationOf(const std::string& text, std::size_t offset) {
  SourceLoc loc;
  loc.line = 1;
  loc.column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++loc.line;
      loc.column = 1;
    } else {
      ++loc.column;
    }
  }
  return loc;
}

YAML::Node loadYaml(const ParseContext& ctx, const std::string& text) {
  // yaml-cpp reads a NUL as the end of a quoted escape and reports "unknown escape character".
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
    ctx.fail(locationOf(text, nul),
             "the scene file contains a NUL byte (0x00); a scene is YAML text: is this a binary file, or "
             "one cut off or padded while it was written?");
  try {
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    ctx.fail(toSourceLoc(e.mark), "YAML nesting deeper than " + std::to_string(e.depth() - 1) +
                                      " levels; a scene is a few levels deep: look for unclosed '[' or "
                                      "'{' brackets before this point");
  } catch (const YAML::ParserException& e) {
    ctx.fail(toSourceLoc(e.mark), "YAML syntax error: " + e.msg);
  }
}

}  // namespace

SceneDesc parseSceneDesc(const std::string& yamlText, const fs::path& baseDir, const std::string& displayName,
                         const std::optional<std::string>& qualityPreset) {
  const ParseContext ctx(displayName);
  const YAML::Node root = loadYaml(ctx, yamlText);
  if (root.IsNull()) {
    ctx.fail({},
             "the scene file is empty: nothing to render; add a 'volume' or 'meshes' section "
             "and a 'camera'");
  }
  const Parser p{ctx, baseDir};
  const SourceLoc rootLoc = toSourceLoc(root.Mark());
  MapReader r(ctx, YamlValue{root, "", rootLoc, rootLoc}, schema::root);

  SceneDesc d;
  d.displayName = displayName;
  d.sourceFile = (baseDir / fs::path(displayName).filename()).lexically_normal();
  if (auto v = r.find("animation")) parseAnimation(ctx, *v, d.animation);
  if (auto v = r.find("volume")) d.volume = parseVolume(ctx, *v, baseDir);
  if (auto v = r.find("transfer_function")) parseTransferFunction(ctx, *v, baseDir, d);
  if (auto v = r.find("volume_shading")) d.volumeShading = p.volumeShading(*v);
  if (auto v = r.find("materials")) {
    for (const auto& [name, value] : readNamedEntries(ctx, *v)) {
      d.materials.push_back(NamedMaterial{name, p.material(value), value.keyLoc});
    }
  }
  if (auto v = r.find("meshes")) {
    for (const YamlValue& item : readList(ctx, *v)) d.meshes.push_back(p.mesh(item));
  }
  d.lighting = p.lighting(r.find("lighting"));
  d.camera = p.camera(r.require("camera"));
  if (auto v = r.find("stereo")) d.animation.stereo = parseStereo(ctx, *v, d.stereoLayoutLoc, baseDir);
  if (auto v = r.find("image")) p.image(*v, d.settings);
  p.render(r.find("render"), qualityPreset, d);
  d.output = p.output(r.find("output"), fs::path(displayName).stem().string(), d);
  if (d.quality) applyQualityPreset(*d.quality, d);
  r.finish();
  return d;
}

}  // namespace voxsurf::detail::scene
