// STL face-record count. OpenMesh's STL reader takes a file as binary only when its size is
// exactly 84 + 50 * (the facet count), so it never trusts a count the size does not back; the
// count here only feeds the face-record bookkeeping.
#include <array>
#include <cstdint>
#include <fstream>
#include <string>

#include "base/Error.h"
#include "meshio/MeshFileChecks.h"
#include "meshio/TextTokens.h"

namespace voxsurf::detail {

namespace fs = std::filesystem;

std::optional<std::size_t> checkStlFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  const std::uintmax_t fileSize = fs::file_size(file);
  std::array<unsigned char, 84> header{};
  if (fileSize >= 84 && in.read(reinterpret_cast<char*>(header.data()), 84)) {
    const std::size_t n = std::size_t(header[80]) | std::size_t(header[81]) << 8 |
                          std::size_t(header[82]) << 16 | std::size_t(header[83]) << 24;
    if (fileSize == 84 + 50 * std::uintmax_t(n)) return n;  // binary STL
    // Not "solid ...": OpenMesh would read it as ASCII STL and find no facets, a misleading
    // "contains no faces" for what is a binary STL cut short (or with a wrong count).
    std::size_t first = 0;
    while (first < 80 &&
           (header[first] == ' ' || header[first] == '\t' || header[first] == '\r' || header[first] == '\n'))
      ++first;
    if (first + 5 > 84 || std::string(reinterpret_cast<const char*>(header.data()) + first, 5) != "solid")
      throw InputError(quotedMeshFile(file) +
                       ": a binary STL (it does not start with 'solid') whose header counts " +
                       std::to_string(n) + " triangle(s), " + std::to_string(84 + 50 * std::uintmax_t(n)) +
                       " bytes, but the file has " + std::to_string(fileSize) +
                       " bytes; the file is truncated or its count is wrong");
  }
  in.clear();
  in.seekg(0);
  std::size_t count = 0;
  TokenReader t(in);
  for (std::string_view token; t.next(token);) {
    if (token == "facet") ++count;
    t.skipRestOfLine();
  }
  return count;
}

}  // namespace voxsurf::detail
