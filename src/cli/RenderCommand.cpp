#include "cli/RenderCommand.h"

#include "cli/AnimationCommand.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <string>
#include <system_error>
#include <vector>

#include "base/Error.h"
#include "imageio/ExrWriter.h"
#include "imageio/PngWriter.h"
#include "render/Renderer.h"
#include "scene/PreparedScene.h"
#include "scene/SceneLoader.h"
#include "surface/IndexBuilder.h"

namespace voxsurf::cli {

namespace {
double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void applyOverrides(const RenderArgs& args, Scene& scene) {
  if (args.out) scene.output.exr = *args.out;
  if (args.png) scene.output.png = *args.png;
  if (args.threads) scene.settings.threads = *args.threads;
  if (args.step) scene.settings.step = *args.step;
  if (args.width) scene.settings.width = *args.width;
  if (args.height) scene.settings.height = *args.height;
  if (args.index) scene.settings.indexBuilder = *parseIndexBuilder(*args.index);
  if (scene.output.exr.extension() != ".exr")
    throw UsageError("output path '" + scene.output.exr.string() + "' must end in .exr");
}

/// Throws RenderError before anything is rendered when `target` obviously cannot be written: it
/// is a directory, or the nearest existing ancestor of its directory is not a writable
/// directory. The EXR and PNG are renamed into place one after the other, so without this check
/// a PNG failing after the EXR was written would leave a failed run's EXR behind.
void checkWritable(const std::filesystem::path& target) {
  namespace fs = std::filesystem;
  const auto fail = [&](const std::string& cause) {
    throw RenderError("cannot write '" + target.string() + "': " + cause);
  };
  std::error_code ec;
  if (fs::is_directory(target, ec)) fail("it is a directory");
  fs::path dir = target.parent_path();
  while (!dir.empty() && !fs::exists(dir, ec) && dir.parent_path() != dir) dir = dir.parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec)) fail("'" + dir.string() + "' is not a directory");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    fail("directory '" + dir.string() + "' is not writable (" + std::strerror(errno) + ")");
}
}  // namespace

void runRender(const RenderArgs& args) {
  const bool tty = !args.quiet && isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  Scene scene = loadScene(args.scene);
  applyOverrides(args, scene);
  AnimationPlan plan = makePlan(scene, planOptions(args));
  if (plan.animated) {
    if (!args.quiet)
      for (const SceneObject& o : scene.objects)
        for (const std::string& w : o.warnings) std::fprintf(stderr, "voxsurf: warning: %s\n", w.c_str());
    runAnimation(args, scene, std::move(plan));
    return;
  }
  if (!args.noWrite) {
    checkWritable(scene.output.exr);
    if (scene.output.png) checkWritable(*scene.output.png);
  }
  if (!args.quiet)
    for (const SceneObject& o : scene.objects)
      for (const std::string& w : o.warnings) std::fprintf(stderr, "voxsurf: warning: %s\n", w.c_str());
  const double loadSeconds = seconds(t0);

  const auto t1 = std::chrono::steady_clock::now();
  const auto prepared = prepareScene(scene);
  const double prepSeconds = seconds(t1);

  std::mutex progressMutex;
  int lastPercent = -1;
  const ProgressFn progress = [&](double f) {
    if (!tty) return;
    const int pct = int(f * 100);
    std::lock_guard lock(progressMutex);
    if (pct == lastPercent) return;
    lastPercent = pct;
    std::fprintf(stderr, "\rrendering %s: %3d%%", args.scene.filename().string().c_str(), pct);
    std::fflush(stderr);
  };

  Image image;
  RenderStats stats;
  std::vector<double> times;
  for (int rep = 0; rep < args.repeat; ++rep) {
    lastPercent = -1;
    image = renderImage(prepared->renderScene, scene.camera, scene.settings, &stats, progress);
    times.push_back(stats.seconds);
  }
  if (tty) std::fprintf(stderr, "\r\033[K");
  std::sort(times.begin(), times.end());
  const double median = times[times.size() / 2];

  if (!args.noWrite) {
    // The EXR last: once it exists under its final name, the preview was written too.
    if (scene.output.png) writePngPreview(*scene.output.png, image, scene.settings.background);
    writeExr(scene.output.exr, image, scene.output.exrOptions);
  }
  if (args.quiet) return;
  const auto& is = prepared->accel.index.stats();
  const auto& L = prepared->accel.grid.lattice;
  std::fprintf(stderr, "voxsurf: %s %dx%d in %.3f s", args.scene.string().c_str(), scene.settings.width,
               scene.settings.height, median);
  if (args.repeat > 1)
    std::fprintf(stderr, " (median of %d, min %.3f, max %.3f)", args.repeat, times.front(), times.back());
  std::fprintf(stderr,
               "\n  load %.3f s, index %s over %dx%dx%d cells: %zu occupied, %zu entries, %.1f KiB, built in "
               "%.2f ms\n",
               loadSeconds, toString(prepared->accel.index.builder()), L.cellCount(0), L.cellCount(1),
               L.cellCount(2), is.occupiedCells, is.entries, double(is.bytes) / 1024.0,
               is.buildSeconds * 1e3);
  std::fprintf(stderr, "  prepare %.3f s, %zu triangles (%zu degenerate skipped), step %.5g\n", prepSeconds,
               prepared->surfaces.size(), prepared->surfaces.skippedDegenerate(), stats.step);
  std::fprintf(stderr, "  %llu rays, %llu volume samples (%.2f M samples/s), %llu triangle tests\n",
               (unsigned long long)stats.rays, (unsigned long long)stats.samples,
               double(stats.samples) / median / 1e6, (unsigned long long)stats.triangleTests);
  if (!args.noWrite) {
    std::fprintf(stderr, "  wrote %s", scene.output.exr.string().c_str());
    if (scene.output.png) std::fprintf(stderr, " and %s", scene.output.png->string().c_str());
    std::fprintf(stderr, "\n");
  }
}

}  // namespace voxsurf::cli
