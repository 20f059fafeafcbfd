// libFuzzer target: the mesh loader (pre-checks, OpenMesh's readers, double positions,
// triangulation). The first byte picks the format, the rest is the file.
#include "FuzzInput.h"
#include "base/Error.h"
#include "meshio/MeshLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kExtensions[] = {".obj", ".off", ".ply", ".stl", ".om"};
  const auto file = voxsurf::fuzz::writeInput(data + 1, size - 1, kExtensions[data[0] % 5]);
  try {
    (void)voxsurf::loadMesh(file);
  } catch (const voxsurf::InputError&) {
  }
  return 0;
}
