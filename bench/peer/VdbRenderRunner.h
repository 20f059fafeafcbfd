#pragma once
// One vdb_render run (Debian's libopenvdb-tools build) of a fog file without shadows.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "peer/PeerCamera.h"
#include "peer/ProcessRunner.h"

namespace voxsurf::peer {

struct VdbRenderJob {
  std::string binary;  ///< path of vdb_render
  std::filesystem::path vdbFile, outExr;
  int width = 640, height = 480;
  double step = 0.5;                   ///< primary step in voxels
  int threads = 0;                     ///< -cpus
  double absorb = 0.1, scatter = 1.5;  ///< -absorb / -scatter (grey); vdb_render's defaults
  VdbRenderCamera camera;
};

/// vdb_render FILE OUT.exr -res WxH -step S -shadowstep 1e9 -cpus N -translate X,Y,Z
///            -lookat X,Y,Z -up X,Y,Z -absorb A,A,A -scatter S,S,S -v
/// A shadow step of 1e9 voxels puts the first shadow sample (at ceil(t0 / step) * step, t0 > 0)
/// beyond every volume, so no shadow ray is marched: shadows are off. -v makes it report
/// its own read / ray-trace / write times.
std::vector<std::string> vdbRenderArgs(const VdbRenderJob& job);

struct VdbRenderTimes {
  std::optional<double> read, render, write;  ///< seconds, from -v's "...completed in X sec"
};
/// The three phase times vdb_render -v prints (3 significant digits).
VdbRenderTimes parseVdbRenderTimes(const std::string& output);

}  // namespace voxsurf::peer
