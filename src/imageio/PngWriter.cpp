#include "imageio/PngWriter.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "base/Error.h"
#include "imageio/AtomicFile.h"
#include "imageio/PreviewOverlay.h"

namespace voxsurf {

std::uint8_t linearToSrgb8(float linear) {
  if (!(linear > 0.0f)) return 0;  // also catches NaN
  if (linear >= 1.0f) return 255;
  const double l = linear;
  const double encoded = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
  return std::uint8_t(std::lround(std::clamp(encoded, 0.0, 1.0) * 255.0));
}

Rgb8Image::Rgb8Image(int w, int h, std::array<std::uint8_t, 3> fill)
    : width(w), height(h), rgb(std::size_t(std::max(w, 0)) * std::size_t(std::max(h, 0)) * 3) {
  for (std::size_t i = 0; i < rgb.size(); i += 3)
    std::copy(fill.begin(), fill.end(), rgb.begin() + std::ptrdiff_t(i));
}

std::array<std::uint8_t, 3> Rgb8Image::at(int x, int y) const {
  const std::size_t i = (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

Rgb8Image toPreviewPixels(const Image& image, Rgb background) {
  Rgb8Image out(image.width, image.height);
  const std::size_t count = std::size_t(image.width) * std::size_t(image.height);
  for (std::size_t i = 0; i < count && i < image.pixels.size(); ++i) {
    const Rgba& c = image.pixels[i];
    const float keep = 1.0f - std::clamp(c.a, 0.0f, 1.0f);  // NaN alpha: clamp passes it, -> NaN -> 0
    out.rgb[3 * i + 0] = linearToSrgb8(c.r + keep * background.r);
    out.rgb[3 * i + 1] = linearToSrgb8(c.g + keep * background.g);
    out.rgb[3 * i + 2] = linearToSrgb8(c.b + keep * background.b);
  }
  return out;
}

void writePng(const std::filesystem::path& path, const Rgb8Image& picture) {
  const auto fail = [&](const std::string& cause) {
    throw RenderError("cannot write '" + path.string() + "': " + cause);
  };
  if (picture.width <= 0 || picture.height <= 0) fail("the image is empty");
  if (picture.rgb.size() != std::size_t(picture.width) * std::size_t(picture.height) * 3)
    fail("pixel count does not match the image size");
  detail::writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
    // The simplified API reports errors through `message` instead of longjmp, which would be
    // unsafe across C++ frames. It writes an sRGB chunk for 8-bit output.
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = png_uint_32(picture.width);
    png.height = png_uint_32(picture.height);
    png.format = PNG_FORMAT_RGB;
    const int ok = png_image_write_to_file(&png, temporary.c_str(), 0, picture.rgb.data(), 0, nullptr);
    const std::string message = png.message;
    png_image_free(&png);
    if (!ok) throw RenderError("libpng: " + message);
  });
}

namespace {
void checkImage(const std::filesystem::path& path, const Image& image) {
  const auto fail = [&](const std::string& cause) {
    throw RenderError("cannot write '" + path.string() + "': " + cause);
  };
  if (image.width <= 0 || image.height <= 0) fail("the image is empty");
  if (image.pixels.size() != std::size_t(image.width) * std::size_t(image.height))
    fail("pixel count does not match the image size");
}
}  // namespace

void writePngPreview(const std::filesystem::path& path, const Image& image, Rgb background) {
  checkImage(path, image);
  writePng(path, toPreviewPixels(image, background));
}

void writePngPreview(const std::filesystem::path& path, const Image& image, Rgb background,
                     const PreviewOverlay& overlay) {
  checkImage(path, image);
  Rgb8Image picture = toPreviewPixels(image, background);
  drawPreviewOverlay(picture, overlay);
  writePng(path, picture);
}

}  // namespace voxsurf
