#pragma once
// Internal to volumeio: the block codecs of VTK's XML compressors. VTK compresses each block of
// an array on its own: vtkZLibDataCompressor with zlib's compress2 (zlib stream),
// vtkLZ4DataCompressor with LZ4_compress_fast (a raw LZ4 block, no frame) and
// vtkLZMADataCompressor with lzma_easy_buffer_encode (a complete .xz stream per block).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace voxsurf::detail {

enum class VtrCompressor { None, ZLib, LZ4, LZMA };

/// The compressor of a `compressor="..."` attribute (empty: None); nullopt when unknown.
std::optional<VtrCompressor> vtrCompressorNamed(std::string_view name);
const char* vtrCompressorName(VtrCompressor c);  ///< "vtkZLibDataCompressor", ...
const char* vtrCodecName(VtrCompressor c);       ///< "zlib", "LZ4", "LZMA", for messages

/// The largest output/input ratio the codec can produce (a bound that catches lying headers
/// before decompressing), or 0 where it has none worth checking (LZMA).
std::size_t vtrMaxRatio(VtrCompressor c);

struct BlockResult {
  enum class Status { Ok, TooLarge, Corrupt } status = Status::Ok;
  std::size_t bytes = 0;  ///< decompressed bytes
  std::string detail;     ///< the codec's own words for Corrupt
};

/// Decompresses one block into [dst, dst + capacity): TooLarge when it holds more.
BlockResult decompressVtrBlock(VtrCompressor c, std::string_view block, void* dst, std::size_t capacity);

/// Compresses one block as VTK's compressor does at its default level. Throws std::runtime_error.
std::string compressVtrBlock(VtrCompressor c, const char* data, std::size_t bytes);

}  // namespace voxsurf::detail
