#include "imageio/AtomicFile.h"

#include <unistd.h>

#include <atomic>
#include <string>
#include <system_error>

#include "base/OutputError.h"

namespace voxsurf::detail {

namespace fs = std::filesystem;

fs::path temporaryPathFor(const fs::path& target) {
  static std::atomic<unsigned long> counter{0};
  fs::path name = target.filename();
  name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return target.parent_path() / name;
}

void writeFileAtomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  const auto fail = [&](const std::string& cause) {
    throw OutputError("cannot write '" + target.string() + "': " + cause);
  };
  if (target.filename().empty()) fail("the path names a directory, not a file");

  std::error_code ec;
  const fs::path parent = target.parent_path();
  if (!parent.empty()) {
    fs::create_directories(parent, ec);
    if (ec) fail("cannot create directory '" + parent.string() + "': " + ec.message());
  }

  const fs::path temporary = temporaryPathFor(target);
  std::string cause;
  try {
    write(temporary);
    fs::rename(temporary, target);
    return;
  } catch (const std::exception& e) {
    cause = e.what();
  } catch (...) {
    cause = "unknown error";
  }
  fs::remove(temporary, ec);  // best effort; the original error is the one worth reporting
  fail(cause);
}

}  // namespace voxsurf::detail
