#include <Imath/half.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMultiView.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "base/Error.h"
#include "imageio/ExrReader.h"
#include "imageio/ExrWriter.h"
#include "imageio/ImageioTestUtil.h"

namespace voxsurf {
namespace {

using test::component;
using test::makeTestImage;
using test::testDir;

constexpr float kInf = std::numeric_limits<float>::infinity();

/// Writes an EXR with OpenEXR directly (not through writeExr): float channels named
/// `<prefix>R` ... from the values of `image`, `channels` selecting which exist.
struct RawChannel {
  std::string name;
  std::vector<float> values;
  Imf::PixelType type = Imf::FLOAT;
};

void writeRaw(const std::filesystem::path& path, Imath::Box2i dataWindow,
              const std::vector<RawChannel>& channels, const Imf::StringVector& views = {},
              const std::vector<std::pair<std::string, std::string>>& strings = {}) {
  Imf::Header header(dataWindow, dataWindow);
  if (!views.empty()) Imf::addMultiView(header, views);
  for (const auto& [name, value] : strings) header.insert(name, Imf::StringAttribute(value));
  header.insert("someInt", Imf::IntAttribute(5));
  const int w = dataWindow.max.x - dataWindow.min.x + 1;
  std::vector<std::vector<Imath::half>> halves;
  Imf::FrameBuffer buffer;
  for (const RawChannel& c : channels) {
    header.channels().insert(c.name, Imf::Channel(c.type));
    if (c.type == Imf::HALF) {
      auto& h = halves.emplace_back(c.values.begin(), c.values.end());
      buffer.insert(c.name, Imf::Slice::Make(Imf::HALF, h.data(), dataWindow, sizeof(Imath::half),
                                             sizeof(Imath::half) * w));
    } else {
      buffer.insert(c.name, Imf::Slice::Make(Imf::FLOAT, c.values.data(), dataWindow, sizeof(float),
                                             sizeof(float) * w));
    }
  }
  Imf::OutputFile out(path.c_str(), header);
  out.setFrameBuffer(buffer);
  out.writePixels(dataWindow.max.y - dataWindow.min.y + 1);
}

std::vector<RawChannel> rgbaz(const Image& image, const std::string& prefix = "", bool depth = true) {
  std::vector<RawChannel> out{{prefix + "R", component(image, &Rgba::r)},
                              {prefix + "G", component(image, &Rgba::g)},
                              {prefix + "B", component(image, &Rgba::b)},
                              {prefix + "A", component(image, &Rgba::a)}};
  if (depth) out.push_back({prefix + "Z", image.depth});
  return out;
}

const Imath::Box2i kWindow3x2({0, 0}, {2, 1});

TEST(ExrReader, ReadsPlainFloatFileExactly) {
  const auto path = testDir() / "plain.exr";
  const Image image = makeTestImage(3, 2);
  writeRaw(path, kWindow3x2, rgbaz(image));
  const ExrReadResult r = readExr(path);
  EXPECT_EQ(r.image.width, 3);
  EXPECT_EQ(r.image.height, 2);
  EXPECT_EQ(r.image.pixels, image.pixels);
  EXPECT_EQ(r.image.depth, image.depth);
  EXPECT_EQ(r.image.depthAt(2, 0), kInf);
  EXPECT_TRUE(r.hasDepth);
  EXPECT_EQ(r.view, "");
  EXPECT_TRUE(r.views.empty());
}

TEST(ExrReader, MissingZLeavesDepthInfinite) {
  const auto path = testDir() / "noz.exr";
  const Image image = makeTestImage(3, 2);
  writeRaw(path, kWindow3x2, rgbaz(image, "", false));
  const ExrReadResult r = readExr(path);
  EXPECT_FALSE(r.hasDepth);
  EXPECT_EQ(r.image.pixels, image.pixels);
  EXPECT_EQ(r.image.depth, std::vector<float>(6, kInf));
}

TEST(ExrReader, HalfChannelsWidenToFloat) {
  const auto path = testDir() / "half.exr";
  auto channels = rgbaz(makeTestImage(3, 2), "", false);
  for (RawChannel& c : channels) c.type = Imf::HALF;
  channels[0].values = {0.1f, 0.5f, 65504.0f, -3.0f, 1e-5f, 2.0f};
  writeRaw(path, kWindow3x2, channels);
  const ExrReadResult r = readExr(path);
  EXPECT_EQ(r.image.at(0, 0).r, 0.0999755859375f);
  EXPECT_EQ(r.image.at(1, 0).r, 0.5f);
  EXPECT_EQ(r.image.at(2, 0).r, 65504.0f);
  EXPECT_EQ(r.image.at(0, 1).r, -3.0f);
  EXPECT_EQ(r.image.at(1, 1).r, float(Imath::half(1e-5f)));
}

TEST(ExrReader, DataWindowOffsetIsDropped) {
  const auto path = testDir() / "offset.exr";
  const Image image = makeTestImage(3, 2);
  writeRaw(path, Imath::Box2i({5, 7}, {7, 8}), rgbaz(image));
  const ExrReadResult r = readExr(path);
  EXPECT_EQ(r.image.width, 3);
  EXPECT_EQ(r.image.height, 2);
  EXPECT_EQ(r.image.pixels, image.pixels);
  EXPECT_EQ(r.image.depth, image.depth);
}

TEST(ExrReader, MultiViewSelectsViewsByNameDefaultFirst) {
  const auto path = testDir() / "stereo.exr";
  const Image left = makeTestImage(3, 2, 0.0f), right = makeTestImage(3, 2, 10.0f);
  auto channels = rgbaz(left);
  auto rightChannels = rgbaz(right, "right.", false);  // right has no Z
  channels.insert(channels.end(), rightChannels.begin(), rightChannels.end());
  writeRaw(path, kWindow3x2, channels, {"left", "right"});

  const ExrReadResult def = readExr(path);
  EXPECT_EQ(def.view, "left");
  EXPECT_EQ(def.views, (std::vector<std::string>{"left", "right"}));
  EXPECT_EQ(def.image.pixels, left.pixels);
  EXPECT_TRUE(def.hasDepth);
  EXPECT_EQ(readExr(path, "left").image.pixels, left.pixels);

  const ExrReadResult r = readExr(path, "right");
  EXPECT_EQ(r.view, "right");
  EXPECT_EQ(r.image.pixels, right.pixels);
  EXPECT_FALSE(r.hasDepth);  // "Z" belongs to left, not to right
}

TEST(ExrReader, MissingViewListsTheViewsThatExist) {
  const auto path = testDir() / "stereo.exr";
  const Image image = makeTestImage(3, 2);
  auto channels = rgbaz(image);
  auto right = rgbaz(image, "right.");
  channels.insert(channels.end(), right.begin(), right.end());
  writeRaw(path, kWindow3x2, channels, {"left", "right"});
  try {
    readExr(path, "centre");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find("has no view 'centre'; its views are: 'left', 'right'"), std::string::npos) << what;
  }
}

TEST(ExrReader, PlainFileHasNoNamedViews) {
  const auto path = testDir() / "plain.exr";
  writeRaw(path, kWindow3x2, rgbaz(makeTestImage(3, 2)));
  try {
    readExr(path, "left");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("its views are: (none)"), std::string::npos) << e.what();
  }
}

TEST(ExrReader, MissingColourChannelIsAnInputError) {
  const auto path = testDir() / "noalpha.exr";
  auto channels = rgbaz(makeTestImage(3, 2));
  channels.erase(channels.begin() + 3);  // A
  writeRaw(path, kWindow3x2, channels);
  try {
    readExr(path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no channel 'A'"), std::string::npos) << e.what();
  }
}

TEST(ExrReader, MissingOrCorruptFileIsAnInputErrorNamingIt) {
  const auto dir = testDir();
  const auto missing = dir / "missing.exr";
  try {
    readExr(missing);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  const auto garbage = dir / "garbage.exr";
  std::ofstream(garbage) << "this is not an OpenEXR file";
  try {
    readExr(garbage);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(garbage.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(readExr(dir), InputError);  // a directory
}

TEST(ExrReader, ReturnsStringAttributesOnly) {
  const auto path = testDir() / "attrs.exr";
  writeRaw(path, kWindow3x2, rgbaz(makeTestImage(3, 2)), {},
           {{"owner", "voxsurf tests"}, {"voxsurf/scene", "a.yaml"}});
  const ExrReadResult r = readExr(path);
  EXPECT_EQ(r.stringAttributes,
            (std::map<std::string, std::string>{{"owner", "voxsurf tests"}, {"voxsurf/scene", "a.yaml"}}));
}

TEST(ExrReader, RoundTripsEveryViewOfWriteExr) {
  const auto path = testDir() / "rt.exr";
  const Image left = makeTestImage(4, 3, 0.0f), right = makeTestImage(4, 3, 7.0f);
  ExrFrame frame;
  frame.views = {{"left", &left}, {"right", &right}};
  frame.attributes["note"] = std::string("hello");
  frame.attributes["n"] = 3;
  ExrOptions options;
  options.pixelType = ExrPixelType::Float;
  writeExr(path, frame, options);
  const ExrReadResult l = readExr(path, "left");
  const ExrReadResult r = readExr(path, "right");
  EXPECT_EQ(l.image.pixels, left.pixels);
  EXPECT_EQ(l.image.depth, left.depth);
  EXPECT_EQ(r.image.pixels, right.pixels);
  EXPECT_EQ(r.image.depth, right.depth);
  EXPECT_TRUE(r.hasDepth);
  EXPECT_EQ(l.stringAttributes, (std::map<std::string, std::string>{{"note", "hello"}}));
}

}  // namespace
}  // namespace voxsurf
