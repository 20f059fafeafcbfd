#include "scene/ConfigSearch.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <system_error>

namespace voxsurf {

namespace fs = std::filesystem;

const char* presetFolder(PresetKind kind) {
  switch (kind) {
    case PresetKind::Quality:
      return "quality";
    case PresetKind::TransferFunction:
      return "transfer_functions";
    case PresetKind::Stereo:
      return "stereo";
  }
  return "";
}

namespace {
fs::path executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

void addRoot(std::vector<fs::path>& roots, const fs::path& dir) {
  if (dir.empty()) return;
  const fs::path normal = dir.lexically_normal();
  if (std::find(roots.begin(), roots.end(), normal) == roots.end()) roots.push_back(normal);
}
}  // namespace

std::vector<fs::path> configRoots(const fs::path& sceneDir) {
  std::vector<fs::path> roots;
  addRoot(roots, (sceneDir.empty() ? fs::path(".") : sceneDir) / "configs");
  if (const char* env = std::getenv("VOXSURF_CONFIG_PATH")) {
    std::string list = env;
    std::size_t start = 0;
    while (start <= list.size()) {
      const std::size_t colon = std::min(list.find(':', start), list.size());
      addRoot(roots, list.substr(start, colon - start));
      start = colon + 1;
    }
  }
  const fs::path exeDir = executableDir();
  if (!exeDir.empty()) {
    addRoot(roots, exeDir / "configs");
    addRoot(roots, exeDir / ".." / "share" / "voxsurf" / "configs");
  }
#ifdef VOXSURF_SOURCE_CONFIGS_DIR
  addRoot(roots, VOXSURF_SOURCE_CONFIGS_DIR);
#endif
  return roots;
}

bool looksLikePresetPath(const std::string& value) {
  return value.find('/') != std::string::npos ||
         (value.size() > 5 && value.compare(value.size() - 5, 5, ".yaml") == 0);
}

PresetLookup findPreset(PresetKind kind, const std::string& value, const fs::path& sceneDir) {
  PresetLookup result;
  std::error_code ec;
  if (looksLikePresetPath(value)) {
    const fs::path file = fs::path(value).is_absolute() ? fs::path(value) : sceneDir / value;
    result.searched.push_back(file.lexically_normal());
    if (fs::is_regular_file(file, ec)) result.file = file.lexically_normal();
    return result;
  }
  for (const fs::path& root : configRoots(sceneDir)) {
    const fs::path dir = root / presetFolder(kind);
    const fs::path file = dir / (value + ".yaml");
    result.searched.push_back(file);
    if (!result.file && fs::is_regular_file(file, ec)) result.file = file;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().extension() != ".yaml") continue;
      const std::string name = it->path().stem().string();
      if (std::find(result.knownNames.begin(), result.knownNames.end(), name) == result.knownNames.end())
        result.knownNames.push_back(name);
    }
  }
  std::sort(result.knownNames.begin(), result.knownNames.end());
  return result;
}

}  // namespace voxsurf
