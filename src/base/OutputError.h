#pragma once
// An output file could not be written (disk full, quota, permissions, a lost mount). A
// RenderError, told apart so that a farm can retry it: the same frame may well succeed once
// space is free or on another node (exit code 74, see docs/farms.md).
#include "base/Error.h"

namespace voxsurf {

class OutputError : public RenderError {
 public:
  using RenderError::RenderError;
};

}  // namespace voxsurf
