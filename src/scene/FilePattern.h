#pragma once
// What the scene checks in a file pattern before the pipeline expands it: does it hold a frame
// placeholder (a run of '#', %d, %0Nd), a view placeholder (%V, %v), and is every '%' sequence
// one of those or %%. The grammar is the pipeline's (pipeline/FramePattern.h); the scene only
// inspects patterns, it never expands them.
#include <string>
#include <string_view>

namespace voxsurf::detail::scene {

struct FilePatternInfo {
  bool frame = false;  ///< has a frame placeholder
  bool view = false;   ///< has %V or %v
  std::string error;   ///< the first malformed '%' sequence ("'%s' is not a placeholder"), or empty
};

FilePatternInfo scanFilePattern(std::string_view pattern);

}  // namespace voxsurf::detail::scene
