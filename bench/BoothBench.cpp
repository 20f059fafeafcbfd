// voxsurf_bench: speed against error for one scene (docs/benchmarks.md).
//
//   voxsurf_bench SCENE.yaml [--size WxH] [--ladder-size WxH] [--repeat N] [--threads N]
//                            [--ref-div D] [--ref-div-max M] [--ref-step S] [--skip-ladder]
//                            [--diag] [--diag-size WxH] [--diag-levels L]
//
// Loads the scene once, then prints markdown tables on stdout (progress on stderr):
//   a. the voxel-polygon index built with each builder (sizes, median build time),
//      and whether the images rendered with them are bit-identical;
//   c. empty-space skipping on/off: time ratio and bit-identity;
//   d. 1 vs 2 threads: time ratio and bit-identity;
//   b. the step ladder (4h .. h/4, h = the scene's step) against a reference: step h/D
//      (D = 16, or --ref-step), halved until successive references differ by < 1/10 of the
//      finest rung's RMSE and < 1/4 of its max (at most h/M, M = 256); every level is printed;
//   --diag: self-convergence (h/k vs h/2k) with volume diffuse, volume shading or early
//      termination switched off, to find what limits the order (at --diag-size, 320x180);
//   the headline: time, rays/s, samples/s at the scene's step with its error from (b).
// Every timed figure is the median of N renders; A/B comparisons interleave A and B runs so
// a load change on the (shared, noisy) machine hits both sides alike. Wall time is what the
// user waits; process CPU time (getrusage, all threads) is printed next to it because it is
// far less sensitive to other processes competing for the cores. Exit 1 on any MISMATCH.
#include <algorithm>
#include <CLI/CLI.hpp>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <sys/resource.h>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "EqualError.h"
#include "ErrorReport.h"
#include "peer/Machine.h"
#include "base/Error.h"
#include "render/ActiveCells.h"
#include "render/Renderer.h"
#include "pipeline/AnimationPlan.h"
#include "pipeline/FramePreparation.h"
#include "pipeline/SceneFrameSource.h"
#include "scene/SceneLoader.h"
#include "surface/IndexBuilder.h"

using namespace voxsurf;

namespace {

struct Options {
  std::string scene;
  std::optional<std::pair<int, int>> size;
  std::optional<std::pair<int, int>> ladderSize;
  int repeat = 5;
  int threads = 0;
  int refDiv = 16;
  int refDivMax = 256;
  std::pair<int, int> diagSize{320, 180};
  int diagLevels = 7;
  double refStep = 0;
  bool skipLadder = false;
  bool diag = false;
  bool schemes = false;
  std::string svg;
  bool error = false;
  std::string errorSvg;
  std::pair<int, int> checkSize{160, 90};
};

std::pair<int, int> parseSize(const std::string& s) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(s);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || w < 1 || h < 1 || !in.eof())
    throw CLI::ValidationError("--size", "bad size '" + s + "' (want WxH)");
  return {w, h};
}

/// Exits (0 for --help, 2 for a bad argument, with CLI11's message) unless the arguments parse.
Options parseArgs(int argc, char** argv) {
  Options o;
  CLI::App app{"voxsurf_bench: speed against error for one scene (docs/benchmarks.md)"};
  std::string size, ladderSize, diagSize;
  app.add_option("scene", o.scene, "scene file (any volume kind: .vtk, .vtr, .vdb, a sequence's frame 1)")
      ->required();
  app.add_option("--size", size, "image size WxH (default: the scene's)");
  app.add_option("--ladder-size", ladderSize, "image size of the step ladder (default: --size)");
  app.add_option("--repeat", o.repeat, "renders per timed figure (median)")->check(CLI::Range(1, 1000));
  app.add_option("--threads", o.threads, "worker threads, 0 = all")->check(CLI::Range(0, 4096));
  app.add_option("--ref-div", o.refDiv, "reference step h/D")->check(CLI::Range(2, 1 << 20));
  app.add_option("--ref-div-max", o.refDivMax, "finest reference h/M")->check(CLI::Range(2, 1 << 20));
  app.add_option("--ref-step", o.refStep, "reference step (overrides --ref-div)")->check(CLI::PositiveNumber);
  app.add_flag("--skip-ladder", o.skipLadder, "no step ladder");
  app.add_flag("--diag", o.diag, "self-convergence diagnostics");
  app.add_flag("--schemes", o.schemes, "sampling schemes (lattice, cell_pieces) at equal error");
  app.add_option("--svg", o.svg, "with --schemes: write the time-against-error plot here");
  app.add_flag("--error", o.error, "the error estimate and render.target_error against the true error");
  app.add_option("--error-svg", o.errorSvg, "with --error: write PREFIX-estimate.svg and PREFIX-target.svg");
  std::string checkSize;
  app.add_option("--check-size", checkSize, "with --error: image size of the reference-integrator check");
  app.add_option("--diag-size", diagSize, "image size of the diagnostics");
  app.add_option("--diag-levels", o.diagLevels, "levels of the diagnostics")->check(CLI::Range(2, 30));
  try {
    app.parse(argc, argv);
    if (!size.empty()) o.size = parseSize(size);
    if (!ladderSize.empty()) o.ladderSize = parseSize(ladderSize);
    if (!diagSize.empty()) o.diagSize = parseSize(diagSize);
    if (!checkSize.empty()) o.checkSize = parseSize(checkSize);
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e));
  }
  return o;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
std::string sci(double v) { return fmt("%.3e", v); }
std::string ms(double seconds) { return fmt("%.1f", seconds * 1e3); }
std::string mega(double v) { return fmt("%.2f", v * 1e-6); }

// ---- image comparison ----------------------------------------------------------------------

struct Diff {
  std::size_t differingPixels = 0;  ///< colour or depth bits differ
  double rmse = 0;                  ///< over all RGBA channels of all pixels
  double maxAbs = 0;                ///< over RGBA
  int maxX = -1, maxY = -1;
  Rgba maxA{}, maxB{};
  int firstX = -1, firstY = -1;
  Rgba firstA{}, firstB{};
  float firstDepthA = 0, firstDepthB = 0;
  bool identical() const { return differingPixels == 0; }
};

bool sameBits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }

Diff compare(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) throw RenderError("compare: image sizes differ");
  Diff d;
  double sum = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const Rgba& p = a.at(x, y);
      const Rgba& q = b.at(x, y);
      const float pc[4] = {p.r, p.g, p.b, p.a}, qc[4] = {q.r, q.g, q.b, q.a};
      bool same = sameBits(a.depthAt(x, y), b.depthAt(x, y));
      for (int c = 0; c < 4; ++c) {
        same = same && sameBits(pc[c], qc[c]);
        const double e = std::abs(double(pc[c]) - double(qc[c]));
        sum += e * e;
        if (e > d.maxAbs) {
          d.maxAbs = e;
          d.maxX = x;
          d.maxY = y;
          d.maxA = p;
          d.maxB = q;
        }
      }
      if (!same) {
        if (d.differingPixels == 0) {
          d.firstX = x;
          d.firstY = y;
          d.firstA = p;
          d.firstB = q;
          d.firstDepthA = a.depthAt(x, y);
          d.firstDepthB = b.depthAt(x, y);
        }
        ++d.differingPixels;
      }
    }
  d.rmse = std::sqrt(sum / (4.0 * double(a.width) * double(a.height)));
  return d;
}

std::string rgba(const Rgba& c) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g, %.9g)", double(c.r), double(c.g), double(c.b),
                double(c.a));
  return buf;
}

std::string verdict(const Diff& d) {
  if (d.identical()) return "OK";
  std::ostringstream o;
  o << "MISMATCH: " << d.differingPixels << " px differ, first (" << d.firstX << "," << d.firstY << ") "
    << rgba(d.firstA) << " depth " << d.firstDepthA << " vs " << rgba(d.firstB) << " depth " << d.firstDepthB
    << "; max abs " << sci(d.maxAbs) << " at (" << d.maxX << "," << d.maxY << ")";
  return o.str();
}

// ---- rendering -----------------------------------------------------------------------------

/// CPU seconds (user + system) used so far by every thread of this process.
double processCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Timed {
  Image image;
  RenderStats stats;            ///< of the last run
  std::vector<double> seconds;  ///< wall (RenderStats::seconds)
  std::vector<double> cpu;      ///< process CPU time over the render, all threads
  double med() const { return median(seconds); }
  double cpuMed() const { return median(cpu); }
  double min() const { return *std::min_element(seconds.begin(), seconds.end()); }
  double max() const { return *std::max_element(seconds.begin(), seconds.end()); }
};

Image renderOnce(const RenderScene& rs, const CameraDesc& cam, const RenderSettings& s, RenderStats& st) {
  return renderImage(rs, cam, s, &st);
}

/// N interleaved runs of each configuration (A B A B ...); keeps the last image of each.
std::vector<Timed> renderInterleaved(const std::vector<std::function<Image(RenderStats&)>>& configs,
                                     int repeat) {
  std::vector<Timed> out(configs.size());
  for (int r = 0; r < repeat; ++r)
    for (std::size_t c = 0; c < configs.size(); ++c) {
      RenderStats st;
      const double cpu0 = processCpuSeconds();
      Image img = configs[c](st);
      out[c].cpu.push_back(processCpuSeconds() - cpu0);
      out[c].seconds.push_back(st.seconds);
      out[c].stats = st;
      if (r + 1 == repeat) out[c].image = std::move(img);
    }
  return out;
}

void progress(const std::string& what) { std::cerr << "voxsurf_bench: " << what << std::endl; }

}  // namespace

int main(int argc, char** argv) try {
  const Options opt = parseArgs(argc, argv);
  const auto benchStart = std::chrono::steady_clock::now();
  progress("loading " + opt.scene);
  // The route every render takes (a still image is a one-frame plan): the plan's first frame,
  // its volume loaded and its surfaces and index built as the frame graph does.
  const Scene scene = loadScene(opt.scene);
  const AnimationPlan plan = makePlan(scene, {});
  if (plan.jobs.empty()) throw InputError(opt.scene + ": the plan has no frames");
  SceneFrameSource source(scene, plan, FrameSink::Discard);
  const std::unique_ptr<PreparedFrame> prepared = prepareFrame(source, plan.jobs.front());
  const Volume* volume = prepared->volume.get();
  const CameraDesc& cam = plan.jobs.front().views.front().camera;

  RenderSettings base = scene.settings;
  if (opt.size) std::tie(base.width, base.height) = *opt.size;
  base.threads = opt.threads;
  const int N = opt.repeat;
  const int hwThreads = int(std::thread::hardware_concurrency());

  // The render scene with skipping on (built here, whatever the scene file says) and off.
  RenderScene rsSkip = prepared->scene;
  double activeBuildSeconds = 0;
  // The precomputed table exists for dense volumes; sparse ones skip per visit either way.
  const auto* dense = dynamic_cast<const ScalarField*>(volume);
  if (dense) {
    std::vector<double> t;
    for (int r = 0; r < N; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      rsSkip.activeCells = ActiveCells(*dense, rsSkip.transferFunction);
      t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    activeBuildSeconds = median(t);
  }
  RenderScene rsNoSkip = rsSkip;
  rsNoSkip.activeCells = ActiveCells();

  // The scene's step h (render.step, or the renderer's default for step 0, read back from a
  // 1x1 render's statistics).
  double sceneStep = base.step;
  if (volume && !(sceneStep > 0)) {
    RenderSettings one = base;
    one.width = one.height = 1;
    RenderStats st;
    renderImage(rsSkip, cam, one, &st);
    sceneStep = st.step;
  }

  std::cout << "# voxsurf_bench " << opt.scene << "\n\n";
  std::cout << "machine: " << peer::cpuModel() << ", " << hwThreads
            << " hardware threads; load average at start " << peer::loadAverage() << "\n\n";
  std::cout << "image " << base.width << "x" << base.height << ", threads "
            << (opt.threads > 0 ? std::to_string(opt.threads) : "all (" + std::to_string(hwThreads) + ")")
            << ", every time is the median of " << N << " runs\n\n";

  // ---- a. index ------------------------------------------------------------------------------
  progress("index builders");
  const Lattice* volLattice = volume ? &volume->lattice() : nullptr;
  const auto& builders = kIndexBuilders;  // [0] = exact, the one the others are compared with
  std::string allBuilders;                // "exact = minmax = none"
  for (const IndexBuilder b : builders)
    allBuilders += (allBuilders.empty() ? "" : " = ") + std::string(toString(b));
  std::vector<SurfaceAccel> accels(3);
  std::vector<double> buildMed(3), buildStatMed(3);
  for (int b = 0; b < 3; ++b) {
    std::vector<double> wall, stat;
    for (int r = 0; r < N; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      SurfaceAccel a =
          SurfaceAccel::build(volLattice, prepared->surfaces->surfaces, builders[std::size_t(b)]);
      wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      stat.push_back(a.index.stats().buildSeconds);
      accels[std::size_t(b)] = std::move(a);
    }
    buildMed[std::size_t(b)] = median(wall);
    buildStatMed[std::size_t(b)] = median(stat);
  }
  std::vector<RenderScene> rsIndex(3, rsSkip);
  for (int b = 0; b < 3; ++b) rsIndex[std::size_t(b)].accel = &accels[std::size_t(b)];
  std::vector<std::function<Image(RenderStats&)>> indexConfigs;
  for (int b = 0; b < 3; ++b) {
    RenderSettings s = base;
    s.indexBuilder = builders[std::size_t(b)];
    indexConfigs.push_back(
        [&, b, s](RenderStats& st) { return renderOnce(rsIndex[std::size_t(b)], cam, s, st); });
  }
  const std::string indexLoad0 = peer::loadAverage();
  const std::vector<Timed> indexRuns = renderInterleaved(indexConfigs, N);
  const std::string indexLoad1 = peer::loadAverage();
  const Lattice& il = accels[0].grid.lattice;
  std::cout << "## a. Voxel-polygon index (" << prepared->surfaces->surfaces.size()
            << " triangles, index lattice " << il.cellCount(0) << "x" << il.cellCount(1) << "x"
            << il.cellCount(2) << " = " << il.totalCells() << " cells); load average " << indexLoad0
            << " before the renders, " << indexLoad1 << " after\n\n";
  std::cout
      << "| builder | occupied cells | entries | max list | bytes | build ms (median) | render ms (median) | "
         "min ms | CPU ms (median) | triangle tests | image vs "
      << toString(builders[0]) << " |\n";
  std::cout << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  bool allOk = true;
  for (int b = 0; b < 3; ++b) {
    const SurfaceIndexStats& st = accels[std::size_t(b)].index.stats();
    const Diff d = compare(indexRuns[0].image, indexRuns[std::size_t(b)].image);
    allOk = allOk && d.identical();
    std::cout << "| " << toString(builders[std::size_t(b)]) << " | " << st.occupiedCells << " | "
              << st.entries << " | " << st.maxListSize << " | " << st.bytes << " | "
              << fmt("%.3f", buildMed[std::size_t(b)] * 1e3) << " (index "
              << fmt("%.3f", buildStatMed[std::size_t(b)] * 1e3) << ") | "
              << ms(indexRuns[std::size_t(b)].med()) << " | " << ms(indexRuns[std::size_t(b)].min()) << " | "
              << ms(indexRuns[std::size_t(b)].cpuMed()) << " | "
              << indexRuns[std::size_t(b)].stats.triangleTests << " | " << (b == 0 ? "-" : verdict(d))
              << " |\n";
  }
  std::cout << "\nbuild ms: wall time of SurfaceAccel::build (grid + index); (index) = SurfaceIndex's own "
               "buildSeconds. "
            << toString(IndexBuilder::None)
            << " is the brute-force reference: every cell lists every triangle (one shared "
               "list). Images compared bit for bit, RGBA and depth: "
            << (allOk ? allBuilders + ": OK" : "MISMATCH") << "\n\n";

  // ---- headline + c. skipping -----------------------------------------------------------------
  double headlineMed = 0, headlineMin = 0, headlineMax = 0, headlineCpu = 0;
  RenderStats headlineStats;
  if (volume) {
    progress("empty-space skipping on/off");
    std::vector<std::function<Image(RenderStats&)>> skipConfigs = {
        [&](RenderStats& st) { return renderOnce(rsSkip, cam, base, st); },
        [&](RenderStats& st) {
          RenderSettings s = base;
          s.skipEmpty = false;
          return renderOnce(rsNoSkip, cam, s, st);
        }};
    const std::string load0 = peer::loadAverage();
    const std::vector<Timed> skipRuns = renderInterleaved(skipConfigs, N);
    const std::string load1 = peer::loadAverage();
    const Diff d = compare(skipRuns[0].image, skipRuns[1].image);
    allOk = allOk && d.identical();
    headlineMed = skipRuns[0].med();
    headlineMin = skipRuns[0].min();
    headlineMax = skipRuns[0].max();
    headlineCpu = skipRuns[0].cpuMed();
    headlineStats = skipRuns[0].stats;
    std::cout << "## c. Empty-space skipping (step " << fmt("%.6g", skipRuns[0].stats.step)
              << "); load average " << load0 << " before, " << load1 << " after\n\n";
    std::cout << "active cells " << rsSkip.activeCells.activeCount() << " of "
              << rsSkip.activeCells.cellCount() << " ("
              << fmt("%.1f", 100.0 * double(rsSkip.activeCells.activeCount()) /
                                 double(std::max<std::size_t>(1, rsSkip.activeCells.cellCount())))
              << " %), ActiveCells built in " << fmt("%.3f", activeBuildSeconds * 1e3) << " ms (median)\n\n";
    std::cout
        << "| skipping | render ms (median) | min ms | CPU ms (median) | volume samples | samples/s (M) |\n"
           "|---|---:|---:|---:|---:|---:|\n";
    for (int i = 0; i < 2; ++i)
      std::cout << "| " << (i == 0 ? "on" : "off") << " | " << ms(skipRuns[std::size_t(i)].med()) << " | "
                << ms(skipRuns[std::size_t(i)].min()) << " | " << ms(skipRuns[std::size_t(i)].cpuMed())
                << " | " << skipRuns[std::size_t(i)].stats.samples << " | "
                << mega(double(skipRuns[std::size_t(i)].stats.samples) / skipRuns[std::size_t(i)].med())
                << " |\n";
    std::cout << "\noff/on time ratio " << fmt("%.2f", skipRuns[1].med() / skipRuns[0].med())
              << "x (CPU time " << fmt("%.2f", skipRuns[1].cpuMed() / skipRuns[0].cpuMed())
              << "x); max abs RGBA "
              << "difference " << sci(d.maxAbs) << "; bit-identical (RGBA + depth): " << verdict(d) << "\n\n";
  } else {
    std::vector<std::function<Image(RenderStats&)>> one = {
        [&](RenderStats& st) { return renderOnce(rsSkip, cam, base, st); }};
    const std::vector<Timed> runs = renderInterleaved(one, N);
    headlineMed = runs[0].med();
    headlineMin = runs[0].min();
    headlineMax = runs[0].max();
    headlineCpu = runs[0].cpuMed();
    headlineStats = runs[0].stats;
    std::cout << "## c. Empty-space skipping: no volume in this scene\n\n";
  }

  // ---- d. threads -----------------------------------------------------------------------------
  {
    progress("threads 1 vs 2");
    auto withThreads = [&](int n) {
      return [&, n](RenderStats& st) {
        RenderSettings s = base;
        s.threads = n;
        return renderOnce(rsSkip, cam, s, st);
      };
    };
    const std::string load0 = peer::loadAverage();
    const std::vector<Timed> runs = renderInterleaved({withThreads(1), withThreads(2)}, N);
    const std::string load1 = peer::loadAverage();
    const Diff d = compare(runs[0].image, runs[1].image);
    allOk = allOk && d.identical();
    std::cout << "## d. Threads; load average " << load0 << " before, " << load1 << " after\n\n"
              << "| threads | render ms (median) | min ms | CPU ms (median) | rays/s (M) "
                 "|\n|---|---:|---:|---:|---:|\n";
    for (int i = 0; i < 2; ++i)
      std::cout << "| " << (i + 1) << " | " << ms(runs[std::size_t(i)].med()) << " | "
                << ms(runs[std::size_t(i)].min()) << " | " << ms(runs[std::size_t(i)].cpuMed()) << " | "
                << mega(double(runs[std::size_t(i)].stats.rays) / runs[std::size_t(i)].med()) << " |\n";
    std::cout << "\n1/2-thread time ratio (speed-up) " << fmt("%.2f", runs[0].med() / runs[1].med())
              << "x on " << hwThreads
              << " hardware threads (CPU time 2/1: " << fmt("%.2f", runs[1].cpuMed() / runs[0].cpuMed())
              << "x, the parallel overhead); bit-identical: " << verdict(d) << "\n\n";
  }

  // ---- b. step ladder -------------------------------------------------------------------------
  std::optional<Diff> headlineErr;
  std::pair<int, int> ladderWH{base.width, base.height};
  if (volume && !opt.skipLadder) {
    RenderSettings ls = base;
    if (opt.ladderSize) std::tie(ls.width, ls.height) = *opt.ladderSize;
    ladderWH = {ls.width, ls.height};
    const double h = sceneStep;

    const double factors[5] = {4, 2, 1, 0.5, 0.25};
    const char* labels[5] = {"4 h", "2 h", "h", "h/2", "h/4"};
    // The rungs are timed round-robin (4h 2h h h/2 h/4, 4h 2h ...) so load drift hits all alike.
    std::vector<std::function<Image(RenderStats&)>> rungConfigs;
    for (int i = 0; i < 5; ++i) {
      RenderSettings s = ls;
      s.step = h * factors[i];
      rungConfigs.push_back([&, s](RenderStats& st) { return renderOnce(rsSkip, cam, s, st); });
    }
    progress("ladder " + fmt("%.6g", h * factors[0]) + " .. " + fmt("%.6g", h * factors[4]));
    const std::string ladderLoad0 = peer::loadAverage();
    const std::vector<Timed> rungs = renderInterleaved(rungConfigs, N);
    const std::string ladderLoad1 = peer::loadAverage();

    // Reference: halve the step from h/D until successive references differ by less than a
    // tenth of the finest rung's RMSE error and a quarter of its max error. The reference is the
    // finest image; for convergence order >= 1 its own error is at most its difference to the
    // previous level.
    struct Level {
      double step;
      RenderStats stats;
      Diff vsNext;
    };
    std::vector<Level> levels;
    double refStep = opt.refStep > 0 ? opt.refStep : h / opt.refDiv;
    RenderSettings rsRef = ls;
    rsRef.step = refStep;
    progress("reference at step " + fmt("%.6g", refStep));
    RenderStats st;
    Image ref = renderImage(rsSkip, cam, rsRef, &st);
    levels.push_back({refStep, st, {}});
    Diff refSelf, finestErr;
    bool refOk = false;
    for (;;) {
      rsRef.step = refStep / 2;
      progress("reference at step " + fmt("%.6g", rsRef.step));
      Image finer = renderImage(rsSkip, cam, rsRef, &st);
      refSelf = compare(ref, finer);
      levels.back().vsNext = refSelf;
      levels.push_back({rsRef.step, st, {}});
      ref = std::move(finer);
      refStep = rsRef.step;
      finestErr = compare(rungs.back().image, ref);
      refOk = refSelf.rmse <= 0.1 * finestErr.rmse && refSelf.maxAbs <= 0.25 * finestErr.maxAbs;
      if (refOk || refStep < h / opt.refDivMax * 1.0001) break;
    }

    std::vector<Diff> errs;
    for (const Timed& t : rungs) errs.push_back(compare(t.image, ref));
    headlineErr = errs[2];

    std::cout << "## b. Step ladder, " << ls.width << "x" << ls.height << ", h = " << fmt("%.6g", h)
              << " (the scene's step); load average " << ladderLoad0 << " before the timed rungs, "
              << ladderLoad1 << " after\n\n";
    std::cout << "Reference convergence (each level against the next, half its step):\n\n"
                 "| reference step | h / step | volume samples | render s | RMSE vs next | max abs vs next | "
                 "max at (x,y): this vs next |\n|---|---:|---:|---:|---:|---:|---|\n";
    for (std::size_t i = 0; i < levels.size(); ++i) {
      const Level& l = levels[i];
      std::cout << "| " << fmt("%.6g", l.step) << " | " << fmt("%.0f", h / l.step) << " | " << l.stats.samples
                << " | " << fmt("%.2f", l.stats.seconds) << " | ";
      if (i + 1 < levels.size())
        std::cout << sci(l.vsNext.rmse) << " | " << sci(l.vsNext.maxAbs) << " | (" << l.vsNext.maxX << ","
                  << l.vsNext.maxY << "): " << rgba(l.vsNext.maxA) << " vs " << rgba(l.vsNext.maxB) << " |\n";
      else
        std::cout << "reference | | |\n";
    }
    std::cout << "\nReference = step " << fmt("%.6g", refStep) << "; its last difference (RMSE "
              << sci(refSelf.rmse) << ", max " << sci(refSelf.maxAbs) << ") is "
              << fmt("%.3f", refSelf.rmse / finestErr.rmse) << " of the finest rung's RMSE and "
              << fmt("%.3f", refSelf.maxAbs / finestErr.maxAbs) << " of its max: "
              << (refOk ? "converged below the errors shown" : "NOT CONVERGED (cap reached)") << ".\n\n";

    std::cout << "| step | render ms (median) | min ms | CPU ms (median) | rays/s (M) | volume samples | "
                 "samples/s (M) | RMSE vs ref | "
                 "max abs vs ref | order (RMSE) | order (max) | max at (x,y) |\n";
    std::cout << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (std::size_t i = 0; i < rungs.size(); ++i) {
      const Diff& d = errs[i];
      std::string oR = "-", oM = "-";
      if (i > 0) {
        const Diff& p = errs[i - 1];
        const double ratio = factors[i - 1] / factors[i];
        if (d.rmse > 0 && p.rmse > 0) oR = fmt("%.2f", std::log(p.rmse / d.rmse) / std::log(ratio));
        if (d.maxAbs > 0 && p.maxAbs > 0) oM = fmt("%.2f", std::log(p.maxAbs / d.maxAbs) / std::log(ratio));
      }
      const double med = rungs[i].med();
      std::cout << "| " << labels[i] << " = " << fmt("%.6g", rungs[i].stats.step) << " | " << ms(med) << " | "
                << ms(rungs[i].min()) << " | " << ms(rungs[i].cpuMed()) << " | "
                << mega(double(rungs[i].stats.rays) / med) << " | " << rungs[i].stats.samples << " | "
                << mega(double(rungs[i].stats.samples) / med) << " | " << sci(d.rmse) << " | "
                << sci(d.maxAbs) << " | " << oR << " | " << oM << " | (" << d.maxX << "," << d.maxY
                << ") |\n";
    }
    std::cout << "\nRMSE and max abs over the premultiplied float RGBA of every pixel (depth excluded); "
                 "order = log(e_prev / e) / log 2 between successive rungs (2 = second order).\n\n";

    if (opt.error) {
      progress("error estimate and target_error");
      bench::ErrorReportInput ei;
      ei.scene = &rsSkip;
      ei.camera = cam;
      ei.settings = ls;
      for (int i = 0; i < 5; ++i)
        ei.rungs.push_back({labels[i], rungs[i].stats.step, rungs[i].med(), &rungs[i].image});
      ei.reference = &ref;
      ei.referenceStep = refStep;
      ei.repeat = N;
      ei.svgPrefix = opt.errorSvg;
      std::tie(ei.checkWidth, ei.checkHeight) = opt.checkSize;
      bench::writeErrorReport(ei);
    }

    // ---- e. sampling schemes at equal error ----------------------------------------------------
    if (opt.schemes) {
      progress("sampling schemes at equal error");
      const double sf[7] = {4, 2, 1, 0.5, 0.25, 0.125, 0.0625};
      const Sampling kinds[2] = {Sampling::Lattice, Sampling::CellPieces};
      const char* names[2] = {"lattice (0.2)", "cell_pieces (0.1)"};
      std::vector<std::function<Image(RenderStats&)>> configs;
      for (int k = 0; k < 2; ++k)
        for (double f : sf) {
          RenderSettings s = ls;
          s.step = h * f;
          s.sampling = kinds[k];
          configs.push_back([&, s](RenderStats& stats) { return renderOnce(rsSkip, cam, s, stats); });
        }
      const std::string load0 = peer::loadAverage();
      const std::vector<Timed> runs = renderInterleaved(configs, N);
      const std::string load1 = peer::loadAverage();
      // The old scheme's own converged image, to show both converge to one reference.
      RenderSettings oldRef = rsRef;
      oldRef.sampling = Sampling::CellPieces;
      RenderStats ost;
      const Diff refAgree = compare(renderImage(rsSkip, cam, oldRef, &ost), ref);
      std::vector<bench::SchemeCurve> curves(2);
      std::cout << "## e. Sampling schemes at equal error (" << ls.width << "x" << ls.height
                << "); load average " << load0 << " before, " << load1 << " after\n\n"
                << "| scheme | step | render ms (median) | volume samples | RMSE vs ref | max abs vs ref |\n"
                   "|---|---:|---:|---:|---:|---:|\n";
      for (int k = 0; k < 2; ++k) {
        curves[std::size_t(k)].name = names[k];
        for (int i = 0; i < 7; ++i) {
          const Timed& t = runs[std::size_t(k * 7 + i)];
          const Diff d = compare(t.image, ref);
          curves[std::size_t(k)].points.push_back({d.rmse, t.med()});
          std::cout << "| " << names[k] << " | " << fmt("%.6g", t.stats.step) << " | " << ms(t.med()) << " | "
                    << t.stats.samples << " | " << sci(d.rmse) << " | " << sci(d.maxAbs) << " |\n";
        }
      }
      std::cout << "\nBoth schemes' references at step " << fmt("%.6g", rsRef.step) << " differ by RMSE "
                << sci(refAgree.rmse) << " (max " << sci(refAgree.maxAbs) << ").\n\n"
                << "| RMSE target | lattice ms | cell_pieces ms | speed-up |\n|---:|---:|---:|---:|\n";
      for (double target : {1e-2, 1e-3, 1e-4}) {
        const auto a = bench::timeToError(curves[0].points, target);
        const auto b = bench::timeToError(curves[1].points, target);
        std::cout << "| " << sci(target) << " | " << (a ? ms(*a) : "not reached") << " | "
                  << (b ? ms(*b) : "not reached") << " | " << (a && b ? fmt("%.2f", *b / *a) + "x" : "-")
                  << " |\n";
      }
      std::cout << "\nTime to a target: the least over the rungs that reach it and the log-log interpolated "
                   "crossings between rungs.\n\n";
      if (!opt.svg.empty()) {
        bench::writeErrorPlotSvg(opt.svg, opt.scene + ": time against error", curves);
        std::cout << "Plot: " << opt.svg << "\n\n";
      }
    }
  }

  // ---- diagnostics: which feature limits the convergence order --------------------------------
  if (volume && opt.diag) {
    RenderSettings ds = base;
    std::tie(ds.width, ds.height) = opt.diagSize;
    const double h = sceneStep;
    std::cout << "## Diagnostics: self-convergence by variant (" << ds.width << "x" << ds.height
              << "; image at step h/k against h/2k)\n\n";
    std::cout << "| variant | RMSE, k = 1, 2, 4, ..., " << (1 << (opt.diagLevels - 1))
              << " | order (RMSE) | max abs | "
              << "order (max) | max at (x,y), finest pair |\n|---|---|---|---|---|---|\n";
    for (int v = 0; v < 4; ++v) {
      RenderScene rs = rsSkip;
      RenderSettings s = ds;
      std::string name = "as in the scene";
      if (v == 1) {
        if (!rs.volumeShading.enabled || rs.volumeShading.diffuse == 0) continue;
        rs.volumeShading.diffuse = 0;
        name = "volume diffuse off (Kd = 0)";
      } else if (v == 2) {
        if (!rs.volumeShading.enabled) continue;
        rs.volumeShading.enabled = false;
        name = "volume shading off (emission only)";
      } else if (v == 3) {
        s.terminationOpacity = 1.0f;  // stop only at transmittance 0
        name = "early termination off";
      }
      progress("diag " + name);
      std::vector<Diff> d;
      RenderStats st;
      s.step = h;
      Image prev = renderImage(rs, cam, s, &st);
      for (int l = 0; l < opt.diagLevels; ++l) {
        s.step = h / double(2 << l);
        Image next = renderImage(rs, cam, s, &st);
        d.push_back(compare(prev, next));
        prev = std::move(next);
      }
      std::ostringstream eR, eM, oR, oM;
      for (std::size_t i = 0; i < d.size(); ++i) {
        const char* sep = i ? ", " : "";
        eR << sep << sci(d[i].rmse);
        eM << sep << sci(d[i].maxAbs);
        if (i > 0) {
          const char* sep2 = i > 1 ? ", " : "";
          oR << sep2
             << (d[i].rmse > 0 ? fmt("%.2f", std::log2(d[i - 1].rmse / d[i].rmse)) : std::string("-"));
          oM << sep2
             << (d[i].maxAbs > 0 ? fmt("%.2f", std::log2(d[i - 1].maxAbs / d[i].maxAbs)) : std::string("-"));
        }
      }
      std::cout << "| " << name << " | " << eR.str() << " | " << oR.str() << " | " << eM.str() << " | "
                << oM.str() << " | (" << d.back().maxX << "," << d.back().maxY << ") |\n";
    }
    std::cout << "\n";
  }

  // ---- headline -------------------------------------------------------------------------------
  std::cout << "## Headline\n\n"
            << base.width << "x" << base.height << ", step " << fmt("%.6g", headlineStats.step)
            << ", skipping on, index " << toString(prepared->surfaces->accel.index.builder()) << ": render "
            << ms(headlineMed) << " ms (median of " << N << ", range " << ms(headlineMin) << " - "
            << ms(headlineMax) << "; the runs of section c), CPU " << ms(headlineCpu)
            << " ms (median, all threads), " << mega(double(headlineStats.rays) / headlineMed)
            << " M rays/s, " << headlineStats.samples << " volume samples, "
            << mega(double(headlineStats.samples) / headlineMed) << " M samples/s, "
            << headlineStats.triangleTests << " triangle tests";
  if (headlineErr)
    std::cout << "; error at this step vs the reference (ladder rung h, " << ladderWH.first << "x"
              << ladderWH.second << "): RMSE " << sci(headlineErr->rmse) << ", max abs "
              << sci(headlineErr->maxAbs);
  std::cout << "\n\n";
  std::cout << "load average at end " << peer::loadAverage() << "; bench wall time "
            << fmt("%.0f",
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - benchStart).count())
            << " s\n";
  return allOk ? 0 : 1;
} catch (const std::exception& e) {
  std::cerr << "voxsurf_bench: " << e.what() << "\n";
  return 2;
}
