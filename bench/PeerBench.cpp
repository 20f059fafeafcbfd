// voxsurf_peer_bench: voxsurf against a peer renderer (vdb_render) and against a bare-kernel
// floor, on volumes it generates itself (docs/benchmarks-peer.md).
//
//   voxsurf_peer_bench [--work DIR] [--scale F] [--sizes WxH,...] [--repeat N] [--step S]
//                      [--threads N] [--seed N] [--files fog.vdb,fog.vtk,shell.vdb] ...
//
// 1. generates a dense fog (fog.vdb + its rectilinear copy fog.vtk) and a sparse shell
//    (shell.vdb) into --work, and a voxsurf scene per file, size and shading;
// 2. times vdb_render and the voxsurf binary (unshaded, shaded) as processes, alternating
//    A B C A B C, medians of --repeat;
// 3. times voxsurf in process (the library route: render only, with sample counts) and the
//    bare kernel (bench/peer/BareKernel.h) on the same data, alternating too;
// 4. checks the images: vdb_render against voxsurf (orientation, silhouettes) and the bare
//    kernel against voxsurf (MATCH);
// 5. equal error: each renderer's RMSE against its own converged image on a step ladder at a
//    small size, and voxsurf timed (in the same rounds as 2.) at the coarsest step whose error
//    is at most vdb_render's at --step (bench/peer/PeerLadder.h);
// and prints markdown on stdout (progress on stderr), with the machine, the load average before
// and after every section and every command it ran. Exit 1 if a renderer failed, 2 on bad input.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "base/Error.h"
#include "imageio/ExrReader.h"
#include "imageio/PngWriter.h"
#include "peer/BareKernel.h"
#include "peer/FogGenerator.h"
#include "peer/ImageCompare.h"
#include "peer/Machine.h"
#include "peer/PeerCamera.h"
#include "peer/PeerLadder.h"
#include "peer/PeerScene.h"
#include "peer/ProcessRunner.h"
#include "peer/VdbRenderRunner.h"
#include "peer/VoxsurfRunner.h"
#include "vdb/VdbIo.h"
#include "volumeio/VtkRectilinear.h"

#ifndef VOXSURF_BINARY
#define VOXSURF_BINARY "voxsurf"
#endif
#ifndef VOXSURF_PEER_WORK
#define VOXSURF_PEER_WORK "build/bench-peer"
#endif

using namespace voxsurf;
using namespace voxsurf::peer;
namespace fs = std::filesystem;

namespace {

struct Size {
  int w = 0, h = 0;
  std::string str() const { return std::to_string(w) + "x" + std::to_string(h); }
};

struct Options {
  fs::path work = VOXSURF_PEER_WORK;
  double scale = 1.0;
  std::vector<Size> sizes;
  int repeat = 3;
  double step = 0.5;
  int threads = 0;
  std::uint32_t seed = 1;
  double termination = 0.999;
  double extinctionScale = 1.0;
  double fogDistance = 450, shellDistance = 900;
  std::vector<std::string> files{"fog.vdb", "fog.vtk", "shell.vdb"};
  std::string voxsurf = VOXSURF_BINARY;
  std::string vdbRender = "vdb_render";
  int errorWidth = 160;  ///< width of the equal-error ladders' images; 0: no equal-error section
};

Size parseSize(const std::string& s) {
  Size z;
  char x = 0;
  std::istringstream in(s);
  if (!(in >> z.w >> x >> z.h) || (x != 'x' && x != 'X') || z.w < 1 || z.h < 1 || !in.eof())
    throw CLI::ValidationError("--sizes", "bad size '" + s + "' (want WxH)");
  return z;
}

Options parseArgs(int argc, char** argv) {
  Options o;
  CLI::App app{
      "voxsurf_peer_bench: voxsurf against vdb_render and a bare-kernel floor (docs/benchmarks-peer.md)"};
  std::vector<std::string> sizes{"640x480", "1920x1080"};
  std::string work = o.work.string();
  app.add_option("--work", work, "work directory for the generated files, scenes, images and logs")
      ->capture_default_str();
  app.add_option("--scale", o.scale, "shrink both volumes (and the camera distances) by F, e.g. 0.25")
      ->check(CLI::Range(0.01, 4.0))
      ->capture_default_str();
  app.add_option("--sizes", sizes, "image sizes WxH")->delimiter(',')->capture_default_str();
  app.add_option("--repeat", o.repeat, "runs per timed figure (median), alternating A B A B")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--step", o.step,
                 "sampling step in voxels (= world units: voxel size 1), for every renderer")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--threads", o.threads, "threads for every renderer (default: hardware threads)")
      ->check(CLI::Range(1, 4096));
  app.add_option("--seed", o.seed, "seed of the generated volumes")->capture_default_str();
  app.add_option("--termination", o.termination,
                 "voxsurf and bare-kernel early termination opacity (vdb_render stops at its own "
                 "1 - sqrt(cutoff / 3) = 0.959)")
      ->check(CLI::Range(0.5, 1.0))
      ->capture_default_str();
  app.add_option("--extinction-scale", o.extinctionScale,
                 "scale vdb_render's absorb 0.1 and scatter 1.5 (and the voxsurf transfer function) by F; "
                 "< 1 makes the fog translucent")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--fog-distance", o.fogDistance, "camera distance from the fog's centre on +z (x scale)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--shell-distance", o.shellDistance,
                 "camera distance from the shell's centre on +z (x scale)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--files", o.files, "which files to bench")
      ->delimiter(',')
      ->check(CLI::IsMember({"fog.vdb", "fog.vtk", "shell.vdb"}))
      ->capture_default_str();
  app.add_option("--voxsurf", o.voxsurf, "the voxsurf binary")->capture_default_str();
  app.add_option("--error-width", o.errorWidth,
                 "width of the equal-error ladders' images (each size's aspect; at most the size's own "
                 "width); 0 skips the equal-error section")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  app.add_option("--vdb-render", o.vdbRender, "the vdb_render binary (skipped with a message if missing)")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
    o.work = work;
    for (const std::string& s : sizes) o.sizes.push_back(parseSize(s));
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e));
  }
  if (o.threads == 0) o.threads = std::max(1, int(std::thread::hardware_concurrency()));
  return o;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
std::string secs(double s) { return fmt("%.4f", s); }
std::string msps(double samples, double seconds) {
  return seconds > 0 ? fmt("%.1f", samples / seconds * 1e-6) : std::string("-");
}
std::string ratio(double a, double b) { return b > 0 ? fmt("%.2f", a / b) : std::string("-"); }

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void progress(const std::string& what) { std::cerr << "voxsurf_peer_bench: " << what << std::endl; }

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Commands run, in order; each printed once with how many times it ran.
struct CommandLog {
  std::vector<std::string> lines;
  std::map<std::string, int> runs;
  void add(const std::string& line) {
    if (runs[line]++ == 0) lines.push_back(line);
  }
};

/// Everything measured for one (file, size).
struct Row {
  std::string file;
  Size size;
  bool vdbRan = false;
  std::vector<double> vdbWall, vdbRender, voxUnWall, voxShWall;  // process route
  std::vector<double> inUn, inSh, bare;                          // in process (render only)
  std::uint64_t samplesUn = 0, samplesSh = 0, bareSamples = 0;
  bool hasBare = false;
  std::optional<ImageDiff> bareMatch;
  std::optional<ImageDiff> peerDiff, peerDiffFlipV, peerDiffFlipH;
  double peerIoU = 0;
  Silhouette silVdb, silVox;
  double inLoadUn = 0, inLoadSh = 0;  // in-process load + prepare, seconds
  std::string loadBefore, loadBetween, loadAfter;
  // Equal error (when vdb_render ran and --error-width > 0): the ladders at errorSize, and
  // voxsurf's process wall times at the coarsest step within vdb_render's error at --step.
  Size errorSize;
  std::optional<Ladder> vdbLadder, unLadder, shLadder;
  double eqStepUn = 0, eqStepSh = 0;  // 0: no rung within (not timed)
  std::vector<double> eqUnWall, eqShWall;
};

// The step ladders of the equal-error section: vdb_render at --step and two finer steps,
// voxsurf from a quarter of --step to 8 times it, each against itself at --step / 16.
const std::vector<double> kVdbRungs = {1.0, 0.5, 0.25};
const std::vector<double> kVoxsurfRungs = {0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0};
constexpr double kReferenceDivisor = 16;

void printEqualError(const std::vector<Row>& rows, double step) {
  bool any = false;
  for (const Row& r : rows) any = any || r.vdbLadder;
  if (!any) return;
  std::cout
      << "\n## Equal error: each renderer against its own converged image\n\n"
         "RMSE (premultiplied RGBA) against the same renderer at step "
      << fmt("%g", step / kReferenceDivisor)
      << ", at the small size given (each size's aspect). vdb_render's look differs from voxsurf's "
         "(termination, boundary voxels): against its own converged image that is not error. "
         "vdb_render samples at t = k step (first order), voxsurf at piece midpoints (second "
         "order).\n\n| file | size | renderer | step: RMSE (max abs) | order |\n|---|---|---|---|---:|\n";
  auto ladderRow = [](const Row& r, const char* who, const Ladder& l) {
    std::cout << "| " << r.file << " | " << r.errorSize.str() << " | " << who << " | ";
    for (std::size_t i = 0; i < l.rungs.size(); ++i)
      std::cout << (i ? ", " : "") << fmt("%g", l.rungs[i].step) << ": " << fmt("%.2e", l.rungs[i].error.rmse)
                << " (" << fmt("%.1e", l.rungs[i].error.maxAbs) << ")";
    // The order over the rungs from --step to its half (vdb_render: rungs 0, 1; voxsurf: 2, 1).
    const bool vdb = std::string(who) == "vdb_render";
    std::cout << " | " << fmt("%.2f", vdb ? l.order(0, 1) : l.order(2, 1)) << " |\n";
  };
  for (const Row& r : rows) {
    if (!r.vdbLadder) continue;
    ladderRow(r, "vdb_render", *r.vdbLadder);
    ladderRow(r, "voxsurf unshaded", *r.unLadder);
    ladderRow(r, "voxsurf shaded", *r.shLadder);
  }
  std::cout
      << "\nTimes: vdb_render at step " << fmt("%g", step)
      << " (the runs above) against voxsurf at the coarsest ladder step whose RMSE is at most "
         "vdb_render's there, timed as processes in the same rounds (median; load and the "
         "per-frame error estimate included).\n\n"
         "| file | resolution | vdb_render RMSE at step "
      << fmt("%g", step)
      << " | voxsurf unshaded: step, RMSE | s | vdb_render / voxsurf | voxsurf shaded: step, RMSE | s | "
         "vdb_render / voxsurf |\n|---|---|---:|---|---:|---:|---|---:|---:|\n";
  for (const Row& r : rows) {
    if (!r.vdbLadder) continue;
    const double vw = median(r.vdbWall);
    auto cells = [&](double eqStep, const Ladder& l, const std::vector<double>& wall) {
      const Rung* rung = nullptr;
      for (const Rung& x : l.rungs)
        if (x.step == eqStep) rung = &x;
      if (!rung) return std::string("none within the ladder | - | -");
      const double w = median(wall);
      return fmt("%g", eqStep) + ", " + fmt("%.2e", rung->error.rmse) + " | " + secs(w) + " | " +
             ratio(vw, w) + "x";
    };
    std::cout << "| " << r.file << " | " << r.size.str() << " | "
              << fmt("%.2e", r.vdbLadder->rungs.front().error.rmse) << " | "
              << cells(r.eqStepUn, *r.unLadder, r.eqUnWall) << " | "
              << cells(r.eqStepSh, *r.shLadder, r.eqShWall) << " |\n";
  }
}

}  // namespace

int main(int argc, char** argv) try {
  const Options opt = parseArgs(argc, argv);
  const auto benchStart = std::chrono::steady_clock::now();
  CommandLog commands;
  {
    std::vector<std::string> self(argv, argv + argc);
    commands.add(shellLine(self));
  }
  bool failed = false;
  fs::create_directories(opt.work / "logs");
  fs::create_directories(opt.work / "images");
  const fs::path work = fs::absolute(opt.work);

  std::cout << "# voxsurf_peer_bench\n\n";
  std::cout << "machine: " << cpuModel() << ", " << std::thread::hardware_concurrency()
            << " hardware threads; load average at start " << loadAverage() << "\n\n";
  std::cout << "threads " << opt.threads << " for every renderer; step " << opt.step << " voxels; extinction "
            << opt.extinctionScale * kExtinctionPerDensity
            << " per unit density per voxel (vdb_render -absorb " << kVdbAbsorb * opt.extinctionScale
            << " -scatter " << kVdbScatter * opt.extinctionScale << "); termination opacity "
            << opt.termination << " (voxsurf, bare kernel); scale " << opt.scale << "; seed " << opt.seed
            << "; every time is the median of " << opt.repeat
            << " runs, the renderers alternating within each round\n\n";

  // ---- volumes ---------------------------------------------------------------------------------
  progress("generating volumes in " + work.string());
  std::string load0 = loadAverage();
  auto t0 = std::chrono::steady_clock::now();
  const DenseFog fog = makeDenseFog(opt.scale, opt.seed);
  const double fogGen = since(t0);
  t0 = std::chrono::steady_clock::now();
  const PeerVolume shell = makeSparseShell(opt.scale, opt.seed);
  const double shellGen = since(t0);
  t0 = std::chrono::steady_clock::now();
  writeVdb(work / "fog.vdb", {fog.vdb.grid});
  writeVdb(work / "shell.vdb", {shell.grid});
  const bool wantVtk = std::find(opt.files.begin(), opt.files.end(), "fog.vtk") != opt.files.end();
  if (wantVtk) writeVtkRectilinear(work / "fog.vtk", rectilinearCopy(fog.dense), VtkEncoding::Binary);
  const double writeSeconds = since(t0);
  std::cout << "## Volumes (in " << work.string() << "); load average " << load0 << " before, "
            << loadAverage() << " after\n\n";
  std::cout
      << "| file | index box | active voxels | active bbox | active / bbox | max density | generated in s |\n"
         "|---|---|---:|---|---:|---:|---:|\n";
  auto volRow = [](const std::string& file, const PeerVolume& v, double seconds) {
    const openvdb::Coord d = v.activeBox.dim();
    std::cout << "| " << file << " | " << v.boxSize << "^3 | " << v.activeVoxels << " | " << v.activeBox.min()
              << " - " << v.activeBox.max() << " (" << d.x() << "x" << d.y() << "x" << d.z() << ") | "
              << fmt("%.1f %%", 100 * v.activeFraction()) << " | " << fmt("%.3f", v.maxValue) << " | "
              << fmt("%.2f", seconds) << " |\n";
  };
  volRow("fog.vdb", fog.vdb, fogGen);
  if (wantVtk)
    std::cout << "| fog.vtk | " << fog.dense.n[0] << "^3 nodes, dense (legacy VTK binary RECTILINEAR_GRID) | "
              << fog.dense.values.size() << " (all) | the whole box | - | " << fmt("%.3f", fog.vdb.maxValue)
              << " | (copy) |\n";
  volRow("shell.vdb", shell, shellGen);
  std::cout
      << "\nfiles written in " << fmt("%.2f", writeSeconds)
      << " s. Voxel size 1: index space = world space, so one step unit is one voxel for both renderers. "
         "Densities below "
      << kThreshold << " are clipped to 0 (inactive).\n\n";

  // ---- cameras and scenes ------------------------------------------------------------------
  const VdbRenderCamera fogCam = cameraOnPlusZ(fog.vdb.activeCentre(), opt.fogDistance * opt.scale);
  const VdbRenderCamera shellCam = cameraOnPlusZ(shell.activeCentre(), opt.shellDistance * opt.scale);
  const TransferFunctionDesc fogTf = vdbRenderLook(fog.vdb.maxValue, opt.extinctionScale);
  const TransferFunctionDesc shellTf = vdbRenderLook(shell.maxValue, opt.extinctionScale);
  auto sceneFor = [&](const std::string& file, const Size& size, bool shading) {
    const fs::path path = work / (file + "." + size.str() + (shading ? ".shaded" : ".unshaded") + ".yaml");
    SceneSpec spec;
    spec.volumeFile = file;
    const bool isShell = file == "shell.vdb";
    spec.transfer = isShell ? shellTf : fogTf;
    spec.shading = shading;
    spec.camera = isShell ? shellCam : fogCam;
    spec.width = size.w;
    spec.height = size.h;
    spec.step = opt.step;
    spec.terminationOpacity = opt.termination;
    spec.extinctionScale = opt.extinctionScale;
    writeScene(path, spec);
    return path;
  };
  std::cout << "## Camera\n\nvdb_render's default perspective camera: focal 50 mm, aperture 41.2136 mm = "
            << fmt("%.4f", fogCam.horizontalFovDegrees())
            << " degrees horizontal field of view; voxsurf fov_y = 2 atan(0.412136 H / W):";
  for (const Size& s : opt.sizes)
    std::cout << " " << s.str() << " -> " << fmt("%.4f", fogCam.fovYDegrees(s.w, s.h));
  std::cout << " degrees. Up +y, looking at the active bbox centre from +z: fog eye "
            << VdbRenderCamera::arg(fogCam.translate) << " -> " << VdbRenderCamera::arg(fogCam.lookAt)
            << ", shell eye " << VdbRenderCamera::arg(shellCam.translate) << " -> "
            << VdbRenderCamera::arg(shellCam.lookAt) << ".\n\n";

  const std::string vdbRender = findExecutable(opt.vdbRender);
  if (vdbRender.empty())
    std::cout << "**vdb_render not found (" << opt.vdbRender
              << "; Debian package libopenvdb-tools): the vdb_render columns are skipped.**\n\n";
  const std::string voxsurfBin = findExecutable(opt.voxsurf);
  if (voxsurfBin.empty()) throw InputError("voxsurf binary not found: " + opt.voxsurf + " (see --voxsurf)");

  // ---- runs ----------------------------------------------------------------------------------
  std::vector<Row> rows;
  std::string sectionLog;
  for (const std::string& file : opt.files) {
    const bool isVdb = file.ends_with(".vdb");
    const bool isFog = file.starts_with("fog");
    std::map<std::string, fs::path> scenes;  // per size: unshaded "u", shaded "s"
    for (const Size& size : opt.sizes) {
      scenes[size.str() + "u"] = sceneFor(file, size, false);
      scenes[size.str() + "s"] = sceneFor(file, size, true);
    }
    for (const Size& size : opt.sizes) {
      Row row;
      row.file = file;
      row.size = size;
      const fs::path sceneUn = scenes[size.str() + "u"], sceneSh = scenes[size.str() + "s"];
      const std::string tag = file + "." + size.str();
      // In process: each scene loaded once (its camera's fov_y depends on the aspect ratio).
      progress(tag + ": loading in process");
      const VoxsurfInProcess inUn(sceneUn);
      const VoxsurfInProcess inSh(sceneSh);
      row.inLoadUn = inUn.loadSeconds();
      row.inLoadSh = inSh.loadSeconds();
      const fs::path vdbExr = work / "images" / (tag + ".vdb_render.exr");
      VdbRenderJob vj;
      vj.binary = vdbRender;
      vj.vdbFile = work / file;
      vj.outExr = vdbExr;
      vj.width = size.w;
      vj.height = size.h;
      vj.step = opt.step;
      vj.threads = opt.threads;
      vj.absorb = kVdbAbsorb * opt.extinctionScale;
      vj.scatter = kVdbScatter * opt.extinctionScale;
      vj.camera = file == "shell.vdb" ? shellCam : fogCam;
      const bool runVdb = isVdb && !vdbRender.empty();
      const auto vdbArgs = vdbRenderArgs(vj);
      const auto unArgs = voxsurfArgs(voxsurfBin, sceneUn, size.w, size.h, opt.step, opt.threads);
      const auto shArgs = voxsurfArgs(voxsurfBin, sceneSh, size.w, size.h, opt.step, opt.threads);

      // Equal error: the ladders at a small size, before the processes that time their result.
      if (runVdb && opt.errorWidth > 0) try {
          progress(tag + ": equal-error ladders");
          Size es;
          es.w = std::min(opt.errorWidth, size.w);
          es.h = std::max(1, int(std::lround(double(size.h) * es.w / size.w)));
          row.errorSize = es;
          VdbRenderJob lj = vj;
          lj.width = es.w;
          lj.height = es.h;
          auto vdbAt = [&](double step) {
            lj.step = step;
            lj.outExr = work / "images" / (tag + ".ladder.vdb_render." + fmt("%g", step) + ".exr");
            const auto args = vdbRenderArgs(lj);
            commands.add(shellLine(args));
            const ProcessResult p = runProcess(args, work / "logs" / (tag + ".ladder.vdb_render.log"));
            if (p.exitCode != 0)
              throw RenderError("vdb_render failed on the ladder (exit " + std::to_string(p.exitCode) +
                                "):\n" + p.output);
            return readExr(lj.outExr).image;
          };
          std::vector<double> steps;
          std::vector<Image> images;
          for (const double k : kVdbRungs) {
            steps.push_back(k * opt.step);
            images.push_back(vdbAt(k * opt.step));
          }
          const double refStep = opt.step / kReferenceDivisor;
          row.vdbLadder = ladderAgainst(steps, images, vdbAt(refStep), refStep);
          const double target = row.vdbLadder->rungs.front().error.rmse;
          for (const bool shaded : {false, true}) {
            const VoxsurfInProcess in(sceneFor(file, es, shaded));
            RenderStats st;
            steps.clear();
            images.clear();
            for (const double k : kVoxsurfRungs) {
              steps.push_back(k * opt.step);
              images.push_back(in.render(es.w, es.h, k * opt.step, opt.threads, st));
            }
            Ladder l = ladderAgainst(steps, images, in.render(es.w, es.h, refStep, opt.threads, st), refStep);
            const Rung* eq = coarsestWithin(l, target);
            (shaded ? row.eqStepSh : row.eqStepUn) = eq ? eq->step : 0;
            (shaded ? row.shLadder : row.unLadder) = std::move(l);
          }
        } catch (const RenderError& e) {  // a renderer failed on a rung: no equal-error row here
          std::cerr << e.what() << "\n";
          failed = true;
          row.vdbLadder.reset();
          row.eqStepUn = row.eqStepSh = 0;
        }
      const auto eqUnArgs = voxsurfArgs(voxsurfBin, sceneUn, size.w, size.h, row.eqStepUn, opt.threads);
      const auto eqShArgs = voxsurfArgs(voxsurfBin, sceneSh, size.w, size.h, row.eqStepSh, opt.threads);

      // Processes: vdb_render, voxsurf unshaded, voxsurf shaded (and both at their equal-error
      // steps), alternating.
      progress(tag + ": processes");
      row.loadBefore = loadAverage();
      for (int r = 0; r < opt.repeat; ++r) {
        if (runVdb) {
          commands.add(shellLine(vdbArgs));
          const ProcessResult p = runProcess(vdbArgs, work / "logs" / (tag + ".vdb_render.log"));
          if (p.exitCode != 0) {
            std::cerr << "vdb_render failed (exit " << p.exitCode << "):\n" << p.output << "\n";
            failed = true;
          } else {
            row.vdbRan = true;
            row.vdbWall.push_back(p.wallSeconds);
            const VdbRenderTimes vt = parseVdbRenderTimes(p.output);
            if (vt.render) row.vdbRender.push_back(*vt.render);
          }
        }
        for (int shaded = 0; shaded < 2; ++shaded) {
          const auto& args = shaded ? shArgs : unArgs;
          commands.add(shellLine(args));
          const ProcessResult p =
              runProcess(args, work / "logs" / (tag + (shaded ? ".voxsurf-shaded.log" : ".voxsurf.log")));
          if (p.exitCode != 0) {
            std::cerr << "voxsurf failed (exit " << p.exitCode << "):\n" << p.output << "\n";
            failed = true;
          }
          (shaded ? row.voxShWall : row.voxUnWall).push_back(p.wallSeconds);
        }
        for (int shaded = 0; shaded < 2; ++shaded) {
          if ((shaded ? row.eqStepSh : row.eqStepUn) <= 0) continue;
          const auto& args = shaded ? eqShArgs : eqUnArgs;
          commands.add(shellLine(args));
          const ProcessResult p = runProcess(
              args, work / "logs" /
                        (tag + (shaded ? ".voxsurf-shaded.equal-error.log" : ".voxsurf.equal-error.log")));
          if (p.exitCode != 0) {
            std::cerr << "voxsurf failed (exit " << p.exitCode << "):\n" << p.output << "\n";
            failed = true;
          }
          (shaded ? row.eqShWall : row.eqUnWall).push_back(p.wallSeconds);
        }
      }
      row.loadBetween = loadAverage();

      // In process: voxsurf unshaded, shaded, bare kernel (fog only), alternating.
      progress(tag + ": in process");
      Image imgUn, imgSh, imgBare;
      BareKernelSettings bs;
      bs.width = size.w;
      bs.height = size.h;
      bs.step = opt.step;
      bs.terminate = float(opt.termination);
      bs.threads = opt.threads;
      const CameraDesc cam = (file == "shell.vdb" ? shellCam : fogCam).toVoxsurf(size.w, size.h);
      row.hasBare = isFog;
      for (int r = 0; r < opt.repeat; ++r) {
        RenderStats st;
        imgUn = inUn.render(size.w, size.h, opt.step, opt.threads, st);
        row.inUn.push_back(st.seconds);
        row.samplesUn = st.samples;
        imgSh = inSh.render(size.w, size.h, opt.step, opt.threads, st);
        row.inSh.push_back(st.seconds);
        row.samplesSh = st.samples;
        if (isFog) {
          BareKernelStats bst;
          imgBare = renderBareKernel(fog.dense, fogTf, cam, bs, &bst);
          row.bare.push_back(bst.seconds);
          row.bareSamples = bst.samples;
        }
      }
      row.loadAfter = loadAverage();

      // Images: PNG previews (over black) to look at, and the checks.
      const Rgb black{0, 0, 0};
      writePngPreview(work / "images" / (tag + ".voxsurf.png"), imgUn, black);
      writePngPreview(work / "images" / (tag + ".voxsurf-shaded.png"), imgSh, black);
      if (isFog) {
        writePngPreview(work / "images" / (tag + ".bare.png"), imgBare, black);
        row.bareMatch = compareImages(imgBare, imgUn);
      }
      if (row.vdbRan) {
        const Image vdbImg = readExr(vdbExr).image;
        writePngPreview(work / "images" / (tag + ".vdb_render.png"), vdbImg, black);
        row.peerDiff = compareImages(vdbImg, imgUn);
        row.peerDiffFlipV = compareImages(vdbImg, flipped(imgUn, Flip::Vertical));
        row.peerDiffFlipH = compareImages(vdbImg, flipped(imgUn, Flip::Horizontal));
        row.peerIoU = silhouetteIoU(vdbImg, imgUn);
        row.silVdb = silhouette(vdbImg);
        row.silVox = silhouette(imgUn);
      }
      rows.push_back(std::move(row));
    }
  }

  // ---- report --------------------------------------------------------------------------------
  std::cout << "## Load average per (file, resolution): before the processes / between processes and "
               "in-process renders / after\n\n| file | resolution | load before | between | after | "
               "in-process load + "
               "prepare s (unshaded, shaded) |\n|---|---|---|---|---|---|\n";
  for (const Row& r : rows)
    std::cout << "| " << r.file << " | " << r.size.str() << " | " << r.loadBefore << " | " << r.loadBetween
              << " | " << r.loadAfter << " | " << fmt("%.2f", r.inLoadUn) << ", " << fmt("%.2f", r.inLoadSh)
              << " |\n";

  std::cout
      << "\n## Times (seconds, median of " << opt.repeat
      << ")\n\n"
         "Process wall time, spawn to exit, load included (vdb_render also writes its EXR; voxsurf runs with "
         "--no-write). voxsurf samples/s: volume samples (RenderStats) over the in-process render time.\n\n"
         "| file | resolution | vdb_render s | voxsurf s (unshaded) | voxsurf s (gradient shading on) | "
         "unshaded / vdb_render | shaded / vdb_render | vdb_render ray-trace s (its -v) | voxsurf render s "
         "(unshaded, in process) | voxsurf render s (shaded, in process) | voxsurf Msamples/s (unshaded) | "
         "voxsurf Msamples/s (shaded) |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows) {
    const double vw = median(r.vdbWall), un = median(r.voxUnWall), sh = median(r.voxShWall);
    const std::string na = r.file.ends_with(".vtk") ? "n/a (no VTK reader)" : "skipped";
    std::cout << "| " << r.file << " | " << r.size.str() << " | " << (r.vdbRan ? secs(vw) : na) << " | "
              << secs(un) << " | " << secs(sh) << " | " << (r.vdbRan ? ratio(un, vw) : "-") << " | "
              << (r.vdbRan ? ratio(sh, vw) : "-") << " | "
              << (r.vdbRender.empty() ? std::string("-") : secs(median(r.vdbRender))) << " | "
              << secs(median(r.inUn)) << " | " << secs(median(r.inSh)) << " | "
              << msps(double(r.samplesUn), median(r.inUn)) << " | "
              << msps(double(r.samplesSh), median(r.inSh)) << " |\n";
  }

  std::cout << "\n## Floor: the bare kernel (bench/peer/BareKernel.h) on the fog's dense array\n\n"
               "Fraction = the full integrator's samples/s over the bare kernel's (in process, render only). "
               "The bare "
               "kernel samples every step inside the box; voxsurf skips cells that cannot be visible, so its "
               "sample "
               "counts are lower.\n\n"
               "| file | resolution | bare samples | bare s | bare Msamples/s | voxsurf samples (unshaded) | "
               "unshaded Msamples/s | fraction of bare | voxsurf samples (shaded) | shaded Msamples/s | "
               "fraction of "
               "bare | voxsurf unshaded s / bare s "
               "|\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows) {
    if (!r.hasBare) continue;
    const double b = median(r.bare), un = median(r.inUn), sh = median(r.inSh);
    const double bRate = b > 0 ? double(r.bareSamples) / b : 0;
    const double uRate = un > 0 ? double(r.samplesUn) / un : 0, sRate = sh > 0 ? double(r.samplesSh) / sh : 0;
    std::cout << "| " << r.file << " | " << r.size.str() << " | " << r.bareSamples << " | " << secs(b)
              << " | " << msps(double(r.bareSamples), b) << " | " << r.samplesUn << " | "
              << msps(double(r.samplesUn), un) << " | " << ratio(uRate, bRate) << " | " << r.samplesSh
              << " | " << msps(double(r.samplesSh), sh) << " | " << ratio(sRate, bRate) << " | "
              << ratio(un, b) << " |\n";
  }

  std::cout << "\n## MATCH: bare kernel vs voxsurf unshaded (premultiplied float RGBA, same camera, transfer "
               "function and step)\n\n| file | resolution | RMSE | max abs | at (x,y) | alpha RMSE "
               "|\n|---|---|---:|---:|---|---:|\n";
  for (const Row& r : rows)
    if (r.bareMatch)
      std::cout << "| " << r.file << " | " << r.size.str() << " | " << fmt("%.3e", r.bareMatch->rmse) << " | "
                << fmt("%.3e", r.bareMatch->maxAbs) << " | (" << r.bareMatch->maxX << "," << r.bareMatch->maxY
                << ") | " << fmt("%.3e", r.bareMatch->alphaRmse) << " |\n";

  std::cout
      << "\n## vdb_render vs voxsurf unshaded (camera and look check)\n\n"
         "RGBA RMSE against voxsurf as rendered and mirrored (a wrong up vector or row order would make a "
         "mirrored image match better); silhouette = alpha > 0.05; centroid = alpha-weighted, pixels from "
         "the "
         "top-left corner. Expected differences: vdb_render stops a ray at alpha 0.959, voxsurf at "
         "--termination; "
         "the sample positions differ (vdb_render t = k step, voxsurf midpoints split at cell faces).\n\n"
         "| file | resolution | RMSE | alpha RMSE | max abs | RMSE vs voxsurf flipped vertically | flipped "
         "horizontally | silhouette IoU | coverage vdb_render / voxsurf | centroid vdb_render | centroid "
         "voxsurf "
         "|\n|---|---|---:|---:|---:|---:|---:|---:|---|---|---|\n";
  for (const Row& r : rows)
    if (r.peerDiff)
      std::cout << "| " << r.file << " | " << r.size.str() << " | " << fmt("%.3e", r.peerDiff->rmse) << " | "
                << fmt("%.3e", r.peerDiff->alphaRmse) << " | " << fmt("%.3e", r.peerDiff->maxAbs) << " | "
                << fmt("%.3e", r.peerDiffFlipV->rmse) << " | " << fmt("%.3e", r.peerDiffFlipH->rmse) << " | "
                << fmt("%.3f", r.peerIoU) << " | " << fmt("%.3f", r.silVdb.coverage) << " / "
                << fmt("%.3f", r.silVox.coverage) << " | (" << fmt("%.2f", r.silVdb.centroidX) << ", "
                << fmt("%.2f", r.silVdb.centroidY) << ") | (" << fmt("%.2f", r.silVox.centroidX) << ", "
                << fmt("%.2f", r.silVox.centroidY) << ") |\n";
  if (vdbRender.empty()) std::cout << "(vdb_render not found: no comparison)\n";

  printEqualError(rows, opt.step);

  std::cout << "\nImages (PNG over black, sRGB) in " << (work / "images").string()
            << ".\n\n## Commands run\n\n";
  for (const std::string& c : commands.lines)
    std::cout << "    " << c << (commands.runs[c] > 1 ? "    # x" + std::to_string(commands.runs[c]) : "")
              << "\n";
  std::cout << "\nload average at end " << loadAverage() << "; bench wall time "
            << fmt("%.1f", since(benchStart)) << " s\n";
  return failed ? 1 : 0;
} catch (const std::exception& e) {
  std::cerr << "voxsurf_peer_bench: " << e.what() << "\n";
  return 2;
}
