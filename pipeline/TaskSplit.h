#pragma once
// Which frames one task of a farm job renders. A job splits its frames into contiguous chunks,
// either a given number of them (`--chunk I/N`) or a given size (`--frames-per-task K`, the
// "chunk size" of Deadline and OpenCue), and each task renders one chunk. With a job array the
// scheduler supplies the task index and the array's range (`--chunk slurm`); a range that does
// not cover every chunk exactly once would lose frames silently, so it is an error before any
// frame is rendered, naming the array to submit instead.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace voxsurf {

/// A job array as one of its tasks sees it (SLURM_ARRAY_TASK_ID, _MIN, _MAX, _COUNT, _STEP).
struct ArrayTask {
  int id = 0;
  std::optional<int> min, max, count, step;
};

struct TaskSplit {
  std::optional<int> index;  ///< 1-based chunk index; unset: the array's task id
  std::optional<int> count;  ///< number of chunks; unset: from framesPerTask or the array
  int framesPerTask = 0;     ///< > 0: chunks of this many frames (the last may be shorter)
  std::optional<ArrayTask> array;
  std::string what = "--chunk";  ///< the option as given, for messages ("--chunk slurm/4")
};

/// How many tasks `split` makes of `frameCount` frames. Throws InputError when the split
/// contradicts itself (N given with --frames-per-task that makes another count), gives no count
/// at all, or makes more chunks than there are frames (some tasks would have nothing to do).
int taskCount(std::size_t frameCount, const TaskSplit& split);

/// The frames of this task: chunk `index` (or the array's task id) of `taskCount` chunks.
/// Throws InputError, before anything is rendered, when the index is out of range or the array
/// (when given) is not exactly 1..taskCount; the message names the array to submit instead.
std::vector<int> taskFrames(const std::vector<int>& frames, const TaskSplit& split);

/// "--array=1-T" for T tasks.
std::string arrayOption(int tasks);

}  // namespace voxsurf
