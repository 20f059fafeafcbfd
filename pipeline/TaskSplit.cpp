#include "pipeline/TaskSplit.h"

#include <algorithm>
#include <set>

#include "base/Error.h"
#include "pipeline/FrameRange.h"

namespace voxsurf {
namespace {

int ceilDiv(std::size_t n, int k) { return int((n + std::size_t(k) - 1) / std::size_t(k)); }

std::string plural(long long n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

/// Frames [first, last) of chunk `index` (1-based) of `tasks`.
std::vector<int> sliceOf(const std::vector<int>& frames, int index, int tasks, int framesPerTask) {
  if (framesPerTask <= 0) return chunk(frames, index, tasks);
  const std::size_t begin = std::size_t(index - 1) * std::size_t(framesPerTask);
  const std::size_t end = std::min(frames.size(), begin + std::size_t(framesPerTask));
  return std::vector<int>(frames.begin() + std::ptrdiff_t(begin), frames.begin() + std::ptrdiff_t(end));
}

/// "frames 55-70" for chunks first..last (consecutive).
std::string framesOfChunks(const std::vector<int>& frames, int first, int last, int tasks,
                           int framesPerTask) {
  const int a = sliceOf(frames, first, tasks, framesPerTask).front();
  const int b = sliceOf(frames, last, tasks, framesPerTask).back();
  std::string s =
      a == b ? "frame " + std::to_string(a) : "frames " + std::to_string(a) + "-" + std::to_string(b);
  s += first == last ? " (chunk " + std::to_string(first) + ")"
                     : " (chunks " + std::to_string(first) + "-" + std::to_string(last) + ")";
  return s;
}

/// The chunks in 1..tasks that no array task renders, as "frames 55-70 (chunk 4), ...".
std::string lostFrames(const std::vector<int>& frames, const std::set<long long>& ids, int tasks,
                       int framesPerTask) {
  std::vector<std::string> runs;
  int runStart = 0;
  for (int c = 1; c <= tasks + 1; ++c) {
    const bool lost = c <= tasks && ids.count(c) == 0;
    if (lost && runStart == 0) runStart = c;
    if (!lost && runStart != 0) {
      runs.push_back(framesOfChunks(frames, runStart, c - 1, tasks, framesPerTask));
      runStart = 0;
    }
  }
  std::string s;
  for (std::size_t i = 0; i < runs.size() && i < 3; ++i) s += (i ? ", " : "") + runs[i];
  if (runs.size() > 3) s += " and more";
  return s;
}

/// Throws unless the array's task ids are exactly 1..tasks.
void checkArrayCovers(const std::vector<int>& frames, const TaskSplit& split, int tasks) {
  const ArrayTask& a = *split.array;
  if (!a.min || !a.max) return;  // not told the range: only the task's own id can be checked
  const int step = std::max(1, a.step.value_or(1));
  std::set<long long> ids;
  for (long long id = *a.min; id <= *a.max && ids.size() <= std::size_t(tasks) + 1; id += step)
    ids.insert(id);
  const long long arrayCount = a.count.value_or(int(ids.size()));
  std::set<long long> wanted;
  for (int c = 1; c <= tasks; ++c) wanted.insert(c);
  if (ids == wanted && arrayCount == tasks) return;

  std::string range = std::to_string(*a.min) + "-" + std::to_string(*a.max);
  if (step != 1) range += ":" + std::to_string(step);
  std::string msg = split.what + ": the job array " + range + " (" + plural(arrayCount, "task") +
                    ") does not match the " + plural(tasks, "chunk") + " of these " +
                    plural(static_cast<long long>(frames.size()), "frame");
  std::vector<std::string> problems;
  if (*a.min < 1)
    problems.push_back("chunks are 1-based, so task " + std::to_string(*a.min) + " has no chunk");
  if (*a.max > tasks)
    problems.push_back("tasks " + std::to_string(std::max<long long>(tasks + 1, *a.min)) + "-" +
                       std::to_string(*a.max) + " have no chunk");
  const std::string lost = lostFrames(frames, ids, tasks, split.framesPerTask);
  if (!lost.empty()) problems.push_back(lost + " would never be rendered");
  if (problems.empty()) problems.push_back("the array has " + plural(arrayCount, "task"));
  msg += ": ";
  for (std::size_t i = 0; i < problems.size(); ++i) msg += (i ? "; " : "") + problems[i];
  throw InputError(msg + "; submit with " + arrayOption(tasks) + " (voxsurf submit slurm writes the script)");
}

}  // namespace

std::string arrayOption(int tasks) { return "--array=1-" + std::to_string(tasks); }

int taskCount(std::size_t frameCount, const TaskSplit& split) {
  int tasks = 0;
  if (split.framesPerTask > 0) {
    tasks = ceilDiv(frameCount, split.framesPerTask);
    if (split.count && *split.count != tasks)
      throw InputError(split.what + ": " + plural(static_cast<long long>(frameCount), "frame") +
                       " at --frames-per-task " + std::to_string(split.framesPerTask) + " make " +
                       plural(tasks, "task") + ", not " + std::to_string(*split.count) + "; give --chunk I/" +
                       std::to_string(tasks) + ", or --chunk I alone");
  } else if (split.count) {
    tasks = *split.count;
  } else if (split.array && (split.array->count || (split.array->min && split.array->max))) {
    const ArrayTask& a = *split.array;
    tasks = a.count ? *a.count : (*a.max - *a.min) / std::max(1, a.step.value_or(1)) + 1;
  } else if (split.array) {
    throw InputError(
        split.what +
        ": the job array's size is not known (SLURM_ARRAY_TASK_MIN, _MAX and _COUNT are not set); "
        "give --chunk slurm/N or --frames-per-task K");
  } else {
    throw InputError(split.what + ": no chunk count: give --chunk I/N or --frames-per-task K");
  }
  if (tasks < 1)
    throw InputError(split.what + ": the chunk count must be >= 1, got " + std::to_string(tasks));
  if (std::size_t(tasks) > frameCount) {
    std::string msg = split.what + ": " + plural(tasks, "chunk") + " for " +
                      plural(static_cast<long long>(frameCount), "frame") + ": chunks " +
                      std::to_string(frameCount + 1) + "-" + std::to_string(tasks) +
                      " would have nothing to render; ";
    msg += split.array ? "submit with " + arrayOption(int(frameCount)) + " or fewer tasks"
                       : "use at most " + std::to_string(frameCount) + " chunks";
    throw InputError(msg);
  }
  return tasks;
}

std::vector<int> taskFrames(const std::vector<int>& frames, const TaskSplit& split) {
  const int tasks = taskCount(frames.size(), split);
  if (split.array) checkArrayCovers(frames, split, tasks);
  const int index = split.array ? split.array->id : split.index.value_or(0);
  if (index < 1 || index > tasks) {
    std::string msg =
        split.what + ": chunk index " + std::to_string(index) + " is not in 1.." + std::to_string(tasks);
    if (index == 0) msg += " (chunks are 1-based)";
    if (split.array)
      msg += "; the array task id is " + std::to_string(index) + ": submit with " + arrayOption(tasks);
    throw InputError(msg);
  }
  return sliceOf(frames, index, tasks, split.framesPerTask);
}

}  // namespace voxsurf
