// libFuzzer target: the VTK XML .vtr reader (every encoding and compressor).
#include "FuzzInput.h"
#include "base/Error.h"
#include "volumeio/VtrReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = voxsurf::fuzz::writeInput(data, size, ".vtr");
  try {
    (void)voxsurf::readVtr(file);
  } catch (const voxsurf::InputError&) {
  }
  return 0;
}
