#pragma once
// Typed exceptions. The library throws and never exits; the CLI catches at the boundary and
// maps them to exit codes (cli/ExitCodes.h): InputError 2, OutputError 74, anything else 1.
#include <stdexcept>
#include <string>

namespace voxsurf {

/// Bad user input: a scene key, a file that is missing or malformed, an out-of-range value.
/// The message names the file (and line where known) and says what would fix it.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Failure while rendering or writing output (I/O errors, out of memory, ...).
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace voxsurf
