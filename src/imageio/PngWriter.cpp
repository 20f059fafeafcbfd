#include "imageio/PngWriter.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "base/Error.h"
#include "imageio/AtomicFile.h"

namespace voxsurf {

std::uint8_t linearToSrgb8(float linear) {
  if (!(linear > 0.0f)) return 0;  // also catches NaN
  if (linear >= 1.0f) return 255;
  const double l = linear;
  const double encoded = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
  return std::uint8_t(std::lround(std::clamp(encoded, 0.0, 1.0) * 255.0));
}

void writePngPreview(const std::filesystem::path& path, const Image& image, Rgb background) {
  const auto fail = [&](const std::string& cause) {
    throw RenderError("cannot write '" + path.string() + "': " + cause);
  };
  if (image.width <= 0 || image.height <= 0) fail("the image is empty");
  const std::size_t count = std::size_t(image.width) * std::size_t(image.height);
  if (image.pixels.size() != count) fail("pixel count does not match the image size");

  std::vector<png_byte> rgb(count * 3);
  for (std::size_t i = 0; i < count; ++i) {
    const Rgba& c = image.pixels[i];
    const float keep = 1.0f - std::clamp(c.a, 0.0f, 1.0f);  // NaN alpha: clamp passes it, -> NaN -> 0
    rgb[3 * i + 0] = linearToSrgb8(c.r + keep * background.r);
    rgb[3 * i + 1] = linearToSrgb8(c.g + keep * background.g);
    rgb[3 * i + 2] = linearToSrgb8(c.b + keep * background.b);
  }

  detail::writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
    // The simplified API reports errors through `message` instead of longjmp, which would be
    // unsafe across C++ frames. It writes an sRGB chunk for 8-bit output.
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = png_uint_32(image.width);
    png.height = png_uint_32(image.height);
    png.format = PNG_FORMAT_RGB;
    const int ok = png_image_write_to_file(&png, temporary.c_str(), 0, rgb.data(), 0, nullptr);
    const std::string message = png.message;
    png_image_free(&png);
    if (!ok) throw RenderError("libpng: " + message);
  });
}

}  // namespace voxsurf
