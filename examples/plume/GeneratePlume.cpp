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

#include <CLI/CLI.hpp>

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

/// Exits (0 for --help, 2 with CLI11's message for a bad argument) unless the arguments parse.
Options parse(int argc, char** argv) {
  Options o;
  CLI::App app{"voxsurf_generate_plume: the smoke-plume time series of the pipeline example"};
  app.add_option("OUTDIR", o.outDir, "directory for plume.NNNN.vdb and obstacle.obj")->required();
  app.add_option("--steps", o.steps, "time steps, 0.25 s apart")->check(CLI::Range(1, 9999));
  app.add_option("--res", o.res, "voxels per metre")->check(CLI::Range(5, 400));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e));
  }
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
  } catch (const std::exception& e) {
    std::fprintf(stderr, "voxsurf_generate_plume: %s\n", e.what());
    return 1;
  }
}
