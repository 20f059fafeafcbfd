#include "pipeline/CameraPath.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "base/Error.h"

namespace voxsurf {
namespace {

// ---- Catmull-Rom segments in the Barry-Goldman pyramidal form ----------------------------------

/// A value of the pyramid and its derivative with respect to the knot parameter.
template <class T>
struct Node {
  T value{};
  T deriv{};
};

/// Linear blend of a (at knot k0) and b (at knot k1) at parameter s, with its derivative. A zero
/// knot interval only arises between equal points (centripetal knots), where `a` is the answer.
template <class T>
Node<T> blend(const Node<T>& a, const Node<T>& b, double k0, double k1, double s) {
  const double h = k1 - k0;
  if (!(h > 0)) return a;
  const double wa = (k1 - s) / h, wb = (s - k0) / h;
  return {a.value * wa + b.value * wb, a.deriv * wa + b.deriv * wb + (b.value - a.value) * (1.0 / h)};
}

/// Non-uniform Catmull-Rom spline through n >= 2 values. v and k hold n + 2 entries: a phantom
/// value reflected through each end key (v[-1] = 2 v[0] - v[1], knots likewise), then the keys.
template <class T>
struct CatmullRom {
  std::vector<T> v;
  std::vector<double> k;

  CatmullRom() = default;
  CatmullRom(const std::vector<T>& values, const std::vector<double>& knots) {
    const std::size_t n = values.size();
    v.reserve(n + 2);
    k.reserve(n + 2);
    v.push_back(values[0] * 2.0 - values[1]);
    k.push_back(2.0 * knots[0] - knots[1]);
    v.insert(v.end(), values.begin(), values.end());
    k.insert(k.end(), knots.begin(), knots.end());
    v.push_back(values[n - 1] * 2.0 - values[n - 2]);
    k.push_back(2.0 * knots[n - 1] - knots[n - 2]);
  }
  double knot(int key) const { return k[std::size_t(key) + 1]; }

  /// Segment `seg` (between keys seg and seg + 1) at knot parameter s, clamped into the segment.
  /// Exactly the key value at either end.
  Node<T> eval(int seg, double s) const {
    const T* P = &v[std::size_t(seg)];
    const double* t = &k[std::size_t(seg)];
    if (!(t[2] > t[1])) return {P[1], T{}};  // two equal keys: the segment is a point
    s = std::clamp(s, t[1], t[2]);
    const Node<T> p0{P[0]}, p1{P[1]}, p2{P[2]}, p3{P[3]};
    const Node<T> a1 = blend(p0, p1, t[0], t[1], s), a2 = blend(p1, p2, t[1], t[2], s),
                  a3 = blend(p2, p3, t[2], t[3], s);
    const Node<T> b1 = blend(a1, a2, t[0], t[2], s), b2 = blend(a2, a3, t[1], t[3], s);
    Node<T> c = blend(b1, b2, t[1], t[2], s);
    if (s == t[1]) c.value = P[1];
    if (s == t[2]) c.value = P[2];
    return c;
  }
};

/// Centripetal knots: intervals |P[i+1] - P[i]|^0.5.
std::vector<double> centripetalKnots(const std::vector<Vec3>& p) {
  std::vector<double> k(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i) k[i] = k[i - 1] + std::sqrt(length(p[i] - p[i - 1]));
  return k;
}

// ---- Monotone C1 cubic (PCHIP, Fritsch-Butland weighted harmonic mean) ----------------------------

/// Interpolates (x[i], y[i]) with x strictly increasing and y non-decreasing, without overshoot.
struct MonotoneCubic {
  std::vector<double> x, y, m;

  MonotoneCubic() = default;
  MonotoneCubic(std::vector<double> xs, std::vector<double> ys) : x(std::move(xs)), y(std::move(ys)) {
    const std::size_t n = x.size();
    m.assign(n, 0.0);
    if (n < 2) return;
    std::vector<double> h(n - 1), d(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      h[i] = x[i + 1] - x[i];
      d[i] = (y[i + 1] - y[i]) / h[i];
    }
    if (n == 2) {
      m[0] = m[1] = d[0];
      return;
    }
    for (std::size_t i = 1; i + 1 < n; ++i) {
      if (d[i - 1] <= 0 || d[i] <= 0) continue;  // flat neighbour: stop there
      const double w1 = 2 * h[i] + h[i - 1], w2 = h[i] + 2 * h[i - 1];
      m[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i]);
    }
    auto edge = [](double h0, double h1, double d0, double d1) {
      const double e = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
      if (e <= 0 || d0 <= 0) return 0.0;
      return std::min(e, 3 * d0);
    };
    m[0] = edge(h[0], h[1], d[0], d[1]);
    m[n - 1] = edge(h[n - 2], h[n - 3], d[n - 2], d[n - 3]);
  }

  /// Value on interval i at X (clamped into the interval); exactly y[i] / y[i+1] at its ends.
  double eval(int i, double X) const {
    const std::size_t a = std::size_t(i);
    if (x.size() < 2) return y[0];
    const double hh = x[a + 1] - x[a];
    const double t = std::clamp((X - x[a]) / hh, 0.0, 1.0);
    const double u = 1 - t;
    const double r = (1 + 2 * t) * u * u * y[a] + t * u * u * hh * m[a] + t * t * (3 - 2 * t) * y[a + 1] -
                     t * t * u * hh * m[a + 1];
    return std::clamp(r, y[a], y[a + 1]);
  }
  int interval(double X) const {
    const int n = int(x.size());
    return std::clamp(int(std::upper_bound(x.begin(), x.end(), X) - x.begin()) - 1, 0, std::max(0, n - 2));
  }
  double operator()(double X) const { return eval(interval(X), X); }
};

// ---- Arc length ------------------------------------------------------------------------------

template <class F>
double simpson(const F& f, double a, double fa, double b, double fb, double m, double fm, double whole,
               double tol, int depth) {
  const double lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);
  const double diff = left + right - whole;
  if (depth <= 0 || std::abs(diff) <= 15 * tol) return left + right + diff / 15;
  return simpson(f, a, fa, m, fm, lm, flm, left, tol / 2, depth - 1) +
         simpson(f, m, fm, b, fb, rm, frm, right, tol / 2, depth - 1);
}

/// Adaptive Simpson quadrature of f over [a, b] to absolute tolerance tol.
template <class F>
double integrate(const F& f, double a, double b, double tol) {
  if (!(b > a)) return 0.0;
  const double m = 0.5 * (a + b), fa = f(a), fb = f(b), fm = f(m);
  return simpson(f, a, fa, b, fb, m, fm, (b - a) / 6 * (fa + 4 * fm + fb), tol, 20);
}

constexpr int kArcSubdivisions = 16;  ///< table entries per segment; the quadrature sets the accuracy

}  // namespace

struct CameraPath::Impl {
  std::vector<CameraKey> keys;
  CameraDesc base;
  std::vector<double> times;
  CatmullRom<Vec3> position, lookAt, up;
  CatmullRom<double> fov;
  MonotoneCubic positionKnot, lookAtKnot;  ///< key time -> knot parameter

  // ConstantSpeed only (constantSpeed false when the path has no length).
  bool constantSpeed = false;
  double totalLength = 0, lengthTolerance = 0;
  struct Entry {
    int seg;
    double s, length;  ///< knot parameter and arc length from the first key
  };
  std::vector<Entry> table;
  MonotoneCubic keyTimeOfTime;  ///< constant-speed time -> key time, for look-at / up / fov

  double speed(int seg, double s) const { return voxsurf::length(position.eval(seg, s).deriv); }
  double segmentLength(int seg, double a, double b) const {
    return integrate([&](double s) { return speed(seg, s); }, a, b, lengthTolerance);
  }
  int segmentAt(double t) const {
    return std::clamp(int(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1, 0,
                      int(times.size()) - 2);
  }
  void buildArcLength(PathTiming timing);
  Vec3 positionAtLength(double target) const;
  CameraDesc atKeyTime(double t, const Vec3* positionOverride) const;
  CameraDesc keyDesc(std::size_t i) const {
    CameraDesc d = base;
    d.position = keys[i].position;
    d.lookAt = keys[i].lookAt;
    d.up = normalize(keys[i].up);
    d.fovYDegrees = keys[i].fovYDegrees;
    return d;
  }
};

void CameraPath::Impl::buildArcLength(PathTiming timing) {
  const int segs = int(keys.size()) - 1;
  double chords = 0;
  for (int i = 0; i < segs; ++i)
    chords += voxsurf::length(keys[std::size_t(i + 1)].position - keys[std::size_t(i)].position);
  lengthTolerance = 1e-13 * chords / (segs * kArcSubdivisions);
  double acc = 0;
  std::vector<double> keyLength{0.0};
  for (int i = 0; i < segs; ++i) {
    const double a = position.knot(i), b = position.knot(i + 1);
    for (int j = 0; j <= kArcSubdivisions; ++j) {
      const double s = j == kArcSubdivisions ? b : a + (b - a) * j / kArcSubdivisions;
      if (j > 0) acc += segmentLength(i, table.back().s, s);
      table.push_back({i, s, acc});
    }
    keyLength.push_back(acc);
  }
  totalLength = acc;
  if (timing != PathTiming::ConstantSpeed || !(totalLength > 0)) return;
  constantSpeed = true;
  // Key i is reached when the constant-speed camera has covered its arc length.
  const double t0 = times.front(), duration = times.back() - t0;
  std::vector<double> from{t0}, to{t0};
  for (std::size_t i = 1; i < keys.size(); ++i) {
    if (keyLength[i] == keyLength[i - 1]) {
      const CameraKey &k = keys[i], &p = keys[i - 1];
      if (!(k.lookAt == p.lookAt && k.up == p.up && k.fovYDegrees == p.fovYDegrees))
        throw InputError("camera path keys " + std::to_string(i - 1) + " and " + std::to_string(i) +
                         " are at one position but differ in look_at, up or fov; a constant-speed camera "
                         "cannot stop there to turn (use key timing, or move the camera between them)");
      continue;
    }
    const double reached = t0 + duration * keyLength[i] / totalLength;
    if (!(reached > from.back())) continue;  // a step too short to resolve in time
    from.push_back(reached);
    to.push_back(times[i]);
  }
  // The last position is reached at the last key time; skipped trailing duplicates (equal in
  // every channel) are shown from there on.
  from.back() = times.back();
  to.back() = times.back();
  keyTimeOfTime = MonotoneCubic(std::move(from), std::move(to));
}

Vec3 CameraPath::Impl::positionAtLength(double target) const {
  if (target <= 0) return keys.front().position;
  if (target >= totalLength) return keys.back().position;
  const auto it = std::upper_bound(table.begin(), table.end(), target,
                                   [](double v, const Entry& e) { return v < e.length; });
  const Entry& e = *(it - 1);  // e.length <= target < it->length, and `it` is in e's segment
  const double want = target - e.length;
  double lo = e.s, hi = it->s, s = lo + (hi - lo) * want / (it->length - e.length);
  for (int iter = 0; iter < 100; ++iter) {
    const double f = segmentLength(e.seg, e.s, s) - want;
    if (std::abs(f) <= 4 * lengthTolerance * kArcSubdivisions) break;
    (f > 0 ? hi : lo) = s;
    const double v = speed(e.seg, s);
    double next = v > 0 ? s - f / v : lo;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == s) break;
    s = next;
  }
  return position.eval(e.seg, s).value;
}

CameraDesc CameraPath::Impl::atKeyTime(double t, const Vec3* positionOverride) const {
  t = std::clamp(t, times.front(), times.back());
  const int i = segmentAt(t);
  CameraDesc d = base;
  d.position = positionOverride ? *positionOverride : position.eval(i, positionKnot.eval(i, t)).value;
  d.lookAt = lookAt.eval(i, lookAtKnot.eval(i, t)).value;
  d.fovYDegrees = std::clamp(fov.eval(i, t).value, 1e-3, 180.0 - 1e-3);
  // Up: renormalised; where the blend of two key ups degenerates (opposite ups, or up along the
  // view direction) the nearer key's up is used instead, so the Camera never sees a bad up.
  const Vec3 u = normalize(up.eval(i, t).value);
  const Vec3 f = normalize(d.lookAt - d.position);
  const bool nearerIsNext = t - times[std::size_t(i)] > times[std::size_t(i + 1)] - t;
  d.up = voxsurf::length(cross(f, u)) > 1e-6 ? u : keys[std::size_t(i) + (nearerIsNext ? 1 : 0)].up;
  return d;
}

CameraPath::CameraPath(std::vector<CameraKey> keys, const CameraDesc& base, PathTiming timing) {
  auto impl = std::make_shared<Impl>();
  impl->keys = std::move(keys);
  impl->base = base;
  const std::vector<CameraKey>& k = impl->keys;
  if (k.empty()) throw InputError("camera path: needs at least one key");
  for (std::size_t i = 0; i < k.size(); ++i) {
    const std::string where = "camera path key " + std::to_string(i);
    if (!std::isfinite(k[i].time)) throw InputError(where + ": time must be finite");
    if (i > 0 && !(k[i].time > k[i - 1].time))
      throw InputError(where + ": key times must increase strictly (t = " + std::to_string(k[i].time) +
                       " s does not come after " + std::to_string(k[i - 1].time) + " s)");
    try {
      (void)Camera(impl->keyDesc(i), 1, 1);
    } catch (const InputError& e) {
      throw InputError(where + " (t = " + std::to_string(k[i].time) + " s): " + e.what());
    }
    impl->times.push_back(k[i].time);
  }
  if (k.size() >= 2) {
    std::vector<Vec3> p, l, u;
    std::vector<double> f;
    for (const CameraKey& key : k) {
      p.push_back(key.position);
      l.push_back(key.lookAt);
      u.push_back(normalize(key.up));
      f.push_back(key.fovYDegrees);
    }
    const std::vector<double> pk = centripetalKnots(p), lk = centripetalKnots(l);
    impl->position = CatmullRom<Vec3>(p, pk);
    impl->lookAt = CatmullRom<Vec3>(l, lk);
    impl->up = CatmullRom<Vec3>(u, impl->times);
    impl->fov = CatmullRom<double>(f, impl->times);
    impl->positionKnot = MonotoneCubic(impl->times, pk);
    impl->lookAtKnot = MonotoneCubic(impl->times, lk);
    impl->buildArcLength(timing);
  }
  m_impl = std::move(impl);
}

const std::vector<CameraKey>& CameraPath::keys() const { return m_impl->keys; }
double CameraPath::length() const { return m_impl->totalLength; }

CameraDesc CameraPath::cameraAt(double time) const {
  const Impl& p = *m_impl;
  if (!std::isfinite(time)) throw InputError("camera path: time " + std::to_string(time) + " is not finite");
  if (p.keys.size() == 1) return p.keyDesc(0);
  if (time <= p.times.front()) return p.keyDesc(0);
  if (time >= p.times.back()) return p.keyDesc(p.keys.size() - 1);
  if (!p.constantSpeed) {
    const int i = p.segmentAt(time);
    if (time == p.times[std::size_t(i)]) return p.keyDesc(std::size_t(i));
    return p.atKeyTime(time, nullptr);
  }
  const double fraction = (time - p.times.front()) / (p.times.back() - p.times.front());
  const Vec3 position = p.positionAtLength(fraction * p.totalLength);
  return p.atKeyTime(p.keyTimeOfTime(time), &position);
}

// ---- Orbit -------------------------------------------------------------------------------------

double orbitDegreesPerSecond(double turns, double durationSeconds) {
  if (!(durationSeconds > 0) || !std::isfinite(durationSeconds) || !std::isfinite(turns))
    throw InputError("orbit: the duration must be > 0 and the number of turns finite");
  return 360.0 * turns / durationSeconds;
}

CameraOrbit::CameraOrbit(const OrbitDesc& desc, const CameraDesc& base) : m_desc(desc), m_base(base) {
  if (!isFinite(desc.center) || !isFinite(desc.axis) || !std::isfinite(desc.height) ||
      !std::isfinite(desc.targetHeight) || !std::isfinite(desc.startAngleDegrees) ||
      !std::isfinite(desc.degreesPerSecond))
    throw InputError("orbit: center, axis, height, target_height, start_angle and speed must be finite");
  if (!(desc.radius > 0) || !std::isfinite(desc.radius)) throw InputError("orbit: radius must be > 0");
  if (!(voxsurf::length(desc.axis) > 0)) throw InputError("orbit: axis must not be zero");
  m_axis = normalize(desc.axis);
  const Vec3 x{1, 0, 0}, y{0, 1, 0};
  Vec3 e0 = x - m_axis * dot(x, m_axis);
  if (voxsurf::length(e0) < 1e-6) e0 = y - m_axis * dot(y, m_axis);
  m_e0 = normalize(e0);
  m_e90 = cross(m_axis, m_e0);
  try {
    (void)Camera(cameraAt(0.0), 1, 1);
  } catch (const InputError& e) {
    throw InputError(std::string("orbit: ") + e.what());
  }
}

CameraDesc CameraOrbit::cameraAt(double time) const {
  if (!std::isfinite(time)) throw InputError("orbit: time " + std::to_string(time) + " is not finite");
  // Reduce the angle to one turn first so long animations keep full precision.
  const double degrees = std::fmod(m_desc.startAngleDegrees + m_desc.degreesPerSecond * time, 360.0);
  const double a = degrees * std::numbers::pi / 180.0;
  CameraDesc d = m_base;
  d.position =
      m_desc.center + (m_e0 * std::cos(a) + m_e90 * std::sin(a)) * m_desc.radius + m_axis * m_desc.height;
  d.lookAt = m_desc.center + m_axis * m_desc.targetHeight;
  d.up = m_axis;
  return d;
}

}  // namespace voxsurf
