#include "reference/ReferenceIntegrator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "shading/Shader.h"

namespace voxsurf::reference {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kX[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                          0.9061798459386640};
constexpr double kW[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                          0.2369268850561891};

struct Sample {
  double sigma = 0;
  double c[3] = {0, 0, 0};
};

// One cell crossed by the ray: its corner data and the trilinear field at any t.
class CellField {
 public:
  CellField(const Lattice& L, const CellIndex& ci, const CellData& d, const Vec3& o, const Vec3& dir)
      : m_data(d), m_o(o), m_dir(dir) {
    for (std::size_t a = 0; a < 3; ++a) {
      m_lo[a] = L.coord(int(a), ci[a]);
      m_w[a] = L.coord(int(a), ci[a] + 1) - m_lo[a];
    }
  }
  void at(double t, double& value, Vec3f& grad) const {
    double u[3];
    for (std::size_t a = 0; a < 3; ++a)
      u[a] = std::clamp((m_o[a] + m_dir[a] * t - m_lo[a]) / m_w[a], 0.0, 1.0);
    value = 0;
    double g[3] = {0, 0, 0};
    for (int n = 0; n < 8; ++n) {
      const double w =
          ((n & 1) ? u[0] : 1 - u[0]) * ((n & 2) ? u[1] : 1 - u[1]) * ((n & 4) ? u[2] : 1 - u[2]);
      value += w * m_data.value[n];
      for (std::size_t a = 0; a < 3; ++a) g[a] += w * m_data.gradient[n][a];
    }
    grad = Vec3f{float(g[0]), float(g[1]), float(g[2])};
  }

 private:
  CellData m_data;
  Vec3 m_o, m_dir;
  double m_lo[3], m_w[3];
};

class RayModel {
 public:
  RayModel(const RenderScene& scene, const Shader& shader, const Vec3f& viewDir)
      : m_scene(scene),
        m_shader(shader),
        m_viewDir(viewDir),
        m_needGradient(scene.transferFunction.hasIsoContours() || scene.volumeShading.enabled) {}

  Sample sample(const CellField& f, double t) const {
    double v;
    Vec3f g;
    f.at(t, v, g);
    const TransferFunction& tf = m_scene.transferFunction;
    const TfSample ts = m_needGradient ? tf.evaluate(float(v), length(g)) : tf.lookup(float(v));
    Sample s;
    if (!(ts.sigma > 0)) return s;
    s.sigma = ts.sigma;
    const Rgb c =
        m_shader.shadeVolume(ts.color, m_needGradient ? g : Vec3f{}, m_viewDir, t, m_scene.volumeShading);
    s.c[0] = c.r, s.c[1] = c.g, s.c[2] = c.b;
    return s;
  }

 private:
  const RenderScene& m_scene;
  const Shader& m_shader;
  Vec3f m_viewDir;
  bool m_needGradient;
};

struct Panel {
  double tau = 0;           // optical depth over the panel
  double e[3] = {0, 0, 0};  // emission, relative to the transmittance at the panel start
};

// tau over [a, b] with 5-point Gauss-Legendre.
double tauGL(const RayModel& m, const CellField& f, double a, double b) {
  double s = 0;
  for (int i = 0; i < 5; ++i) s += kW[i] * m.sample(f, 0.5 * (a + b) + 0.5 * (b - a) * kX[i]).sigma;
  return 0.5 * (b - a) * s;
}

Panel panelGL(const RayModel& m, const CellField& f, double a, double b) {
  Panel p;
  for (int i = 0; i < 5; ++i) {
    const double t = 0.5 * (a + b) + 0.5 * (b - a) * kX[i];
    const Sample s = m.sample(f, t);
    p.tau += kW[i] * s.sigma;
    if (s.sigma > 0) {
      const double w = kW[i] * s.sigma * std::exp(-tauGL(m, f, a, t));
      for (int k = 0; k < 3; ++k) p.e[k] += w * s.c[k];
    }
  }
  p.tau *= 0.5 * (b - a);
  for (double& e : p.e) e *= 0.5 * (b - a);
  return p;
}

Panel join(const Panel& l, const Panel& r) {
  Panel p;
  p.tau = l.tau + r.tau;
  const double T = std::exp(-l.tau);
  for (int k = 0; k < 3; ++k) p.e[k] = l.e[k] + T * r.e[k];
  return p;
}

// The ray's state: colour so far and transmittance; integrates panels left to right.
struct Accumulator {
  double c[3] = {0, 0, 0};
  double T = 1;
  double stopAt = 0;  // transmittance where the ray stops
  bool done = false;
};

class Integrator {
 public:
  Integrator(const RayModel& m, const ReferenceOptions& o) : m_model(m), m_opt(o) {}

  // Adds [a, b] of cell `f` to `acc`, splitting panels until they agree with their halves.
  void integrate(const CellField& f, double a, double b, Accumulator& acc) const {
    add(f, a, b, panelGL(m_model, f, a, b), 0, acc);
  }

 private:
  void add(const CellField& f, double a, double b, const Panel& whole, int depth, Accumulator& acc) const {
    if (acc.done) return;
    const double mid = 0.5 * (a + b);
    const Panel l = panelGL(m_model, f, a, mid), r = panelGL(m_model, f, mid, b);
    const Panel both = join(l, r);
    double diff = std::abs(both.tau - whole.tau);
    for (int k = 0; k < 3; ++k) diff = std::max(diff, std::abs(both.e[k] - whole.e[k]));
    if (diff > m_opt.tolerance && depth < m_opt.maxDepth) {
      add(f, a, mid, l, depth + 1, acc);
      add(f, mid, b, r, depth + 1, acc);
      return;
    }
    if (acc.T * std::exp(-both.tau) > acc.stopAt) {
      for (int k = 0; k < 3; ++k) acc.c[k] += acc.T * both.e[k];
      acc.T *= std::exp(-both.tau);
      return;
    }
    // The ray stops inside [a, b]: where T reaches stopAt (tau is monotone in t), by bisection.
    const double need = std::log(acc.T / acc.stopAt);
    double lo = a, hi = b;
    for (int i = 0; i < 60; ++i) {
      const double t = 0.5 * (lo + hi);
      (tauSplit(f, a, t) < need ? lo : hi) = t;
    }
    Accumulator part = acc;
    part.stopAt = 0;
    addNoStop(f, a, hi, panelGL(m_model, f, a, hi), 0, part);
    for (int k = 0; k < 3; ++k) acc.c[k] = part.c[k];
    acc.T = acc.stopAt;
    acc.done = true;
  }
  void addNoStop(const CellField& f, double a, double b, const Panel& whole, int depth,
                 Accumulator& acc) const {
    const double mid = 0.5 * (a + b);
    const Panel l = panelGL(m_model, f, a, mid), r = panelGL(m_model, f, mid, b);
    const Panel both = join(l, r);
    double diff = std::abs(both.tau - whole.tau);
    for (int k = 0; k < 3; ++k) diff = std::max(diff, std::abs(both.e[k] - whole.e[k]));
    if (diff > m_opt.tolerance && depth < m_opt.maxDepth) {
      addNoStop(f, a, mid, l, depth + 1, acc);
      addNoStop(f, mid, b, r, depth + 1, acc);
      return;
    }
    for (int k = 0; k < 3; ++k) acc.c[k] += acc.T * both.e[k];
    acc.T *= std::exp(-both.tau);
  }
  // tau over [a, t] to the tolerance (adaptive on tau alone).
  double tauSplit(const CellField& f, double a, double t, int depth = 0) const {
    const double whole = tauGL(m_model, f, a, t), mid = 0.5 * (a + t);
    const double l = tauGL(m_model, f, a, mid), r = tauGL(m_model, f, mid, t);
    if (std::abs(l + r - whole) <= m_opt.tolerance || depth >= m_opt.maxDepth) return l + r;
    return tauSplit(f, a, mid, depth + 1) + tauSplit(f, mid, t, depth + 1);
  }

  const RayModel& m_model;
  const ReferenceOptions& m_opt;
};

// The ray's span inside the lattice box, [t0, t1]; t0 > t1 when it misses.
void clipToBox(const Box3& box, const Vec3& o, const Vec3& d, double& t0, double& t1) {
  t0 = -kInf, t1 = kInf;
  for (std::size_t a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < box.lo[a] || o[a] > box.hi[a]) t0 = kInf;
      continue;
    }
    double ta = (box.lo[a] - o[a]) / d[a], tb = (box.hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
  }
}

// The points of [a, b] where Levoy's iso-contour opacity has a kink: where the cell's field
// crosses a contour's value fv, and the edges of its shell, where |f - fv| = r |grad f|. Beyond
// an edge the opacity is 0, so a shell that enters a panel by a sliver narrower than the gap
// between the panel's last Gauss-Legendre node and its end (4.7 % of it; 2.3 % in each half) is
// missed by the panel and by both its halves, which then agree on zero and end the refinement:
// fig6's volume lost 7e-4 of its optical depth that way on a rim ray, a floor of 3e-6 RMSE no
// step removed. Cut at the edges, every panel's opacity is smooth or zero throughout. Found by
// 64 probes and bisection: within a cell the field along the ray is a cubic in t and a shell
// spans about 2 r / |d f / d t| >= 2 r, wider than the probes' spacing in any cell of a grid
// whose cells are less than 128 r long.
void shellEdges(const TransferFunction& tf, const CellField& f, double a, double b,
                std::vector<double>& out) {
  constexpr int kProbe = 64;
  for (const IsoContour& iso : tf.isoContours()) {
    // Both signs at t: inside the shell (r |grad f| - |f - fv| > 0) and above the value.
    const auto signs = [&](double t) {
      double v;
      Vec3f g;
      f.at(t, v, g);
      return std::array<bool, 2>{iso.thickness * double(length(g)) - std::abs(v - iso.value) > 0,
                                 v > iso.value};
    };
    std::array<bool, 2> prev = signs(a);
    for (int i = 1; i <= kProbe; ++i) {
      const double l = a + (b - a) * (i - 1) / kProbe, r = a + (b - a) * i / kProbe;
      const std::array<bool, 2> now = signs(r);
      for (std::size_t k = 0; k < 2; ++k) {
        if (now[k] == prev[k]) continue;
        double lo = l, hi = r;  // the sign at lo is prev[k], at hi now[k]
        for (int n = 0; n < 60; ++n) {
          const double m = 0.5 * (lo + hi);
          (signs(m)[k] == prev[k] ? lo : hi) = m;
        }
        out.push_back(0.5 * (lo + hi));
      }
      prev = now;
    }
  }
}

int cellOf(const std::vector<double>& c, double x) {
  const auto it = std::upper_bound(c.begin(), c.end(), x);
  return std::clamp(int(it - c.begin()) - 1, 0, int(c.size()) - 2);
}
}  // namespace

Rgba traceReference(const RenderScene& scene, const RenderSettings& settings, const Vec3& origin,
                    const Vec3& dir, double tStart, const ReferenceOptions& options) {
  if (scene.surfaces && scene.surfaces->size() > 0)
    throw std::invalid_argument("traceReference: volumes only, the scene has surfaces");
  Rgba out{0, 0, 0, 0};
  if (!scene.volume || !scene.transferFunction.anyOpacity()) return out;
  const Volume& volume = *scene.volume;
  const Lattice& L = volume.lattice();
  const Vec3 o = volume.worldToVolume().apply(origin), d = volume.worldToVolume().linear(dir);
  double t0, t1;
  clipToBox(L.bounds(), o, d, t0, t1);
  t0 = std::max(t0, tStart);
  if (!(t1 > t0)) return out;
  std::vector<double> cuts{t0, t1};
  for (int a = 0; a < 3; ++a) {
    if (d[std::size_t(a)] == 0.0) continue;
    for (double c : L.coords(a)) {
      const double t = (c - o[std::size_t(a)]) / d[std::size_t(a)];
      if (t > t0 && t < t1) cuts.push_back(t);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  const Shader shader(scene.lighting);
  const RayModel model(scene, shader, Vec3f(-dir));
  const Integrator integrator(model, options);
  Accumulator acc;
  acc.stopAt = 1.0 - double(settings.terminationOpacity);
  auto accessor = volume.makeAccessor();
  for (std::size_t i = 0; i + 1 < cuts.size() && !acc.done; ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    if (!(b > a)) continue;
    const Vec3 p = o + d * (0.5 * (a + b));
    const CellIndex ci{cellOf(L.coords(0), p.x), cellOf(L.coords(1), p.y), cellOf(L.coords(2), p.z)};
    CellData data;
    if (!volume.loadCell(ci, data, accessor.get())) continue;
    const CellField field(L, ci, data, o, d);
    std::vector<double> pieces{a, b};
    shellEdges(scene.transferFunction, field, a, b, pieces);
    std::sort(pieces.begin(), pieces.end());
    for (std::size_t j = 0; j + 1 < pieces.size() && !acc.done; ++j)
      if (pieces[j + 1] > pieces[j]) integrator.integrate(field, pieces[j], pieces[j + 1], acc);
  }
  out.r = float(acc.c[0]), out.g = float(acc.c[1]), out.b = float(acc.c[2]);
  out.a = float(1.0 - acc.T);
  return out;
}

Image renderReference(const RenderScene& scene, const CameraDesc& cameraDesc, const RenderSettings& settings,
                      const ReferenceOptions& options) {
  const Camera camera(cameraDesc, settings.width, settings.height);
  Image image(settings.width, settings.height);
  tbb::parallel_for(tbb::blocked_range<int>(0, settings.height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < settings.width; ++x) {
        Vec3 o, d;
        camera.ray(x + 0.5, y + 0.5, o, d);
        image.at(x, y) = traceReference(scene, settings, o, d, camera.nearClip(), options);
      }
  });
  return image;
}

}  // namespace voxsurf::reference
