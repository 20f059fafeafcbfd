#include "render/Renderer.h"

#include <atomic>
#include <chrono>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "base/Error.h"
#include "render/RayIntegrator.h"

namespace voxsurf {

namespace {
void checkScene(const RenderScene& scene, const RenderSettings& settings) {
  if (!scene.surfaces || !scene.accel) throw RenderError("renderImage: scene has no surface set or index");
  if (settings.tileSize < 1) throw InputError("render tile_size must be >= 1");
}

// In an arena of settings.threads, or in the caller's: inside the frame graph, threads waiting
// on the graph help render (a nested arena would get no free worker on a 2-core machine).
template <typename F>
void runParallel(const RenderSettings& settings, F&& run) {
  if (settings.threads > 0 && settings.threads != tbb::this_task_arena::max_concurrency()) {
    tbb::task_arena arena(settings.threads);
    arena.execute(run);
  } else {
    run();
  }
}

void sumStats(const tbb::enumerable_thread_specific<RayScratch>& scratches, RenderStats& stats) {
  stats.samples = 0;
  stats.triangleTests = 0;
  for (const auto& s : scratches) {
    stats.samples += s.samples;
    stats.triangleTests += s.triangleTests;
  }
}
}  // namespace

Image renderImage(const RenderScene& scene, const CameraDesc& cameraDesc, const RenderSettings& settings,
                  RenderStats* stats, const ProgressFn& progress) {
  checkScene(scene, settings);
  const auto start = std::chrono::steady_clock::now();
  const Camera camera(cameraDesc, settings.width, settings.height);
  const RayIntegrator integrator(scene, settings);
  Image image(settings.width, settings.height);

  const int tile = settings.tileSize;
  const int tilesX = (settings.width + tile - 1) / tile;
  const int tilesY = (settings.height + tile - 1) / tile;
  const int tiles = tilesX * tilesY;
  tbb::enumerable_thread_specific<RayScratch> scratches;
  std::atomic<int> done{0};

  auto body = [&](const tbb::blocked_range<int>& r) {
    RayScratch& scratch = scratches.local();
    for (int t = r.begin(); t != r.end(); ++t) {
      const int x0 = (t % tilesX) * tile, y0 = (t / tilesX) * tile;
      const int x1 = std::min(x0 + tile, settings.width), y1 = std::min(y0 + tile, settings.height);
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          Vec3 o, d;
          camera.ray(x + 0.5, y + 0.5, o, d);
          const RayResult rr = integrator.trace(o, d, camera.nearClip(), scratch);
          image.at(x, y) = rr.color;
          image.depthAt(x, y) = rr.depth;
        }
      const int n = ++done;
      if (progress) progress(double(n) / double(tiles));
    }
  };
  auto run = [&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, tiles, 1), body, tbb::simple_partitioner());
  };
  runParallel(settings, run);

  if (stats) {
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats->rays = std::uint64_t(settings.width) * std::uint64_t(settings.height);
    sumStats(scratches, *stats);
    stats->step = integrator.step();
  }
  return image;
}

std::vector<Rgba> renderPixels(const RenderScene& scene, const CameraDesc& cameraDesc,
                               const RenderSettings& settings, const std::vector<PixelXY>& pixels,
                               RenderStats* stats) {
  checkScene(scene, settings);
  const auto start = std::chrono::steady_clock::now();
  const Camera camera(cameraDesc, settings.width, settings.height);
  const RayIntegrator integrator(scene, settings);
  for (const PixelXY& p : pixels)
    if (p.x < 0 || p.y < 0 || p.x >= settings.width || p.y >= settings.height)
      throw RenderError("renderPixels: pixel (" + std::to_string(p.x) + "," + std::to_string(p.y) +
                        ") is outside the " + std::to_string(settings.width) + "x" +
                        std::to_string(settings.height) + " image");
  std::vector<Rgba> out(pixels.size());
  tbb::enumerable_thread_specific<RayScratch> scratches;
  const int n = int(pixels.size()), chunk = 64;
  auto run = [&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, (n + chunk - 1) / chunk, 1),
        [&](const tbb::blocked_range<int>& r) {
          RayScratch& scratch = scratches.local();
          for (int c = r.begin(); c != r.end(); ++c)
            for (int i = c * chunk; i < std::min(n, (c + 1) * chunk); ++i) {
              const PixelXY& p = pixels[std::size_t(i)];
              Vec3 o, d;
              camera.ray(p.x + 0.5, p.y + 0.5, o, d);
              out[std::size_t(i)] = integrator.trace(o, d, camera.nearClip(), scratch).color;
            }
        },
        tbb::simple_partitioner());
  };
  runParallel(settings, run);
  if (stats) {
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats->rays = pixels.size();
    sumStats(scratches, *stats);
    stats->step = integrator.step();
  }
  return out;
}

}  // namespace voxsurf
