// Writer for legacy VTK RECTILINEAR_GRID files (coordinates as double, scalars as float).
#include <bit>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include "base/Error.h"
#include "volumeio/VtkRectilinear.h"

namespace voxsurf {
namespace {

/// Buffers output and writes it in large chunks.
class ChunkedWriter {
 public:
  explicit ChunkedWriter(std::ofstream& out) : m_out(out) { m_buf.reserve(kChunk + 64); }
  void put(std::string_view s) {
    m_buf += s;
    if (m_buf.size() >= kChunk) flush();
  }
  void flush() {
    m_out.write(m_buf.data(), std::streamsize(m_buf.size()));
    m_buf.clear();
  }

  /// ASCII: shortest text that reads back exactly at T's precision, 9 values a line.
  template <class T>
  void putAscii(const std::vector<T>& values) {
    char num[64];
    for (std::size_t i = 0; i < values.size(); ++i) {
      const auto r = std::to_chars(num, num + sizeof num, values[i]);
      m_buf.append(num, r.ptr);
      m_buf.push_back(i + 1 == values.size() || i % 9 == 8 ? '\n' : ' ');
      if (m_buf.size() >= kChunk) flush();
    }
    if (values.empty()) m_buf.push_back('\n');
  }

  /// BINARY: big-endian, followed by the newline VTK writes after a block.
  template <class T>
  void putBigEndian(const std::vector<T>& values) {
    using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    for (const T v : values) {
      Bits b;
      std::memcpy(&b, &v, sizeof v);
      if constexpr (std::endian::native == std::endian::little) {
        if constexpr (sizeof(T) == 4)
          b = __builtin_bswap32(b);
        else
          b = __builtin_bswap64(b);
      }
      char bytes[sizeof(T)];
      std::memcpy(bytes, &b, sizeof b);
      m_buf.append(bytes, sizeof bytes);
      if (m_buf.size() >= kChunk) flush();
    }
    m_buf.push_back('\n');
  }

 private:
  static constexpr std::size_t kChunk = std::size_t(1) << 20;
  std::ofstream& m_out;
  std::string m_buf;
};

/// VTK's name encoding: spaces, '%' and non-printable bytes become %XX.
std::string encodeVtkName(const std::string& name) {
  if (name.empty()) return "scalars";
  std::string out;
  static const char* hex = "0123456789ABCDEF";
  for (const char ch : name) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c <= ' ' || c > '~' || c == '%') {
      out.push_back('%');
      out.push_back(hex[c >> 4]);
      out.push_back(hex[c & 15]);
    } else {
      out.push_back(ch);
    }
  }
  return out;
}

}  // namespace

void writeVtkRectilinear(const std::filesystem::path& file, const ScalarField& field, VtkEncoding encoding) {
  const Lattice& lattice = field.lattice();
  if (lattice.totalNodes() == 0 || field.values().size() != lattice.totalNodes())
    throw InputError(file.string() + ": cannot write an empty scalar field (it has no lattice)");
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw RenderError(file.string() + ": cannot open for writing (" + std::strerror(errno) +
                      "); check that the directory exists and is writable");
  }
  const bool binary = encoding == VtkEncoding::Binary;
  ChunkedWriter w(out);
  w.put("# vtk DataFile Version 3.0\nvoxsurf scalar field\n");
  w.put(binary ? "BINARY\n" : "ASCII\n");
  w.put("DATASET RECTILINEAR_GRID\nDIMENSIONS " + std::to_string(lattice.nodeCount(0)) + " " +
        std::to_string(lattice.nodeCount(1)) + " " + std::to_string(lattice.nodeCount(2)) + "\n");
  static const char* kCoord[3] = {"X_COORDINATES ", "Y_COORDINATES ", "Z_COORDINATES "};
  for (int a = 0; a < 3; ++a) {
    w.put(kCoord[a] + std::to_string(lattice.nodeCount(a)) + " double\n");
    binary ? w.putBigEndian(lattice.coords(a)) : w.putAscii(lattice.coords(a));
  }
  w.put("POINT_DATA " + std::to_string(lattice.totalNodes()) + "\nSCALARS " + encodeVtkName(field.name()) +
        " float 1\nLOOKUP_TABLE default\n");
  binary ? w.putBigEndian(field.values()) : w.putAscii(field.values());
  w.flush();
  out.close();
  if (!out)
    throw RenderError(file.string() + ": write failed (" + std::strerror(errno) + "); check free disk space");
}

}  // namespace voxsurf
