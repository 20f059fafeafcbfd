#include "volumeio/VtrCodecs.h"

#include <lz4.h>
#include <lzma.h>
#include <zlib.h>

#include <climits>
#include <stdexcept>

namespace voxsurf::detail {

std::optional<VtrCompressor> vtrCompressorNamed(std::string_view name) {
  if (name.empty()) return VtrCompressor::None;
  if (name == "vtkZLibDataCompressor") return VtrCompressor::ZLib;
  if (name == "vtkLZ4DataCompressor") return VtrCompressor::LZ4;
  if (name == "vtkLZMADataCompressor") return VtrCompressor::LZMA;
  return std::nullopt;
}

const char* vtrCompressorName(VtrCompressor c) {
  switch (c) {
    case VtrCompressor::ZLib:
      return "vtkZLibDataCompressor";
    case VtrCompressor::LZ4:
      return "vtkLZ4DataCompressor";
    case VtrCompressor::LZMA:
      return "vtkLZMADataCompressor";
    case VtrCompressor::None:
      break;
  }
  return "";
}

const char* vtrCodecName(VtrCompressor c) {
  switch (c) {
    case VtrCompressor::ZLib:
      return "zlib";
    case VtrCompressor::LZ4:
      return "LZ4";
    case VtrCompressor::LZMA:
      return "LZMA";
    case VtrCompressor::None:
      break;
  }
  return "raw";
}

std::size_t vtrMaxRatio(VtrCompressor c) {
  switch (c) {
    case VtrCompressor::ZLib:
      return 1032;  // deflate's limit
    case VtrCompressor::LZ4:
      return 255;  // LZ4 block format: at most ~255 output bytes per input byte
    default:
      return 0;
  }
}

BlockResult decompressVtrBlock(VtrCompressor c, std::string_view block, void* dst, std::size_t capacity) {
  BlockResult r;
  switch (c) {
    case VtrCompressor::ZLib: {
      uLongf got = uLongf(capacity);
      const int rc = ::uncompress(static_cast<Bytef*>(dst), &got,
                                  reinterpret_cast<const Bytef*>(block.data()), uLong(block.size()));
      r.bytes = got;
      if (rc == Z_BUF_ERROR) r.status = BlockResult::Status::TooLarge;
      if (rc != Z_OK && rc != Z_BUF_ERROR) {
        r.status = BlockResult::Status::Corrupt;
        r.detail = rc == Z_DATA_ERROR ? "corrupt or cut short" : "zlib error " + std::to_string(rc);
      }
      return r;
    }
    case VtrCompressor::LZ4: {
      if (block.size() > std::size_t(INT_MAX) || capacity > std::size_t(INT_MAX)) {
        r.status = BlockResult::Status::Corrupt;
        r.detail = "a block over 2 GiB, more than LZ4 blocks hold";
        return r;
      }
      // LZ4_decompress_safe never writes past capacity; it fails on overlong output too, so
      // tell the two apart with one more byte of room.
      const int got =
          LZ4_decompress_safe(block.data(), static_cast<char*>(dst), int(block.size()), int(capacity));
      if (got < 0) {
        r.status = BlockResult::Status::Corrupt;
        r.detail = "corrupt, cut short, or larger than the header says";
        return r;
      }
      r.bytes = std::size_t(got);
      return r;
    }
    case VtrCompressor::LZMA: {
      std::uint64_t memlimit = UINT64_MAX;
      std::size_t inPos = 0, outPos = 0;
      const lzma_ret rc = lzma_stream_buffer_decode(
          &memlimit, 0, nullptr, reinterpret_cast<const std::uint8_t*>(block.data()), &inPos, block.size(),
          static_cast<std::uint8_t*>(dst), &outPos, capacity);
      r.bytes = outPos;
      if (rc == LZMA_BUF_ERROR && outPos == capacity) {
        r.status = BlockResult::Status::TooLarge;
      } else if (rc != LZMA_OK) {
        r.status = BlockResult::Status::Corrupt;
        r.detail = rc == LZMA_DATA_ERROR || rc == LZMA_FORMAT_ERROR ? "not an .xz stream, or corrupt"
                   : rc == LZMA_BUF_ERROR                           ? "cut short"
                                          : "liblzma error " + std::to_string(int(rc));
      }
      return r;
    }
    case VtrCompressor::None:
      break;
  }
  r.status = BlockResult::Status::Corrupt;
  r.detail = "not a compressed block";
  return r;
}

std::string compressVtrBlock(VtrCompressor c, const char* data, std::size_t bytes) {
  std::string out;
  switch (c) {
    case VtrCompressor::ZLib: {
      uLongf size = compressBound(uLong(bytes));
      out.resize(size);
      if (compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(data),
                    uLong(bytes), Z_DEFAULT_COMPRESSION) != Z_OK)
        throw std::runtime_error("zlib compression failed");
      out.resize(size);
      return out;
    }
    case VtrCompressor::LZ4: {
      out.resize(std::size_t(LZ4_compressBound(int(bytes))));
      const int n = LZ4_compress_fast(data, out.data(), int(bytes), int(out.size()), 1);
      if (n <= 0) throw std::runtime_error("LZ4 compression failed");
      out.resize(std::size_t(n));
      return out;
    }
    case VtrCompressor::LZMA: {
      out.resize(lzma_stream_buffer_bound(bytes));
      std::size_t pos = 0;
      if (lzma_easy_buffer_encode(LZMA_PRESET_DEFAULT, LZMA_CHECK_CRC64, nullptr,
                                  reinterpret_cast<const std::uint8_t*>(data), bytes,
                                  reinterpret_cast<std::uint8_t*>(out.data()), &pos, out.size()) != LZMA_OK)
        throw std::runtime_error("LZMA compression failed");
      out.resize(pos);
      return out;
    }
    case VtrCompressor::None:
      break;
  }
  return std::string(data, bytes);
}

}  // namespace voxsurf::detail
