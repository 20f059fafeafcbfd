// Camera paths against a reference centripetal Catmull-Rom written in Hermite form (tangent
// m1 = (P1-P0)/(t1-t0) - (P2-P0)/(t2-t0) + (P2-P1)/(t2-t1)), not the pyramid the implementation
// evaluates; smoothness by one-sided finite differences; constant speed by sampled speeds and a
// polyline arc length; orbits against their closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "base/Error.h"
#include "pipeline/CameraPath.h"

namespace voxsurf {
namespace {

std::vector<CameraKey> fixtureKeys() {
  return {
      {0.0, {0, -10, 2}, {0, 0, 0}, {0, 0, 1}, 40},
      {1.5, {6, -6, 3}, {0.5, 0, 0.2}, {0.1, 0, 1}, 35},
      {2.0, {8, 0, 1}, {0.5, 0.5, 0}, {0, 0.1, 1}, 30},
      {4.0, {7.5, 0.3, 1.2}, {0, 1, 0}, {0, 0, 1}, 45},  // a sharp turn close to the previous key
      {5.0, {0, 8, 4}, {0, 0, 1}, {-0.1, 0, 1}, 50},
  };
}

CameraDesc baseCamera() {
  CameraDesc b;
  b.nearClip = 0.25;
  b.shiftY = 0.1;
  return b;
}

/// Reference centripetal Catmull-Rom through points with reflected phantom ends, in Hermite form.
struct ReferenceSpline {
  std::vector<Vec3> p;  // with phantoms
  std::vector<double> t;
  explicit ReferenceSpline(std::vector<Vec3> keys) {
    const std::size_t n = keys.size();
    p.push_back(keys[0] * 2.0 - keys[1]);
    p.insert(p.end(), keys.begin(), keys.end());
    p.push_back(keys[n - 1] * 2.0 - keys[n - 2]);
    t.push_back(0);
    for (std::size_t i = 1; i < p.size(); ++i) t.push_back(t.back() + std::sqrt(length(p[i] - p[i - 1])));
  }
  Vec3 tangent(std::size_t i) const {  // at p[i], 1 <= i <= n
    return (p[i] - p[i - 1]) / (t[i] - t[i - 1]) - (p[i + 1] - p[i - 1]) / (t[i + 1] - t[i - 1]) +
           (p[i + 1] - p[i]) / (t[i + 1] - t[i]);
  }
  /// Segment seg (keys seg, seg + 1) at local u in [0, 1].
  Vec3 at(std::size_t seg, double u) const {
    const std::size_t i = seg + 1;
    const double h = t[i + 1] - t[i];
    const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u),
                 h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
    return p[i] * h00 + tangent(i) * (h * h10) + p[i + 1] * h01 + tangent(i + 1) * (h * h11);
  }
  /// Distance from q to segment seg (dense search, then golden-section refinement).
  double distance(std::size_t seg, const Vec3& q) const {
    const int N = 400;
    int best = 0;
    for (int j = 1; j <= N; ++j)
      if (length(at(seg, double(j) / N) - q) < length(at(seg, double(best) / N) - q)) best = j;
    double a = std::max(0.0, (best - 1.0) / N), b = std::min(1.0, (best + 1.0) / N);
    for (int it = 0; it < 200; ++it) {
      const double m1 = a + (b - a) * 0.381966, m2 = b - (b - a) * 0.381966;
      if (length(at(seg, m1) - q) < length(at(seg, m2) - q))
        b = m2;
      else
        a = m1;
    }
    return length(at(seg, 0.5 * (a + b)) - q);
  }
  double polylineLength(std::size_t seg, int samples = 20000) const {
    double sum = 0;
    for (int j = 0; j < samples; ++j)
      sum += length(at(seg, double(j + 1) / samples) - at(seg, double(j) / samples));
    return sum;
  }
};

std::vector<Vec3> positionsOf(const std::vector<CameraKey>& k) {
  std::vector<Vec3> p;
  for (const CameraKey& key : k) p.push_back(key.position);
  return p;
}
std::vector<Vec3> lookAtsOf(const std::vector<CameraKey>& k) {
  std::vector<Vec3> p;
  for (const CameraKey& key : k) p.push_back(key.lookAt);
  return p;
}

void expectFinite(const CameraDesc& d) {
  EXPECT_TRUE(isFinite(d.position) && isFinite(d.lookAt) && isFinite(d.up) && std::isfinite(d.fovYDegrees));
  EXPECT_NO_THROW(Camera(d, 16, 9));
}

TEST(CameraPath, PassesThroughEveryKeyAtItsTime) {
  const auto keys = fixtureKeys();
  const CameraPath path(keys, baseCamera());
  for (const CameraKey& k : keys) {
    const CameraDesc d = path.cameraAt(k.time);
    EXPECT_NEAR(length(d.position - k.position), 0.0, 1e-12);
    EXPECT_NEAR(length(d.lookAt - k.lookAt), 0.0, 1e-12);
    EXPECT_NEAR(length(d.up - normalize(k.up)), 0.0, 1e-12);
    EXPECT_NEAR(d.fovYDegrees, k.fovYDegrees, 1e-12);
    EXPECT_EQ(d.nearClip, 0.25);
    EXPECT_EQ(d.shiftY, 0.1);
  }
}

TEST(CameraPath, FollowsTheCentripetalCatmullRomCurve) {
  const auto keys = fixtureKeys();
  const CameraPath path(keys, baseCamera());
  const ReferenceSpline pos(positionsOf(keys)), look(lookAtsOf(keys));
  for (std::size_t seg = 0; seg + 1 < keys.size(); ++seg)
    for (double f : {0.1, 0.3, 0.5, 0.77, 0.95}) {
      const double t = keys[seg].time + f * (keys[seg + 1].time - keys[seg].time);
      const CameraDesc d = path.cameraAt(t);
      EXPECT_LT(pos.distance(seg, d.position), 1e-9) << "segment " << seg << " f " << f;
      EXPECT_LT(look.distance(seg, d.lookAt), 1e-9) << "segment " << seg << " f " << f;
      expectFinite(d);
    }
}

TEST(CameraPath, IsC1InTimeAtInteriorKeys) {
  const auto keys = fixtureKeys();
  const CameraPath path(keys, baseCamera());
  // Truncation error O(h^2) (2e-7 relative at h = 1e-4, 2e-9 at 1e-5); a kink would not shrink.
  const double h = 1e-5;
  auto pos = [&](double t) { return path.cameraAt(t).position; };
  auto look = [&](double t) { return path.cameraAt(t).lookAt; };
  auto up = [&](double t) { return path.cameraAt(t).up; };
  auto fov = [&](double t) { return Vec3{path.cameraAt(t).fovYDegrees, 0, 0}; };
  for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
    const double t = keys[i].time;
    for (const auto& [name, f] : std::vector<std::pair<const char*, std::function<Vec3(double)>>>{
             {"position", pos}, {"look_at", look}, {"up", up}, {"fov", fov}}) {
      // Second-order one-sided differences: each side's own derivative to O(h^2).
      const Vec3 left = (f(t) * 3.0 - f(t - h) * 4.0 + f(t - 2 * h)) / (2 * h);
      const Vec3 right = (f(t + h) * 4.0 - f(t) * 3.0 - f(t + 2 * h)) / (2 * h);
      const double scale = std::max(length(left), 1e-3);
      EXPECT_LT(length(left - right) / scale, 1e-6) << name << " at key " << i;
    }
    EXPECT_GT(length((pos(t + h) - pos(t - h)) / (2 * h)), 0.1) << "the camera does not stop at keys";
  }
}

TEST(CameraPath, HoldsTheEndKeysOutsideTheKeyTimes) {
  const auto keys = fixtureKeys();
  const CameraPath path(keys, baseCamera());
  EXPECT_EQ(path.cameraAt(-3).position, keys.front().position);
  EXPECT_EQ(path.cameraAt(99).lookAt, keys.back().lookAt);
}

TEST(CameraPath, TwoKeysMoveInAStraightLineAtConstantSpeed) {
  const CameraPath path(
      {{1, {0, 0, 0}, {0, 10, 0}, {0, 0, 1}, 40}, {3, {10, 0, 0}, {10, 10, 0}, {0, 0, 1}, 60}}, baseCamera());
  for (double t : {1.0, 1.5, 2.0, 2.25, 3.0}) {
    const CameraDesc d = path.cameraAt(t);
    EXPECT_NEAR(length(d.position - Vec3{5 * (t - 1), 0, 0}), 0.0, 1e-12) << t;
    EXPECT_NEAR(length(d.lookAt - Vec3{5 * (t - 1), 10, 0}), 0.0, 1e-12) << t;
    EXPECT_NEAR(d.fovYDegrees, 40 + 10 * (t - 1), 1e-12) << t;
  }
  EXPECT_NEAR(path.length(), 10.0, 1e-12);
}

TEST(CameraPath, OneKeyIsStatic) {
  const CameraKey k{2, {1, 2, 3}, {0, 0, 0}, {0, 0, 1}, 33};
  const CameraPath path({k}, baseCamera());
  for (double t : {-5.0, 2.0, 7.0}) {
    const CameraDesc d = path.cameraAt(t);
    EXPECT_EQ(d.position, k.position);
    EXPECT_EQ(d.lookAt, k.lookAt);
    EXPECT_EQ(d.fovYDegrees, 33);
  }
  EXPECT_EQ(path.length(), 0.0);
}

TEST(CameraPath, LengthMatchesAPolyline) {
  const auto keys = fixtureKeys();
  const ReferenceSpline ref(positionsOf(keys));
  double expected = 0;
  for (std::size_t seg = 0; seg + 1 < keys.size(); ++seg) expected += ref.polylineLength(seg);
  EXPECT_NEAR(CameraPath(keys, baseCamera()).length(), expected, 1e-6 * expected);
}

TEST(CameraPath, ConstantSpeedHasConstantSpeedAndKeepsTheEnds) {
  const auto keys = fixtureKeys();
  const CameraPath path(keys, baseCamera(), PathTiming::ConstantSpeed);
  const double t0 = keys.front().time, t1 = keys.back().time, T = t1 - t0;
  EXPECT_NEAR(length(path.cameraAt(t0).position - keys.front().position), 0.0, 1e-12);
  EXPECT_NEAR(length(path.cameraAt(t1).position - keys.back().position), 0.0, 1e-12);
  EXPECT_NEAR(length(path.cameraAt(t0).lookAt - keys.front().lookAt), 0.0, 1e-12);
  EXPECT_NEAR(length(path.cameraAt(t1).lookAt - keys.back().lookAt), 0.0, 1e-12);
  const int N = 1000;
  const double h = 1e-5;
  double sum = 0, sumSq = 0, worst = 0;
  std::vector<double> speeds;
  for (int j = 0; j < N; ++j) {
    const double t = t0 + T * (j + 0.5) / N;
    const double v = length(path.cameraAt(t + h).position - path.cameraAt(t - h).position) / (2 * h);
    speeds.push_back(v);
    sum += v;
    sumSq += v * v;
  }
  const double mean = sum / N, variance = sumSq / N - mean * mean;
  for (double v : speeds) worst = std::max(worst, std::abs(v / mean - 1));
  EXPECT_LT(variance / (mean * mean), 1e-4);
  EXPECT_LT(worst, 1e-6);
  EXPECT_NEAR(mean, path.length() / T, 1e-6 * mean);
}

TEST(CameraPath, ConstantSpeedReachesEachKeyWhenItsArcLengthSays) {
  const auto keys = fixtureKeys();
  const CameraPath path(keys, baseCamera(), PathTiming::ConstantSpeed);
  const ReferenceSpline ref(positionsOf(keys));
  std::vector<double> lengthTo{0};
  for (std::size_t seg = 0; seg + 1 < keys.size(); ++seg)
    lengthTo.push_back(lengthTo.back() + ref.polylineLength(seg));
  const double T = keys.back().time - keys.front().time;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const double t = keys.front().time + T * lengthTo[i] / lengthTo.back();
    const CameraDesc d = path.cameraAt(t);
    EXPECT_LT(length(d.position - keys[i].position), 1e-6) << "key " << i;
    EXPECT_LT(length(d.lookAt - keys[i].lookAt), 1e-6) << "look-at follows the position, key " << i;
    EXPECT_NEAR(d.fovYDegrees, keys[i].fovYDegrees, 1e-6) << "key " << i;
  }
}

TEST(CameraPath, DuplicatePositionsGiveNoNaN) {
  // Keys 1 and 2 share a position (zero centripetal knot interval): the camera waits there while
  // it turns. Keys 3 and 4 are identical in every channel.
  const std::vector<CameraKey> keys{
      {0, {0, -10, 0}, {0, 0, 0}, {0, 0, 1}, 40}, {1, {5, -5, 0}, {0, 0, 0}, {0, 0, 1}, 40},
      {2, {5, -5, 0}, {1, 1, 0}, {0, 0, 1}, 45},  {3, {10, 0, 0}, {1, 1, 0}, {0, 0, 1}, 45},
      {4, {10, 0, 0}, {1, 1, 0}, {0, 0, 1}, 45},  {5, {10, 5, 0}, {1, 1, 0}, {0, 0, 1}, 45}};
  const CameraPath path(keys, baseCamera());
  for (int j = 0; j <= 1000; ++j) expectFinite(path.cameraAt(-0.5 + 6.0 * j / 1000));
  for (double t : {1.25, 1.5, 1.75}) EXPECT_EQ(path.cameraAt(t).position, (Vec3{5, -5, 0})) << t;
  for (const CameraKey& k : keys)
    EXPECT_NEAR(length(path.cameraAt(k.time).position - k.position), 0.0, 1e-12);

  // Constant speed: identical keys are harmless ...
  std::vector<CameraKey> same = keys;
  same[2].lookAt = same[1].lookAt;
  same[2].fovYDegrees = same[1].fovYDegrees;
  const CameraPath steady(same, baseCamera(), PathTiming::ConstantSpeed);
  for (int j = 0; j <= 1000; ++j) expectFinite(steady.cameraAt(6.0 * j / 1000));
  EXPECT_NEAR(length(steady.cameraAt(5).position - keys.back().position), 0.0, 1e-12);
  // ... but a constant-speed camera cannot stop to turn.
  EXPECT_THROW(CameraPath(keys, baseCamera(), PathTiming::ConstantSpeed), InputError);
}

TEST(CameraPath, LeadingDuplicateAndTurningInPlace) {
  const std::vector<CameraKey> keys{{0, {0, -10, 0}, {0, 0, 0}, {0, 0, 1}, 40},
                                    {1, {0, -10, 0}, {0, 0, 0}, {0, 0, 1}, 40},
                                    {2, {3, -10, 0}, {0, 0, 0}, {0, 0, 1}, 40}};
  for (PathTiming timing : {PathTiming::KeyTimes, PathTiming::ConstantSpeed}) {
    const CameraPath path(keys, baseCamera(), timing);
    for (int j = 0; j <= 200; ++j) expectFinite(path.cameraAt(2.0 * j / 200));
  }
  // Every key at one position: constant speed has nothing to do, the look-at still turns.
  const std::vector<CameraKey> turn{{0, {0, -10, 0}, {0, 0, 0}, {0, 0, 1}, 40},
                                    {1, {0, -10, 0}, {5, 0, 0}, {0, 0, 1}, 40},
                                    {2, {0, -10, 0}, {5, 0, 3}, {0, 0, 1}, 40}};
  const CameraPath path(turn, baseCamera(), PathTiming::ConstantSpeed);
  EXPECT_EQ(path.length(), 0.0);
  for (int j = 0; j <= 200; ++j) expectFinite(path.cameraAt(2.0 * j / 200));
  EXPECT_NEAR(length(path.cameraAt(1).lookAt - Vec3{5, 0, 0}), 0.0, 1e-12);
}

TEST(CameraPath, OppositeUpsAndExtremeFovStayValid) {
  const std::vector<CameraKey> keys{{0, {0, -10, 0}, {0, 0, 0}, {0, 0, 1}, 2},
                                    {0.1, {0, -10, 0.1}, {0, 0, 0}, {0, 0, -1}, 178},
                                    {5, {0, -10, 0.2}, {0, 0, 0}, {0, 0, 1}, 2}};
  const CameraPath path(keys, baseCamera());
  for (int j = 0; j <= 1000; ++j) {
    const CameraDesc d = path.cameraAt(5.0 * j / 1000);
    expectFinite(d);
    EXPECT_GT(d.fovYDegrees, 0.0);
    EXPECT_LT(d.fovYDegrees, 180.0);
  }
}

TEST(CameraPath, InvalidKeysAreErrors) {
  const CameraDesc b = baseCamera();
  EXPECT_THROW(CameraPath({}, b), InputError);
  EXPECT_THROW(CameraPath({{1, {0, -1, 0}}, {1, {0, -2, 0}}}, b), InputError);
  EXPECT_THROW(CameraPath({{2, {0, -1, 0}}, {1, {0, -2, 0}}}, b), InputError);
  EXPECT_THROW(CameraPath({{NAN, {0, -1, 0}}}, b), InputError);
  EXPECT_THROW(CameraPath({{0, {0, 0, 0}, {0, 0, 0}}}, b), InputError);
  EXPECT_THROW(CameraPath({{0, {0, 0, -1}, {0, 0, 0}, {0, 0, 1}}}, b), InputError);
  EXPECT_THROW(CameraPath({{0, {0, -1, 0}, {0, 0, 0}, {0, 0, 1}, 190}}, b), InputError);
  try {
    CameraPath({{0, {0, -1, 0}}, {1, {0, 0, 0}, {0, 0, 0}}}, b);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("camera path key 1"), std::string::npos) << e.what();
  }
}

TEST(CameraOrbit, ClosedForm) {
  OrbitDesc o;
  o.center = {1, 2, 3};
  o.axis = {0, 0, 2};
  o.radius = 5;
  o.height = 1.5;
  o.targetHeight = 0.5;
  o.startAngleDegrees = 30;
  o.degreesPerSecond = 90;
  const CameraOrbit orbit(o, baseCamera());
  for (double t : {0.0, 1.0, 2.5, -0.7, 1000.25}) {
    const double a = (30 + 90 * t) * std::numbers::pi / 180;
    const CameraDesc d = orbit.cameraAt(t);
    EXPECT_NEAR(length(d.position - Vec3{1 + 5 * std::cos(a), 2 + 5 * std::sin(a), 4.5}), 0.0, 1e-10) << t;
    EXPECT_EQ(d.lookAt, (Vec3{1, 2, 3.5}));
    EXPECT_EQ(d.up, (Vec3{0, 0, 1}));
    EXPECT_EQ(d.nearClip, 0.25);
    expectFinite(d);
  }
}

TEST(CameraOrbit, AxisAlongXStartsAlongY) {
  OrbitDesc o;
  o.axis = {1, 0, 0};
  o.radius = 2;
  o.degreesPerSecond = 90;
  const CameraOrbit orbit(o, baseCamera());
  EXPECT_NEAR(length(orbit.cameraAt(0).position - Vec3{0, 2, 0}), 0.0, 1e-12);
  EXPECT_NEAR(length(orbit.cameraAt(1).position - Vec3{0, 0, 2}), 0.0, 1e-12);
}

TEST(CameraOrbit, TurnsAndErrors) {
  EXPECT_DOUBLE_EQ(orbitDegreesPerSecond(2, 10), 72.0);
  EXPECT_THROW(orbitDegreesPerSecond(1, 0), InputError);
  OrbitDesc o;
  o.radius = 0;
  EXPECT_THROW(CameraOrbit(o, baseCamera()), InputError);
  o.radius = 1;
  o.axis = {0, 0, 0};
  EXPECT_THROW(CameraOrbit(o, baseCamera()), InputError);
}

}  // namespace
}  // namespace voxsurf
