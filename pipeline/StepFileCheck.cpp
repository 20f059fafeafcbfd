#include "pipeline/StepFileCheck.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "base/Error.h"

namespace voxsurf {
namespace fs = std::filesystem;
namespace {

std::string lowerExtension(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

/// The first `n` bytes as printable text, for messages.
std::string shown(const std::string& head, std::size_t n = 24) {
  std::string s;
  for (char c : head.substr(0, n)) s += std::isprint(static_cast<unsigned char>(c)) ? c : '.';
  return s;
}

/// What is wrong with `file` as a volume step; empty if its header looks right.
std::string stepProblem(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return "does not exist";
  if (!fs::is_regular_file(file, ec)) return "is not a regular file";
  std::ifstream in(file, std::ios::binary);
  if (!in) return "cannot be opened (" + std::string(std::strerror(errno)) + ")";
  std::string head(1024, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  if (head.empty()) return "is empty";
  const std::string ext = lowerExtension(file);
  if (ext == ".vdb") {
    // OpenVDB files start with the magic number 0x56444220 ("VDB " as a little-endian int32).
    if (head.size() < 8 || std::memcmp(head.data(), " BDV", 4) != 0)
      return "is not an OpenVDB file (it starts with '" + shown(head) + "')";
    return {};
  }
  const bool legacyMagic = head.rfind("# vtk DataFile Version", 0) == 0;
  if (ext == ".vtr") {
    // The same hints as the readers give (volumeio): the wrong one of the two VTK formats.
    if (legacyMagic)
      return "is a legacy VTK file ('# vtk DataFile ...'), not VTK XML; name it .vtk so the legacy "
             "reader reads it";
    if (head.find("<VTKFile") == std::string::npos || head.find("RectilinearGrid") == std::string::npos)
      return "is not a VTK XML RectilinearGrid file (no <VTKFile type=\"RectilinearGrid\"> in its header)";
    return {};
  }
  if (!legacyMagic && (head.find("<?xml") != std::string::npos || head.find("<VTKFile") != std::string::npos))
    return "is not a legacy VTK file: it is an XML VTK file; a RectilinearGrid is read as .vtr, so give "
           "the file the .vtr extension (.vti image data is not supported)";
  if (!legacyMagic)
    return "is not a legacy VTK file (it starts with '" + shown(head) + "', not '# vtk DataFile Version')";
  if (head.find("DATASET") == std::string::npos)
    return "is not a legacy VTK file (no DATASET line in its header)";
  return {};
}

}  // namespace

const char* volumeKey(AnimatedVolumeDesc::Source source) {
  switch (source) {
    case AnimatedVolumeDesc::Source::File:
      return "volume.file";
    case AnimatedVolumeDesc::Source::Sequence:
      return "volume.sequence";
    case AnimatedVolumeDesc::Source::Pvd:
      return "volume.pvd";
  }
  return "volume";
}

std::size_t checkStepFiles(const Scene& scene, const AnimationPlan& plan) {
  std::size_t checked = 0;
  if (const auto& v = scene.animation.volume) {
    for (int step : plan.neededSteps) {
      const fs::path& file = plan.steps.at(std::size_t(step)).file;
      const std::string problem = stepProblem(file);
      ++checked;
      if (problem.empty()) continue;
      const std::string which = plan.steps.size() > 1 ? "time step " + std::to_string(step) + ": " : "";
      throw InputError(v->pathLoc.where() + ": " + volumeKey(v->source) + ": " + which + "'" + file.string() +
                       "' " + problem + " (checked before the first frame)");
    }
  }
  for (const fs::path& mesh : plan.meshFiles) {
    std::error_code ec;
    ++checked;
    if (!fs::is_regular_file(mesh, ec))
      throw InputError("mesh sequence file '" + mesh.string() +
                       "' does not exist (checked before the first frame)");
  }
  return checked;
}

}  // namespace voxsurf
