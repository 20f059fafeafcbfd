#include "peer/BareKernel.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <vector>

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "shading/TransferFunction.h"

namespace voxsurf::peer {

namespace {

struct Entry {
  float r, g, b, a;  ///< premultiplied colour and opacity of one step
};

struct Table {
  std::vector<Entry> e;
  float v0 = 0, scale = 0;  ///< index = (v - v0) * scale
};

Table buildTable(const TransferFunctionDesc& desc, double step) {
  const TransferFunction tf(desc);
  Table t;
  const double v0 = desc.points.empty() ? 0.0 : desc.points.front().value;
  const double v1 = desc.points.empty() ? 1.0 : desc.points.back().value;
  t.v0 = float(v0);
  t.scale = v1 > v0 ? float(double(kBareTableSize - 1) / (v1 - v0)) : 0.0f;
  t.e.resize(kBareTableSize);
  for (int i = 0; i < kBareTableSize; ++i) {
    const double v = v0 + (v1 - v0) * double(i) / double(kBareTableSize - 1);
    const TfSample s = tf.lookup(float(v));
    const double a = std::isinf(s.sigma) ? 1.0 : -std::expm1(-s.sigma * step);
    t.e[std::size_t(i)] = {float(a * s.color.r), float(a * s.color.g), float(a * s.color.b), float(a)};
  }
  return t;
}

}  // namespace

Image renderBareKernel(const DenseGrid& grid, const TransferFunctionDesc& transfer,
                       const CameraDesc& cameraDesc, const BareKernelSettings& s, BareKernelStats* stats) {
  const Table table = buildTable(transfer, s.step);
  const Camera camera(cameraDesc, s.width, s.height);
  Image img(s.width, s.height);
  const int nx = grid.n[0], ny = grid.n[1], nz = grid.n[2];
  const float* vals = grid.values.data();
  const std::size_t sy = std::size_t(nx), sz = std::size_t(nx) * std::size_t(ny);
  const float hi[3] = {float(nx - 1), float(ny - 1), float(nz - 1)};
  const int maxCell[3] = {nx - 2, ny - 2, nz - 2};
  const float step = float(s.step);
  const float transmitStop = 1.0f - s.terminate;
  const float last = float(kBareTableSize - 1);
  std::atomic<std::uint64_t> totalSamples{0};

  auto renderTile = [&](const tbb::blocked_range2d<int>& r) {
    std::uint64_t samples = 0;
    for (int py = r.rows().begin(); py != r.rows().end(); ++py)
      for (int px = r.cols().begin(); px != r.cols().end(); ++px) {
        Vec3 od, dd;
        camera.ray(px + 0.5, py + 0.5, od, dd);
        const float o[3] = {float(od.x), float(od.y), float(od.z)};
        const float d[3] = {float(dd.x), float(dd.y), float(dd.z)};
        // Slab clip to [0, n-1]^3.
        float t0 = 0.0f, t1 = 3.4e38f;
        bool miss = false;
        for (int a = 0; a < 3; ++a) {
          if (d[a] == 0.0f) {
            if (o[a] < 0.0f || o[a] > hi[a]) miss = true;
            continue;
          }
          const float inv = 1.0f / d[a];
          float ta = (0.0f - o[a]) * inv, tb = (hi[a] - o[a]) * inv;
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta);
          t1 = std::min(t1, tb);
        }
        Rgba& out = img.at(px, py);
        if (miss || !(t0 < t1)) continue;
        float cr = 0, cg = 0, cb = 0, T = 1.0f;
        float k = std::ceil(t0 / step - 0.5f);
        for (float t = (k + 0.5f) * step; t < t1; k += 1.0f, t = (k + 0.5f) * step) {
          if (t < t0) continue;
          ++samples;
          float p[3];
          int c[3];
          float f[3];
          for (int a = 0; a < 3; ++a) {
            p[a] = std::clamp(o[a] + t * d[a], 0.0f, hi[a]);
            c[a] = std::min(int(p[a]), maxCell[a]);
            f[a] = p[a] - float(c[a]);
          }
          const float* q = vals + std::size_t(c[0]) + sy * std::size_t(c[1]) + sz * std::size_t(c[2]);
          const float x00 = q[0] + f[0] * (q[1] - q[0]);
          const float x10 = q[sy] + f[0] * (q[sy + 1] - q[sy]);
          const float x01 = q[sz] + f[0] * (q[sz + 1] - q[sz]);
          const float x11 = q[sz + sy] + f[0] * (q[sz + sy + 1] - q[sz + sy]);
          const float y0 = x00 + f[1] * (x10 - x00);
          const float y1 = x01 + f[1] * (x11 - x01);
          const float v = y0 + f[2] * (y1 - y0);
          const float x = std::clamp((v - table.v0) * table.scale, 0.0f, last);
          const int i = std::min(int(x), kBareTableSize - 2);
          const float u = x - float(i);
          const Entry& e0 = table.e[std::size_t(i)];
          const Entry& e1 = table.e[std::size_t(i) + 1];
          const float a = e0.a + u * (e1.a - e0.a);
          if (a <= 0.0f) continue;
          cr += T * (e0.r + u * (e1.r - e0.r));
          cg += T * (e0.g + u * (e1.g - e0.g));
          cb += T * (e0.b + u * (e1.b - e0.b));
          T *= 1.0f - a;
          if (T <= transmitStop) break;
        }
        out = Rgba{cr, cg, cb, 1.0f - T};
      }
    totalSamples.fetch_add(samples, std::memory_order_relaxed);
  };

  const int tile = std::max(1, s.tile);
  tbb::task_arena arena(s.threads > 0 ? s.threads : tbb::task_arena::automatic);
  const auto start = std::chrono::steady_clock::now();
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range2d<int>(0, s.height, tile, 0, s.width, tile), renderTile,
                      tbb::simple_partitioner());
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (stats) {
    stats->seconds = seconds;
    stats->samples = totalSamples.load();
  }
  return img;
}

}  // namespace voxsurf::peer
