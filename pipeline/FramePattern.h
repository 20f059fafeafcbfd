#pragma once
// Per-frame file names: output patterns ("out/frame_####.exr", "img_%04d_%V.png") and input
// sequences ("sim/density_####.vdb"), expanded and matched against the disk. The grammar
// (####, %d, %0Nd, %V, %v, %%) is parsed by scene/FilePattern.h, the one parser the scene checks
// use too.
//
// Padding follows printf("%0Nd"): the sign counts towards the width (-1 -> "-001" for ####) and
// a number wider than the pad is never truncated (12345 -> "12345"). Every frame placeholder in a
// pattern gets the same frame. A malformed '%' sequence is an error.
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace voxsurf {

/// True if `pattern` has a frame placeholder ('#' run, %d or %0Nd). Does not throw; a malformed
/// '%' sequence counts as no placeholder (expandPattern reports it).
bool hasFramePlaceholder(std::string_view pattern);

/// True if `pattern` has %V or %v.
bool hasViewPlaceholder(std::string_view pattern);

/// `pattern` with the placeholders replaced. Throws InputError for a malformed '%' sequence or
/// for %V / %v with an empty `view`.
std::string expandPattern(std::string_view pattern, int frame, std::string_view view = "");

/// Checks an output pattern before rendering: well formed; a frame placeholder when more than one
/// frame is rendered (otherwise every frame would overwrite one file); a view placeholder exactly
/// when rendering stereo views to separate files. Throws InputError naming `what` (the option or
/// scene key); a %V without separate views says why there are none (`whyOneFile`).
void validateOutputPattern(std::string_view pattern, std::size_t frameCount, bool stereo,
                           std::string_view what = "output",
                           std::string_view whyOneFile = "the render is not stereo");

/// The existing files of an input sequence, sorted by frame number: every regular file in the
/// pattern's directory whose name is exactly expandPattern(fileNamePattern, n, view) for some n
/// (so "####" matches "0007" and "12345" but not "007"; use %d for unpadded names). Only the
/// file name may hold placeholders. Throws InputError if the pattern has no frame placeholder,
/// has one in its directory part, or the directory does not exist. An empty result is not an
/// error here; the caller says what it was looking for.
std::vector<std::pair<int, std::filesystem::path>> findSequence(const std::filesystem::path& pattern,
                                                                std::string_view view = "");

}  // namespace voxsurf
