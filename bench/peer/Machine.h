#pragma once
// What the machine was doing: CPU model and load average, printed around every timed section.
#include <string>

namespace voxsurf::peer {

/// "model name" of the first CPU in /proc/cpuinfo ("unknown" when unreadable).
std::string cpuModel();
/// The three load averages of /proc/loadavg ("1 min 5 min 15 min").
std::string loadAverage();

}  // namespace voxsurf::peer
