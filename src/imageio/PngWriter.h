#pragma once
// 8-bit sRGB PNG preview of a rendered frame, for eyeballing; the EXR stays the real output.
#include <cstdint>
#include <filesystem>

#include "base/Color.h"
#include "base/Image.h"
#include "imageio/Rgb8Image.h"

namespace voxsurf {

struct PreviewOverlay;

/// sRGB OETF (IEC 61966-2-1 piecewise curve, not a 2.2 power) of a linear value clamped to
/// [0, 1], quantised to 8 bits with round-to-nearest. NaN maps to 0.
std::uint8_t linearToSrgb8(float linear);

/// Writes `image` composited over the opaque scene-linear `background` (premultiplied "over":
/// out = c + (1 - a) * background, a clamped to [0, 1]) as 8-bit RGB with an sRGB chunk. Atomic
/// like writeExr (temporary + rename, parent directories created); throws RenderError naming
/// `path` on an invalid image or any I/O failure, leaving no file behind.
void writePngPreview(const std::filesystem::path& path, const Image& image, Rgb background);
/// As above with a legend and labels drawn over the preview (PreviewOverlay.h); never the EXR.
void writePngPreview(const std::filesystem::path& path, const Image& image, Rgb background,
                     const PreviewOverlay& overlay);

/// Writes an 8-bit sRGB picture (plots, contact sheets), atomically as above.
void writePng(const std::filesystem::path& path, const Rgb8Image& picture);

}  // namespace voxsurf
