#include "pipeline/FrameCheck.h"

#include <unistd.h>

#include <cmath>
#include <map>
#include <set>
#include <system_error>

#include "base/Error.h"
#include "imageio/ExrReader.h"

namespace voxsurf {
namespace fs = std::filesystem;
namespace {

/// Why `file` is not view(s) `views` of frame `frame` at width x height; empty if it is. Sets
/// `unreadable` when the file cannot be read at all (partial rather than foreign).
std::string exrProblem(const fs::path& file, const std::vector<std::string>& views, int frame, int width,
                       int height, bool& unreadable) {
  std::error_code ec;
  if (fs::file_size(file, ec) == 0 || ec) {
    unreadable = true;
    return file.string() + " is empty";
  }
  for (const std::string& view : views) {
    ExrReadResult exr;
    try {
      exr = readExr(file, view);
    } catch (const std::exception& e) {
      // A missing view of a readable file is foreign; anything else (truncation) is partial.
      unreadable = !view.empty() ? std::string(e.what()).find("has no view") == std::string::npos : true;
      return file.string() + " is not a readable EXR" + (view.empty() ? "" : " view '" + view + "'") + " (" +
             e.what() + ")";
    }
    if (view.empty() && !exr.views.empty())
      return file.string() + " is a multi-view EXR, a mono frame was expected";
    if (exr.image.width != width || exr.image.height != height)
      return file.string() + " is " + std::to_string(exr.image.width) + "x" +
             std::to_string(exr.image.height) + ", the frame is " + std::to_string(width) + "x" +
             std::to_string(height);
    const auto it = exr.numberAttributes.find("voxsurf:frame");
    if (it == exr.numberAttributes.end())
      return file.string() + " was not written by voxsurf (no voxsurf:frame)";
    if (it->second != double(frame))
      return file.string() + " holds frame " + std::to_string(std::lround(it->second)) + ", not frame " +
             std::to_string(frame);
  }
  return {};
}

}  // namespace

const char* frameStateName(FrameState state) {
  switch (state) {
    case FrameState::Complete:
      return "complete";
    case FrameState::Missing:
      return "missing";
    case FrameState::Partial:
      return "partial";
    case FrameState::Foreign:
      return "foreign";
  }
  return "?";
}

FrameCheck checkFrame(const FrameJob& job, int width, int height) {
  // Each EXR with the views it must hold.
  std::vector<std::pair<fs::path, std::vector<std::string>>> exrs;
  if (!job.output.empty()) {
    std::vector<std::string> views;
    for (const ViewJob& v : job.views) views.push_back(v.name);
    exrs.emplace_back(job.output, views);
  }
  for (const ViewJob& v : job.views)
    if (!v.output.empty()) exrs.push_back({v.output, {""}});

  std::vector<fs::path> present, absent;
  for (const auto& [file, views] : exrs) (fs::exists(file) ? present : absent).push_back(file);
  if (!job.png.empty()) (fs::exists(job.png) ? present : absent).push_back(job.png);
  if (present.empty()) return {FrameState::Missing, absent.front().string() + " does not exist"};

  for (const auto& [file, views] : exrs) {
    if (!fs::exists(file)) continue;
    bool unreadable = false;
    const std::string problem = exrProblem(file, views, job.frame, width, height, unreadable);
    if (!problem.empty()) return {unreadable ? FrameState::Partial : FrameState::Foreign, problem};
  }
  if (!absent.empty()) return {FrameState::Partial, absent.front().string() + " does not exist"};
  return {FrameState::Complete, {}};
}

std::vector<fs::path> staleTemporaries(const std::vector<FrameJob>& jobs) {
  std::map<fs::path, std::set<std::string>> byDir;  // directory -> final file names
  for (const FrameJob& j : jobs) {
    std::vector<fs::path> files = j.outputs();
    if (!j.png.empty()) files.push_back(j.png);
    for (const fs::path& f : files) byDir[f.parent_path()].insert(f.filename().string());
  }
  const std::string ownPid = std::to_string(::getpid());
  std::vector<fs::path> stale;
  for (const auto& [dir, names] : byDir) {
    std::error_code ec;
    for (fs::directory_iterator it(dir.empty() ? fs::path(".") : dir, ec), end; !ec && it != end;
         it.increment(ec)) {
      const std::string name = it->path().filename().string();
      const std::size_t tmp = name.rfind(".tmp-");
      if (tmp == std::string::npos || names.count(name.substr(0, tmp)) == 0) continue;
      const std::string tail = name.substr(tmp + 5);  // <pid>-<n>
      const std::size_t dash = tail.find('-');
      if (dash == std::string::npos || dash == 0 || dash + 1 == tail.size() ||
          tail.find_first_not_of("0123456789-") != std::string::npos ||
          tail.find('-', dash + 1) != std::string::npos)
        continue;
      if (tail.substr(0, dash) == ownPid) continue;
      stale.push_back(dir / name);
    }
  }
  return stale;
}

}  // namespace voxsurf
