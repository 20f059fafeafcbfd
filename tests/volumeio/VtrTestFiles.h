#pragma once
// Test helpers for the VTK XML tests: hand-made .vtr files built by code that shares nothing
// with src/volumeio (byte order by shifts, base64 by a bit buffer, zlib blocks by compress2),
// with every header word open to tampering.
#include <zlib.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "volumeio/VtkTestFiles.h"
#include "volumeio/VtrWriter.h"

namespace voxsurf::test {

/// Bytes of `v` in the file's byte order.
template <class T>
std::string orderedBytes(T v, bool bigEndianOrder) {
  std::string b = bigEndian(v);
  if (!bigEndianOrder) std::reverse(b.begin(), b.end());
  return b;
}

template <class T>
std::string orderedBytes(const std::vector<T>& v, bool bigEndianOrder) {
  std::string out;
  for (const T x : v) out += orderedBytes(x, bigEndianOrder);
  return out;
}

/// RFC 4648 base64 with '=' padding.
inline std::string toBase64(const std::string& bytes) {
  static const std::string kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::uint32_t buffer = 0;
  int bits = 0;
  for (const char c : bytes) {
    buffer = (buffer << 8) | static_cast<unsigned char>(c);
    bits += 8;
    while (bits >= 6) {
      bits -= 6;
      out.push_back(kAlphabet[(buffer >> bits) & 63]);
    }
  }
  if (bits > 0) out.push_back(kAlphabet[(buffer << (6 - bits)) & 63]);
  while (out.size() % 4 != 0) out.push_back('=');
  return out;
}

inline std::string zlibCompress(const std::string& bytes) {
  uLongf size = compressBound(uLong(bytes.size()));
  std::string out(size, '\0');
  EXPECT_EQ(compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                      reinterpret_cast<const Bytef*>(bytes.data()), uLong(bytes.size()), 9),
            Z_OK);
  out.resize(size);
  return out;
}

/// One binary DataArray payload in VTK's layout: header words, then data or zlib blocks.
struct Payload {
  bool header64 = true;
  bool big = false;
  bool zlib = false;
  std::vector<std::uint64_t> header;  ///< [bytes] or [nblocks, blockSize, lastBlockSize, compressed sizes...]
  std::string body;

  std::string words() const {
    std::string out;
    for (const std::uint64_t w : header)
      out += header64 ? orderedBytes(w, big) : orderedBytes(std::uint32_t(w), big);
    return out;
  }
  std::string raw() const { return words() + body; }
  /// VTK: uncompressed header and data are one base64 stream, compressed ones two.
  std::string base64() const { return zlib ? toBase64(words()) + toBase64(body) : toBase64(raw()); }
};

inline Payload makePayload(const std::string& data, bool zlib, bool header64, bool big,
                           std::size_t blockSize) {
  Payload p{header64, big, zlib, {}, {}};
  if (!zlib) {
    p.header = {data.size()};
    p.body = data;
    return p;
  }
  p.header = {(data.size() + blockSize - 1) / blockSize, blockSize, data.size() % blockSize};
  for (std::size_t at = 0; at < data.size(); at += blockSize) {
    const std::string z = zlibCompress(data.substr(at, blockSize));
    p.header.push_back(z.size());
    p.body += z;
  }
  return p;
}

struct TestArray {
  std::string type;  ///< "Float32", ...
  std::string name;
  std::string bytes;  ///< values in the file's byte order
  std::string ascii;  ///< the same values as text
  int components = 1;
};

template <class T>
TestArray testArray(const std::string& type, const std::string& name, const std::vector<T>& v, bool big,
                    int comps = 1) {
  TestArray a{type, name, orderedBytes(v, big), "", comps};
  char buf[64];
  for (const T x : v) {
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    a.ascii += std::string(buf, r.ptr) + " ";
  }
  return a;
}

struct TestLayout {
  VtrEncoding encoding = VtrEncoding::AppendedRaw;
  bool zlib = false;
  bool header64 = true;
  bool big = false;
  std::size_t blockSize = 32768;
};

/// A whole .vtr file. `tamper(payload, index)` may edit each binary payload before it is
/// encoded (index counts point arrays, then the x, y, z coordinates).
inline std::string buildVtr(const TestLayout& layout, const std::string& extent,
                            const std::vector<TestArray>& point, const std::array<TestArray, 3>& coords,
                            const std::string& scalars = "",
                            const std::function<void(Payload&, std::size_t)>& tamper = {}) {
  const bool appended =
      layout.encoding == VtrEncoding::AppendedRaw || layout.encoding == VtrEncoding::AppendedBase64;
  std::string appendedData;
  std::size_t index = 0;
  auto element = [&](const TestArray& a) {
    std::string s = "        <DataArray type=\"" + a.type + "\" Name=\"" + a.name +
                    "\" NumberOfComponents=\"" + std::to_string(a.components) + "\" format=\"";
    if (layout.encoding == VtrEncoding::Ascii) {
      ++index;
      return s + "ascii\">\n          " + a.ascii + "\n        </DataArray>\n";
    }
    Payload p = makePayload(a.bytes, layout.zlib, layout.header64, layout.big, layout.blockSize);
    if (tamper) tamper(p, index);
    ++index;
    if (!appended) return s + "binary\">\n          " + p.base64() + "\n        </DataArray>\n";
    s += "appended\" offset=\"" + std::to_string(appendedData.size()) + "\"/>\n";
    appendedData += layout.encoding == VtrEncoding::AppendedRaw ? p.raw() : p.base64();
    return s;
  };
  std::string t = "<?xml version=\"1.0\"?>\n<VTKFile type=\"RectilinearGrid\" version=\"1.0\" byte_order=\"" +
                  std::string(layout.big ? "BigEndian" : "LittleEndian") + "\" header_type=\"" +
                  (layout.header64 ? "UInt64" : "UInt32") + "\"" +
                  (layout.zlib ? " compressor=\"vtkZLibDataCompressor\"" : "") + ">\n";
  t += "  <RectilinearGrid WholeExtent=\"" + extent + "\">\n    <Piece Extent=\"" + extent + "\">\n";
  t += scalars.empty() ? "      <PointData>\n" : "      <PointData Scalars=\"" + scalars + "\">\n";
  for (const auto& a : point) t += element(a);
  t += "      </PointData>\n      <Coordinates>\n";
  for (const auto& a : coords) t += element(a);
  t += "      </Coordinates>\n    </Piece>\n  </RectilinearGrid>\n";
  if (appended) {
    t += std::string("  <AppendedData encoding=\"") +
         (layout.encoding == VtrEncoding::AppendedRaw ? "raw" : "base64") + "\">\n   _" + appendedData +
         "\n  </AppendedData>\n";
  }
  return t + "</VTKFile>\n";
}

// --- The hand grid: 3 x 2 x 2 nodes, node (i,j,k) holds i + 3j + 6k except (2,1,1) = 11.5 ---

inline std::vector<float> handValues() {
  std::vector<float> v;
  for (int n = 0; n < 12; ++n) v.push_back(float(n));
  v[11] = 11.5f;
  return v;
}
inline const std::vector<float> kHandX{0.0f, 0.5f, 2.0f};
inline const std::vector<double> kHandY{-1.0, 1.0};
inline const std::vector<std::int32_t> kHandZ{10, 20};
inline const std::string kHandExtent = "0 2 0 1 0 1";

inline std::array<TestArray, 3> handCoords(bool big) {
  return {testArray("Float32", "x", kHandX, big), testArray("Float64", "y", kHandY, big),
          testArray("Int32", "z", kHandZ, big)};
}

inline std::string handVtr(const TestLayout& layout,
                           const std::function<void(Payload&, std::size_t)>& tamper = {}) {
  return buildVtr(layout, kHandExtent, {testArray("Float32", "density", handValues(), layout.big)},
                  handCoords(layout.big), "density", tamper);
}

}  // namespace voxsurf::test
