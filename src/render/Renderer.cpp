#include "render/Renderer.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <utility>
#include <vector>
#include <chrono>
#include <memory>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include "base/Error.h"
#include "render/RayIntegrator.h"

namespace voxsurf {

namespace {
void checkScene(const RenderScene& scene, const RenderSettings& settings) {
  if (!scene.surfaces || !scene.accel) throw RenderError("renderImage: scene has no surface set or index");
  if (settings.tileSize < 1) throw InputError("render tile_size must be >= 1");
}

// In an arena of settings.threads (at most the hardware threads: oneTBB would give no more
// workers, and warned on stderr that it would not), or in the caller's: inside the frame graph,
// threads waiting on the graph help render (a nested arena would get no free worker on a
// 2-core machine).
template <typename F>
void runParallel(const RenderSettings& settings, F&& run) {
  const int threads = std::min(settings.threads, tbb::info::default_concurrency());
  if (threads > 0 && threads != tbb::this_task_arena::max_concurrency()) {
    tbb::task_arena arena(threads);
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

namespace {
// The side render's pixels grouped by tile (compressed rows: the pixels of tile t are
// pixel[first[t] .. first[t + 1])), and one integrator per side step.
struct SideWork {
  std::vector<std::uint32_t> first, pixel;
  std::vector<std::unique_ptr<RayIntegrator>> integrators;
};

SideWork prepareSide(const RenderScene& scene, const RenderSettings& settings, double frameStep,
                     SideRender& side, int tilesX, int tiles) {
  SideWork w;
  const int tile = settings.tileSize;
  w.first.assign(std::size_t(tiles) + 1, 0);
  for (const PixelXY& p : side.pixels) {
    if (p.x < 0 || p.y < 0 || p.x >= settings.width || p.y >= settings.height)
      throw RenderError("renderImage: side pixel (" + std::to_string(p.x) + "," + std::to_string(p.y) +
                        ") is outside the image");
    ++w.first[std::size_t((p.y / tile) * tilesX + p.x / tile) + 1];
  }
  for (int t = 0; t < tiles; ++t) w.first[std::size_t(t) + 1] += w.first[std::size_t(t)];
  w.pixel.resize(side.pixels.size());
  std::vector<std::uint32_t> fill(w.first.begin(), w.first.end() - 1);
  for (std::size_t i = 0; i < side.pixels.size(); ++i) {
    const PixelXY& p = side.pixels[i];
    w.pixel[fill[std::size_t((p.y / tile) * tilesX + p.x / tile)]++] = std::uint32_t(i);
  }
  for (const double step : side.steps) {
    if (!(step > 0)) throw RenderError("renderImage: a side render's step must be > 0");
    RenderSettings s = settings;
    s.step = step;
    s.stepScale = 1;
    if (!(s.thinStep > 0)) s.thinStep = frameStep;
    w.integrators.push_back(std::make_unique<RayIntegrator>(scene, s));
  }
  side.values.assign(side.steps.size(), std::vector<Rgba>(side.pixels.size()));
  return w;
}

// Per-thread totals of the side render, kept apart from the frame's statistics.
struct SideTally {
  std::uint64_t samples = 0;
  double seconds = 0;
};
}  // namespace

Image renderImage(const RenderScene& scene, const CameraDesc& cameraDesc, const RenderSettings& settings,
                  RenderStats* stats, const ProgressFn& progress, SideRender* side) {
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
  tbb::enumerable_thread_specific<SideTally> sideTallies;
  const SideWork sideWork =
      side ? prepareSide(scene, settings, integrator.step(), *side, tilesX, tiles) : SideWork{};
  std::atomic<int> done{0};

  // Tile t's side pixels at every side step, after its own pixels (see SideRender).
  auto traceSide = [&](int t, RayScratch& scratch) {
    const std::uint32_t b = sideWork.first[std::size_t(t)], e = sideWork.first[std::size_t(t) + 1];
    if (b == e) return;
    const auto t0 = std::chrono::steady_clock::now();
    const std::uint64_t before = scratch.samples, testsBefore = scratch.triangleTests;
    for (std::size_t s = 0; s < sideWork.integrators.size(); ++s)
      for (std::uint32_t k = b; k < e; ++k) {
        const std::uint32_t at = sideWork.pixel[k];
        const PixelXY& p = side->pixels[at];
        Vec3 o, d;
        camera.ray(p.x + 0.5, p.y + 0.5, o, d);
        side->values[s][at] = sideWork.integrators[s]->trace(o, d, camera.nearClip(), scratch).color;
      }
    SideTally& tally = sideTallies.local();
    tally.samples += scratch.samples - before;
    scratch.samples = before;
    scratch.triangleTests = testsBefore;
    tally.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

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
      if (side) traceSide(t, scratch);
      const int n = ++done;
      if (progress) progress(double(n) / double(tiles));
    }
  };
  int threads = 1;
  auto run = [&] {
    threads = tbb::this_task_arena::max_concurrency();
    tbb::parallel_for(tbb::blocked_range<int>(0, tiles, 1), body, tbb::simple_partitioner());
  };
  runParallel(settings, run);
  if (side) {
    side->samples = 0;
    side->threadSeconds = 0;
    for (const SideTally& t : sideTallies) {
      side->samples += t.samples;
      side->threadSeconds += t.seconds;
    }
    side->threads = threads;
  }

  if (stats) {
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats->rays = std::uint64_t(settings.width) * std::uint64_t(settings.height);
    sumStats(scratches, *stats);
    stats->step = integrator.step();
  }
  return image;
}

struct PixelRenderer::Impl {
  Impl(const RenderScene& scene, const CameraDesc& cameraDesc, const RenderSettings& s)
      : settings(s), camera(cameraDesc, s.width, s.height), integrator(scene, s) {}
  RenderSettings settings;
  Camera camera;
  RayIntegrator integrator;
  // Kept between calls: a thread's scratch (its triangle mailbox, the volume's accessor) is
  // built on its first ray. Its counters are zeroed at each call's start.
  mutable tbb::enumerable_thread_specific<RayScratch> scratches;
};

PixelRenderer::PixelRenderer(const RenderScene& scene, const CameraDesc& camera,
                             const RenderSettings& settings) {
  checkScene(scene, settings);
  m_impl = std::make_unique<Impl>(scene, camera, settings);
}

PixelRenderer::~PixelRenderer() = default;

std::vector<Rgba> PixelRenderer::render(const std::vector<PixelXY>& pixels, RenderStats* stats,
                                        std::vector<std::uint64_t>* pixelSamples) const {
  const auto start = std::chrono::steady_clock::now();
  const RenderSettings& settings = m_impl->settings;
  const Camera& camera = m_impl->camera;
  const RayIntegrator& integrator = m_impl->integrator;
  for (const PixelXY& p : pixels)
    if (p.x < 0 || p.y < 0 || p.x >= settings.width || p.y >= settings.height)
      throw RenderError("renderPixels: pixel (" + std::to_string(p.x) + "," + std::to_string(p.y) +
                        ") is outside the " + std::to_string(settings.width) + "x" +
                        std::to_string(settings.height) + " image");
  std::vector<Rgba> out(pixels.size());
  if (pixelSamples) pixelSamples->assign(pixels.size(), 0);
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
  tbb::enumerable_thread_specific<RayScratch>& scratches = m_impl->scratches;
  for (RayScratch& s : scratches) s.samples = 0, s.triangleTests = 0;
  const int n = int(pixels.size());
  auto run = [&] {
    // Runs of up to 64 pixels (neighbours share bricks), shorter for a call of a few hundred
    // pixels so that every thread gets some: the error estimate's later stages render 4 to 200.
    const int chunk = std::clamp(n / (4 * tbb::this_task_arena::max_concurrency()), 4, 64);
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
              const std::uint64_t before = scratch.samples;
              out[at] = integrator.trace(o, d, camera.nearClip(), scratch).color;
              if (pixelSamples) (*pixelSamples)[at] = scratch.samples - before;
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

std::vector<Rgba> renderPixels(const RenderScene& scene, const CameraDesc& cameraDesc,
                               const RenderSettings& settings, const std::vector<PixelXY>& pixels,
                               RenderStats* stats) {
  return PixelRenderer(scene, cameraDesc, settings).render(pixels, stats);
}

}  // namespace voxsurf
