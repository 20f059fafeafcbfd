#pragma once
// Frame specs ("--frames 1-240x2", "1,5,10-20") and splitting a frame list into chunks for
// array jobs ("--chunk 3/8", the index optionally from SLURM_ARRAY_TASK_ID).
#include <cstddef>
#include <string_view>
#include <vector>

namespace voxsurf {

/// Largest number of frames a spec may expand to; a typo such as "1-100000000" is an error
/// rather than a 400 MB allocation.
inline constexpr std::size_t kMaxFrameCount = 10'000'000;

/// Parses a frame spec: comma-separated items, each `F` (one frame), `A-B` (A..B inclusive) or
/// `A-BxS` (every S-th frame from A, not beyond B). Frames are integers and may be negative
/// ("-5--1"); whitespace is allowed around numbers and separators. The result is sorted and
/// free of duplicates ("5,1-3,2" -> 1,2,3,5), so the order a user lists items in never changes
/// which frame a chunk gets. A descending range ("10-1") is an error, as in Blender. Throws
/// InputError naming `what` (the option or scene key) and the offending item.
std::vector<int> parseFrameRange(std::string_view spec, std::string_view what = "--frames");

/// Chunk `index` (1-based) of `count`: a contiguous slice of `frames`, the slices balanced (their
/// sizes differ by at most one, the larger ones first) and together covering every frame exactly
/// once. With more chunks than frames some chunks are empty. Throws InputError if count < 1 or
/// index is not in 1..count.
std::vector<int> chunk(const std::vector<int>& frames, int index, int count);

struct ChunkSpec {
  int index = 1;  ///< 1-based
  int count = 1;
};

/// Parses "I/N" (e.g. "--chunk 3/8"); checks 1 <= I <= N. Throws InputError naming `what`.
ChunkSpec parseChunk(std::string_view spec, std::string_view what = "--chunk");

/// The integer value of environment variable `var` (e.g. "SLURM_ARRAY_TASK_ID"), taken as-is as
/// a 1-based chunk index: submit with `sbatch --array=1-N` so that task ids are 1..N. (SLURM
/// array ids are whatever the user asked for; an array 0-(N-1) gives id 0, which chunk() rejects
/// with a message saying so.) Throws InputError if the variable is unset, empty or not an integer.
int chunkIndexFromEnv(const char* var);

}  // namespace voxsurf
