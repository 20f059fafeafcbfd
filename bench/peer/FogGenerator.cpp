#include "peer/FogGenerator.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <openvdb/tools/Count.h>
#include <openvdb/tools/Dense.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "lattice/Lattice.h"
#include "vdb/VdbIo.h"

namespace voxsurf::peer {

namespace {

/// Uniform numbers from std::mt19937, whose output sequence the standard fixes (the standard
/// distributions are implementation-defined), so a seed gives the same volume everywhere.
class Rng {
 public:
  explicit Rng(std::uint32_t seed) : m_gen(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * (double(m_gen()) / 4294967296.0); }

 private:
  std::mt19937 m_gen;
};

struct Blob {
  double cx, cy, cz, sigma, amplitude;
  double at(double x, double y, double z) const {
    const double dx = x - cx, dy = y - cy, dz = z - cz;
    return amplitude * std::exp(-(dx * dx + dy * dy + dz * dz) / (2 * sigma * sigma));
  }
  /// Distance from the centre beyond which the blob is below the threshold.
  double reach() const { return sigma * std::sqrt(2 * std::log(std::max(1.0, amplitude / kThreshold))); }
};

openvdb::FloatGrid::Ptr newGrid() {
  initializeOpenVdb();
  openvdb::FloatGrid::Ptr g = openvdb::FloatGrid::create(0.0f);
  g->setName("density");
  g->setGridClass(openvdb::GRID_FOG_VOLUME);
  g->setTransform(openvdb::math::Transform::createLinearTransform(1.0));
  return g;
}

void finish(PeerVolume& v) {
  v.activeVoxels = v.grid->activeVoxelCount();
  v.activeBox = v.grid->evalActiveVoxelBoundingBox();
  v.maxValue = openvdb::tools::minMax(v.grid->tree()).max();
}

}  // namespace

double PeerVolume::activeFraction() const {
  if (activeBox.empty()) return 0;
  return double(activeVoxels) / double(activeBox.volume());
}

openvdb::Vec3d PeerVolume::activeCentre() const { return activeBox.getCenter(); }

DenseFog makeDenseFog(double scale, std::uint32_t seed) {
  const int n = std::max(8, int(std::lround(256 * scale)));
  Rng rng(seed);
  std::vector<Blob> blobs;
  for (int b = 0; b < 5; ++b) {
    Blob bl;
    bl.cx = rng.uniform(0.3, 0.7) * (n - 1);
    bl.cy = rng.uniform(0.3, 0.7) * (n - 1);
    bl.cz = rng.uniform(0.3, 0.7) * (n - 1);
    bl.sigma = rng.uniform(0.115, 0.155) * n;
    bl.amplitude = rng.uniform(0.25, 1.0);
    blobs.push_back(bl);
  }
  DenseFog fog;
  fog.dense.n = {n, n, n};
  fog.dense.values.assign(std::size_t(n) * std::size_t(n) * std::size_t(n), 0.0f);
  tbb::parallel_for(tbb::blocked_range<int>(0, n), [&](const tbb::blocked_range<int>& r) {
    for (int k = r.begin(); k != r.end(); ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          double v = 0;
          for (const Blob& bl : blobs) v += bl.at(i, j, k);
          fog.dense.values[fog.dense.index(i, j, k)] = v < kThreshold ? 0.0f : float(v);
        }
  });
  fog.vdb.name = "fog";
  fog.vdb.boxSize = n;
  fog.vdb.grid = newGrid();
  const openvdb::CoordBBox box(openvdb::Coord(0), openvdb::Coord(n - 1));
  openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(box, fog.dense.values.data());
  // Tolerance 0: exactly the clipped zeros (the background) stay inactive.
  openvdb::tools::copyFromDense(dense, *fog.vdb.grid, 0.0f, /*serial=*/false);
  finish(fog.vdb);
  return fog;
}

PeerVolume makeSparseShell(double scale, std::uint32_t seed) {
  const int m = std::max(16, int(std::lround(512 * scale)));
  Rng rng(seed ^ 0x5eedu);
  const double c = 0.5 * (m - 1);
  const double radius = 200.0 / 512.0 * m;
  const double half = std::max(3.0 * m / 512.0, 1.5);  // half thickness of the bump
  const double amplitude = 0.3;
  PeerVolume v;
  v.name = "shell";
  v.boxSize = m;
  v.grid = newGrid();
  auto acc = v.grid->getAccessor();
  // Shell: amplitude (1 - u^2)^2, u = (r - radius) / half, over |u| < 1.
  const double ro = radius + half, ri = std::max(0.0, radius - half);
  const int lo = std::max(0, int(std::floor(c - ro))), hi = std::min(m - 1, int(std::ceil(c + ro)));
  auto setShell = [&](int i, int j, int k) {
    const double dx = i - c, dy = j - c, dz = k - c;
    const double u = (std::sqrt(dx * dx + dy * dy + dz * dz) - radius) / half;
    if (std::abs(u) >= 1) return;
    const double w = 1 - u * u;
    const float val = float(amplitude * w * w);
    if (val >= kThreshold) acc.setValue(openvdb::Coord(i, j, k), val);
  };
  for (int i = lo; i <= hi; ++i)
    for (int j = lo; j <= hi; ++j) {
      const double rho2 = (i - c) * (i - c) + (j - c) * (j - c);
      const double zo2 = ro * ro - rho2;
      if (zo2 < 0) continue;
      const double zo = std::sqrt(zo2), zi = std::sqrt(std::max(0.0, ri * ri - rho2));
      // The two caps of the shell above and below this column (one run when it grazes).
      const int a0 = std::max(0, int(std::floor(c - zo))), a1 = int(std::ceil(c - zi));
      const int b0 = int(std::floor(c + zi)), b1 = std::min(m - 1, int(std::ceil(c + zo)));
      for (int k = a0; k <= std::min(a1, m - 1); ++k) setShell(i, j, k);
      for (int k = std::max(b0, a1 + 1); k <= b1; ++k) setShell(i, j, k);
    }
  // Three small dense blobs inside the shell.
  for (int b = 0; b < 3; ++b) {
    Blob bl;
    double dx = 0, dy = 0, dz = 0, len = 0;
    do {
      dx = rng.uniform(-1, 1);
      dy = rng.uniform(-1, 1);
      dz = rng.uniform(-1, 1);
      len = std::sqrt(dx * dx + dy * dy + dz * dz);
    } while (len > 1 || len < 1e-3);
    const double d = rng.uniform(0.1, 0.5) * radius / len;
    bl.cx = c + dx * d;
    bl.cy = c + dy * d;
    bl.cz = c + dz * d;
    bl.sigma = std::max(8.0 * m / 512.0, 1.5);
    bl.amplitude = rng.uniform(0.6, 1.0);
    const double reach = bl.reach();
    for (int i = int(std::floor(bl.cx - reach)); i <= int(std::ceil(bl.cx + reach)); ++i)
      for (int j = int(std::floor(bl.cy - reach)); j <= int(std::ceil(bl.cy + reach)); ++j)
        for (int k = int(std::floor(bl.cz - reach)); k <= int(std::ceil(bl.cz + reach)); ++k) {
          const openvdb::Coord ijk(i, j, k);
          const float val = acc.getValue(ijk) + float(bl.at(i, j, k));
          if (val >= kThreshold) acc.setValue(ijk, val);
        }
  }
  finish(v);
  return v;
}

ScalarField rectilinearCopy(const DenseGrid& dense) {
  std::vector<double> axes[3];
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < dense.n[std::size_t(a)]; ++i) axes[a].push_back(double(i));
  return ScalarField(Lattice(axes[0], axes[1], axes[2]), dense.values, "density");
}

}  // namespace voxsurf::peer
