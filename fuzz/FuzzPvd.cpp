// libFuzzer target: the ParaView .pvd collection reader.
#include "FuzzInput.h"
#include "base/Error.h"
#include "volumeio/PvdReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = voxsurf::fuzz::writeInput(data, size, ".pvd");
  try {
    (void)voxsurf::readPvd(file);
  } catch (const voxsurf::InputError&) {
  }
  return 0;
}
