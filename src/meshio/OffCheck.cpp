// OFF pre-check. OpenMesh's OFF reader trusts the header counts: it reserves memory for them
// (2e9 vertices is std::bad_alloc), reads exactly that many faces even past the end of the file
// (a failed `>>` leaves the previous face's indices in place, so a short file repeats its last
// face hundreds of times), does not skip '#' comments (the stream fails and the rest is
// garbage), and hands every vertex index on unchecked. This walks the file as that reader does
// (ASCII: `>>` tokens, the rest of a vertex line and of a COFF face line dropped; binary: 32-bit
// little-endian values) and refuses all of that with the line or record.
#include <cstdint>
#include <fstream>
#include <limits>
#include <string>

#include "base/Error.h"
#include "meshio/MeshFileChecks.h"
#include "meshio/TextTokens.h"

namespace voxsurf::detail {
namespace {

namespace fs = std::filesystem;

/// The header keyword's flags as OpenMesh's OFF reader parses them: [ST][C][N][4][n]OFF[ BINARY].
struct OffHeader {
  bool texcoords = false, colors = false, normals = false, binary = false;
  std::string keyword;
};

std::optional<OffHeader> parseHeaderLine(std::string line) {
  OffHeader h;
  h.keyword = excerpt(line, 20);
  std::size_t p = 0;
  const auto flag = [&](const char* text) {
    const std::size_t n = std::char_traits<char>::length(text);
    if (line.compare(p, n, text) != 0) return false;
    p += n;
    return true;
  };
  h.texcoords = flag("ST");
  h.colors = flag("C");
  h.normals = flag("N");
  if (flag("4") || flag("n")) return std::nullopt;  // 4D or nD vertices: OpenMesh refuses the file itself
  if (line.compare(p, 3, "OFF") != 0) return std::nullopt;
  h.binary = line.size() >= p + 4 + 6 && line.compare(p + 4, 6, "BINARY") == 0;
  return h;
}

class OffWalk {
 public:
  OffWalk(const fs::path& file, const OffHeader& header) : m_file(file), m_header(header) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(quotedMeshFile(m_file) + ": " + where + what);
  }

  /// Vertex and face counts against the bytes left: at least `vertexBytes` per vertex and
  /// `faceBytes` per face, before OpenMesh reserves memory for them.
  void checkCounts(std::uint64_t nV, std::uint64_t nF, std::uint64_t vertexBytes, std::uint64_t faceBytes,
                   std::uint64_t bodyBytes, std::uint64_t slack) const {
    const std::uint64_t needed = nV * vertexBytes + nF * faceBytes;
    if (needed > bodyBytes + slack) {
      fail("", "the header declares " + std::to_string(nV) + " vertices and " + std::to_string(nF) +
                   " faces, which need at least " + std::to_string(needed) + " bytes, but only " +
                   std::to_string(bodyBytes) +
                   " follow the header; the file is truncated or its counts are wrong");
    }
  }

  std::size_t ascii(std::ifstream& in, std::uint64_t fileSize) const {
    TokenReader t(in);
    t.skipRestOfLine();  // the header keyword line, as OpenMesh's getline
    std::uint64_t counts[3] = {};
    const char* names[3] = {"vertex count", "face count", "edge count"};
    std::string_view token;
    for (int k = 0; k < 3; ++k) {
      if (!t.next(token))
        fail("", "the file ends before the " + std::string(names[k]) + " (line 2: 'V F E')");
      const auto v = parseIntegerToken(token);
      if (!token.empty() && token[0] == '#') {
        fail("line " + std::to_string(t.line()) + ": ",
             "OpenMesh's OFF reader does not skip '#' comments; remove the comment line(s)");
      }
      if (!v || *v < 0 || *v > std::numeric_limits<std::uint32_t>::max()) {
        fail("line " + std::to_string(t.line()) + ": ",
             std::string(names[k]) + " '" + excerpt(token, 20) + "' is not a whole number in 0..4294967295");
      }
      counts[k] = std::uint64_t(*v);
    }
    const std::uint64_t nV = counts[0], nF = counts[1];
    checkCounts(nV, nF, 6, 8, fileSize - std::min(fileSize, t.offset()), 1);  // "0 0 0\n", "3 0 1 2\n"

    const int coordinates = m_header.normals ? 6 : 3;
    for (std::uint64_t i = 0; i < nV; ++i) {
      for (int k = 0; k < coordinates; ++k) {
        if (!t.next(token)) {
          fail("", "the file ends after " + std::to_string(i) + " of the " + std::to_string(nV) +
                       " vertices its header declares; it is truncated or the vertex count is wrong");
        }
        if (token[0] == '#') {
          fail("line " + std::to_string(t.line()) + ": ",
               "OpenMesh's OFF reader does not skip '#' comments; remove the comment");
        }
        if (!parseFloatToken(token)) {
          fail("line " + std::to_string(t.line()) + ": ",
               "vertex " + std::to_string(i) + " has '" + excerpt(token, 20) +
                   "' where a finite number is needed; OpenMesh's reader would misread every value after it");
        }
      }
      t.skipRestOfLine();  // colours / texture coordinates, read by OpenMesh from the rest of the line
    }
    for (std::uint64_t f = 0; f < nF; ++f) {
      const auto ends = [&] {
        fail("", "the file ends after " + std::to_string(f) + " of the " + std::to_string(nF) +
                     " faces its header declares; it is truncated or the face count is wrong");
      };
      if (!t.next(token)) ends();
      const std::string where = "line " + std::to_string(t.line()) + ": face " + std::to_string(f) + ": ";
      const auto corners = parseIntegerToken(token);
      if (!corners || *corners < 0) fail(where, "'" + excerpt(token, 20) + "' is not a corner count");
      for (long long c = 0; c < *corners; ++c) {
        if (!t.next(token)) ends();
        const auto index = parseIntegerToken(token);
        if (!index || *index < 0 || std::uint64_t(*index) >= nV) {
          fail(where, "vertex index '" + excerpt(token, 20) + "' is not one of the file's vertices 0.." +
                          std::to_string(nV == 0 ? 0 : nV - 1) + " (OFF indices start at 0)");
        }
      }
      if (m_header.colors) {
        t.skipRestOfLine();  // the face colour, read by OpenMesh from the rest of the line
      } else if (t.lineHasMore()) {
        std::size_t extra = 0;
        while (t.nextOnLine(token)) ++extra;
        fail(where,
             "the face line has " + std::to_string(extra) +
                 " value(s) after its vertex indices (a face colour?) but the header is '" +
                 m_header.keyword +
                 "'; OpenMesh reads per-face colours only with a 'COFF' header, so change the first line to "
                 "COFF");
      }
    }
    return std::size_t(nF);
  }

  std::size_t binary(std::ifstream& in, std::uint64_t fileSize) const {
    std::string line;
    std::getline(in, line);
    std::uint64_t offset = std::uint64_t(in.tellg());
    auto readU32 = [&](std::uint32_t& v) {
      unsigned char b[4];
      if (!in.read(reinterpret_cast<char*>(b), 4)) return false;
      v = std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
          std::uint32_t(b[3]) << 24;
      offset += 4;
      return true;
    };
    std::uint32_t nV = 0, nF = 0, nE = 0;
    if (!readU32(nV) || !readU32(nF) || !readU32(nE))
      fail("", "the binary header ends before its vertex, face and edge counts");
    const std::uint64_t vertexBytes =
        4 * (3 + (m_header.normals ? 3 : 0) + (m_header.colors ? 3 : 0) + (m_header.texcoords ? 2 : 0));
    const std::uint64_t colorBytes = m_header.colors ? 12 : 0;
    checkCounts(nV, nF, vertexBytes, 4 + colorBytes, fileSize - std::min(fileSize, offset), 0);
    offset += std::uint64_t(nV) * vertexBytes;
    in.seekg(std::streamoff(offset));
    for (std::uint64_t f = 0; f < nF; ++f) {
      const std::string where = "face " + std::to_string(f) + " (byte " + std::to_string(offset) + "): ";
      std::uint32_t corners = 0;
      if (!readU32(corners) || offset + 4ull * corners + colorBytes > fileSize) {
        fail("", "the file ends in face " + std::to_string(f) + " of the " + std::to_string(nF) +
                     " faces its header declares; it is truncated or the face count is wrong");
      }
      for (std::uint32_t c = 0; c < corners; ++c) {
        std::uint32_t index = 0;
        readU32(index);
        if (index >= nV) {
          fail(where, "vertex index " + std::to_string(index) + " is not one of the file's vertices 0.." +
                          std::to_string(nV == 0 ? 0 : nV - 1));
        }
      }
      offset += colorBytes;
      in.seekg(std::streamoff(offset));
    }
    return nF;
  }

 private:
  const fs::path& m_file;
  const OffHeader& m_header;
};

}  // namespace

std::optional<std::size_t> checkOffFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string first;
  if (!in || !std::getline(in, first)) return std::nullopt;
  const std::optional<OffHeader> header = parseHeaderLine(first);
  if (!header) return std::nullopt;
  const std::uint64_t size = fs::file_size(file);
  in.clear();
  in.seekg(0);
  const OffWalk walk(file, *header);
  return header->binary ? walk.binary(in, size) : walk.ascii(in, size);
}

}  // namespace voxsurf::detail
