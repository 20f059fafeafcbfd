#pragma once
// Internal to volumeio: decoding of one VTK XML <DataArray> into numbers.
//
// Layouts (VTK's vtkXMLWriter): a binary array is a header followed by its data. Without a
// compressor the header is one word, the data size in bytes. With vtkZLibDataCompressor it is
// [nblocks, blockSize, lastBlockSize, compressedSize_0 .. compressedSize_{nblocks-1}] followed
// by the zlib blocks; every block inflates to blockSize bytes except the last, which inflates
// to lastBlockSize (0 means a full block). Words are UInt32 or UInt64 (header_type) in the
// file's byte order. format="binary" is base64 text inside the element: uncompressed header
// and data are one base64 stream, compressed header and blocks are two (the header stream
// ends in '=' padding). format="appended" starts at `offset` bytes (raw) or characters
// (base64) after the '_' of <AppendedData>, in the same layouts.
#include "volumeio/VtrCodecs.h"
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "volumeio/VtkTypes.h"
#include "volumeio/VtrXml.h"

namespace voxsurf::detail {

/// How binary data is stored, from the <VTKFile> and <AppendedData> attributes.
struct VtrEncodingInfo {
  bool bigEndian = false;
  bool header64 = false;                           ///< header_type="UInt64"
  VtrCompressor compressor = VtrCompressor::None;  ///< compressor="vtk...DataCompressor"
  bool hasAppended = false;
  bool appendedBase64 = false;
  std::string_view appended;  ///< bytes after the '_' marker
};

/// An array to read: `what` names it in messages ("PointData array 'rho'"), `count` is the
/// number of values the grid needs and `countWhy` says where that number comes from
/// ("the Piece Extent 0 6 0 4 0 3 has 7 x 5 x 4 = 140 points").
struct VtrArrayRequest {
  const XmlElement* element = nullptr;
  std::string what;
  std::size_t count = 0;
  std::string countWhy;
};

class VtrArrayDecoder {
 public:
  VtrArrayDecoder(const XmlSource& source, const VtrEncodingInfo& encoding)
      : m_src(source), m_enc(encoding) {}

  /// Decodes exactly `request.count` values. Throws InputError "<file>: line N: <what>: ..."
  /// for unsupported types or formats, counts that do not match, truncated data, bad base64
  /// and zlib failures.
  std::vector<float> readFloats(const VtrArrayRequest& request) const;
  std::vector<double> readDoubles(const VtrArrayRequest& request) const;

 private:
  template <class T>
  std::vector<T> read(const VtrArrayRequest& request) const;

  const XmlSource& m_src;
  VtrEncodingInfo m_enc;
};

}  // namespace voxsurf::detail
