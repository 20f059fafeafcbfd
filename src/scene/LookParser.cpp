#include "scene/LookParser.h"

#include <cmath>

#include "scene/PresetParser.h"
#include "shading/ColorMap.h"

namespace voxsurf::detail::scene {
namespace {

namespace fs = std::filesystem;

/// Where a list's items came from and whether one gave a colour (for the colormap rule).
struct PointsRead {
  std::optional<SourceLoc> colorLoc;
  std::string colorPath;
};

void readPoints(const ParseContext& ctx, const YamlValue& list, SceneDesc& d, PointsRead& read) {
  TransferFunctionDesc& tf = d.transferFunction;
  tf.points.clear();
  d.tfPointValueLocs.clear();
  for (const YamlValue& item : readList(ctx, list)) {
    MapReader p(ctx, item, schema::tfPoint);
    TfControlPoint point;
    const YamlValue value = p.require("value");
    point.value = readNumber(ctx, value);
    if (auto color = p.find("color")) {
      point.color = readColor(ctx, *color);
      if (!read.colorLoc) {
        read.colorLoc = color->keyLoc;
        read.colorPath = color->path;
      }
    }
    point.opacity = p.get<float>("opacity", point.opacity, Range::closed(0, 1));
    p.finish();
    tf.points.push_back(point);
    d.tfPointValueLocs.push_back(value.loc);
  }
}

void readIsoContours(const ParseContext& ctx, const YamlValue& list, TransferFunctionDesc& tf) {
  tf.isoContours.clear();
  for (const YamlValue& item : readList(ctx, list)) {
    MapReader c(ctx, item, schema::isoContour);
    IsoContour iso;
    iso.value = readNumber(ctx, c.require("value"));
    iso.color = c.getColor("color", iso.color);
    iso.opacity = c.get<float>("opacity", iso.opacity, Range::closed(0, 1));
    iso.thickness = c.get<double>("thickness", iso.thickness, Range::above(0));
    c.finish();
    tf.isoContours.push_back(iso);
  }
}

/// The keys of one transfer-function map (a scene's or a preset's) over what `d` holds. Returns
/// whether its points gave colours.
bool readTransferFunctionKeys(const ParseContext& ctx, MapReader& r, SceneDesc& d) {
  TransferFunctionDesc& tf = d.transferFunction;
  if (auto name = r.find("colormap")) {
    const std::vector<std::string> names = colorMapNames();
    const std::string chosen = names[readEnumIndex(ctx, *name, names)];
    if (!tf.colormap) tf.colormap.emplace();
    tf.colormap->name = chosen;
  }
  std::optional<YamlValue> range = r.find("range");
  if (range) {
    if (!range->node.IsSequence() || range->node.size() != 2)
      ctx.fail(range->loc,
               range->path + " must be a list of 2 numbers [low, high], got " + describeNode(range->node));
    const std::vector<YamlValue> ends = readList(ctx, *range);
    const double lo = readNumber(ctx, ends[0]), hi = readNumber(ctx, ends[1]);
    if (!(lo < hi))
      ctx.fail(range->loc, range->path + " must have low < high, got [" + formatNumber(lo) + ", " +
                               formatNumber(hi) + "]");
    if (!tf.colormap)
      ctx.fail(range->keyLoc, range->path + " is the value range of a colour map; add 'colormap' (one of " +
                                  joinNames(colorMapNames()) + ") or remove it");
    tf.colormap->lo = lo;
    tf.colormap->hi = hi;
  }
  tf.unitLength = r.get<double>("unit_length", tf.unitLength, Range::above(0));
  tf.tableSize = r.get<int>("table_size", tf.tableSize, Range::closed(2, 65536));
  PointsRead read;
  if (auto points = r.find("points")) readPoints(ctx, *points, d, read);
  if (tf.colormap && read.colorLoc)
    ctx.fail(*read.colorLoc,
             read.colorPath +
                 " cannot be combined with a colour map: the map gives the colour, the points "
                 "give opacity only; remove 'color' here or 'colormap'");
  if (auto contours = r.find("iso_contours")) readIsoContours(ctx, *contours, tf);
  return read.colorLoc.has_value();
}

/// A colour map's range defaults to the points' value range.
void defaultColorMapRange(const ParseContext& ctx, const MapReader& r, bool rangeGiven,
                          TransferFunctionDesc& tf) {
  if (!tf.colormap || rangeGiven) return;
  const auto& P = tf.points;
  if (P.size() >= 2 && P.front().value < P.back().value) {
    tf.colormap->lo = P.front().value;
    tf.colormap->hi = P.back().value;
    return;
  }
  ctx.fail(r.loc(), r.path() +
                        ".range is needed with a colour map when the points do not span a value range: "
                        "give the values the map spans, e.g. range: [0, 1]");
}

void checkPresetPointOrder(const ParseContext& ctx, const SceneDesc& d) {
  const auto& P = d.transferFunction.points;
  for (std::size_t i = 1; i < P.size(); ++i)
    if (!(P[i].value > P[i - 1].value))
      ctx.fail(d.tfPointValueLocs[i], "points[" + std::to_string(i) + "].value (" + formatNumber(P[i].value) +
                                          ") must be greater than the previous point's value (" +
                                          formatNumber(P[i - 1].value) + ")");
}

}  // namespace

void parseTransferFunction(const ParseContext& ctx, const YamlValue& value, const fs::path& sceneDir,
                           SceneDesc& d) {
  MapReader r(ctx, value, schema::transferFunction);
  bool rangeGiven = false, presetPointColours = false;
  std::string presetName;
  if (auto preset = r.find("preset")) {
    presetName = readString(ctx, *preset);
    const LoadedPreset p = loadPreset(ctx, *preset, PresetKind::TransferFunction, sceneDir);
    MapReader pr(*p.ctx, p.root, schema::transferFunction);
    refuseNestedPreset(pr);
    presetPointColours = readTransferFunctionKeys(*p.ctx, pr, d);
    checkPresetPointOrder(*p.ctx, d);
    rangeGiven = pr.find("range").has_value();
    d.tfPointsFromPreset = true;
    pr.finish();
  }
  const bool scenePoints = r.find("points").has_value();
  if (scenePoints) d.tfPointsFromPreset = false;
  readTransferFunctionKeys(ctx, r, d);
  // A colour map given here over a preset whose points carry colours would drop those colours.
  if (const auto map = r.find("colormap"); map && presetPointColours && !scenePoints)
    ctx.fail(map->loc, map->path + " cannot be combined with preset '" + presetName +
                           "', whose points give colours; give 'points' with opacity only here as well");
  rangeGiven = rangeGiven || r.find("range").has_value();
  r.finish();
  defaultColorMapRange(ctx, r, rangeGiven, d.transferFunction);
}

std::optional<QualityPreset> readQualityPreset(const ParseContext& ctx,
                                               const std::optional<YamlValue>& presetValue,
                                               const std::optional<std::string>& cliPreset,
                                               const fs::path& sceneDir) {
  if (!presetValue && !cliPreset) return std::nullopt;
  const LoadedPreset p = cliPreset ? loadPresetNamed("--preset", *cliPreset, PresetKind::Quality, sceneDir)
                                   : loadPreset(ctx, *presetValue, PresetKind::Quality, sceneDir);
  MapReader r(*p.ctx, p.root, schema::qualityPreset);
  QualityPreset q;
  q.name = cliPreset ? *cliPreset : readString(ctx, *presetValue);
  q.imageScale = r.get<double>("image_scale", q.imageScale, Range::openClosed(0, 16));
  q.stepScale = r.get<double>("step_scale", q.stepScale, Range::openClosed(0, 1000));
  if (auto t = r.find("termination_opacity"))
    q.terminationOpacity = float(readNumber(*p.ctx, *t, Range::openClosed(0, 1)));
  if (auto v = r.find("previews")) q.previews = readBool(*p.ctx, *v);
  r.finish();
  return q;
}

void applyQualityPreset(const QualityPreset& q, SceneDesc& d) {
  RenderSettings& s = d.settings;
  s.width = std::clamp(int(std::lround(s.width * q.imageScale)), 1, 16384);
  s.height = std::clamp(int(std::lround(s.height * q.imageScale)), 1, 16384);
  s.stepScale = q.stepScale;
  if (q.previews && !*q.previews) {
    d.output.png.reset();
    d.outputPngText = {};
  } else if (q.previews && *q.previews && !d.output.png) {
    d.output.png = fs::path(d.output.exr).replace_extension(".png");
    if (!d.outputExrText.value.empty()) {
      d.outputPngText = d.outputExrText;
      d.outputPngText.value = fs::path(d.outputExrText.value).replace_extension(".png").string();
    }
  }
}

void parsePreviewOverlay(const ParseContext& ctx, MapReader& output, const SceneDesc& d, OutputSettings& o) {
  if (auto legend = output.find("legend")) {
    MapReader l(ctx, *legend, schema::legend);
    LegendSettings s;
    if (d.volume)
      s.title = !d.volume->series.arrayName.empty() ? d.volume->series.arrayName : d.volume->series.grid;
    if (s.title.empty()) s.title = "value";
    s.title = l.get<std::string>("title", s.title);
    s.units = l.get<std::string>("units", s.units);
    s.ticks = l.get<int>("ticks", s.ticks, Range::closed(2, 11));
    l.finish();
    o.legend = s;
  }
  if (auto burn = output.find("burn_in")) {
    MapReader b(ctx, *burn, schema::burnIn);
    o.burnInFrame = b.get<bool>("frame", o.burnInFrame);
    o.burnInTime = b.get<bool>("time", o.burnInTime);
    b.finish();
  }
}

}  // namespace voxsurf::detail::scene
