#pragma once
// A check of a .vdb file's framing before OpenVDB reads it. OpenVDB's reader trusts every length
// and count it reads: past the end of a file cut short, a failed read leaves the length it was
// reading unset, and the reader then allocates and loops by that garbage (5-24 GB and up to a
// minute on a file cut inside its header, before it fails). This walks what OpenVDB reads
// before any grid's tree, and every grid's extent, against the file's size.
#include <filesystem>

namespace voxsurf {

/// Throws InputError naming the file, the part of it that does not fit and the file's size,
/// when a length, count or grid position of `file` lies beyond its end (or runs backwards):
/// the file is truncated or its framing is damaged. Checked, for OpenVDB file format versions
/// 220-224 (OpenVDB 3 to 11):
/// - the header and the file's metadata (every name, type name and value length);
/// - the grid count and each grid's descriptor (names, type, and its start, data and end
///   offsets, which must be increasing and within the file), hopping from grid to grid;
/// - each grid's own metadata, at its start.
/// Returns without a word for anything it cannot judge: not a VDB file (OpenVDB says so), a
/// format version it does not know, or a stream written without grid offsets (only the header
/// and the file metadata are checked there). Reads at most a few kilobytes plus the metadata.
void checkVdbFileFraming(const std::filesystem::path& file);

}  // namespace voxsurf
