#include <Imath/half.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMultiView.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "base/Error.h"
#include "imageio/ExrWriter.h"
#include "imageio/ImageioTestUtil.h"

namespace voxsurf {
namespace {

using test::channelNames;
using test::component;
using test::filesIn;
using test::makeTestImage;
using test::readChannel;
using test::testDir;

constexpr float kInf = std::numeric_limits<float>::infinity();

ExrOptions floatOptions(ExrCompression c = ExrCompression::ZIP) {
  ExrOptions o;
  o.pixelType = ExrPixelType::Float;
  o.compression = c;
  return o;
}

// --- pixel values -------------------------------------------------------------------------

class LosslessCompression : public ::testing::TestWithParam<ExrCompression> {};

TEST_P(LosslessCompression, FloatRgbaAndDepthRoundTripBitExact) {
  const auto path = testDir() / "f.exr";
  const Image image = makeTestImage(5, 3);
  writeExr(path, image, floatOptions(GetParam()));

  Imf::InputFile file(path.c_str());
  EXPECT_EQ(int(file.header().compression()), int(GetParam()));  // both enums list the same order
  EXPECT_EQ(channelNames(file.header()), (std::set<std::string>{"A", "B", "G", "R", "Z"}));
  for (const char* c : {"R", "G", "B", "A", "Z"})
    EXPECT_EQ(file.header().channels().findChannel(c)->type, Imf::FLOAT) << c;
  EXPECT_EQ(readChannel(path, "R"), component(image, &Rgba::r));
  EXPECT_EQ(readChannel(path, "G"), component(image, &Rgba::g));
  EXPECT_EQ(readChannel(path, "B"), component(image, &Rgba::b));
  EXPECT_EQ(readChannel(path, "A"), component(image, &Rgba::a));
  EXPECT_EQ(readChannel(path, "Z"), image.depth);
}

INSTANTIATE_TEST_SUITE_P(ExrWriter, LosslessCompression,
                         ::testing::Values(ExrCompression::None, ExrCompression::RLE, ExrCompression::ZIPS,
                                           ExrCompression::ZIP, ExrCompression::PIZ),
                         [](const auto& p) { return std::string(compressionName(p.param)); });

TEST(ExrWriter, PixelAtXYLandsAtXYWithRowZeroAtTop) {
  const auto path = testDir() / "o.exr";
  Image image(3, 2);
  image.at(2, 0).r = 7.0f;  // top right
  image.at(0, 1).g = 9.0f;  // bottom left
  writeExr(path, image, floatOptions());
  EXPECT_EQ(readChannel(path, "R"), (std::vector<float>{0, 0, 7, 0, 0, 0}));
  EXPECT_EQ(readChannel(path, "G"), (std::vector<float>{0, 0, 0, 9, 0, 0}));
  Imf::InputFile file(path.c_str());
  EXPECT_EQ(file.header().dataWindow(), Imath::Box2i({0, 0}, {2, 1}));
  EXPECT_EQ(file.header().displayWindow(), Imath::Box2i({0, 0}, {2, 1}));
}

TEST(ExrWriter, HalfRgbaRoundsToNearestHalfAndDepthStaysExactFloat) {
  const auto path = testDir() / "h.exr";
  Image image(4, 1);
  image.at(0, 0) = {0.1f, 1.0f / 3.0f, 1000.7f, 0.999f};
  image.at(1, 0) = {65504.0f, -2.5f, 1e-5f, 0.5f};  // max half; exact; subnormal half
  image.at(2, 0) = {65520.0f, -1e6f, 0.0f, 1.0f};   // overflow -> +-inf
  image.at(3, 0) = {3.14159f, 2.0e-8f, 12345.678f, 0.0f};
  image.depth = {1.0f / 3.0f, 123456.789f, kInf, 1e-30f};  // not representable in half
  writeExr(path, image, ExrOptions{});                     // default: Half, ZIP, with depth

  Imf::InputFile file(path.c_str());
  for (const char* c : {"R", "G", "B", "A"})
    EXPECT_EQ(file.header().channels().findChannel(c)->type, Imf::HALF) << c;
  EXPECT_EQ(file.header().channels().findChannel("Z")->type, Imf::FLOAT);
  EXPECT_EQ(file.header().compression(), Imf::ZIP_COMPRESSION);

  const auto r = readChannel(path, "R");
  const auto g = readChannel(path, "G");
  const auto b = readChannel(path, "B");
  const auto a = readChannel(path, "A");
  for (int x = 0; x < 4; ++x) {
    const Rgba& p = image.at(x, 0);
    EXPECT_EQ(r[x], float(Imath::half(p.r))) << x;
    EXPECT_EQ(g[x], float(Imath::half(p.g))) << x;
    EXPECT_EQ(b[x], float(Imath::half(p.b))) << x;
    EXPECT_EQ(a[x], float(Imath::half(p.a))) << x;
  }
  // Independent of Imath: a few values spelled out, and relative error within half's 2^-11.
  EXPECT_EQ(r[0], 0.0999755859375f);
  EXPECT_EQ(r[1], 65504.0f);
  EXPECT_EQ(g[1], -2.5f);
  EXPECT_EQ(r[2], kInf);
  EXPECT_EQ(g[2], -kInf);
  EXPECT_NEAR(b[0], 1000.7f, 1000.7f * 0x1p-11f);
  EXPECT_NEAR(g[0], 1.0f / 3.0f, (1.0f / 3.0f) * 0x1p-11f);
  EXPECT_NE(r[0], 0.1f);  // it really is half

  EXPECT_EQ(readChannel(path, "Z"), image.depth);
}

TEST(ExrWriter, WriteDepthFalseOmitsZ) {
  const auto path = testDir() / "nz.exr";
  Image image = makeTestImage(2, 2);
  image.depth.clear();  // not needed without depth
  ExrOptions o;
  o.writeDepth = false;
  writeExr(path, image, o);
  Imf::InputFile file(path.c_str());
  EXPECT_EQ(channelNames(file.header()), (std::set<std::string>{"A", "B", "G", "R"}));
}

// Measured in this OpenEXR version and documented on ExrOptions::compression.
TEST(ExrWriter, EveryCompressionIsRecordedAndKeepsDepthExactExceptPxr24) {
  const auto dir = testDir();
  Image image = makeTestImage(16, 16);
  image.depth[1] = 1.0f / 3.0f;  // needs all 24 mantissa bits, so PXR24's rounding shows
  for (ExrCompression c :
       {ExrCompression::None, ExrCompression::RLE, ExrCompression::ZIPS, ExrCompression::ZIP,
        ExrCompression::PIZ, ExrCompression::PXR24, ExrCompression::B44, ExrCompression::B44A,
        ExrCompression::DWAA, ExrCompression::DWAB}) {
    const auto path = dir / (std::string(compressionName(c)) + ".exr");
    ExrOptions o;
    o.compression = c;
    writeExr(path, image, o);
    Imf::InputFile file(path.c_str());
    EXPECT_EQ(int(file.header().compression()), int(c)) << compressionName(c);  // enums share order
    if (c != ExrCompression::PXR24) {
      EXPECT_EQ(readChannel(path, "Z"), image.depth) << compressionName(c);
    } else {
      EXPECT_NE(readChannel(path, "Z"), image.depth);
    }
  }
}

// --- multi-view ---------------------------------------------------------------------------

TEST(ExrWriter, SingleViewIsAPlainFileWithoutMultiView) {
  const auto path = testDir() / "one.exr";
  const Image image = makeTestImage(2, 2);
  writeExr(path, ExrFrame{{{"left", &image}}, {}, {}, {}, {}}, floatOptions());
  Imf::InputFile file(path.c_str());
  EXPECT_FALSE(Imf::hasMultiView(file.header()));
  EXPECT_EQ(channelNames(file.header()), (std::set<std::string>{"A", "B", "G", "R", "Z"}));
}

TEST(ExrWriter, TwoViewsShareOnePartDefaultViewUnprefixed) {
  const auto path = testDir() / "stereo.exr";
  const Image left = makeTestImage(4, 3, 0.0f);
  const Image right = makeTestImage(4, 3, 50.0f);
  ExrFrame frame;
  frame.views = {{"left", &left}, {"right", &right}};
  writeExr(path, frame, floatOptions());

  Imf::InputFile file(path.c_str());
  ASSERT_TRUE(Imf::hasMultiView(file.header()));
  EXPECT_EQ(Imf::multiView(file.header()), (Imf::StringVector{"left", "right"}));
  EXPECT_EQ(Imf::defaultViewName(Imf::multiView(file.header())), "left");
  EXPECT_EQ(channelNames(file.header()), (std::set<std::string>{"A", "B", "G", "R", "Z", "right.A", "right.B",
                                                                "right.G", "right.R", "right.Z"}));
  EXPECT_EQ(readChannel(path, "R"), component(left, &Rgba::r));
  EXPECT_EQ(readChannel(path, "A"), component(left, &Rgba::a));
  EXPECT_EQ(readChannel(path, "Z"), left.depth);
  EXPECT_EQ(readChannel(path, "right.R"), component(right, &Rgba::r));
  EXPECT_EQ(readChannel(path, "right.B"), component(right, &Rgba::b));
  EXPECT_EQ(readChannel(path, "right.Z"), right.depth);
  EXPECT_NE(readChannel(path, "R"), readChannel(path, "right.R"));
  // OpenEXR's own view mapping agrees with the layout.
  EXPECT_EQ(Imf::viewFromChannelName("R", Imf::multiView(file.header())), "left");
  EXPECT_EQ(Imf::viewFromChannelName("right.G", Imf::multiView(file.header())), "right");
}

TEST(ExrWriter, ThirdViewIsPrefixedToo) {
  const auto path = testDir() / "three.exr";
  const Image a = makeTestImage(2, 1, 0), b = makeTestImage(2, 1, 1), c = makeTestImage(2, 1, 2);
  ExrFrame frame;
  frame.views = {{"centre", &a}, {"left", &b}, {"right", &c}};
  ExrOptions o = floatOptions();
  o.writeDepth = false;
  writeExr(path, frame, o);
  Imf::InputFile file(path.c_str());
  EXPECT_EQ(Imf::multiView(file.header()), (Imf::StringVector{"centre", "left", "right"}));
  EXPECT_EQ(channelNames(file.header()),
            (std::set<std::string>{"A", "B", "G", "R", "left.A", "left.B", "left.G", "left.R", "right.A",
                                   "right.B", "right.G", "right.R"}));
  EXPECT_EQ(readChannel(path, "left.G"), component(b, &Rgba::g));
}

// --- attributes ---------------------------------------------------------------------------

TEST(ExrWriter, AttributesReadBackThroughOpenExrHeader) {
  const auto path = testDir() / "attr.exr";
  const Image image = makeTestImage(2, 2);
  ExrFrame frame;
  frame.views = {{"", &image}};
  Imath::M44f w2c;
  w2c.translate(Imath::V3f(1.5f, -2.0f, 3.25f));
  w2c[0][1] = 0.125f;
  Imath::M44f w2ndc;
  w2ndc[2][3] = -1.0f;
  w2ndc[3][3] = 0.0f;
  frame.worldToCamera = w2c;
  frame.worldToNDC = w2ndc;
  frame.framesPerSecond = FrameRate::fromDouble(23.976);
  frame.attributes["voxsurf/scene"] = std::string("configs/head.yaml");
  frame.attributes["voxsurf/frame"] = 17;
  frame.attributes["voxsurf/step"] = 0.5f;
  frame.attributes["voxsurf/time"] = 1.0 / 3.0;
  writeExr(path, frame, floatOptions());

  Imf::InputFile file(path.c_str());
  const Imf::Header& h = file.header();
  ASSERT_TRUE(Imf::hasWorldToCamera(h));
  EXPECT_EQ(Imf::worldToCamera(h), w2c);
  ASSERT_TRUE(Imf::hasWorldToNDC(h));
  EXPECT_EQ(Imf::worldToNDC(h), w2ndc);
  ASSERT_TRUE(Imf::hasFramesPerSecond(h));
  EXPECT_EQ(Imf::framesPerSecond(h).n, 24000);
  EXPECT_EQ(Imf::framesPerSecond(h).d, 1001u);
  EXPECT_EQ(h.typedAttribute<Imf::StringAttribute>("voxsurf/scene").value(), "configs/head.yaml");
  EXPECT_EQ(h.typedAttribute<Imf::IntAttribute>("voxsurf/frame").value(), 17);
  EXPECT_EQ(h.typedAttribute<Imf::FloatAttribute>("voxsurf/step").value(), 0.5f);
  EXPECT_EQ(h.typedAttribute<Imf::DoubleAttribute>("voxsurf/time").value(), 1.0 / 3.0);
}

TEST(ExrWriter, NoOptionalAttributesUnlessGiven) {
  const auto path = testDir() / "bare.exr";
  writeExr(path, makeTestImage(1, 1));
  Imf::InputFile file(path.c_str());
  EXPECT_FALSE(Imf::hasWorldToCamera(file.header()));
  EXPECT_FALSE(Imf::hasWorldToNDC(file.header()));
  EXPECT_FALSE(Imf::hasFramesPerSecond(file.header()));
}

TEST(ExrWriter, FrameRateFromDoubleIsExact) {
  EXPECT_EQ(FrameRate::fromDouble(24.0), (FrameRate{24, 1}));
  EXPECT_EQ(FrameRate::fromDouble(29.97), (FrameRate{30000, 1001}));
  EXPECT_EQ(FrameRate::fromDouble(25.0), (FrameRate{25, 1}));
}

// --- compression names --------------------------------------------------------------------

TEST(ExrWriter, CompressionNamesParseCaseInsensitivelyAndRoundTrip) {
  EXPECT_EQ(parseCompression("none"), ExrCompression::None);
  EXPECT_EQ(parseCompression("RLE"), ExrCompression::RLE);
  EXPECT_EQ(parseCompression("zips"), ExrCompression::ZIPS);
  EXPECT_EQ(parseCompression("Zip"), ExrCompression::ZIP);
  EXPECT_EQ(parseCompression("piz"), ExrCompression::PIZ);
  EXPECT_EQ(parseCompression("PXR24"), ExrCompression::PXR24);
  EXPECT_EQ(parseCompression("b44"), ExrCompression::B44);
  EXPECT_EQ(parseCompression("b44a"), ExrCompression::B44A);
  EXPECT_EQ(parseCompression("dwaa"), ExrCompression::DWAA);
  EXPECT_EQ(parseCompression("DWAB"), ExrCompression::DWAB);
  for (int i = 0; i <= int(ExrCompression::DWAB); ++i) {
    const auto c = ExrCompression(i);
    EXPECT_EQ(parseCompression(compressionName(c)), c);
  }
  EXPECT_EQ(ExrOptions{}.compression, ExrCompression::ZIP);
  EXPECT_EQ(ExrOptions{}.pixelType, ExrPixelType::Half);
  EXPECT_TRUE(ExrOptions{}.writeDepth);
}

TEST(ExrWriter, UnknownCompressionNameListsValidNames) {
  try {
    parseCompression("zipp");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "unknown EXR compression 'zipp'; valid names are: none, rle, zips, zip, piz, pxr24, b44, b44a, "
              "dwaa, dwab");
  }
  EXPECT_THROW(parseCompression(""), InputError);
  EXPECT_THROW(parseCompression("zip "), InputError);
}

// --- atomic output and errors -------------------------------------------------------------

TEST(ExrWriter, WriteLeavesOnlyTheTargetAndCreatesParents) {
  const auto dir = testDir();
  const auto path = dir / "a" / "b" / "frame.0001.exr";
  writeExr(path, makeTestImage(3, 3));
  EXPECT_EQ(filesIn(dir / "a" / "b"), (std::set<std::string>{"frame.0001.exr"}));
  Imf::InputFile file(path.c_str());  // complete, readable
  EXPECT_EQ(file.header().dataWindow().max, Imath::V2i(2, 2));
}

TEST(ExrWriter, OverwritesAnExistingFile) {
  const auto path = testDir() / "f.exr";
  writeExr(path, makeTestImage(3, 3, 0.0f), floatOptions());
  const Image second = makeTestImage(2, 1, 9.0f);
  writeExr(path, second, floatOptions());
  EXPECT_EQ(readChannel(path, "R"), component(second, &Rgba::r));
  EXPECT_EQ(filesIn(path.parent_path()), (std::set<std::string>{"f.exr"}));
}

TEST(ExrWriter, PathUnderARegularFileThrowsRenderErrorAndLeavesNothing) {
  const auto dir = testDir();
  std::ofstream(dir / "blocker") << "not a directory";
  const auto path = dir / "blocker" / "sub" / "f.exr";
  try {
    writeExr(path, makeTestImage(2, 2));
    FAIL() << "no exception";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(filesIn(dir), (std::set<std::string>{"blocker"}));
}

TEST(ExrWriter, TargetThatIsADirectoryFailsAfterWritingAndRemovesTheTemporary) {
  const auto dir = testDir();
  std::filesystem::create_directories(dir / "f.exr" / "keep");
  EXPECT_THROW(writeExr(dir / "f.exr", makeTestImage(2, 2)), RenderError);
  EXPECT_EQ(filesIn(dir), (std::set<std::string>{"f.exr"}));
  EXPECT_TRUE(std::filesystem::is_directory(dir / "f.exr" / "keep"));
}

TEST(ExrWriter, InvalidFramesThrowRenderErrorBeforeTouchingTheDisk) {
  const auto dir = testDir();
  const auto path = dir / "sub" / "bad.exr";
  const Image a = makeTestImage(2, 2), b = makeTestImage(3, 2);
  const Image empty;
  const auto expectRejected = [&](const ExrFrame& frame, const std::string& fragment) {
    try {
      writeExr(path, frame, floatOptions());
      ADD_FAILURE() << "no exception for " << fragment;
    } catch (const RenderError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path.string()), std::string::npos) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  };
  expectRejected(ExrFrame{}, "no views");
  expectRejected(ExrFrame{{{"left", &a}, {"right", &b}}, {}, {}, {}, {}}, "differs in size");
  expectRejected(ExrFrame{{{"left", &a}, {"left", &a}}, {}, {}, {}, {}}, "used twice");
  expectRejected(ExrFrame{{{"left", &a}, {"r.ight", &a}}, {}, {}, {}, {}}, "must not contain '.'");
  expectRejected(ExrFrame{{{"left", &a}, {"", &a}}, {}, {}, {}, {}}, "empty name");
  expectRejected(ExrFrame{{{"left", nullptr}}, {}, {}, {}, {}}, "no image");
  expectRejected(ExrFrame{{{"", &empty}}, {}, {}, {}, {}}, "is empty");
  ExrFrame clash{{{"", &a}}, {}, {}, {}, {}};
  clash.attributes["compression"] = 3;
  expectRejected(clash, "clashes");
  ExrFrame reserved{{{"", &a}}, {}, {}, {}, {}};
  reserved.attributes["worldToCamera"] = std::string("identity");  // standard name, wrong type
  expectRejected(reserved, "clashes");
  ExrFrame zeroFps{{{"", &a}}, {}, {}, FrameRate{24, 0}, {}};
  expectRejected(zeroFps, "denominator 0");
  Image shortDepth = makeTestImage(2, 2);
  shortDepth.depth.pop_back();
  expectRejected(ExrFrame{{{"", &shortDepth}}, {}, {}, {}, {}}, "depth count");
  EXPECT_FALSE(std::filesystem::exists(dir / "sub"));
}

}  // namespace
}  // namespace voxsurf
