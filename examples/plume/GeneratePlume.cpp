// voxsurf_generate_plume OUTDIR [--steps N] [--res R]: writes the smoke-plume time series of the
// pipeline example into OUTDIR: plume.0001.vdb ... plume.NNNN.vdb (one sparse float grid
// "density" each, steps 0.25 s apart, voxel size 1/R m in the clean booth's coordinates) and
// obstacle.obj (the booth's work table, whose top the plume rises from). See Plume.h.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "base/Error.h"
#include "booth/BoothGeometry.h"
#include "plume/Plume.h"
#include "vdb/VdbIo.h"

namespace {

constexpr double kStepSeconds = 0.25;

struct Options {
  std::filesystem::path outDir;
  int steps = 36;
  int res = 50;  // voxels per metre
};

int parseInt(const std::string& flag, const char* text, int lo, int hi) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (!*text || *end || v < lo || v > hi)
    throw voxsurf::InputError(flag + " expects an integer in [" + std::to_string(lo) + ", " +
                              std::to_string(hi) + "], got '" + text + "'");
  return int(v);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--steps" || a == "--res") && i + 1 < argc) {
      if (a == "--steps")
        o.steps = parseInt(a, argv[++i], 1, 9999);
      else
        o.res = parseInt(a, argv[++i], 5, 400);
    } else if (!a.empty() && a[0] != '-' && o.outDir.empty()) {
      o.outDir = a;
    } else {
      throw voxsurf::InputError("unexpected argument '" + a + "'");
    }
  }
  if (o.outDir.empty()) throw voxsurf::InputError("missing OUTDIR");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace voxsurf;
  try {
    const Options opt = parse(argc, argv);
    const auto start = std::chrono::steady_clock::now();
    std::filesystem::create_directories(opt.outDir);
    const booth::BoothLayout& layout = booth::defaultLayout();
    plume::PlumeParams params;
    params.voxelSize = 1.0 / opt.res;

    booth::PolygonMesh table = booth::makeTable(layout);
    table.name = "obstacle";
    booth::writeObj(opt.outDir / "obstacle.obj", table);

    std::uint64_t maxActive = 0;
    std::size_t maxBytes = 0;
    for (int step = 1; step <= opt.steps; ++step) {
      const plume::PlumeState state(step * kStepSeconds, params, layout);
      const openvdb::FloatGrid::Ptr grid = plume::makePlumeGrid(state, params);
      char name[32];
      std::snprintf(name, sizeof name, "plume.%04d.vdb", step);
      writeVdb(opt.outDir / name, {grid});
      maxActive = std::max<std::uint64_t>(maxActive, grid->activeVoxelCount());
      maxBytes = std::max<std::size_t>(maxBytes, std::size_t(grid->memUsage()));
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "%d steps (%.2f s apart), voxel %.4g m: up to %llu active voxels, %.1f MB per grid; "
        "obstacle.obj; %s in %.2f s\n",
        opt.steps, kStepSeconds, params.voxelSize, static_cast<unsigned long long>(maxActive),
        double(maxBytes) / 1e6, opt.outDir.string().c_str(), seconds);
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr,
                 "voxsurf_generate_plume: %s\nusage: voxsurf_generate_plume OUTDIR [--steps N] [--res R]\n",
                 e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "voxsurf_generate_plume: %s\n", e.what());
    return 1;
  }
}
