#pragma once
// `voxsurf movie`: renders the frames' PNG previews (no EXR) through the render route into
// MOVIE.frames/, then encodes them with ffmpeg, run as a program, at the animation's fps.
// Stereo: one side-by-side movie (left | right) or one movie per eye.
#include <filesystem>
#include <string>
#include <vector>

#include "cli/CommandLine.h"

namespace voxsurf::cli {

void runMovie(const RenderArgs& args);

/// The ffmpeg found for `voxsurf movie`: $VOXSURF_FFMPEG if set, else `ffmpeg` on PATH.
/// Throws RenderError saying how to install it when there is none.
std::filesystem::path ffmpegProgram();

/// The ffmpeg command line that encodes the numbered PNG sequences `inputs` (printf patterns,
/// one per eye; two are put side by side) at `fps` into `output` as H.264 in `format`.
std::vector<std::string> ffmpegArguments(const std::filesystem::path& ffmpeg,
                                         const std::vector<std::string>& inputs, double fps,
                                         const std::filesystem::path& output, const std::string& format);

}  // namespace voxsurf::cli
