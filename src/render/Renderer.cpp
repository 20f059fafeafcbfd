#include "render/Renderer.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <utility>
#include <vector>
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

// Position of (x, y) along a Hilbert curve over a 2^order square (the classic rotate-and-flip
// walk): neighbouring positions are neighbouring tiles, so the rays of consecutive tiles cross
// the same bricks and each thread's BrickNodeCache (which takes a contiguous run of the curve)
// loads a brick about once instead of once per row of tiles.
std::uint64_t hilbertIndex(std::uint32_t order, std::uint32_t x, std::uint32_t y) {
  std::uint64_t d = 0;
  for (std::uint32_t s = 1u << (order - 1); s > 0; s >>= 1) {
    const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += std::uint64_t(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = s - 1 - (x & (s - 1)) + (x & ~(s - 1));
        y = s - 1 - (y & (s - 1)) + (y & ~(s - 1));
      }
      std::swap(x, y);
    }
  }
  return d;
}

/// The tiles of a tilesX x tilesY grid (index y * tilesX + x) in Hilbert order.
std::vector<int> tileOrder(int tilesX, int tilesY) {
  std::uint32_t order = 1;
  while ((1 << order) < std::max(tilesX, tilesY)) ++order;
  std::vector<std::pair<std::uint64_t, int>> keyed;
  keyed.reserve(std::size_t(tilesX) * std::size_t(tilesY));
  for (int y = 0; y < tilesY; ++y)
    for (int x = 0; x < tilesX; ++x)
      keyed.emplace_back(hilbertIndex(order, std::uint32_t(x), std::uint32_t(y)), y * tilesX + x);
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> tiles;
  tiles.reserve(keyed.size());
  for (const auto& k : keyed) tiles.push_back(k.second);
  return tiles;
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
  const std::vector<int> order = tileOrder(tilesX, tilesY);
  tbb::enumerable_thread_specific<RayScratch> scratches;
  std::atomic<int> done{0};

  auto body = [&](const tbb::blocked_range<int>& r) {
    RayScratch& scratch = scratches.local();
    for (int i = r.begin(); i != r.end(); ++i) {
      const int t = order[std::size_t(i)];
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
  // Traced in the Hilbert order of their 64 x 64-pixel tiles, so that the pixels one thread
  // takes in a row lie close together and share bricks (see tileOrder); written back in place.
  const int tile = 64, tilesX = (settings.width + tile - 1) / tile,
            tilesY = (settings.height + tile - 1) / tile;
  std::vector<int> rank(std::size_t(tilesX) * std::size_t(tilesY));
  {
    const std::vector<int> order = tileOrder(tilesX, tilesY);
    for (std::size_t i = 0; i < order.size(); ++i) rank[std::size_t(order[i])] = int(i);
  }
  std::vector<std::pair<std::uint64_t, std::uint32_t>> visit;
  visit.reserve(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const PixelXY& p = pixels[i];
    const std::uint64_t key = std::uint64_t(rank[std::size_t((p.y / tile) * tilesX + p.x / tile)]) << 32 |
                              std::uint64_t(p.y % tile) << 16 | std::uint64_t(p.x % tile);
    visit.emplace_back(key, std::uint32_t(i));
  }
  std::sort(visit.begin(), visit.end());
  tbb::enumerable_thread_specific<RayScratch> scratches;
  const int n = int(pixels.size()), chunk = 64;
  auto run = [&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, (n + chunk - 1) / chunk, 1),
        [&](const tbb::blocked_range<int>& r) {
          RayScratch& scratch = scratches.local();
          for (int c = r.begin(); c != r.end(); ++c)
            for (int i = c * chunk; i < std::min(n, (c + 1) * chunk); ++i) {
              const std::uint32_t at = visit[std::size_t(i)].second;
              const PixelXY& p = pixels[at];
              Vec3 o, d;
              camera.ray(p.x + 0.5, p.y + 0.5, o, d);
              out[at] = integrator.trace(o, d, camera.nearClip(), scratch).color;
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
