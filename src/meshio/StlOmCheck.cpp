// STL and OM pre-checks. OpenMesh's STL reader takes a file as binary only when its size is
// exactly 84 + 50 * (the facet count), so it never trusts a count the size does not back; the
// count here only feeds the face-record bookkeeping. Its OM reader loops over the header's
// vertex, face and edge counts, some loops without an end-of-file test, so those are bounded by
// the file size first.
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

void checkOmFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::array<unsigned char, 16> h{};
  if (!in.read(reinterpret_cast<char*>(h.data()), 16) || h[0] != 'O' || h[1] != 'M')
    return;  // OpenMesh decides
  const std::uintmax_t size = fs::file_size(file);
  const char* names[3] = {"vertices", "faces", "edges"};
  for (int k = 0; k < 3; ++k) {
    const std::size_t at = 4 + 4 * std::size_t(k);
    const std::uint64_t n = std::uint64_t(h[at]) | std::uint64_t(h[at + 1]) << 8 |
                            std::uint64_t(h[at + 2]) << 16 | std::uint64_t(h[at + 3]) << 24;
    if (n > size) {
      throw InputError(quotedMeshFile(file) + ": the OM header declares " + std::to_string(n) + " " +
                       names[k] + " but the file has only " + std::to_string(size) +
                       " bytes; the file is corrupt or truncated");
    }
  }
}

}  // namespace voxsurf::detail
