// The legend and labels drawn over PNG previews with Cairo, the camera-path plot and the
// contact sheet: exact colours where the pixels are written directly (the colour bar, the
// thumbnails), text where it must be, and nothing drawn outside.
#include <gtest/gtest.h>

#include "base/Error.h"
#include "imageio/ContactSheet.h"
#include "imageio/PathPlot.h"
#include "imageio/PngWriter.h"
#include "imageio/PreviewOverlay.h"
#include "support/TestSupport.h"

namespace voxsurf {
namespace {

using Px = std::array<std::uint8_t, 3>;

ColorBar blackToWhite() {
  ColorBar bar;
  bar.colors = {{0, 0, 0}, {255, 255, 255}};
  bar.lo = 0;
  bar.hi = 2;
  bar.title = "density";
  bar.units = "kg/m3";
  bar.ticks = 3;
  return bar;
}

/// Pixels that differ from `fill` inside [x0, x1) x [y0, y1).
int changedPixels(const Rgb8Image& p, int x0, int y0, int x1, int y1, Px fill) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += p.at(x, y) != fill;
  return n;
}

TEST(PreviewOverlay, ColourBarHoldsTheBarColoursBottomToTop) {
  const Px grey{60, 90, 120};
  Rgb8Image p(400, 240, grey);
  PreviewOverlay o;
  o.colorBar = blackToWhite();
  drawPreviewOverlay(p, o);
  const BarRect r = barRect(p.width, p.height);
  ASSERT_LT(r.x0, r.x1);
  ASSERT_LT(r.y0, r.y1);
  const int h = r.y1 - r.y0;
  for (int y = r.y0; y < r.y1; ++y) {
    const double u = 1.0 - (double(y - r.y0) + 0.5) / double(h);  // the row's centre
    const auto expected = std::uint8_t(std::lround(255 * u));
    EXPECT_EQ(p.at(r.x0, y), (Px{expected, expected, expected})) << "row " << y;
    EXPECT_EQ(p.at(r.x1 - 1, y), (Px{expected, expected, expected})) << "row " << y;
  }
  // Labels and title left of and above the bar; the left half of the picture untouched.
  EXPECT_GT(changedPixels(p, 0, 0, r.x0, p.height, grey), 200);
  EXPECT_EQ(changedPixels(p, 0, 0, p.width / 2, p.height, grey), 0);
}

TEST(PreviewOverlay, BurnInLinesGoTopLeftOnly) {
  const Px black{0, 0, 0};
  Rgb8Image p(320, 180, black);
  PreviewOverlay o;
  o.lines = {"frame 12", "t = 0.5 s"};
  drawPreviewOverlay(p, o);
  EXPECT_GT(changedPixels(p, 0, 0, 100, 40, black), 50);            // white text
  EXPECT_EQ(changedPixels(p, 0, 60, p.width, p.height, black), 0);  // below the two lines
  EXPECT_EQ(changedPixels(p, 160, 0, p.width, p.height, black), 0);
}

TEST(PreviewOverlay, EmptyOverlayWritesTheSamePreview) {
  Image image(8, 4);
  for (auto& px : image.pixels) px = Rgba{0.2f, 0.4f, 0.6f, 1.0f};
  const auto dir = test::testDir();
  writePngPreview(dir / "plain.png", image, Rgb{});
  writePngPreview(dir / "empty.png", image, Rgb{}, PreviewOverlay{});
  EXPECT_EQ(test::readFile(dir / "plain.png"), test::readFile(dir / "empty.png"));
  PreviewOverlay o;
  o.lines = {"x"};
  writePngPreview(dir / "text.png", image, Rgb{}, o);
  EXPECT_NE(test::readFile(dir / "plain.png"), test::readFile(dir / "text.png"));
}

TEST(PreviewOverlay, TickLabels) {
  EXPECT_EQ(tickLabel(0.25), "0.25");
  EXPECT_EQ(tickLabel(1e-17), "0");
  EXPECT_EQ(tickLabel(-1e-13), "0");
  EXPECT_EQ(tickLabel(1234.4), "1234");
  EXPECT_EQ(tickLabel(12345), "1.234e+04");
}

TEST(PathPlot, TwoPanelsWithThePathDrawnInBoth) {
  PathPlotInput in;
  in.title = "test";
  in.boxes = {{Box3{{0, 0, 0}, {1, 1, 1}}, true}};
  for (int f = 1; f <= 10; ++f) {
    in.frames.push_back(f);
    in.positions.push_back({-1.0 + 0.3 * f, -1, 0.5});
    in.lookAts.push_back({0.5, 0.5, 0.5});
  }
  in.labelEvery = 3;
  const Rgb8Image p = drawPathPlot(in, 300, 200);
  EXPECT_EQ(p.width, 600);
  EXPECT_EQ(p.height, 254);
  const Px white{255, 255, 255};
  // Both panels hold drawings (path, box, labels) apart from their frame.
  EXPECT_GT(changedPixels(p, 5, 60, 295, 250, white), 500);
  EXPECT_GT(changedPixels(p, 305, 60, 595, 250, white), 500);
}

TEST(ContactSheet, ThumbnailsAreCopiedExactlyInRowOrder) {
  std::vector<Thumbnail> t;
  for (int i = 0; i < 5; ++i) t.push_back({Rgb8Image(20, 10, {std::uint8_t(40 * i), 7, 9}), "frame"});
  const Rgb8Image sheet = makeContactSheet(t, 3, "sheet");
  // gap 6, label strip 16, title 28: cell i at x = 6 + (i % 3) * 26, y = 28 + (i / 3) * 32 + 16.
  for (int i = 0; i < 5; ++i) {
    const int x = 6 + (i % 3) * 26, y = 28 + (i / 3) * 32 + 16;
    EXPECT_EQ(sheet.at(x, y), (Px{std::uint8_t(40 * i), 7, 9})) << i;
    EXPECT_EQ(sheet.at(x + 19, y + 9), (Px{std::uint8_t(40 * i), 7, 9})) << i;
  }
  EXPECT_THROW(makeContactSheet({}, 3, "none"), RenderError);
}

}  // namespace
}  // namespace voxsurf
