// Which frames a farm task renders (pipeline/TaskSplit.h): chunks by count and by size, and job
// arrays that do not cover every chunk exactly once refused with the array to submit instead.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "base/Error.h"
#include "pipeline/FrameRange.h"
#include "pipeline/TaskSplit.h"
#include "support/TestSupport.h"

namespace voxsurf {
namespace {

/// The 24 frames 1, 4, ..., 70 of "1-72x3".
std::vector<int> frames24() { return parseFrameRange("1-72x3"); }

TaskSplit slurmArray(int id, int min, int max, std::optional<int> count = std::nullopt) {
  TaskSplit s;
  s.array = ArrayTask{id, min, max, count ? count : std::optional<int>(max - min + 1), 1};
  s.what = "--chunk slurm";
  return s;
}

std::string errorOf(const std::vector<int>& frames, const TaskSplit& split) {
  try {
    taskFrames(frames, split);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TaskSplit, ArrayOfFourGivesFourBalancedChunks) {
  std::vector<int> all;
  for (int id = 1; id <= 4; ++id) {
    const std::vector<int> f = taskFrames(frames24(), slurmArray(id, 1, 4));
    EXPECT_EQ(f.size(), 6u) << id;
    all.insert(all.end(), f.begin(), f.end());
  }
  EXPECT_EQ(all, frames24());
}

TEST(TaskSplit, FramesPerTaskSizesTheChunksAndTheLastIsShorter) {
  TaskSplit s;
  s.framesPerTask = 10;
  EXPECT_EQ(taskCount(24, s), 3);
  s.index = 3;
  EXPECT_EQ(taskFrames(frames24(), s), (std::vector<int>{61, 64, 67, 70}));
  s.index = 1;
  EXPECT_EQ(taskFrames(frames24(), s).front(), 1);
  EXPECT_EQ(taskFrames(frames24(), s).back(), 28);
}

TEST(TaskSplit, FramesPerTaskWithAnArrayNeedsExactlyItsTaskCount) {
  TaskSplit s = slurmArray(2, 1, 3);
  s.framesPerTask = 10;
  EXPECT_EQ(taskFrames(frames24(), s), parseFrameRange("31-58x3"));
  s = slurmArray(1, 1, 4);
  s.framesPerTask = 10;
  EXPECT_TRUE(test::contains(errorOf(frames24(), s), "tasks 4-4 have no chunk; submit with --array=1-3"))
      << errorOf(frames24(), s);
}

// Regression: --array=1-3 with slurm/4 wrote 18 of 24 frames and exited 0.
TEST(TaskSplit, TooFewTasksNamesTheLostFramesAndTheArrayToSubmit) {
  TaskSplit s = slurmArray(1, 1, 3);
  s.count = 4;
  s.what = "--chunk slurm/4";
  EXPECT_EQ(errorOf(frames24(), s),
            "--chunk slurm/4: the job array 1-3 (3 tasks) does not match the 4 chunks of these 24 frames: "
            "frames 55-70 (chunk 4) would never be rendered; submit with --array=1-4 (voxsurf submit slurm "
            "writes the script)");
}

// Regression: --array=0-3 left chunk 4 unrendered.
TEST(TaskSplit, ZeroBasedArrayIsRefusedByEveryTask) {
  for (int id = 0; id <= 3; ++id) {
    TaskSplit s = slurmArray(id, 0, 3);
    s.count = 4;
    EXPECT_EQ(errorOf(frames24(), s),
              "--chunk slurm: the job array 0-3 (4 tasks) does not match the 4 chunks of these 24 frames: "
              "chunks are 1-based, so task 0 has no chunk; frames 55-70 (chunk 4) would never be rendered; "
              "submit with --array=1-4 (voxsurf submit slurm writes the script)")
        << id;
  }
}

// Regression: --array=1-8 with slurm/4 failed tasks 5-8 with "chunk indices are 1-based".
TEST(TaskSplit, TooManyTasksIsRefusedByEveryTask) {
  for (int id : {1, 8}) {
    TaskSplit s = slurmArray(id, 1, 8);
    s.count = 4;
    EXPECT_TRUE(test::contains(errorOf(frames24(), s), "tasks 5-8 have no chunk; submit with --array=1-4"))
        << errorOf(frames24(), s);
  }
}

TEST(TaskSplit, ChunkCountFromTheArrayWhenNotGiven) {
  const std::vector<int> f = taskFrames(frames24(), slurmArray(3, 1, 3));
  EXPECT_EQ(f, parseFrameRange("49-70x3"));
}

TEST(TaskSplit, SteppedArrayLosesTheSkippedChunks) {
  TaskSplit s = slurmArray(1, 1, 4, 2);
  s.array->step = 2;
  s.count = 4;
  EXPECT_TRUE(test::contains(errorOf(frames24(), s), "the job array 1-4:2 (2 tasks)"))
      << errorOf(frames24(), s);
  EXPECT_TRUE(test::contains(errorOf(frames24(), s), "frames 19-34 (chunk 2), frames 55-70 (chunk 4)"))
      << errorOf(frames24(), s);
}

// Regression: more chunks than frames exited 0 and printed nothing.
TEST(TaskSplit, MoreChunksThanFramesIsAnError) {
  TaskSplit s;
  s.index = 3;
  s.count = 3;
  EXPECT_EQ(errorOf({1, 2}, s),
            "--chunk: 3 chunks for 2 frames: chunks 3-3 would have nothing to render; use at most 2 chunks");
  TaskSplit a = slurmArray(1, 1, 30);
  EXPECT_TRUE(test::contains(errorOf(frames24(), a), "submit with --array=1-24 or fewer tasks"))
      << errorOf(frames24(), a);
}

TEST(TaskSplit, ContradictoryCountAndSizeIsAnError) {
  TaskSplit s;
  s.index = 1;
  s.count = 4;
  s.framesPerTask = 10;
  EXPECT_TRUE(test::contains(errorOf(frames24(), s), "24 frames at --frames-per-task 10 make 3 tasks, not 4"))
      << errorOf(frames24(), s);
}

TEST(TaskSplit, ArrayWithoutItsSizeNeedsACount) {
  TaskSplit s;
  s.array = ArrayTask{1, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
  s.what = "--chunk slurm";
  EXPECT_EQ(errorOf(frames24(), s),
            "--chunk slurm: the job array's size is not known (SLURM_ARRAY_TASK_MIN, _MAX and _COUNT are not "
            "set); give --chunk slurm/N or --frames-per-task K");
}

TEST(TaskSplit, WithoutTheArrayRangeOnlyTheIdIsChecked) {
  TaskSplit s;
  s.array = ArrayTask{5, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
  s.count = 4;
  EXPECT_TRUE(test::contains(errorOf(frames24(), s),
                             "chunk index 5 is not in 1..4; the array task id is 5: submit with --array=1-4"))
      << errorOf(frames24(), s);
  s.array->id = 4;
  EXPECT_EQ(taskFrames(frames24(), s), parseFrameRange("55-70x3"));
}

}  // namespace
}  // namespace voxsurf
