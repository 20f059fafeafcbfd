// voxsurf_generate_booth OUTDIR: writes the paper's clean-booth example (section 5) into OUTDIR:
// booth.vtk (45 x 37 x 37 non-uniform rectilinear grid of dust concentration, binary legacy VTK)
// and table.obj, balancer.obj, ceiling_grid.obj, lights.obj. See examples/booth/README.md.
#include <cstdio>
#include <exception>
#include <filesystem>

#include "base/Error.h"
#include "booth/BoothGeometry.h"
#include "booth/BoothGrid.h"
#include "booth/DustPlume.h"
#include "volumeio/VtkRectilinear.h"

int main(int argc, char** argv) {
  using namespace voxsurf;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTDIR\n", argv[0]);
    return 2;
  }
  try {
    const std::filesystem::path outDir = argv[1];
    std::filesystem::create_directories(outDir);
    const booth::BoothLayout& layout = booth::defaultLayout();

    const ScalarField dust = booth::makeDustField(booth::makeBoothLattice(layout), layout);
    writeVtkRectilinear(outDir / "booth.vtk", dust, VtkEncoding::Binary);

    std::size_t total = 0;
    for (const booth::PolygonMesh& mesh : booth::makeBoothMeshes(layout)) {
      booth::writeObj(outDir / (mesh.name + ".obj"), mesh);
      std::printf("%-13s %3zu polygons%s\n", mesh.name.c_str(), mesh.polygonCount(),
                  booth::isClosedPolygonMesh(mesh) ? ", closed" : ", open sheet");
      total += mesh.polygonCount();
    }
    std::printf("total         %3zu polygons; booth.vtk %d x %d x %d nodes in %s\n", total,
                dust.lattice().nodeCount(0), dust.lattice().nodeCount(1), dust.lattice().nodeCount(2),
                outDir.string().c_str());
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "voxsurf_generate_booth: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "voxsurf_generate_booth: %s\n", e.what());
    return 1;
  }
}
