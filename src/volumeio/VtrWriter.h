#pragma once
// Writers for VTK XML RectilinearGrid files (.vtr) and ParaView collections (.pvd), for tests,
// examples and exporting results to ParaView. See docs/formats/vtk-xml.md.
#include <filesystem>
#include <vector>

#include "field/ScalarField.h"
#include "volumeio/PvdReader.h"

namespace voxsurf {

enum class VtrEncoding {
  Ascii,          ///< format="ascii" (shortest digits that read back exactly)
  Base64,         ///< format="binary": base64 inside each DataArray
  AppendedRaw,    ///< format="appended", <AppendedData encoding="raw"> (ParaView's default)
  AppendedBase64  ///< format="appended", <AppendedData encoding="base64">
};
enum class VtrHeaderType { UInt32, UInt64 };
/// Type of the point-data array on disk. Both read back bit-exactly (Float64 holds the float
/// values widened); coordinates are always written as Float64.
enum class VtrValueType { Float32, Float64 };

/// Bytes each zlib block holds before compression (VTK's default block size).
inline constexpr std::size_t kVtrZlibBlockBytes = 32768;

/// Writes `field` as a single-piece RectilinearGrid in the machine's byte order, with one
/// point array named field.name() (marked as the active Scalars). `zlib` compresses the binary
/// encodings with vtkZLibDataCompressor; VTK never compresses ASCII, so it is ignored for
/// Ascii. Throws InputError for an empty field, RenderError when the file cannot be written.
void writeVtr(const std::filesystem::path& file, const ScalarField& field,
              VtrEncoding encoding = VtrEncoding::AppendedRaw, bool zlib = false,
              VtrHeaderType headerType = VtrHeaderType::UInt64,
              VtrValueType valueType = VtrValueType::Float32);

/// The compressor of the binary encodings: VTK's vtkZLibDataCompressor, vtkLZ4DataCompressor
/// and vtkLZMADataCompressor, each block of kVtrZlibBlockBytes compressed on its own.
enum class VtrCompression { None, ZLib, LZ4, LZMA };

/// writeVtr with any of VTK's compressors (ignored for Ascii, as VTK does).
void writeVtr(const std::filesystem::path& file, const ScalarField& field, VtrEncoding encoding,
              VtrCompression compression, VtrHeaderType headerType = VtrHeaderType::UInt64,
              VtrValueType valueType = VtrValueType::Float32);

/// Writes a ParaView collection listing `entries` in the given order. Each file is written as
/// given (generic format): a relative path is relative to the .pvd's directory. Throws
/// InputError for a non-finite time, an empty file name or a negative part, RenderError when
/// the file cannot be written.
void writePvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries);

}  // namespace voxsurf
