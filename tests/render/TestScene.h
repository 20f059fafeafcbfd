#pragma once
// Scenes built in code with exactly known geometry and fields, for closed-form render tests.
#include <cmath>
#include <functional>
#include <random>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>

#include "render/RayIntegrator.h"
#include "render/RenderScene.h"
#include "render/Renderer.h"
#include "surface/TriangleMesh.h"

namespace voxsurf::test {

/// Strictly increasing coordinates from lo to hi with a geometric stretch `ratio` between the
/// last and the first cell (ratio 1 = uniform).
inline std::vector<double> stretched(double lo, double hi, int cells, double ratio) {
  std::vector<double> w(static_cast<std::size_t>(cells));
  const double q = cells > 1 ? std::pow(ratio, 1.0 / double(cells - 1)) : 1.0;
  double sum = 0;
  for (int i = 0; i < cells; ++i) sum += (w[std::size_t(i)] = std::pow(q, double(i)));
  std::vector<double> c{lo};
  double acc = 0;
  for (int i = 0; i < cells; ++i) {
    acc += w[std::size_t(i)];
    c.push_back(i + 1 == cells ? hi : lo + (hi - lo) * acc / sum);
  }
  return c;
}

/// Axis-aligned box as 12 outward-wound triangles.
inline TriangleMesh boxMesh(const Vec3& lo, const Vec3& hi) {
  TriangleMesh m;
  m.name = "box";
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  const std::uint32_t q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                 {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    m.triangles.push_back({f[0], f[1], f[2]});
    m.triangles.push_back({f[0], f[2], f[3]});
  }
  setFlatNormals(m);
  m.closed = isClosedTriangleMesh(m);
  return m;
}

/// UV sphere, closed, outward wound, with smooth normals.
inline TriangleMesh sphereMesh(const Vec3& c, double r, int rings, int segments) {
  TriangleMesh m;
  m.name = "sphere";
  m.positions.push_back(c + Vec3{0, 0, r});
  for (int i = 1; i < rings; ++i) {
    const double th = std::numbers::pi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double ph = 2 * std::numbers::pi * j / segments;
      m.positions.push_back(
          c + Vec3{r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th)});
    }
  }
  m.positions.push_back(c + Vec3{0, 0, -r});
  const auto ring = [&](int i, int j) { return std::uint32_t(1 + (i - 1) * segments + (j % segments)); };
  const auto south = std::uint32_t(m.positions.size() - 1);
  for (int j = 0; j < segments; ++j) m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < segments; ++j)
    m.triangles.push_back({ring(rings - 1, j), south, ring(rings - 1, j + 1)});
  m.cornerNormals.resize(m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      m.cornerNormals[t][std::size_t(k)] = Vec3f(normalize(m.positions[m.triangles[t][std::size_t(k)]] - c));
  m.closed = isClosedTriangleMesh(m);
  return m;
}

/// Open square sheet in the plane x = x0 spanning [y0,y1] x [z0,z1], normal +x.
inline TriangleMesh sheetX(double x0, double y0, double y1, double z0, double z1) {
  TriangleMesh m;
  m.name = "sheet";
  m.positions = {{x0, y0, z0}, {x0, y1, z0}, {x0, y1, z1}, {x0, y0, z1}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  setFlatNormals(m);
  m.closed = false;
  return m;
}

/// Unlit materials: colour exactly c_s * ambient.
inline Material flatMaterial(Rgb c, bool translucent = false, float kt = 0.0f) {
  Material m;
  m.color = c;
  m.ambient = 1.0f;
  m.diffuse = 0.0f;
  m.specular = 0.0f;
  m.translucent = translucent;
  m.kt0 = m.kt1 = kt;
  return m;
}

/// Owns everything a RenderScene points at.
struct SceneFixture {
  std::optional<ScalarField> field;
  SurfaceSet surfaces;
  SurfaceAccel accel;
  RenderScene scene;
  RenderSettings settings;

  SceneFixture() {
    scene.volumeShading.enabled = false;
    settings.terminationOpacity = 1.0f;
    settings.tileSize = 8;
  }
  void setField(Lattice lattice, const std::function<double(const Vec3&)>& f) {
    std::vector<float> v;
    for (int k = 0; k < lattice.nodeCount(2); ++k)
      for (int j = 0; j < lattice.nodeCount(1); ++j)
        for (int i = 0; i < lattice.nodeCount(0); ++i)
          v.push_back(float(f({lattice.coord(0, i), lattice.coord(1, j), lattice.coord(2, k)})));
    field.emplace(std::move(lattice), std::move(v));
  }
  /// Two-entry table: colour c, opacity per unit length a0 at value v0 and a1 at v1.
  void setTransfer(double v0, double v1, Rgb c0, Rgb c1, float a0, float a1, double unit = 1.0) {
    TransferFunctionDesc d;
    d.points = {{v0, c0, a0}, {v1, c1, a1}};
    d.unitLength = unit;
    d.tableSize = 2;
    scene.transferFunction = TransferFunction(d);
  }
  void finish(IndexBuilder builder = IndexBuilder::Exact) {
    scene.volume = field ? &*field : nullptr;
    scene.surfaces = &surfaces;
    accel = SurfaceAccel::build(field ? &field->lattice() : nullptr, surfaces, builder);
    scene.accel = &accel;
  }
  RayResult trace(const Vec3& o, const Vec3& d, double tStart = 0) const {
    RayIntegrator integ(scene, settings);
    RayScratch scratch;
    return integ.trace(o, normalize(d), tStart, scratch);
  }
};

/// Length of the chord of the ray o + d t (t >= tStart, d unit) inside box [lo, hi].
inline double chord(const Vec3& lo, const Vec3& hi, const Vec3& o, const Vec3& d, double tStart = 0) {
  double t0 = tStart, t1 = 1e300;
  for (std::size_t a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (o[a] < lo[a] || o[a] > hi[a]) return 0;
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 > t0 ? t1 - t0 : 0;
}

/// The pixels of a width x height image of `scene` from `camera` whose value differs between
/// steps `a` and `b` (settings otherwise as given): those that depend on the step, which a
/// volume footprint must hold (render/VolumeFootprint.h).
inline std::vector<PixelXY> stepDependentPixels(const RenderScene& scene, const CameraDesc& camera,
                                                RenderSettings settings, int width, int height, double a,
                                                double b) {
  settings.width = width;
  settings.height = height;
  settings.step = a;
  const Image ia = renderImage(scene, camera, settings);
  settings.step = b;
  const Image ib = renderImage(scene, camera, settings);
  std::vector<PixelXY> out;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (!(ia.at(x, y) == ib.at(x, y))) out.push_back({x, y});
  return out;
}

}  // namespace voxsurf::test
