#include "peer/VdbRenderRunner.h"

#include <cstdio>
#include <sstream>
#include "base/FormatNumber.h"

namespace voxsurf::peer {

namespace {
std::string num(double v) { return formatNumber(v); }  // reads back exactly
}  // namespace

std::vector<std::string> vdbRenderArgs(const VdbRenderJob& j) {
  return {j.binary,
          j.vdbFile.string(),
          j.outExr.string(),
          "-res",
          std::to_string(j.width) + "x" + std::to_string(j.height),
          "-step",
          num(j.step),
          "-shadowstep",
          "1e9",
          "-cpus",
          std::to_string(j.threads),
          "-translate",
          VdbRenderCamera::arg(j.camera.translate),
          "-lookat",
          VdbRenderCamera::arg(j.camera.lookAt),
          "-up",
          VdbRenderCamera::arg(j.camera.up),
          "-absorb",
          num(j.absorb) + "," + num(j.absorb) + "," + num(j.absorb),
          "-scatter",
          num(j.scatter) + "," + num(j.scatter) + "," + num(j.scatter),
          "-v"};
}

VdbRenderTimes parseVdbRenderTimes(const std::string& output) {
  VdbRenderTimes t;
  std::istringstream in(output);
  std::string line;
  std::optional<double>* phase = nullptr;
  while (std::getline(in, line)) {
    if (line.find(": reading") != std::string::npos)
      phase = &t.read;
    else if (line.find(": ray-tracing") != std::string::npos)
      phase = &t.render;
    else if (line.find(": writing") != std::string::npos)
      phase = &t.write;
    const auto p = line.find("completed in ");
    if (p != std::string::npos && phase) {
      double v = 0;
      if (std::sscanf(line.c_str() + p + 13, "%lf", &v) == 1) *phase = v;
      phase = nullptr;
    }
  }
  return t;
}

}  // namespace voxsurf::peer
