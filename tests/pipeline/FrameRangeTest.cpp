// Frame specs and chunks: results against frame lists written out by hand or by a plain loop,
// chunks against the defining property (in order, they concatenate to the frame list).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "base/Error.h"
#include "pipeline/FrameRange.h"
#include "support/TestSupport.h"

namespace voxsurf {
namespace {

std::string errorOf(std::string_view spec) {
  return test::inputErrorOf([&] { parseFrameRange(spec); });
}

TEST(FrameRange, SingleFrame) { EXPECT_EQ(parseFrameRange("7"), std::vector<int>{7}); }

TEST(FrameRange, SteppedRange) {
  std::vector<int> expected;
  for (int f = 1; f <= 240; f += 2) expected.push_back(f);
  EXPECT_EQ(parseFrameRange("1-240x2"), expected);
  EXPECT_EQ(parseFrameRange("10-20x3"), (std::vector<int>{10, 13, 16, 19}));
  EXPECT_EQ(parseFrameRange("1-10x20"), std::vector<int>{1});
  EXPECT_EQ(parseFrameRange("5-5"), std::vector<int>{5});
}

TEST(FrameRange, ListOfItems) {
  EXPECT_EQ(parseFrameRange("1,5,10-20"),
            (std::vector<int>{1, 5, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20}));
}

TEST(FrameRange, WhitespaceAroundTokens) {
  EXPECT_EQ(parseFrameRange("  1 - 5 x 2 ,\t10 "), (std::vector<int>{1, 3, 5, 10}));
}

TEST(FrameRange, SortedAndDuplicatesRemoved) {
  EXPECT_EQ(parseFrameRange("10-12,1,11,1"), (std::vector<int>{1, 10, 11, 12}));
  EXPECT_EQ(parseFrameRange("5,1-3,2"), (std::vector<int>{1, 2, 3, 5}));
}

TEST(FrameRange, NegativeFrames) {
  EXPECT_EQ(parseFrameRange("-5--3,0"), (std::vector<int>{-5, -4, -3, 0}));
  EXPECT_EQ(parseFrameRange("-3-2x2"), (std::vector<int>{-3, -1, 1}));
}

TEST(FrameRange, BadItemMessageNamesItAndShowsExamples) {
  EXPECT_EQ(errorOf("1-x"), "--frames: '1-x' is not a frame range; use e.g. 1-240x2 or 1,5,10-20");
  EXPECT_EQ(errorOf("1,1-x"),
            "--frames: '1-x' is not a frame range (in '1,1-x'); use e.g. 1-240x2 or 1,5,10-20");
  try {
    parseFrameRange("abc", "frames");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("frames: 'abc'", 0), 0u) << e.what();
  }
}

TEST(FrameRange, MalformedSpecsAreErrors) {
  for (const char* spec :
       {"",    "  ",          "1-x",           "x",      "1,,2",    "1,",        ",1", "1-2-3",
        "1 2", "1-10x",       "7x2",           "1-10y2", "+5",      "1.5",       "1-", "-",
        "1--", "99999999999", "1-99999999999", "1-10x0", "1-10x-2", "1-20000000"})
    EXPECT_THROW(parseFrameRange(spec), InputError) << "'" << spec << "'";
}

TEST(FrameRange, DescendingRangeIsAnErrorThatSaysHowToFixIt) {
  const std::string msg = errorOf("10-1");
  EXPECT_NE(msg.find("counts down"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1-10"), std::string::npos) << msg;
}

TEST(FrameRange, OutOfRangeNumberIsNamed) {
  EXPECT_NE(errorOf("1-3000000000").find("out of range"), std::string::npos);
}

TEST(FrameChunk, ChunksCoverEveryFrameOnceInOrderAndAreBalanced) {
  for (int n = 0; n <= 40; ++n) {
    std::vector<int> frames;
    for (int i = 0; i < n; ++i) frames.push_back(3 * i - 7);
    for (int count = 1; count <= 12; ++count) {
      std::vector<int> joined;
      std::size_t smallest = frames.size() + 1, largest = 0, previous = frames.size() + 1;
      for (int index = 1; index <= count; ++index) {
        const std::vector<int> c = chunk(frames, index, count);
        joined.insert(joined.end(), c.begin(), c.end());
        smallest = std::min(smallest, c.size());
        largest = std::max(largest, c.size());
        EXPECT_LE(c.size(), previous) << "larger chunks come first";
        previous = c.size();
      }
      EXPECT_EQ(joined, frames) << n << " frames in " << count << " chunks";
      EXPECT_LE(largest - smallest, 1u) << n << " frames in " << count << " chunks";
    }
  }
}

TEST(FrameChunk, TenFramesInThreeChunks) {
  const std::vector<int> f = parseFrameRange("1-10");
  EXPECT_EQ(chunk(f, 1, 3), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(chunk(f, 2, 3), (std::vector<int>{5, 6, 7}));
  EXPECT_EQ(chunk(f, 3, 3), (std::vector<int>{8, 9, 10}));
}

TEST(FrameChunk, IndexOutOfRangeIsAnError) {
  const std::vector<int> f = parseFrameRange("1-10");
  EXPECT_THROW(chunk(f, 4, 3), InputError);
  EXPECT_THROW(chunk(f, -1, 3), InputError);
  EXPECT_THROW(chunk(f, 1, 0), InputError);
  try {
    chunk(f, 0, 8);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--array=1-8"), std::string::npos) << e.what();
  }
}

TEST(FrameChunk, ParseChunkSpec) {
  const ChunkSpec c = parseChunk(" 3 / 8 ");
  EXPECT_EQ(c.index, 3);
  EXPECT_EQ(c.count, 8);
  for (const char* spec : {"0/8", "9/8", "3", "3/0", "a/b", "3/8/1", "", "/8", "3/"})
    EXPECT_THROW(parseChunk(spec), InputError) << spec;
}

TEST(FrameChunk, IndexFromEnvironmentIsTakenAsIs) {
  const char* var = "VOXSURF_TEST_CHUNK_INDEX";
  ::unsetenv(var);
  EXPECT_THROW(chunkIndexFromEnv(var), InputError);
  ::setenv(var, "3", 1);
  EXPECT_EQ(chunkIndexFromEnv(var), 3);
  ::setenv(var, " 4\n", 1);
  EXPECT_EQ(chunkIndexFromEnv(var), 4);
  ::setenv(var, "0", 1);
  EXPECT_EQ(chunkIndexFromEnv(var), 0);  // chunk() then rejects it with a hint about --array=1-N
  for (const char* bad : {"", "abc", "3x", "1.5"}) {
    ::setenv(var, bad, 1);
    EXPECT_THROW(chunkIndexFromEnv(var), InputError) << bad;
  }
  ::unsetenv(var);
}

}  // namespace
}  // namespace voxsurf
