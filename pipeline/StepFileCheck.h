#pragma once
// Early failure for long animations: before the first frame, every volume step file the plan
// needs (sequence files, .pvd entries) and every mesh-sequence file it uses must exist and open
// with the header its format starts with. Otherwise a missing or corrupt step would be found only
// at the frame that needs it, hours into a job, after the earlier frames were written. Only
// headers are read (the leading bytes), so the check costs a file open per step.
#include <cstddef>

#include "pipeline/AnimationPlan.h"

namespace voxsurf {

/// "volume.file", "volume.sequence" or "volume.pvd".
const char* volumeKey(AnimatedVolumeDesc::Source source);

/// Throws InputError at the scene key (file:line:col) naming the time step, the file and what is
/// wrong with it. Returns the number of files checked.
std::size_t checkStepFiles(const Scene& scene, const AnimationPlan& plan);

}  // namespace voxsurf
