// File patterns: frame numbers against snprintf (the printf rules the patterns promise), views
// and sequences against files the test creates.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "base/Error.h"
#include "pipeline/FramePattern.h"
#include "support/TestSupport.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;

std::string printfFrame(const char* format, int frame) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, frame);
  return buf;
}

TEST(FramePattern, HashRunIsZeroPaddedToItsLength) {
  EXPECT_EQ(expandPattern("frame_####.exr", 7), "frame_0007.exr");
  EXPECT_EQ(expandPattern("f#.png", 7), "f7.png");
  EXPECT_EQ(expandPattern("####", 12345), "12345");
}

TEST(FramePattern, PaddingFollowsPrintfIncludingNegativeFrames) {
  for (int frame : {-123456, -1234, -999, -5, -1, 0, 1, 9, 10, 999, 1000, 99999, 123456}) {
    EXPECT_EQ(expandPattern("####", frame), printfFrame("%04d", frame)) << frame;
    EXPECT_EQ(expandPattern("#", frame), printfFrame("%01d", frame)) << frame;
    EXPECT_EQ(expandPattern("%04d", frame), printfFrame("%04d", frame)) << frame;
    EXPECT_EQ(expandPattern("%06d", frame), printfFrame("%06d", frame)) << frame;
    EXPECT_EQ(expandPattern("%d", frame), printfFrame("%d", frame)) << frame;
  }
  EXPECT_EQ(expandPattern("####", -1), "-001");
  EXPECT_EQ(expandPattern("%d", -2147483647 - 1), "-2147483648");
}

TEST(FramePattern, EveryFramePlaceholderGetsTheFrame) {
  EXPECT_EQ(expandPattern("shot_##/img_%03d.exr", 4), "shot_04/img_004.exr");
}

TEST(FramePattern, StereoViews) {
  EXPECT_EQ(expandPattern("img_%V_%04d_%v.png", 7, "left"), "img_left_0007_l.png");
  EXPECT_EQ(expandPattern("img_%V_%04d_%v.png", 7, "right"), "img_right_0007_r.png");
  EXPECT_THROW(expandPattern("img_%V_####.png", 7), InputError);
  EXPECT_THROW(expandPattern("img_%v_####.png", 7, ""), InputError);
}

TEST(FramePattern, LiteralPercent) {
  EXPECT_EQ(expandPattern("100%%_####", 7), "100%_0007");
  EXPECT_EQ(expandPattern("%%d", 7), "%d");
  EXPECT_FALSE(hasFramePlaceholder("%%d"));
}

TEST(FramePattern, MalformedPlaceholdersAreErrors) {
  const std::vector<std::string> bad{"%s",   "a%4d", "end%",  "%05",
                                     "%0d5", "%x",   "%099d", std::string(33, '#')};
  for (const std::string& p : bad) EXPECT_THROW(expandPattern(p, 1), InputError) << p;
}

TEST(FramePattern, Placeholders) {
  EXPECT_TRUE(hasFramePlaceholder("#"));
  EXPECT_TRUE(hasFramePlaceholder("a_%d"));
  EXPECT_TRUE(hasFramePlaceholder("a_%03d.exr"));
  EXPECT_FALSE(hasFramePlaceholder("out.exr"));
  EXPECT_FALSE(hasFramePlaceholder("out_%V.exr"));
  EXPECT_FALSE(hasFramePlaceholder("bad%s"));
  EXPECT_TRUE(hasViewPlaceholder("out_%V.exr"));
  EXPECT_TRUE(hasViewPlaceholder("out_%v.exr"));
  EXPECT_FALSE(hasViewPlaceholder("out_%%V.exr"));
  EXPECT_FALSE(hasViewPlaceholder("out_####.exr"));
}

TEST(FramePattern, OutputPatternValidation) {
  EXPECT_NO_THROW(validateOutputPattern("out.exr", 1, false));
  EXPECT_NO_THROW(validateOutputPattern("out_####.exr", 240, false));
  EXPECT_NO_THROW(validateOutputPattern("out_####_%V.exr", 240, true));
  EXPECT_NO_THROW(validateOutputPattern("out_%v.exr", 1, true));
  try {
    validateOutputPattern("out.exr", 240, false, "--output");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--output: 'out.exr' has no frame placeholder"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(validateOutputPattern("out_####.exr", 2, true), InputError);
  EXPECT_THROW(validateOutputPattern("out_####_%V.exr", 2, false), InputError);
  try {
    validateOutputPattern("out_####_%V.exr", 2, false, "--out", "stereo.layout is multiview");
    ADD_FAILURE() << "a view placeholder without separate views";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("but stereo.layout is multiview"), std::string::npos) << e.what();
  }
  EXPECT_THROW(validateOutputPattern("out_%q.exr", 1, false), InputError);
}

class FindSequence : public ::testing::Test {
 protected:
  void SetUp() override { dir = test::testDir(); }
  void touch(const std::string& name) { std::ofstream(dir / name) << "x"; }
  fs::path dir;
};

TEST_F(FindSequence, ListsExactlyTheFilesThePatternExpandsTo) {
  for (const char* f : {"density_0002.vdb", "density_0010.vdb", "density_0001.vdb", "density_12345.vdb",
                        "density_-001.vdb", "density_007.vdb", "density_00007.vdb", "density_0003.vdb.bak",
                        "density_5.vdb", "other_0004.vdb", "density_abcd.vdb"})
    touch(f);
  fs::create_directories(dir / "density_0004.vdb");  // a directory is not a step
  const auto found = findSequence(dir / "density_####.vdb");
  const std::vector<std::pair<int, fs::path>> expected{{-1, dir / "density_-001.vdb"},
                                                       {1, dir / "density_0001.vdb"},
                                                       {2, dir / "density_0002.vdb"},
                                                       {10, dir / "density_0010.vdb"},
                                                       {12345, dir / "density_12345.vdb"}};
  EXPECT_EQ(found, expected);
  const auto unpadded = findSequence(dir / "density_%d.vdb");
  const std::vector<std::pair<int, fs::path>> expectedUnpadded{{5, dir / "density_5.vdb"},
                                                               {12345, dir / "density_12345.vdb"}};
  EXPECT_EQ(unpadded, expectedUnpadded);
  EXPECT_EQ(findSequence(dir / "density_%04d.vdb"), expected);
}

TEST_F(FindSequence, RegexCharactersInNamesAreLiteral) {
  touch("a+b(1)[x]_0003.vtk");
  touch("aab(1)[x]_0004.vtk");
  const auto found = findSequence(dir / "a+b(1)[x]_####.vtk");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].first, 3);
}

TEST_F(FindSequence, DigitsAfterThePlaceholder) {
  touch("v00125.vdb");
  const auto found = findSequence(dir / "v####5.vdb");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].first, 12);
}

TEST_F(FindSequence, ViewPlaceholderIsFilledIn) {
  touch("eye_left_0001.vdb");
  touch("eye_right_0001.vdb");
  const auto found = findSequence(dir / "eye_%V_####.vdb", "right");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].second, dir / "eye_right_0001.vdb");
}

TEST_F(FindSequence, EmptyWhenNothingMatches) { EXPECT_TRUE(findSequence(dir / "none_####.vdb").empty()); }

TEST_F(FindSequence, Errors) {
  EXPECT_THROW(findSequence(dir / "density.vdb"), InputError);
  EXPECT_THROW(findSequence(dir / "missing" / "density_####.vdb"), InputError);
  EXPECT_THROW(findSequence(dir / "run_##" / "density_####.vdb"), InputError);
}

}  // namespace
}  // namespace voxsurf
