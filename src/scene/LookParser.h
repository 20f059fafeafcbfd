#pragma once
// Parse step for how a scene looks before and after it is rendered: the transfer function
// (control points, a named colour map, a transfer-function preset), quality presets, and the
// PNG preview's legend and burn-in. Same rules as SceneParser: typed accessors, file:line:col.
#include <filesystem>
#include <optional>
#include <string>

#include "scene/SceneDesc.h"

namespace voxsurf::detail::scene {

/// `transfer_function`, over its preset if it names one (the scene's keys win; its `points` or
/// `iso_contours` replace the preset's lists).
void parseTransferFunction(const ParseContext& ctx, const YamlValue& value,
                           const std::filesystem::path& sceneDir, SceneDesc& d);

/// The quality preset a scene's `render.preset` names (or `cliPreset`, which wins), or nullopt.
/// Reads the preset file; the render section's own keys are read afterwards by the caller.
std::optional<QualityPreset> readQualityPreset(const ParseContext& ctx,
                                               const std::optional<YamlValue>& presetValue,
                                               const std::optional<std::string>& cliPreset,
                                               const std::filesystem::path& sceneDir);

/// Applies the preset's image scale and previews to what the scene said (after image, render
/// and output are parsed).
void applyQualityPreset(const QualityPreset& q, SceneDesc& d);

/// `output.legend` and `output.burn_in`.
void parsePreviewOverlay(const ParseContext& ctx, MapReader& output, const SceneDesc& d, OutputSettings& o);

}  // namespace voxsurf::detail::scene
