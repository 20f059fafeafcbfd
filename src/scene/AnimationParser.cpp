#include "scene/AnimationParser.h"

#include <algorithm>
#include <cctype>

#include "scene/FilePattern.h"
#include "scene/PresetParser.h"

namespace voxsurf::detail::scene {
namespace {

namespace fs = std::filesystem;
using Series = AnimatedVolumeDesc;

Series::Format formatOf(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".vdb") return Series::Format::Vdb;
  if (ext == ".vtr") return Series::Format::Vtr;
  return Series::Format::LegacyVtk;
}

/// "volume.file 'booth.vtk' is a legacy VTK file", "volume.sequence 'a.####.vtr' names VTK XML
/// (.vtr) files".
std::string describeSource(const VolumeDesc& d, const std::string& written, Series::Format f) {
  const bool plural = d.series.source == Series::Source::Sequence;
  std::string kind = f == Series::Format::Vdb   ? "OpenVDB (.vdb) file"
                     : f == Series::Format::Vtr ? "VTK XML (.vtr) file"
                                                : "legacy VTK file";
  const std::string article = kind.front() == 'O' ? "an " : "a ";
  return d.key + " '" + written + "' " + (plural ? "names " + kind + "s" : "is " + article + kind);
}

/// volume.grid / volume.array: names inside the file, each for one kind of file; volume.inactive.
void readNames(const ParseContext& ctx, MapReader& r, const VolumeDesc& d, const std::string& written,
               Series& s) {
  if (auto grid = r.find("grid")) {
    if (s.format && *s.format != Series::Format::Vdb) {
      ctx.fail(grid->keyLoc, "volume.grid applies only to OpenVDB (.vdb) files, and " +
                                 describeSource(d, written, *s.format) +
                                 "; remove volume.grid (volume.array names the array of a VTK file)");
    }
    s.grid = readString(ctx, *grid);
  }
  if (auto array = r.find("array")) {
    if (s.format == Series::Format::Vdb) {
      ctx.fail(array->keyLoc, "volume.array names an array of a VTK file, and " +
                                  describeSource(d, written, *s.format) +
                                  "; use volume.grid for the grid name");
    }
    s.arrayName = readString(ctx, *array);
  }
  if (auto inactive = r.find("inactive")) {
    if (s.format && *s.format != Series::Format::Vdb) {
      ctx.fail(inactive->keyLoc,
               "volume.inactive applies only to OpenVDB (.vdb) files, whose voxels can be "
               "inactive, and " +
                   describeSource(d, written, *s.format) + "; remove volume.inactive");
    }
    s.inactive = Series::Inactive(readEnumIndex(ctx, *inactive, {"value", "no_data"}));
  }
  if (auto cellData = r.find("cell_data")) {
    if (s.format == Series::Format::Vdb) {
      ctx.fail(cellData->keyLoc,
               "volume.cell_data applies only to the cell data of VTK files (.vtk, .vtr), and " +
                   describeSource(d, written, *s.format) +
                   ", whose grids have values on their voxels' nodes; remove volume.cell_data");
    }
    s.cellData = CellDataMode(readEnumIndex(ctx, *cellData, {"nodes", "constant"}));
    s.cellDataGiven = true;
    s.cellDataLoc = locate(ctx, cellData->keyLoc);
  }
}

/// The time-series keys, each refused where it has no meaning.
void readTiming(const ParseContext& ctx, MapReader& r, Series& s) {
  const bool file = s.source == Series::Source::File, pvd = s.source == Series::Source::Pvd;
  auto onlyFor = [&](std::string_view key, bool pvdToo) -> std::optional<YamlValue> {
    std::optional<YamlValue> v = r.find(key);
    if (v && (file || (pvd && !pvdToo))) {
      const std::string which = pvdToo ? "a time series (volume.sequence or volume.pvd)" : "volume.sequence";
      const std::string why =
          file ? "volume.file is one volume, shown in every frame" : "volume.pvd gives the time of each step";
      ctx.fail(v->keyLoc, v->path + " applies only to " + which + "; " + why);
    }
    return v;
  };
  if (auto v = onlyFor("first_step_time", false)) s.firstStepTime = readNumber(ctx, *v);
  if (auto v = onlyFor("step_interval", false))
    s.stepIntervalSeconds = readNumber(ctx, *v, Range::atLeast(0));
  if (auto v = onlyFor("interpolation", true))
    s.interpolation = Series::Interpolation(readEnumIndex(ctx, *v, {"hold", "nearest", "linear"}));
  if (auto v = onlyFor("sequence_end", true))
    s.sequenceEnd = Series::SequenceEnd(readEnumIndex(ctx, *v, {"clip", "extend", "repeat", "ping_pong"}));
}

CameraPathKeyDesc pathKey(const ParseContext& ctx, const YamlValue& v, const CameraDesc& base,
                          PathKeyLocs& locs) {
  MapReader r(ctx, v, schema::cameraPathKey);
  CameraPathKeyDesc key;
  const auto timing = *r.findOneOf({"frame", "time"}, MapReader::OneOf::Exactly);
  (timing.first == 0 ? key.frame : key.time) = readNumber(ctx, timing.second);
  locs.timing = timing.second.loc;
  key.position = readVec3(ctx, r.require("position"));
  const YamlValue lookAt = r.require("look_at");
  key.lookAt = readVec3(ctx, lookAt);
  locs.lookAt = lookAt.loc;
  key.up = base.up;
  locs.up = r.loc();
  if (auto up = r.find("up")) {
    key.up = readVec3(ctx, *up);
    locs.up = up->loc;
    locs.upGiven = true;
  }
  key.fovYDegrees = r.get<double>("fov_y", base.fovYDegrees, Range::open(0, 180));
  r.finish();
  key.loc = locate(ctx, r.loc());
  return key;
}

}  // namespace

SceneFileLocation locate(const ParseContext& ctx, SourceLoc loc) {
  return {ctx.displayName(), loc.line, loc.column};
}

fs::path resolveScenePath(const fs::path& baseDir, const std::string& text) {
  const fs::path p(text);
  return p.is_absolute() ? p.lexically_normal() : (baseDir / p).lexically_normal();
}

Located<fs::path> readFilePath(const ParseContext& ctx, const YamlValue& v, const fs::path& baseDir) {
  const std::string text = readString(ctx, v);
  if (text.empty()) ctx.fail(v.loc, v.path + " must be a file path, got an empty value");
  return {resolveScenePath(baseDir, text), v.loc};
}

Located<fs::path> readSequencePattern(const ParseContext& ctx, const YamlValue& v, const fs::path& baseDir,
                                      std::string_view example) {
  Located<fs::path> path = readFilePath(ctx, v, baseDir);
  const std::string text = readString(ctx, v);
  const FilePatternInfo info = scanFilePattern(text);
  if (!info.error.empty()) {
    ctx.fail(v.loc, v.path + " '" + text + "': " + info.error +
                        "; use #### or %04d (zero-padded frame number), %d (unpadded) or %% (a literal %)");
  }
  const fs::path written(text);
  if (scanFilePattern(written.parent_path().string()).frame) {
    ctx.fail(v.loc, v.path + " '" + text +
                        "' has a frame placeholder in its directory; it may only be in the file name");
  }
  if (!scanFilePattern(written.filename().string()).frame) {
    ctx.fail(v.loc, v.path + " must contain a frame placeholder in its file name ('####' or %04d), e.g. " +
                        std::string(example) + "; got '" + text + "'");
  }
  return path;
}

Transform readPlacement(MapReader& r) {
  const ParseContext& ctx = r.context();
  Transform t;
  if (auto scale = r.find("scale")) {
    t.scale = readScalarOrVec3(ctx, *scale);
    if (t.scale.x == 0 || t.scale.y == 0 || t.scale.z == 0) {
      ctx.fail(scale->loc, scale->path + " must not be zero on any axis (it would flatten the mesh)");
    }
  }
  t.rotateDegrees = r.getVec3("rotate_degrees", t.rotateDegrees);
  t.translate = r.getVec3("translate", t.translate);
  return t;
}

void parseAnimation(const ParseContext& ctx, const YamlValue& v, AnimationDesc& a) {
  MapReader r(ctx, v, schema::animation);
  a.fps = r.get<double>("fps", a.fps, Range::above(0));
  if (auto frames = r.find("frames")) {
    a.frames = readString(ctx, *frames);
    if (a.frames.empty()) {
      ctx.fail(frames->loc,
               "animation.frames must be a frame spec such as \"1-48\" or \"1,5,10-20x2\", got an "
               "empty value (leave the key out to render the frames given on the command line)");
    }
    a.framesLoc = locate(ctx, frames->loc);
  }
  a.timeOffset = r.get<double>("time_offset", a.timeOffset);
  a.residentSteps = r.get<int>("resident_steps", a.residentSteps, Range::atLeast(1));
  r.finish();
}

namespace {
/// The rig keys of one stereo map (a scene's or a rig preset's) over `s`.
void readStereoKeys(const ParseContext& ctx, MapReader& r, StereoDesc& s) {
  s.interaxial = r.get<double>("interaxial", s.interaxial, Range::above(0));
  s.convergence = r.get<double>("convergence", s.convergence, Range::above(0));
  if (auto layout = r.find("layout"))
    s.layout = StereoDesc::Layout(readEnumIndex(ctx, *layout, {"multiview", "separate"}));
}
}  // namespace

StereoDesc parseStereo(const ParseContext& ctx, const YamlValue& v, SourceLoc& layoutLoc,
                       const fs::path& sceneDir) {
  MapReader r(ctx, v, schema::stereo);
  StereoDesc s;
  s.loc = locate(ctx, r.loc());
  if (auto preset = r.find("preset")) {
    const LoadedPreset p = loadPreset(ctx, *preset, PresetKind::Stereo, sceneDir);
    MapReader pr(*p.ctx, p.root, schema::stereo);
    refuseNestedPreset(pr);
    readStereoKeys(*p.ctx, pr, s);
    pr.finish();
  }
  readStereoKeys(ctx, r, s);
  // A layout rule broken later is reported at the scene's layout, else at its stereo map.
  layoutLoc = r.loc();
  if (auto layout = r.find("layout")) layoutLoc = layout->loc;
  r.finish();
  return s;
}

VolumeDesc parseVolume(const ParseContext& ctx, const YamlValue& v, const fs::path& baseDir) {
  MapReader r(ctx, v, schema::volume);
  VolumeDesc d;
  Series& s = d.series;
  // Source order matches Series::Source.
  const auto [index, source] = *r.findOneOf({"file", "sequence", "pvd"}, MapReader::OneOf::ExactlyOrFirst);
  s.source = Series::Source(index);
  d.key = source.path;
  const Located<fs::path> path = s.source == Series::Source::Sequence
                                     ? readSequencePattern(ctx, source, baseDir, "plume.####.vdb")
                                     : readFilePath(ctx, source, baseDir);
  if (s.source == Series::Source::File && path.value.extension() == ".pvd") {
    ctx.fail(path.loc, "volume.file '" + readString(ctx, source) +
                           "' is a ParaView collection; name it with volume.pvd instead of volume.file");
  }
  s.path = path.value;
  d.pathLoc = path.loc;
  s.pathLoc = locate(ctx, path.loc);
  if (s.source != Series::Source::Pvd) s.format = formatOf(s.path);
  readNames(ctx, r, d, readString(ctx, source), s);
  readTiming(ctx, r, s);
  r.finish();
  return d;
}

void parseMeshKeyframes(const ParseContext& ctx, const YamlValue& v, MeshDesc& mesh) {
  for (const YamlValue& item : readList(ctx, v)) {
    MapReader r(ctx, item, schema::meshKeyframe);
    MeshKeyframe k;
    const YamlValue frame = r.require("frame");
    k.frame = readNumber(ctx, frame);
    k.transform = readPlacement(r);
    r.finish();
    k.loc = locate(ctx, r.loc());
    mesh.keyframes.push_back(k);
    mesh.keyframeFrameLocs.push_back(frame.loc);
  }
}

CameraPathDesc parseCameraPath(const ParseContext& ctx, const YamlValue& v, const CameraDesc& base,
                               std::vector<PathKeyLocs>& keyLocs) {
  MapReader r(ctx, v, schema::cameraPath);
  CameraPathDesc path;
  path.loc = locate(ctx, r.loc());
  path.constantSpeed = r.get<bool>("constant_speed", path.constantSpeed);
  const YamlValue keys = r.require("keys");
  const std::vector<YamlValue> items = readList(ctx, keys);
  if (items.empty()) {
    ctx.fail(keys.loc,
             "camera.path.keys must hold at least one key, e.g. "
             "{frame: 1, position: [0, -5, 1], look_at: [0, 0, 0]}");
  }
  for (const YamlValue& item : items) {
    PathKeyLocs locs;
    path.keys.push_back(pathKey(ctx, item, base, locs));
    keyLocs.push_back(locs);
  }
  r.finish();
  return path;
}

CameraOrbitDesc parseCameraOrbit(const ParseContext& ctx, const YamlValue& v) {
  MapReader r(ctx, v, schema::cameraOrbit);
  CameraOrbitDesc o;
  o.loc = locate(ctx, r.loc());
  o.center = readVec3(ctx, r.require("center"));
  o.radius = readNumber(ctx, r.require("radius"), Range::above(0));
  o.height = r.get<double>("height", o.center.z);
  o.targetHeight = r.get<double>("target_height", o.center.z);
  o.startDegrees = r.get<double>("start_degrees", o.startDegrees);
  const auto speed = *r.findOneOf({"degrees_per_second", "turns"}, MapReader::OneOf::Exactly);
  (speed.first == 0 ? o.degreesPerSecond : o.turns) = readNumber(ctx, speed.second);
  r.finish();
  return o;
}

}  // namespace voxsurf::detail::scene
