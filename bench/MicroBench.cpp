// voxsurf_microbench: Google Benchmark kernels of the ray caster (docs/benchmarks.md).
//  - watertight ray/triangle test, per test, with the per-ray setup hoisted (and the setup alone)
//  - CellWalker cells/s through a non-uniform (sinh-stretched) 256^3-node lattice
//  - ScalarField::sample / sampleValue per sample, random cells and coherent along a ray
//  - CellRaySampler (the integrator's per-cell cubic-in-t sampler): setup per cell visit, and
//    value / value+gradient per sample
//  - TransferFunction::lookup / evaluate per call (figure-6-like table + 3 iso contours)
//  - the voxel-polygon index build (exact, minmax) of a closed 1 M-triangle sphere on a 256^3
//    lattice, with 1 and 2 threads
//  - loading a closed 1 M-triangle binary PLY (double vertices, uchar/int faces) through
//    loadMeshWithInfo, the scene's route (closedness and normals included), with 1 and 2 threads
// Per-item times are the "time_per_item" counter (seconds per item, inverse rate, SI prefix);
// items_per_second is the rate.
// Inputs are generated with a fixed seed so runs compare.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <sys/resource.h>
#include <unistd.h>
#include <vector>

#include "field/CellRaySampler.h"
#include "field/ScalarField.h"
#include "lattice/CellWalker.h"
#include "lattice/Lattice.h"
#include "meshio/MeshLoader.h"
#include "shading/TransferFunction.h"
#include "surface/RayTriangle.h"
#include "surface/SurfaceIndex.h"
#include "surface/SurfaceSet.h"

#include <tbb/global_control.h>

using namespace voxsurf;

namespace {

/// CPU seconds of the whole process (every thread, user + system) so far: less disturbed by
/// other load on the machine than wall time.
double processCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// Peak resident set size of the process so far, in bytes.
double peakRssBytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) * 1024.0;
}

void perItem(benchmark::State& state, double itemsTotal) {
  state.SetItemsProcessed(std::int64_t(itemsTotal));
  // Seconds per item (printed with an SI prefix: "4.6n" = 4.6 ns).
  state.counters["time_per_item"] =
      benchmark::Counter(itemsTotal, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Two-sided sinh stretching on [0, len], finest (by `ratio` vs the coarsest) in the middle,
// like the booth grid.
std::vector<double> stretched(int nodes, double len, double strength) {
  std::vector<double> c(static_cast<std::size_t>(nodes));
  for (int i = 0; i < nodes; ++i) {
    const double s = 2.0 * double(i) / double(nodes - 1) - 1.0;  // [-1, 1]
    c[std::size_t(i)] = 0.5 * len * (1.0 + std::sinh(strength * s) / std::sinh(strength));
  }
  c.front() = 0.0;
  c.back() = len;
  return c;
}

Lattice nonUniformLattice(int nodes) {
  return Lattice(stretched(nodes, 3.0, 2.0), stretched(nodes, 2.4, 2.0), stretched(nodes, 2.6, 2.5));
}

Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  for (;;) {
    const Vec3 v{n(rng), n(rng), n(rng)};
    const double l = length(v);
    if (l > 1e-6) return v / l;
  }
}

// ---- ray / triangle -------------------------------------------------------------------------

struct TriangleSoup {
  std::vector<Vec3> v;  // 3 per triangle
  Vec3 origin{0.1, -0.2, 0.3};
  Vec3 dir;
};

// Triangles of size ~0.5 centred within ~0.5 of points along the ray: roughly a third hit.
TriangleSoup makeSoup(std::size_t count) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0), t(1.0, 10.0);
  TriangleSoup s;
  s.dir = normalize(Vec3{0.3, 1.0, -0.2});
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3 c = s.origin + s.dir * t(rng) + Vec3{u(rng), u(rng), u(rng)} * 0.35;
    for (int k = 0; k < 3; ++k) s.v.push_back(c + Vec3{u(rng), u(rng), u(rng)} * 0.5);
  }
  return s;
}

void BM_RayTriangleWatertight(benchmark::State& state) {
  const TriangleSoup soup = makeSoup(std::size_t(state.range(0)));
  const RayTriangleSetup setup(soup.origin, soup.dir);  // hoisted: once per ray
  const std::size_t n = soup.v.size() / 3;
  std::size_t hits = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) {
      TriangleHit h;
      const bool hit =
          intersectWatertight(setup, soup.v[3 * i], soup.v[3 * i + 1], soup.v[3 * i + 2], 0.0, 1e30, h);
      hits += hit;
      benchmark::DoNotOptimize(h);
    }
    benchmark::ClobberMemory();
  }
  perItem(state, double(state.iterations()) * double(n));
  state.counters["hit_fraction"] = double(hits) / (double(state.iterations()) * double(n));
}
BENCHMARK(BM_RayTriangleWatertight)->Arg(216)->Arg(4096);

void BM_RayTriangleSetup(benchmark::State& state) {
  std::mt19937_64 rng(7);
  std::vector<Vec3> dirs(1024);
  for (auto& d : dirs) d = randomUnit(rng);
  const Vec3 o{0.1, 0.2, 0.3};
  for (auto _ : state)
    for (const Vec3& d : dirs) {
      RayTriangleSetup s(o, d);
      benchmark::DoNotOptimize(s);
    }
  perItem(state, double(state.iterations()) * double(dirs.size()));
}
BENCHMARK(BM_RayTriangleSetup);

// ---- CellWalker -----------------------------------------------------------------------------

void BM_CellWalker(benchmark::State& state) {
  const Lattice L = nonUniformLattice(int(state.range(0)));
  const Box3 b = L.bounds();
  const Vec3 centre = (b.lo + b.hi) * 0.5;
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  // Rays from a sphere around the box through random points inside it.
  std::vector<std::pair<Vec3, Vec3>> rays(256);
  for (auto& r : rays) {
    const Vec3 target = centre + Vec3{u(rng) * 3.0, u(rng) * 2.4, u(rng) * 2.6};
    const Vec3 o = centre + randomUnit(rng) * 4.0;
    r = {o, normalize(target - o)};
  }
  std::uint64_t cells = 0;
  for (auto _ : state)
    for (const auto& [o, d] : rays) {
      CellWalker w(L, o, d, 0.0, 1e30);
      CellSpan s;
      while (w.next(s)) {
        ++cells;
        benchmark::DoNotOptimize(s);
      }
    }
  perItem(state, double(cells));
  state.counters["cells_per_ray"] = double(cells) / (double(state.iterations()) * double(rays.size()));
}
BENCHMARK(BM_CellWalker)->Arg(256)->Arg(45);

// ---- ScalarField ----------------------------------------------------------------------------

const ScalarField& field128() {
  static const ScalarField f = [] {
    Lattice L = nonUniformLattice(128);
    std::vector<float> v(L.totalNodes());
    for (int k = 0; k < L.nodeCount(2); ++k)
      for (int j = 0; j < L.nodeCount(1); ++j)
        for (int i = 0; i < L.nodeCount(0); ++i) {
          const double x = L.coord(0, i), y = L.coord(1, j), z = L.coord(2, k);
          v[L.nodeId(i, j, k)] =
              float(std::exp(-((x - 1.5) * (x - 1.5) + (y - 1.2) * (y - 1.2) + (z - 0.9) * (z - 0.9))));
        }
    return ScalarField(std::move(L), std::move(v), "bench");
  }();
  return f;
}

struct Located {
  CellIndex c;
  Vec3 p;
};

// Random points over the whole field (cache-unfriendly) or consecutive points along one ray
// (the integrator's access pattern: the same cell many times in a row).
std::vector<Located> fieldPoints(const ScalarField& f, bool coherent) {
  const Box3 b = f.lattice().bounds();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Located> pts;
  const std::size_t n = 1 << 16;
  const Vec3 e = b.hi - b.lo;
  const Vec3 o = b.lo + e * 0.001, d = normalize(e) * (0.998 * length(e) / double(n));
  for (std::size_t i = 0; pts.size() < n; ++i) {
    Located l;
    l.p = coherent ? o + d * double(i)
                   : Vec3{b.lo.x + e.x * u(rng), b.lo.y + e.y * u(rng), b.lo.z + e.z * u(rng)};
    if (f.locate(l.p, l.c)) pts.push_back(l);
  }
  return pts;
}

void BM_FieldSample(benchmark::State& state) {
  const ScalarField& f = field128();
  const std::vector<Located> pts = fieldPoints(f, state.range(0) != 0);
  for (auto _ : state)
    for (const Located& l : pts) benchmark::DoNotOptimize(f.sample(l.c, l.p));
  perItem(state, double(state.iterations()) * double(pts.size()));
}
BENCHMARK(BM_FieldSample)->ArgName("coherent")->Arg(0)->Arg(1);

void BM_FieldSampleValue(benchmark::State& state) {
  const ScalarField& f = field128();
  const std::vector<Located> pts = fieldPoints(f, state.range(0) != 0);
  for (auto _ : state)
    for (const Located& l : pts) benchmark::DoNotOptimize(f.sampleValue(l.c, l.p));
  perItem(state, double(state.iterations()) * double(pts.size()));
}
BENCHMARK(BM_FieldSampleValue)->ArgName("coherent")->Arg(0)->Arg(1);

// ---- CellRaySampler -------------------------------------------------------------------------

struct CellVisit {
  CellIndex c;
  Vec3 o, d;
  double t0, t1;
};

// The cell visits of 64 rays through the 128^3 field: what the integrator builds samplers for.
std::vector<CellVisit> cellVisits(const ScalarField& f) {
  const Box3 b = f.lattice().bounds();
  const Vec3 centre = (b.lo + b.hi) * 0.5;
  std::mt19937_64 rng(11);
  std::vector<CellVisit> v;
  for (int r = 0; r < 64; ++r) {
    const Vec3 o = centre + randomUnit(rng) * 5.0;
    const Vec3 d = normalize(centre + randomUnit(rng) * 0.5 - o);
    CellWalker w(f.lattice(), o, d, 0.0, 1e30);
    CellSpan s;
    while (w.next(s)) v.push_back({s.cell, o, d, s.t0, s.t1});
  }
  return v;
}

void BM_CellRaySamplerSetup(benchmark::State& state) {
  const ScalarField& f = field128();
  const std::vector<CellVisit> visits = cellVisits(f);
  const bool grad = state.range(0) != 0;
  for (auto _ : state)
    for (const CellVisit& v : visits) {
      CellRaySampler s(f, v.c, v.o, v.d, v.t0, grad);
      benchmark::DoNotOptimize(s);
    }
  perItem(state, double(state.iterations()) * double(visits.size()));
}
BENCHMARK(BM_CellRaySamplerSetup)->ArgName("gradient")->Arg(0)->Arg(1);

// Samples at 8 points per cell visit (setup excluded): value, or value + gradient.
void BM_CellRaySamplerEval(benchmark::State& state) {
  const ScalarField& f = field128();
  const std::vector<CellVisit> visits = cellVisits(f);
  const bool grad = state.range(0) != 0;
  std::vector<CellRaySampler> samplers;
  for (const CellVisit& v : visits) samplers.emplace_back(f, v.c, v.o, v.d, v.t0, grad);
  for (auto _ : state)
    for (std::size_t i = 0; i < visits.size(); ++i) {
      const double dt = (visits[i].t1 - visits[i].t0) / 8.0;
      for (int k = 0; k < 8; ++k) {
        const double t = visits[i].t0 + (k + 0.5) * dt;
        benchmark::DoNotOptimize(samplers[i].value(t));
        if (grad) benchmark::DoNotOptimize(samplers[i].gradient(t));
      }
    }
  perItem(state, double(state.iterations()) * double(visits.size()) * 8.0);
}
BENCHMARK(BM_CellRaySamplerEval)->ArgName("gradient")->Arg(0)->Arg(1);

// ---- TransferFunction -----------------------------------------------------------------------

TransferFunction fig6Tf() {
  TransferFunctionDesc d;
  d.unitLength = 0.04;
  d.points = {
      {0.0, {0.2f, 0.4f, 1.0f}, 0.0f}, {0.5, {0.3f, 0.9f, 0.3f}, 0.05f}, {1.0, {1.0f, 0.2f, 0.1f}, 0.2f}};
  d.isoContours = {{0.2, {0.25f, 0.5f, 1.0f}, 0.45f, 0.02},
                   {0.4, {0.35f, 0.95f, 0.3f}, 0.7f, 0.02},
                   {0.7, {1.0f, 0.3f, 0.1f}, 0.95f, 0.02}};
  return TransferFunction(d);
}

void BM_TfLookup(benchmark::State& state) {
  const TransferFunction tf = fig6Tf();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> u(-0.05f, 1.05f);
  std::vector<float> v(4096);
  for (float& x : v) x = u(rng);
  for (auto _ : state)
    for (float x : v) benchmark::DoNotOptimize(tf.lookup(x));
  perItem(state, double(state.iterations()) * double(v.size()));
}
BENCHMARK(BM_TfLookup);

void BM_TfEvaluate(benchmark::State& state) {
  const TransferFunction tf = fig6Tf();
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<float> u(-0.05f, 1.05f), g(0.0f, 20.0f);
  std::vector<std::pair<float, float>> v(4096);
  for (auto& [x, gm] : v) {
    x = u(rng);
    gm = g(rng);
  }
  for (auto _ : state)
    for (const auto& [x, gm] : v) benchmark::DoNotOptimize(tf.evaluate(x, gm));
  perItem(state, double(state.iterations()) * double(v.size()));
}
BENCHMARK(BM_TfEvaluate);

}  // namespace

// ---- voxel-polygon index build --------------------------------------------------------------
// A UV sphere of radius 100 in a 256^3 unit lattice, ~1 M triangles (two per quad).
const SurfaceSet& sphere1M() {
  static const SurfaceSet set = [] {
    TriangleMesh m;
    const int nu = 1000, nv = 500;  // 2 nu (nv - 1) = 998 000 triangles
    const double r = 100, c = 128;
    m.positions.push_back({c, c, c + r});
    for (int v = 1; v < nv; ++v)
      for (int u = 0; u < nu; ++u) {
        const double th = M_PI * v / nv, ph = 2 * M_PI * u / nu;
        m.positions.push_back(
            {c + r * std::sin(th) * std::cos(ph), c + r * std::sin(th) * std::sin(ph), c + r * std::cos(th)});
      }
    m.positions.push_back({c, c, c - r});
    auto at = [&](int v, int u) { return std::uint32_t(1 + (v - 1) * nu + (u % nu)); };
    const auto south = std::uint32_t(m.positions.size() - 1);
    for (int u = 0; u < nu; ++u) {
      m.triangles.push_back({0, at(1, u), at(1, u + 1)});
      m.triangles.push_back({at(nv - 1, u), south, at(nv - 1, u + 1)});
    }
    for (int v = 1; v + 1 < nv; ++v)
      for (int u = 0; u < nu; ++u) {
        m.triangles.push_back({at(v, u), at(v + 1, u), at(v + 1, u + 1)});
        m.triangles.push_back({at(v, u), at(v + 1, u + 1), at(v, u + 1)});
      }
    m.cornerNormals.assign(m.triangles.size(), {Vec3f{0, 0, 1}, Vec3f{0, 0, 1}, Vec3f{0, 0, 1}});
    SurfaceSet s;
    s.addObject(m, Material{}, true, "sphere");
    return s;
  }();
  return set;
}

void BM_IndexBuild1M(benchmark::State& state) {
  const SurfaceSet& set = sphere1M();
  std::vector<double> axis(257);
  for (int i = 0; i <= 256; ++i) axis[std::size_t(i)] = i;
  IndexGrid grid;
  grid.lattice = Lattice(axis, axis, axis);
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                    std::size_t(state.range(1)));
  const IndexBuilder builder = state.range(0) ? IndexBuilder::Exact : IndexBuilder::MinMax;
  std::size_t entries = 0;
  const double cpu0 = processCpuSeconds();
  for (auto _ : state) {
    const SurfaceIndex index = SurfaceIndex::build(set, grid, builder);
    entries = index.stats().entries;
    benchmark::DoNotOptimize(entries);
  }
  // Milliseconds of CPU, all threads, per build.
  state.counters["cpu_ms_all_threads"] = 1e3 * (processCpuSeconds() - cpu0) / double(state.iterations());
  state.counters["triangles"] = double(set.size());
  state.counters["entries"] = double(entries);
  const SurfaceIndexStats st = SurfaceIndex::build(set, grid, builder).stats();
  state.counters["index_bytes_per_triangle"] = double(st.bytes + st.occupancyBytes) / double(set.size());
  state.counters["occupancy_bytes_per_triangle"] = double(st.occupancyBytes) / double(set.size());
}
BENCHMARK(BM_IndexBuild1M)
    ->ArgNames({"exact", "threads"})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({0, 1})
    ->Args({0, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// ---- binary PLY load ------------------------------------------------------------------------
// A torus grid of 1000 x 500 quads, two triangles each (1 M triangles, 500 000 vertices), closed
// and consistently oriented, written once as binary little-endian PLY with double x y z and
// `list uchar int vertex_indices` faces into a temporary directory (removed at exit).
const std::filesystem::path& torusPly1M() {
  struct File {
    std::filesystem::path dir, path;
    File() {
      dir = std::filesystem::temp_directory_path() / ("voxsurf_microbench_" + std::to_string(::getpid()));
      std::filesystem::create_directories(dir);
      path = dir / "torus1M.ply";
      const int nu = 1000, nv = 500;
      const double R = 100, r = 30;
      std::ofstream out(path, std::ios::binary);
      out << "ply\nformat binary_little_endian 1.0\nelement vertex " << nu * nv
          << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << 2 * nu * nv
          << "\nproperty list uchar int vertex_indices\nend_header\n";
      std::vector<char> buf;
      auto put = [&](const auto& v) {
        const char* b = reinterpret_cast<const char*>(&v);
        buf.insert(buf.end(), b, b + sizeof(v));
      };
      for (int v = 0; v < nv; ++v)
        for (int u = 0; u < nu; ++u) {
          const double ph = 2 * M_PI * u / nu, th = 2 * M_PI * v / nv;
          put((R + r * std::cos(th)) * std::cos(ph));
          put((R + r * std::cos(th)) * std::sin(ph));
          put(r * std::sin(th));
        }
      auto at = [&](int v, int u) { return std::int32_t((v % nv) * nu + (u % nu)); };
      for (int v = 0; v < nv; ++v)
        for (int u = 0; u < nu; ++u) {
          const std::uint8_t three = 3;
          put(three), put(at(v, u)), put(at(v, u + 1)), put(at(v + 1, u + 1));
          put(three), put(at(v, u)), put(at(v + 1, u + 1)), put(at(v + 1, u));
        }
      out.write(buf.data(), std::streamsize(buf.size()));
    }
    ~File() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  };
  static const File file;
  return file.path;
}

void BM_PlyLoad1M(benchmark::State& state) {
  const std::filesystem::path& file = torusPly1M();
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                    std::size_t(state.range(0)));
  std::size_t triangles = 0;
  bool closed = false;
  const double cpu0 = processCpuSeconds(), rss0 = peakRssBytes();
  for (auto _ : state) {
    const MeshLoadResult r = loadMeshWithInfo(file);
    triangles = r.mesh.triangleCount();
    closed = r.mesh.closed;
    benchmark::DoNotOptimize(triangles);
  }
  state.counters["cpu_ms_all_threads"] = 1e3 * (processCpuSeconds() - cpu0) / double(state.iterations());
  // How far the peak resident size rose during the loads, per triangle (meaningful on the first
  // benchmark of a run, before an earlier load has raised the peak).
  state.counters["peak_rss_growth_bytes_per_triangle"] =
      (peakRssBytes() - rss0) / double(std::max<std::size_t>(triangles, 1));
  if (!closed || triangles != 1000000) state.SkipWithError("the torus did not load as 1 M closed triangles");
  state.counters["triangles"] = double(triangles);
}
BENCHMARK(BM_PlyLoad1M)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
