#pragma once
// OpenEXR output of rendered frames: RGBA (+Z) scanline files, one or more views in one part.
// File layout and attribute semantics are documented in docs/formats/outputs.md.
#include <Imath/ImathMatrix.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "base/Image.h"

namespace voxsurf {

enum class ExrPixelType { Half, Float };

enum class ExrCompression { None, RLE, ZIPS, ZIP, PIZ, PXR24, B44, B44A, DWAA, DWAB };

/// Parses a compression name ("none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a",
/// "dwaa", "dwab"; case-insensitive). Throws InputError listing the valid names otherwise.
ExrCompression parseCompression(std::string_view name);
/// The lower-case name parseCompression accepts for `c`.
std::string_view compressionName(ExrCompression c);

struct ExrOptions {
  /// For R, G, B, A; Z is always 32-bit float. Half rounds to nearest; |v| >= 65520 becomes +-inf.
  ExrPixelType pixelType = ExrPixelType::Half;
  /// Lossless: None, RLE, ZIPS, ZIP, PIZ. Lossy: PXR24 rounds float channels (Z included) to 24
  /// bits, half stays exact; B44/B44A are lossy on half channels, float stays exact; DWAA/DWAB
  /// are lossy on R, G, B (float too), A and Z stay exact.
  ExrCompression compression = ExrCompression::ZIP;
  bool writeDepth = true;  ///< write the Image's depth as channel Z
};

/// Frame rate as an exact rational, as OpenEXR's framesPerSecond attribute stores it.
struct FrameRate {
  int numerator = 24;
  unsigned denominator = 1;
  /// Nearest exact rate: 23.976 -> 24000/1001, 29.97 -> 30000/1001, ... (Imf::guessExactFps).
  static FrameRate fromDouble(double fps);
  constexpr bool operator==(const FrameRate&) const = default;
};

/// A free header attribute; written as OpenEXR int, float, double or string attribute.
using ExrAttribute = std::variant<int, float, double, std::string>;

/// One view of a frame. `image` is not owned and must outlive the writeExr call.
struct ExrView {
  std::string name;  ///< e.g. "left"; non-empty, no '.', unique. Ignored for a single view.
  const Image* image = nullptr;
  /// This view's camera. In a multi-view file they are written as `<name>.worldToCamera` and
  /// `<name>.worldToNDC` (the prefix rule of the view's channels, "right.R"), for every view;
  /// ignored for a single view (ExrFrame's matrices are that view's).
  std::optional<Imath::M44f> worldToCamera = std::nullopt, worldToNDC = std::nullopt;
};

struct ExrFrame {
  /// One view: plain RGBA(+Z) file without a multiView attribute. Two or more: one multi-view
  /// part; views[0] is the default view with unprefixed channels (R, G, B, A, Z), every other
  /// view's channels are prefixed with its name ("right.R"). All views must share one size.
  std::vector<ExrView> views;
  /// Standard attributes, OpenEXR conventions; in a multi-view file those of the default view.
  std::optional<Imath::M44f> worldToCamera;
  std::optional<Imath::M44f> worldToNDC;
  std::optional<FrameRate> framesPerSecond;
  /// Extra header attributes. Names must not clash with the ones the writer sets itself
  /// (channels, compression, dataWindow, multiView, worldToCamera, ...).
  std::map<std::string, ExrAttribute> attributes;
};

/// Writes `frame` to `path` atomically (temporary file in the same directory, then rename;
/// missing parent directories are created). Depth +inf (nothing hit) is stored as +inf.
/// Throws RenderError naming `path` on an invalid frame or any I/O failure; on failure no
/// file is left at `path` (an existing one is untouched) and no temporary remains.
void writeExr(const std::filesystem::path& path, const ExrFrame& frame, const ExrOptions& options = {});

/// Single-view shorthand.
void writeExr(const std::filesystem::path& path, const Image& image, const ExrOptions& options = {});

}  // namespace voxsurf
