#pragma once
// Internal to volumeio: a whole input file as read-only bytes.
//
// On POSIX the file is memory-mapped (pre-faulted), which avoids zero-filling and copying a
// buffer the size of the file: for large volumes fresh-page faults, not parsing, dominated the
// load time. Elsewhere, or when mapping fails, the file is read into memory. Contract: the file
// must not be truncated while it is mapped (the process would get SIGBUS).
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace voxsurf::detail {

class MappedFile {
 public:
  /// Throws InputError "<file>: ..." if the file is missing, a directory or unreadable.
  /// `kind` names what the caller expected, for the directory message ("a .vtr file": "is a
  /// directory, not a .vtr file; give the path of a .vtr file"); by default "a file".
  explicit MappedFile(const std::filesystem::path& file, std::string_view kind = "a file");
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const { return m_bytes; }

 private:
  void* m_map = nullptr;
  std::size_t m_mapSize = 0;
  std::string m_copy;  ///< used when the file is not mapped
  std::string_view m_bytes;
};

/// Asks the OS to back [data, data + bytes) with huge pages (Linux; a no-op elsewhere). Call on
/// freshly reserved, not yet touched memory: it makes the first touch of big arrays far cheaper.
void adviseHugePages(void* data, std::size_t bytes);

}  // namespace voxsurf::detail
