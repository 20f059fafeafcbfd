#include "vdb/VdbFileCheck.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "base/Error.h"

namespace voxsurf {

namespace {

// The layout OpenVDB writes (io/Archive, io/GridDescriptor, MetaMap, Metadata), little-endian
// as OpenVDB writes it on every platform it supports:
//   header: int64 magic, uint32 format version, uint32 library major, uint32 minor,
//           char hasGridOffsets, [char compressed: versions 220-221], 36 chars of UUID
//   metadata: uint32 count, then per entry: string name, string type name, uint32 size + bytes
//   uint32 grid count (with grid offsets), then per grid, one after the other:
//     descriptor: string unique name, string type, string instance parent,
//                 int64 grid start, int64 data start, int64 end
//     at its start: [uint32 compression: versions >= 222], metadata, transform, topology;
//     the leaf data from its data start; the next descriptor at its end.
//   string: uint32 length + that many bytes.
constexpr std::int64_t kMagic = 0x56444220;  // "VDB " (OPENVDB_MAGIC)
constexpr std::uint32_t kOldestKnown = 220, kNewestKnown = 224;

class Reader {
 public:
  Reader(const std::filesystem::path& file, std::ifstream& in, std::uint64_t size)
      : m_file(file), m_in(in), m_size(size) {}

  std::uint64_t size() const { return m_size; }
  std::uint64_t pos() const { return m_pos; }

  /// Reads n bytes at the current position, or throws: the file ends before `what`.
  void read(void* out, std::uint64_t n, const std::string& what) {
    need(n, what);
    m_in.read(static_cast<char*>(out), std::streamsize(n));
    if (!m_in) fail("cannot read " + what + " at byte " + std::to_string(m_pos));
    m_pos += n;
  }
  template <typename T>
  T value(const std::string& what) {
    T v{};
    read(&v, sizeof(T), what);
    return v;
  }
  /// Skips n bytes, which must lie in the file before `limit`.
  void skip(std::uint64_t n, const std::string& what, std::uint64_t limit) {
    need(n, what, limit);
    seek(m_pos + n);
  }
  /// A length-prefixed string, read only up to kKeep bytes (the rest skipped).
  std::string string(const std::string& what, std::uint64_t limit) {
    const std::uint32_t n = value<std::uint32_t>("the length of " + what);
    need(n, what + " (" + std::to_string(n) + " bytes)", limit);
    constexpr std::uint32_t kKeep = 256;
    std::string s(std::min(n, kKeep), '\0');
    if (!s.empty()) read(s.data(), s.size(), what);
    if (n > kKeep) seek(m_pos + (n - kKeep));
    return s;
  }
  void seek(std::uint64_t p) {
    m_in.clear();
    m_in.seekg(std::streamoff(p));
    if (!m_in) fail("cannot seek to byte " + std::to_string(p));
    m_pos = p;
  }
  /// The metadata map at the current position, which must end before `limit`.
  void metadata(const std::string& whose, std::uint64_t limit) {
    const std::uint32_t count = value<std::uint32_t>("the metadata count of " + whose);
    // An entry takes at least 12 bytes (two empty strings and a size).
    if (std::uint64_t(count) * 12 > limit - std::min(limit, m_pos))
      fail("the metadata of " + whose + " claims " + std::to_string(count) + " entries at byte " +
           std::to_string(m_pos) + ", more than the " + std::to_string(limit - std::min(limit, m_pos)) +
           " bytes left for it can hold");
    for (std::uint32_t i = 0; i < count; ++i) {
      const std::string entry = "metadata entry " + std::to_string(i + 1) + " of " + whose;
      const std::string name = string("the name of " + entry, limit);
      const std::string type = string("the type name of " + entry, limit);
      const std::uint32_t bytes = value<std::uint32_t>("the value size of '" + name + "' (" + whose + ")");
      skip(bytes,
           "the value of '" + name + "' (" + type + ", " + std::to_string(bytes) + " bytes, " + whose + ")",
           limit);
    }
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError("'" + m_file.string() + "' is truncated or damaged: " + why + "; the file has " +
                     std::to_string(m_size) + " bytes. Write or copy it again");
  }

 private:
  void need(std::uint64_t n, const std::string& what, std::uint64_t limit = UINT64_MAX) {
    const std::uint64_t end = std::min(limit, m_size);
    if (m_pos > end || n > end - m_pos) {
      if (end == m_size) fail("it ends before " + what + ", which starts at byte " + std::to_string(m_pos));
      fail(what + " at byte " + std::to_string(m_pos) + " runs past byte " + std::to_string(end) +
           ", where its part of the file ends");
    }
  }

  const std::filesystem::path& m_file;
  std::ifstream& m_in;
  std::uint64_t m_size;
  std::uint64_t m_pos = 0;
};

}  // namespace

void checkVdbFileFraming(const std::filesystem::path& file) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) return;  // OpenVDB's open reports it
  std::ifstream in(file, std::ios::binary);
  if (!in) return;
  Reader r(file, in, size);
  std::int64_t magic = 0;
  if (size < sizeof magic) {
    // OpenVDB compares the bytes it did not read too, and can take a few bytes of the magic
    // number for a VDB file with no grids.
    char head[sizeof magic] = {};
    in.read(head, std::streamsize(size));
    if (std::memcmp(head, &kMagic, std::size_t(size)) == 0)
      r.fail("it ends inside the magic number that starts a VDB file");
    return;  // not a VDB file: OpenVDB says so
  }
  r.read(&magic, sizeof magic, "the magic number");
  if (magic != kMagic) return;
  const std::uint32_t version = r.value<std::uint32_t>("the file format version");
  if (version < kOldestKnown || version > kNewestKnown) return;  // OpenVDB judges it
  r.value<std::uint32_t>("the library major version");
  r.value<std::uint32_t>("the library minor version");
  const bool offsets = r.value<char>("the grid offsets flag") != 0;
  if (version < 222) r.value<char>("the compression flag");
  char uuid[36];
  r.read(uuid, sizeof uuid, "the file's UUID");
  r.metadata("the file", size);
  if (!offsets) return;  // grids streamed one after another, with no positions to check
  const std::int32_t grids = r.value<std::int32_t>("the grid count");
  // A descriptor takes at least 36 bytes (three empty strings and three offsets).
  if (grids < 0 || std::uint64_t(grids) * 36 > size - r.pos())
    r.fail("the header claims " + std::to_string(grids) + " grids, more than the " +
           std::to_string(size - r.pos()) + " bytes after it can hold");
  for (std::int32_t g = 0; g < grids; ++g) {
    const std::string which = "grid " + std::to_string(g + 1) + " of " + std::to_string(grids);
    const std::string name = r.string("the name of " + which, size);
    const std::string whose = which + " ('" + name + "')";
    r.string("the type of " + whose, size);
    r.string("the instance parent of " + whose, size);
    const std::int64_t start = r.value<std::int64_t>("the start offset of " + whose);
    const std::int64_t data = r.value<std::int64_t>("the data offset of " + whose);
    const std::int64_t end = r.value<std::int64_t>("the end offset of " + whose);
    const auto at = [](std::int64_t p) { return std::to_string(p); };
    if (!(start >= std::int64_t(r.pos()) && start <= data && data <= end))
      r.fail("the offsets of " + whose + " (start " + at(start) + ", data " + at(data) + ", end " + at(end) +
             ") are not in order after its descriptor, which ends at byte " + std::to_string(r.pos()));
    if (std::uint64_t(end) > size) r.fail(whose + " ends at byte " + at(end) + ", past the end of the file");
    r.seek(std::uint64_t(start));
    if (version >= 222) r.skip(4, "the compression flags of " + whose, std::uint64_t(data));
    r.metadata(whose, std::uint64_t(data));
    r.seek(std::uint64_t(end));
  }
}

}  // namespace voxsurf
