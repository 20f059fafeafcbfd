#pragma once
// A whole input file as read-only bytes, read into memory (the volume and mesh readers).
//
// The file is read, not memory-mapped: a mapped file that another process truncates in place
// (a simulation rewriting its output, a copy still in progress) kills the reader with SIGBUS
// on the next touch of a vanished page, and no parser check can prevent that. A file that
// changes size while it is read yields the bytes that were there (a shorter file reads short,
// and its parser reports it as truncated). The buffer is not zero-filled and asks for huge
// pages, so reading costs about one copy out of the page cache.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string_view>

namespace voxsurf {

class FileBytes {
 public:
  /// Throws InputError "<file>: ..." if the file is missing, a directory or unreadable.
  /// `kind` names what the caller expected, for the directory message ("a .vtr file": "is a
  /// directory, not a .vtr file; give the path of a .vtr file"); by default "a file".
  explicit FileBytes(const std::filesystem::path& file, std::string_view kind = "a file");
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;

  std::string_view bytes() const { return {m_data.get(), m_size}; }

 private:
  std::unique_ptr<char[]> m_data;
  std::size_t m_size = 0;
};

}  // namespace voxsurf
