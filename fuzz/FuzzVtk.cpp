// libFuzzer target: the legacy VTK rectilinear reader.
#include "FuzzInput.h"
#include "base/Error.h"
#include "volumeio/VtkRectilinear.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = voxsurf::fuzz::writeInput(data, size, ".vtk");
  try {
    (void)voxsurf::readVtkRectilinear(file);
  } catch (const voxsurf::InputError&) {
  }
  return 0;
}
