#pragma once
// Internal to meshio: keeps OpenMesh's chatter off the terminal while a file is read.
// OpenMesh's readers print to omerr/omlog/omout (multiplexed onto std::cerr, std::clog and
// std::cout) and sometimes to std::cerr directly, so without this their lines ("Unsupported
// entry type", "complex edge", ...) come before voxsurf's own message. The capture also holds a
// process-wide lock: OpenMesh's reader modules are singletons with per-read state.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace voxsurf::detail {

struct LoggedLine {
  std::string text;         ///< without the newline, at most 200 characters
  std::size_t repeats = 1;  ///< times it was printed
};

class OpenMeshLogCapture {
 public:
  OpenMeshLogCapture();   ///< locks, then redirects the streams
  ~OpenMeshLogCapture();  ///< restores the streams (and OpenMesh's enabled flags), then unlocks
  OpenMeshLogCapture(const OpenMeshLogCapture&) = delete;
  OpenMeshLogCapture& operator=(const OpenMeshLogCapture&) = delete;

  /// Distinct lines in order of first appearance (at most 20; later new ones are only counted).
  const std::vector<LoggedLine>& lines() const;
  std::size_t droppedLines() const;

 private:
  struct State;
  std::unique_ptr<State> m_state;
};

/// "OpenMesh said: 'a' (x3); 'b'" for the first `max` lines, or "" when there are none.
std::string describe(const std::vector<LoggedLine>& lines, std::size_t max = 3);

}  // namespace voxsurf::detail
