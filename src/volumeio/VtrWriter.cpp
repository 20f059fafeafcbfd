// Writers for VTK XML RectilinearGrid (.vtr) and ParaView collection (.pvd) files. The binary
// layouts are described in VtrDataArray.h.
#include "volumeio/VtrWriter.h"

#include <stdexcept>

#include "volumeio/VtrCodecs.h"

#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <string_view>

#include "base/Error.h"
#include "volumeio/VtrBase64.h"

namespace voxsurf {
namespace {

std::string xmlEscape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out.push_back(c);
    }
  }
  return out;
}

/// A binary array before encoding: its header words and its (possibly compressed) data.
struct Blob {
  std::string header;
  std::string body;
};

class BlobMaker {
 public:
  BlobMaker(const std::filesystem::path& file, detail::VtrCompressor compressor, bool header64)
      : m_file(file), m_compressor(compressor), m_header64(header64) {}

  Blob make(const char* data, std::size_t bytes) const {
    if (m_compressor == detail::VtrCompressor::None) return {words({bytes}), std::string(data, bytes)};
    std::vector<std::uint64_t> header{(bytes + kVtrZlibBlockBytes - 1) / kVtrZlibBlockBytes,
                                      kVtrZlibBlockBytes, bytes % kVtrZlibBlockBytes};
    Blob blob;
    for (std::size_t at = 0; at < bytes; at += kVtrZlibBlockBytes) {
      const std::size_t n = std::min(kVtrZlibBlockBytes, bytes - at);
      std::string block;
      try {
        block = detail::compressVtrBlock(m_compressor, data + at, n);
      } catch (const std::runtime_error& e) {
        throw RenderError(m_file.string() + ": " + e.what());
      }
      blob.body += block;
      header.push_back(block.size());
    }
    blob.header = words(header);
    return blob;
  }

 private:
  std::string words(const std::vector<std::uint64_t>& values) const {
    std::string out;
    for (const std::uint64_t v : values) {
      if (m_header64) {
        out.append(reinterpret_cast<const char*>(&v), 8);
      } else {
        if (v > UINT32_MAX)
          throw InputError(m_file.string() + ": an array of " + std::to_string(v) +
                           " bytes is too large for header_type UInt32; write with VtrHeaderType::UInt64");
        const auto w = std::uint32_t(v);
        out.append(reinterpret_cast<const char*>(&w), 4);
      }
    }
    return out;
  }

  const std::filesystem::path& m_file;
  detail::VtrCompressor m_compressor;
  bool m_header64;
};

template <class T>
void appendAscii(std::string& out, const std::vector<T>& values, const char* indent) {
  char num[64];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i % 6 == 0) out += indent;
    const auto r = std::to_chars(num, num + sizeof num, values[i]);
    out.append(num, r.ptr);
    out.push_back(i + 1 == values.size() || i % 6 == 5 ? '\n' : ' ');
  }
}

template <class T>
std::string_view bytesOf(const std::vector<T>& v) {
  return std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

void writeFile(const std::filesystem::path& file, const std::string& head,
               const std::vector<std::string>& tail) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw RenderError(file.string() + ": cannot open for writing (" + std::strerror(errno) +
                      "); check that the directory exists and is writable");
  }
  out.write(head.data(), std::streamsize(head.size()));
  for (const auto& s : tail) out.write(s.data(), std::streamsize(s.size()));
  out.close();
  if (!out)
    throw RenderError(file.string() + ": write failed (" + std::strerror(errno) + "); check free disk space");
}

}  // namespace

void writeVtr(const std::filesystem::path& file, const ScalarField& field, VtrEncoding encoding, bool zlib,
              VtrHeaderType headerType, VtrValueType valueType) {
  writeVtr(file, field, encoding, zlib ? VtrCompression::ZLib : VtrCompression::None, headerType, valueType);
}

void writeVtr(const std::filesystem::path& file, const ScalarField& field, VtrEncoding encoding,
              VtrCompression compression, VtrHeaderType headerType, VtrValueType valueType) {
  const Lattice& lattice = field.lattice();
  if (lattice.totalNodes() == 0 || field.values().size() != lattice.totalNodes())
    throw InputError(file.string() + ": cannot write an empty scalar field (it has no lattice)");
  const bool ascii = encoding == VtrEncoding::Ascii;
  const bool appended = encoding == VtrEncoding::AppendedRaw || encoding == VtrEncoding::AppendedBase64;
  const bool base64Data = encoding == VtrEncoding::Base64 || encoding == VtrEncoding::AppendedBase64;
  const detail::VtrCompressor codec =
      ascii ? detail::VtrCompressor::None : detail::VtrCompressor(int(compression));
  const bool compressed = codec != detail::VtrCompressor::None;
  const BlobMaker blobs(file, codec, headerType == VtrHeaderType::UInt64);
  const bool f64 = valueType == VtrValueType::Float64;
  const std::vector<double> widened =
      f64 ? std::vector<double>(field.values().begin(), field.values().end()) : std::vector<double>();

  std::string extent;
  for (int a = 0; a < 3; ++a) extent += (a ? " 0 " : "0 ") + std::to_string(lattice.nodeCount(a) - 1);
  const std::string name = field.name().empty() ? "scalars" : field.name();
  std::string head =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"RectilinearGrid\" version=\"1.0\" byte_order=\"";
  head += std::endian::native == std::endian::big ? "BigEndian" : "LittleEndian";
  head += headerType == VtrHeaderType::UInt64 ? "\" header_type=\"UInt64\"" : "\" header_type=\"UInt32\"";
  head += compressed ? std::string(" compressor=\"") + detail::vtrCompressorName(codec) + "\">\n" : ">\n";
  head += "  <RectilinearGrid WholeExtent=\"" + extent + "\">\n    <Piece Extent=\"" + extent + "\">\n";

  std::vector<std::string> appendedParts;
  std::size_t offset = 0;
  // One DataArray: its start tag, then inline data or an offset into the appended block.
  auto dataArray = [&](const char* type, const std::string& arrayName, std::string_view bytes,
                       auto asciiValues) {
    const char* format = ascii ? "ascii" : appended ? "appended" : "binary";
    head += std::string("        <DataArray type=\"") + type + "\" Name=\"" + xmlEscape(arrayName) +
            "\" format=\"" + format + "\"";
    if (ascii) {
      head += ">\n";
      asciiValues(head);
      head += "        </DataArray>\n";
      return;
    }
    const Blob blob = blobs.make(bytes.data(), bytes.size());
    std::string data = !base64Data  ? blob.header + blob.body
                       : compressed ? detail::encodeBase64(blob.header) + detail::encodeBase64(blob.body)
                                    : detail::encodeBase64(blob.header + blob.body);
    if (appended) {
      head += " offset=\"" + std::to_string(offset) + "\"/>\n";
      offset += data.size();
      appendedParts.push_back(std::move(data));
    } else {
      head += ">\n          " + data + "\n        </DataArray>\n";
    }
  };

  head += "      <PointData Scalars=\"" + xmlEscape(name) + "\">\n";
  if (f64) {
    dataArray("Float64", name, bytesOf(widened),
              [&](std::string& out) { appendAscii(out, widened, "          "); });
  } else {
    dataArray("Float32", name, bytesOf(field.values()),
              [&](std::string& out) { appendAscii(out, field.values(), "          "); });
  }
  head += "      </PointData>\n      <CellData>\n      </CellData>\n      <Coordinates>\n";
  static const char* kCoordNames[3] = {"x_coordinates", "y_coordinates", "z_coordinates"};
  for (int a = 0; a < 3; ++a) {
    const std::vector<double>& c = lattice.coords(a);
    dataArray("Float64", kCoordNames[a], bytesOf(c),
              [&](std::string& out) { appendAscii(out, c, "          "); });
  }
  head += "      </Coordinates>\n    </Piece>\n  </RectilinearGrid>\n";
  if (appended) {
    head += encoding == VtrEncoding::AppendedRaw ? "  <AppendedData encoding=\"raw\">\n   _"
                                                 : "  <AppendedData encoding=\"base64\">\n   _";
    appendedParts.push_back("\n  </AppendedData>\n</VTKFile>\n");
  } else {
    head += "</VTKFile>\n";
  }
  writeFile(file, head, appendedParts);
}

void writePvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries) {
  std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"";
  text += std::endian::native == std::endian::big ? "BigEndian\">\n" : "LittleEndian\">\n";
  text += "  <Collection>\n";
  char num[64];
  for (const PvdEntry& e : entries) {
    if (!std::isfinite(e.time))
      throw InputError(
          file.string() +
          ": cannot write a DataSet with a non-finite time; every time step needs a finite time");
    if (e.file.empty()) throw InputError(file.string() + ": cannot write a DataSet with an empty file name");
    if (e.part < 0)
      throw InputError(file.string() + ": cannot write a DataSet with negative part " +
                       std::to_string(e.part));
    const auto r = std::to_chars(num, num + sizeof num, e.time);
    text += "    <DataSet timestep=\"" + std::string(num, r.ptr) + "\" group=\"\" part=\"" +
            std::to_string(e.part) + "\" file=\"" + xmlEscape(e.file.generic_string()) + "\"/>\n";
  }
  text += "  </Collection>\n</VTKFile>\n";
  writeFile(file, text, {});
}

}  // namespace voxsurf
