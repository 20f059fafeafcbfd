#pragma once
// The grammar of per-frame file names, parsed here once: output patterns ("out/frame_####.exr",
// "img_%04d_%V.png") and input sequences ("sim/density_####.vdb"). The scene inspects patterns
// with it when it checks a scene file; the pipeline (pipeline/FramePattern.h) expands them.
// It lives in scene, below the pipeline, so both use this one parser.
//
// Placeholders:
//   a run of N '#'   the frame number zero-padded to N characters ("####", 7 -> "0007")
//   %d, %0Nd         printf style: unpadded, or zero-padded to N characters (N <= 32)
//   %V, %v           the stereo view name ("left") or its first letter ("l")
//   %%               a literal '%'
// Any other '%' sequence, and a run of more than 32 '#', is malformed.
#include <string>
#include <string_view>
#include <vector>

namespace voxsurf {

struct PatternToken {
  enum class Kind { Literal, Frame, View, ViewInitial };
  Kind kind = Kind::Literal;
  std::string text;  ///< Literal: the text, '%%' already reduced to '%'
  int width = 0;     ///< Frame: minimum characters, 0 = unpadded
};

struct FilePatternInfo {
  std::vector<PatternToken> tokens;  ///< the whole pattern; a malformed '%' is kept as a literal
  bool frame = false;                ///< has a frame placeholder
  bool view = false;                 ///< has %V or %v
  std::string error;                 ///< the first malformed sequence ("'%s' is not a placeholder"), or empty
};

/// Splits `pattern` into tokens. Does not throw: callers decide what a malformed pattern means.
FilePatternInfo scanFilePattern(std::string_view pattern);

}  // namespace voxsurf
