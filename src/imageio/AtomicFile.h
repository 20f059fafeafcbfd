#pragma once
// Write-to-temporary-then-rename, shared by the EXR and PNG writers so a reader (or a crashed
// render) never sees a half-written output file under its final name.
#include <filesystem>
#include <functional>

namespace voxsurf::detail {

/// Name of the temporary file used for `target`: same directory, "<filename>.tmp-<pid>-<n>" with a
/// per-process counter, so it never ends in the target's extension and concurrent writers (threads
/// or processes) never share one.
std::filesystem::path temporaryPathFor(const std::filesystem::path& target);

/// Creates missing parent directories of `target`, calls `write` with a fresh temporary path in
/// the same directory, then renames the temporary onto `target` (replacing an existing file).
/// If anything fails - directory creation, `write` throwing, or the rename - the temporary is
/// removed and RenderError is thrown naming `target` and the cause; `target` is left untouched.
/// A process killed mid-write can leave a "*.tmp-*" file behind; it is never the final name.
void writeFileAtomically(const std::filesystem::path& target,
                         const std::function<void(const std::filesystem::path& temporary)>& write);

}  // namespace voxsurf::detail
