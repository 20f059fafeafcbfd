#pragma once
// Shared by the libFuzzer targets: the readers take paths, so each input is written to one
// file per process (in $TMPDIR or /tmp) under the extension the reader dispatches on. Any
// InputError is the expected answer to a bad file; anything else escaping, a crash, a hang or a
// sanitizer report is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace voxsurf::fuzz {

inline std::filesystem::path inputFile(const std::string& extension) {
  const char* tmp = std::getenv("TMPDIR");
  return std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
         ("voxsurf-fuzz-" + std::to_string(::getpid()) + extension);
}

inline std::filesystem::path writeInput(const std::uint8_t* data, std::size_t size,
                                        const std::string& extension) {
  const std::filesystem::path file = inputFile(extension);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return file;
}

}  // namespace voxsurf::fuzz
