#pragma once
// "Model only what a scene needs": from a scene and the requested frames, exactly which volume
// time steps, mesh files and index builds the frames need, and what that costs in memory.
// `voxsurf info` prints it; the frame graph executes it and loads nothing else.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/FrameJob.h"
#include "pipeline/FrameRange.h"
#include "pipeline/TaskSplit.h"
#include "pipeline/TimeMapping.h"
#include "scene/Scene.h"

namespace voxsurf {

struct StepFile {
  std::filesystem::path file;
  double time = 0;  ///< scene time, seconds
  int number = 0;   ///< number in the file name (sequences) or position in the collection
};

struct PlanOptions {
  std::optional<std::string> frames;                   ///< --frames, overrides animation.frames
  std::optional<TaskSplit> chunk;                      ///< --chunk, --frames-per-task (one farm task)
  std::optional<std::filesystem::path> outputPattern;  ///< --out
};

struct AnimationPlan {
  std::size_t allFrames = 0;  ///< frames of the whole job, before --chunk took this task's share
  std::vector<FrameJob> jobs;
  std::vector<StepFile> steps;                   ///< every step of the volume sequence (index = step)
  std::vector<int> neededSteps;                  ///< distinct steps the jobs use, ascending
  std::vector<std::filesystem::path> meshFiles;  ///< mesh sequence files the jobs use
  int meshStates = 0;            ///< distinct surface states (index builds if the lattice is fixed)
  std::size_t bytesPerStep = 0;  ///< estimate (from file sizes)
  int residentSteps = 2;
  double fps = 24;
  bool stereo = false;
  /// False for a still image (frame 1 of a scene with nothing that changes): its default output
  /// out/<stem>.exr gets no frame number. Stills and animations take the same route otherwise.
  bool animated = false;
};

/// Throws InputError (bad frame spec, empty sequence, missing .pvd entries, bad output pattern).
AnimationPlan makePlan(const Scene& scene, const PlanOptions& options);

/// Human-readable plan for `voxsurf info`.
std::string describePlan(const Scene& scene, const AnimationPlan& plan);

}  // namespace voxsurf
