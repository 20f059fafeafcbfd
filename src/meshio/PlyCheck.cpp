// PLY pre-check: the header (PlyHeader.cpp), then the element counts against the bytes that
// follow it (OpenMesh reserves memory for them first: 2e9 vertices is std::bad_alloc), then the
// body up to the faces, walked as OpenMesh's reader will: ASCII values as `>>` tokens (a value
// `>> float` cannot read, such as "nan", fails the stream and garbles the rest), binary values
// by their sizes. A file that ends early (OpenMesh stops quietly with fewer elements) or a face
// index past the vertices is refused with the element, record and line or byte offset.
#include <array>
#include <cstdint>
#include <fstream>
#include <string>

#include "base/Error.h"
#include "meshio/MeshFileChecks.h"
#include "meshio/PlyHeader.h"

namespace voxsurf::detail {
namespace {

namespace fs = std::filesystem;
using namespace ply;

[[noreturn]] void fail(const fs::path& file, const std::string& what) {
  throw InputError(quotedMeshFile(file) + ": " + what);
}

std::string recordName(const Element& e, std::uint64_t i) {
  return "element '" + e.name + "' " + std::to_string(i) + " (of " + std::to_string(e.count) + ")";
}

[[noreturn]] void endsEarly(const fs::path& file, const Element& e, std::uint64_t i) {
  fail(file, "the file ends in " + recordName(e, i) +
                 " declared by its header; it is truncated or the header count is wrong");
}

/// Smallest size of one record of `e`: binary, every scalar and list count; ASCII, 2 bytes
/// ("0 ") per scalar or list count.
std::uint64_t minimumRecordBytes(const Element& e, bool binary) {
  std::uint64_t bytes = 0;
  for (const Property& p : e.properties) bytes += binary ? sizeOf(p.countType.value_or(p.type)) : 2;
  return bytes;
}

void checkCounts(const fs::path& file, const Header& h, std::uint64_t bodyBytes) {
  const bool binary = h.format != Header::Format::Ascii;
  std::uint64_t needed = 0;
  std::string what;
  for (const Element& e : h.elements) {
    const std::uint64_t each = minimumRecordBytes(e, binary);
    needed += e.count * each;
    if (e.count > 0 && each > 0) {
      what += (what.empty() ? "" : ", ") + std::to_string(e.count) + " '" + e.name + "' of at least " +
              std::to_string(each) + " byte(s)";
    }
  }
  if (needed > bodyBytes + (binary ? 0 : 1)) {
    fail(file, "the header declares " + what + ", " + std::to_string(needed) + " bytes in all, but only " +
                   std::to_string(bodyBytes) + " follow it; the file is truncated or its counts are wrong");
  }
}

std::uint64_t vertexCount(const Header& h) {
  return h.vertexElement ? h.elements[*h.vertexElement].count : 0;
}

std::string indexProblem(long long index, std::uint64_t vertices) {
  if (index >= 0 && std::uint64_t(index) < vertices) return {};
  return "vertex index " + std::to_string(index) + " is not one of the file's vertices 0.." +
         std::to_string(vertices == 0 ? 0 : vertices - 1) + " (PLY indices start at 0)";
}

void walkAscii(const fs::path& file, const Header& h, TokenReader& t) {
  const std::uint64_t vertices = vertexCount(h);
  std::string_view token;
  for (const Element& e : h.elements) {
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (const Property& p : e.properties) {
        const auto bad = [&](const std::string& what) {
          fail(file, "line " + std::to_string(t.line()) + ": " + recordName(e, i) + ", property '" + p.name +
                         "': " + what);
        };
        if (!t.next(token)) endsEarly(file, e, i);
        if (!p.countType) {
          const bool number = p.role == Role::Coordinate || (p.role == Role::Color && isFloat(p.type));
          const bool integer = p.role == Role::TexNumber || (p.role == Role::Color && !isFloat(p.type));
          if (number && !parseFloatToken(token)) {
            bad("'" + excerpt(token, 20) +
                "' is not a finite number; OpenMesh's reader would misread every value after it");
          }
          if (integer && !parseIntegerToken(token)) bad("'" + excerpt(token, 20) + "' is not a whole number");
          continue;
        }
        const auto n = parseIntegerToken(token);
        if (!n || *n < 0) bad("list count '" + excerpt(token, 20) + "' is not a whole number >= 0");
        for (long long k = 0; k < *n; ++k) {
          if (!t.next(token)) endsEarly(file, e, i);
          if (p.role != Role::Indices) continue;
          const auto index = parseIntegerToken(token);
          if (!index) bad("vertex index '" + excerpt(token, 20) + "' is not a whole number");
          if (const std::string problem = indexProblem(*index, vertices); !problem.empty()) bad(problem);
        }
      }
    }
  }
}

class BinaryReader {
 public:
  BinaryReader(const fs::path& file, std::uint64_t offset, std::uint64_t size, bool bigEndian)
      : m_in(file, std::ios::binary), m_offset(offset), m_size(size), m_big(bigEndian) {
    m_in.seekg(std::streamoff(offset));
  }
  std::uint64_t offset() const { return m_offset; }
  bool skip(std::uint64_t bytes) {
    if (bytes > m_size - m_offset) return false;
    m_offset += bytes;
    m_in.seekg(std::streamoff(m_offset));
    return true;
  }
  /// An integer-typed value (list counts, indices); false at the end of the file.
  bool integer(Type type, long long& value) {
    const std::size_t n = sizeOf(type);
    std::array<unsigned char, 8> b{};
    if (n > m_size - m_offset || !m_in.read(reinterpret_cast<char*>(b.data()), std::streamsize(n)))
      return false;
    m_offset += n;
    std::uint64_t u = 0;
    for (std::size_t k = 0; k < n; ++k) u |= std::uint64_t(b[m_big ? n - 1 - k : k]) << (8 * k);
    if (isSigned(type) && n < 8 && (u >> (8 * n - 1)) != 0) u |= ~std::uint64_t(0) << (8 * n);  // sign-extend
    value = (long long)u;
    return true;
  }

 private:
  std::ifstream m_in;
  std::uint64_t m_offset, m_size;
  bool m_big;
};

void walkBinary(const fs::path& file, const Header& h, std::uint64_t size) {
  const std::uint64_t vertices = vertexCount(h);
  BinaryReader r(file, h.bodyOffset, size, h.format == Header::Format::BinaryBigEndian);
  for (const Element& e : h.elements) {
    bool lists = false;
    for (const Property& p : e.properties) lists = lists || p.countType.has_value();
    if (!lists) {  // fixed-size records
      const std::uint64_t each = minimumRecordBytes(e, true);
      if (!r.skip(e.count * each)) endsEarly(file, e, (size - r.offset()) / each);
      continue;
    }
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (const Property& p : e.properties) {
        if (!p.countType) {
          if (!r.skip(sizeOf(p.type))) endsEarly(file, e, i);
          continue;
        }
        long long n = 0;
        if (!r.integer(*p.countType, n)) endsEarly(file, e, i);
        if (n < 0) fail(file, recordName(e, i) + ": negative list count " + std::to_string(n));
        if (p.role != Role::Indices) {
          if (!r.skip(std::uint64_t(n) * sizeOf(p.type))) endsEarly(file, e, i);
          continue;
        }
        for (long long k = 0; k < n; ++k) {
          long long index = 0;
          const std::uint64_t at = r.offset();
          if (!r.integer(p.type, index)) endsEarly(file, e, i);
          if (const std::string problem = indexProblem(index, vertices); !problem.empty())
            fail(file, recordName(e, i) + " (byte " + std::to_string(at) + "): " + problem);
        }
      }
    }
  }
}

}  // namespace

std::optional<std::size_t> checkPlyFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  TokenReader t(in);
  const std::optional<Header> header = parseHeader(t, file);
  if (!header) return std::nullopt;
  const std::uint64_t size = fs::file_size(file);
  checkCounts(file, *header, size - std::min(size, header->bodyOffset));
  if (header->format == Header::Format::Ascii) {
    walkAscii(file, *header, t);
  } else {
    walkBinary(file, *header, size);
  }
  return header->faceElement ? std::size_t(header->elements[*header->faceElement].count) : 0;
}

}  // namespace voxsurf::detail
