#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include "base/Error.h"
#include "imageio/ImageioTestUtil.h"
#include "imageio/PngWriter.h"

namespace voxsurf {
namespace {

using test::filesIn;
using test::testDir;

struct Decoded {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  std::array<std::uint8_t, 3> at(int x, int y) const {
    const std::size_t i = 3 * (std::size_t(y) * std::size_t(width) + std::size_t(x));
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

/// Decodes with libpng, asking for exactly the stored 8-bit RGB (no conversion happens for such a file).
Decoded decodePng(const std::filesystem::path& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  Decoded out;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    ADD_FAILURE() << "libpng: " << image.message;
    return out;
  }
  EXPECT_EQ(image.format, PNG_FORMAT_RGB);  // as stored: 8-bit, no alpha
  image.format = PNG_FORMAT_RGB;
  out.width = int(image.width);
  out.height = int(image.height);
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) ADD_FAILURE() << image.message;
  return out;
}

std::string fileBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(PngWriter, SrgbEncodingUsesThePiecewiseCurve) {
  EXPECT_EQ(linearToSrgb8(0.0f), 0);
  EXPECT_EQ(linearToSrgb8(1.0f), 255);
  EXPECT_EQ(linearToSrgb8(0.5f), 188);  // gamma 2.2 would give 186
  EXPECT_EQ(linearToSrgb8(0.2f), 124);  // gamma 2.2: 123
  EXPECT_EQ(linearToSrgb8(0.25f), 137);
  EXPECT_EQ(linearToSrgb8(0.001f), 3);       // linear toe: 12.92 * 0.001 * 255 = 3.29; gamma 2.2: 11
  EXPECT_EQ(linearToSrgb8(0.0031308f), 10);  // segment boundary, 0.04045 * 255 = 10.3
  EXPECT_EQ(linearToSrgb8(0.18f), 118);
  EXPECT_EQ(linearToSrgb8(-0.5f), 0);
  EXPECT_EQ(linearToSrgb8(7.0f), 255);
  EXPECT_EQ(linearToSrgb8(std::numeric_limits<float>::infinity()), 255);
  EXPECT_EQ(linearToSrgb8(std::numeric_limits<float>::quiet_NaN()), 0);
}

TEST(PngWriter, CompositesPremultipliedOverBackgroundAndEncodesSrgb) {
  const auto path = testDir() / "preview.png";
  Image image(4, 2);
  image.at(0, 0) = {0.5f, 0.5f, 0.5f, 1.0f};   // opaque: background ignored
  image.at(1, 0) = {0.0f, 0.0f, 0.0f, 0.0f};   // empty: pure background
  image.at(2, 0) = {0.25f, 0.0f, 0.0f, 0.5f};  // half coverage, premultiplied
  image.at(3, 0) = {4.0f, -1.0f, 0.2f, 1.0f};  // out of range clamps
  image.at(0, 1) = {0.0f, 0.0f, 0.0f, 1.0f};   // opaque black
  image.at(1, 1) = {1.0f, 1.0f, 1.0f, 1.0f};
  image.at(2, 1) = {0.0f, 0.0f, 0.0f, 1.5f};  // alpha > 1 does not subtract background
  image.at(3, 1) = {0.1f, 0.1f, 0.1f, 0.6f};
  writePngPreview(path, image, Rgb{0.5f, 0.2f, 0.0f});

  const Decoded d = decodePng(path);
  ASSERT_EQ(d.width, 4);
  ASSERT_EQ(d.height, 2);
  using Px = std::array<std::uint8_t, 3>;
  EXPECT_EQ(d.at(0, 0), (Px{188, 188, 188}));
  EXPECT_EQ(d.at(1, 0), (Px{188, 124, 0}));
  EXPECT_EQ(d.at(2, 0), (Px{188, 89, 0}));  // r 0.25 + 0.5*0.5 = 0.5, g 0.5*0.2 = 0.1
  EXPECT_EQ(d.at(3, 0), (Px{255, 0, 124}));
  EXPECT_EQ(d.at(0, 1), (Px{0, 0, 0}));
  EXPECT_EQ(d.at(1, 1), (Px{255, 255, 255}));
  EXPECT_EQ(d.at(2, 1), (Px{0, 0, 0}));
  EXPECT_EQ(d.at(3, 1), (Px{149, 118, 89}));  // 0.1 + 0.4*(0.5, 0.2, 0) = (0.3, 0.18, 0.1)
}

TEST(PngWriter, RowZeroIsTheTopRowAndFileIs8BitRgbTaggedSrgb) {
  const auto path = testDir() / "rows.png";
  Image image(1, 2);
  image.at(0, 0) = {1, 0, 0, 1};
  image.at(0, 1) = {0, 0, 1, 1};
  writePngPreview(path, image, Rgb{});
  const Decoded d = decodePng(path);
  EXPECT_EQ(d.at(0, 0), (std::array<std::uint8_t, 3>{255, 0, 0}));
  EXPECT_EQ(d.at(0, 1), (std::array<std::uint8_t, 3>{0, 0, 255}));

  const std::string bytes = fileBytes(path);
  ASSERT_GT(bytes.size(), 26u);
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(int(std::uint8_t(bytes[24])), 8);  // bit depth
  EXPECT_EQ(int(std::uint8_t(bytes[25])), 2);  // colour type 2 = RGB, no alpha
  EXPECT_NE(bytes.find("sRGB"), std::string::npos);
}

TEST(PngWriter, WriteLeavesOnlyTheTargetAndCreatesParents) {
  const auto dir = testDir();
  writePngPreview(dir / "p" / "x.png", Image(2, 2), Rgb{});
  EXPECT_EQ(filesIn(dir / "p"), (std::set<std::string>{"x.png"}));
}

TEST(PngWriter, PathUnderARegularFileThrowsRenderErrorAndLeavesNothing) {
  const auto dir = testDir();
  std::ofstream(dir / "blocker") << "x";
  const auto path = dir / "blocker" / "x.png";
  try {
    writePngPreview(path, Image(2, 2), Rgb{});
    FAIL() << "no exception";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(filesIn(dir), (std::set<std::string>{"blocker"}));
}

TEST(PngWriter, TargetThatIsADirectoryRemovesTheTemporary) {
  const auto dir = testDir();
  std::filesystem::create_directories(dir / "x.png" / "keep");
  EXPECT_THROW(writePngPreview(dir / "x.png", Image(2, 2), Rgb{}), RenderError);
  EXPECT_EQ(filesIn(dir), (std::set<std::string>{"x.png"}));
}

TEST(PngWriter, EmptyOrInconsistentImageIsARenderError) {
  const auto dir = testDir();
  EXPECT_THROW(writePngPreview(dir / "e.png", Image{}, Rgb{}), RenderError);
  Image bad(2, 2);
  bad.pixels.pop_back();
  EXPECT_THROW(writePngPreview(dir / "b.png", bad, Rgb{}), RenderError);
  EXPECT_TRUE(filesIn(dir).empty());
}

}  // namespace
}  // namespace voxsurf
