// voxsurf_generate_stretched DIR: the equal-error bench's wildly non-uniform grid
// (docs/benchmarks.md, "0.2: the Lattice sampler against the 0.1 scheme at equal error").
//
// A unit box whose x cells grow geometrically from 1e-4 to 1 of the widest (widths spanning 1e4,
// 96 cells), y and z cells spanning 1e2 (48 cells each), as a boundary-layer mesh is graded
// towards a wall. The field resolves what such a mesh is built for: a layer exp(-x / 0.004)
// against the wall at x = 0, plus two smooth blobs in the coarse part. Writes DIR/stretched.vtk
// (legacy VTK, binary) and DIR/stretched.yaml (unshaded, a camera that sees the wall layer and
// the blobs, rays crossing both the thin and the wide cells).
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "field/ScalarField.h"
#include "volumeio/VtkRectilinear.h"

namespace {
// n cells on [0, 1], widths growing geometrically by `span` from the first to the last.
std::vector<double> graded(int n, double span) {
  const double q = std::pow(span, 1.0 / (n - 1));
  std::vector<double> w(static_cast<std::size_t>(n));
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += (w[std::size_t(i)] = std::pow(q, i));
  std::vector<double> c{0.0};
  for (int i = 0; i < n; ++i) c.push_back(c.back() + w[std::size_t(i)] / sum);
  c.back() = 1.0;
  return c;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: voxsurf_generate_stretched DIR\n");
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    const std::vector<double> x = graded(96, 1e4), y = graded(48, 1e2), z = graded(48, 1e2);
    const voxsurf::Lattice lattice(x, y, z);
    std::vector<float> values(x.size() * y.size() * z.size());
    for (std::size_t k = 0; k < z.size(); ++k)
      for (std::size_t j = 0; j < y.size(); ++j)
        for (std::size_t i = 0; i < x.size(); ++i) {
          auto blob = [&](double cx, double cy, double cz, double r) {
            const double dx = x[i] - cx, dy = y[j] - cy, dz = z[k] - cz;
            return std::exp(-(dx * dx + dy * dy + dz * dz) / (r * r));
          };
          const double wall = std::exp(-x[i] / 0.004) * (0.6 + 0.4 * std::sin(6 * y[j]) * std::cos(5 * z[k]));
          values[lattice.nodeId(int(i), int(j), int(k))] =
              float(0.8 * wall + 0.7 * blob(0.55, 0.45, 0.5, 0.18) + 0.5 * blob(0.8, 0.7, 0.35, 0.12));
        }
    voxsurf::writeVtkRectilinear(dir / "stretched.vtk", voxsurf::ScalarField(lattice, values, "density"));
    std::ofstream scene(dir / "stretched.yaml");
    scene
        << "# Written by voxsurf_generate_stretched (docs/benchmarks.md): cell widths spanning 1e4 along x.\n"
           "volume: {file: stretched.vtk}\n"
           "transfer_function:\n"
           "  unit_length: 0.05\n"
           "  points:\n"
           "    - {value: 0.0, color: [0.2, 0.3, 0.9], opacity: 0.0}\n"
           "    - {value: 0.3, color: [0.3, 0.8, 0.4], opacity: 0.15}\n"
           "    - {value: 0.7, color: [1.0, 0.6, 0.2], opacity: 0.4}\n"
           "    - {value: 1.0, color: [1.0, 0.2, 0.1], opacity: 0.7}\n"
           "camera: {projection: perspective, position: [-0.9, -1.1, 1.3], look_at: [0.45, 0.5, 0.45], "
           "up: [0, 0, 1], fov_y: 40}\n"
           "image: {width: 640, height: 360}\n"
           "render: {step: 0.01}   # the default step (half the median cell) is 0.00048\n";
    if (!scene) throw std::runtime_error("cannot write " + (dir / "stretched.yaml").string());
    std::printf("wrote %s and %s\n", (dir / "stretched.vtk").c_str(), (dir / "stretched.yaml").c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "voxsurf_generate_stretched: %s\n", e.what());
    return 1;
  }
}
