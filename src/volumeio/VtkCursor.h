#pragma once
// Internal to volumeio: a read cursor over a whole legacy VTK file held in memory.
//
// Legacy VTK mixes line-oriented keyword lines with data blocks. Keyword lines are read whole
// (nextLineTokens). ASCII data is a run of whitespace-separated numbers that ignores line
// breaks; BINARY data is raw big-endian bytes starting right after the newline that ends the
// keyword line (the newline VTK writes after each block is skipped as whitespace by the next
// keyword read). Errors name the file and the keyword line being processed.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "volumeio/VtkTypes.h"

namespace voxsurf::detail {

class VtkCursor {
 public:
  VtkCursor(std::string_view text, std::filesystem::path file) : m_text(text), m_file(std::move(file)) {}

  void setBinary(bool binary) { m_binary = binary; }
  bool binary() const { return m_binary; }
  const std::filesystem::path& file() const { return m_file; }

  /// The next line without its line break (and trailing '\r'); false at end of file.
  bool nextRawLine(std::string_view& line);
  /// Tokens of the next non-blank line; the line break is consumed. Empty at end of file.
  std::vector<std::string_view> nextLineTokens();
  /// The next whitespace-delimited token (at most 64 bytes), not consumed; empty at end of file.
  std::string_view peekToken() const;

  /// Reads `count` values stored as `type` (numeric types only) into `out`. `what` names the
  /// array in error messages ("X_COORDINATES", "SCALARS 'rho'").
  void readValues(VtkType type, std::size_t count, float* out, const std::string& what);
  void readValues(VtkType type, std::size_t count, double* out, const std::string& what);
  /// Steps over `count` values of any type, checking numeric ASCII values parse.
  void skipValues(VtkType type, std::size_t count, const std::string& what);
  /// Steps over raw bytes (BINARY COLOR_SCALARS and LOOKUP_TABLE blocks).
  void skipBytes(std::size_t count, const std::string& what);
  /// Throws unless `count` values of `type` can still fit in the file (guards allocations).
  void requireRoom(VtkType type, std::size_t count, const std::string& what);

  /// Start of the last keyword line, which error messages cite; restore it to cite an earlier line.
  std::size_t lineMark() const { return m_lineStart; }
  void setLineMark(std::size_t mark) { m_lineStart = mark; }

  /// Throws InputError "<file>: <location>: <problem>" (location: the current keyword line).
  [[noreturn]] void fail(const std::string& problem) const;

 private:
  template <class T>
  void readAscii(VtkType type, std::size_t count, T* out, const std::string& what);
  template <class T>
  void readBinary(VtkType type, std::size_t count, T* out, const std::string& what);
  void skipAsciiTokens(std::size_t count, const std::string& what);
  void skipBinaryStrings(std::size_t count, const std::string& what);
  [[noreturn]] void failTruncated(const std::string& what, std::size_t expected, std::size_t found,
                                  const std::string& next) const;
  std::string location() const;
  std::size_t remaining() const { return m_text.size() - m_pos; }

  std::string_view m_text;
  std::filesystem::path m_file;
  std::size_t m_pos = 0;
  std::size_t m_lineStart = 0;                    ///< start of the last keyword line (for messages)
  std::size_t m_firstBinary = std::string::npos;  ///< after this, line numbers mean nothing
  bool m_binary = false;
};

}  // namespace voxsurf::detail
