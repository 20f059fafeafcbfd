#pragma once
// Whether a frame's files on disk are the frame the plan would write: every EXR present, readable
// to the last pixel, of the expected size and views, and stamped with the frame's number
// (voxsurf:frame); its preview present when the plan has one. `--resume` skips only complete
// frames and `voxsurf verify` lists the others. Temporaries a killed writer left behind
// ("<file>.tmp-<pid>-<n>", imageio/AtomicFile.h) are found here too.
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/FrameJob.h"

namespace voxsurf {

enum class FrameState {
  Complete,
  Missing,  ///< no file of the frame exists
  Partial,  ///< some files missing, or an EXR that cannot be read (truncated, empty)
  Foreign,  ///< a readable EXR that is not this frame: other size, views or frame number
};

struct FrameCheck {
  FrameState state = FrameState::Missing;
  std::string detail;  ///< the file and what is wrong with it; empty when complete
};

/// Checks `job`'s files against a `width` x `height` render.
FrameCheck checkFrame(const FrameJob& job, int width, int height);

/// "complete", "missing", "partial" or "foreign".
const char* frameStateName(FrameState state);

/// Temporaries of the jobs' files ("<file>.tmp-<pid>-<n>" beside each output and preview) that
/// no live writer of this process owns: what a killed or crashed run left behind.
std::vector<std::filesystem::path> staleTemporaries(const std::vector<FrameJob>& jobs);

}  // namespace voxsurf
