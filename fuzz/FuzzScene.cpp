// libFuzzer target: the YAML scene parser (parse and key checks; no files are loaded).
#include <cstddef>
#include <cstdint>
#include <string>

#include "base/Error.h"
#include "scene/SceneParser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)voxsurf::detail::scene::parseSceneDesc(text, "/nonexistent", "fuzz.yaml");
  } catch (const voxsurf::InputError&) {
  }
  return 0;
}
