#pragma once
// Animated cameras: a keyframed path through given camera keys, and an orbit.
//
// CameraPath interpolates position and look-at with centripetal Catmull-Rom splines (alpha =
// 0.5, evaluated in the Barry-Goldman pyramidal form), which pass through every key, have no
// cusps or self-intersections inside a segment, and are C1 in their knot parameter. The knot
// parameter is mapped to time by a monotone C1 cubic (PCHIP) through (key time, key knot), so
// each key is reached exactly at its time and the motion is C1 in time. Up and fov use
// Catmull-Rom splines with the key times as knots; up is renormalised, fov clamped into
// (0, 180). End tangents come from phantom keys reflected through the end keys (P[-1] =
// 2 P[0] - P[1]), so a two-key path is a straight line at constant speed. Before the first and
// after the last key the camera holds the end key. Details: docs/pipeline-model.md.
#include <memory>
#include <vector>

#include "base/Vec3.h"
#include "render/Camera.h"

namespace voxsurf {

struct CameraKey {
  double time = 0;  ///< seconds (a frame key is converted by the caller: time = (frame - offset) / fps)
  Vec3 position{0, -10, 0};
  Vec3 lookAt{0, 0, 0};
  Vec3 up{0, 0, 1};
  double fovYDegrees = 40.0;
};

enum class PathTiming {
  KeyTimes,       ///< each key is reached at its time
  ConstantSpeed,  ///< constant speed along the position curve from the first to the last key time;
                  ///< interior keys are reached when their arc length says, look-at / up / fov
                  ///< follow the position (a key's look-at is shown when its position is reached)
};

class CameraPath {
 public:
  /// `base` supplies everything a key does not (projection, ortho height, near clip, window shift).
  /// Throws InputError for no keys, key times that are not finite and strictly increasing, a key
  /// the Camera would reject (position == look-at, bad up or fov), and, for ConstantSpeed, two
  /// consecutive keys at one position that differ otherwise (the camera would have to stop).
  CameraPath(std::vector<CameraKey> keys, const CameraDesc& base, PathTiming timing = PathTiming::KeyTimes);

  /// The camera at `time` (seconds). A one-key path is static.
  CameraDesc cameraAt(double time) const;

  const std::vector<CameraKey>& keys() const;
  /// Arc length of the position curve from the first to the last key (world units).
  double length() const;

 private:
  struct Impl;                         ///< splines and arc-length table, in CameraPath.cpp
  std::shared_ptr<const Impl> m_impl;  ///< immutable after construction, so copies share it
};

/// A camera circling `center` about `axis`.
struct OrbitDesc {
  Vec3 center{0, 0, 0};
  Vec3 axis{0, 0, 1};            ///< orbit axis and camera up (normalised on use)
  double radius = 10;            ///< > 0
  double height = 0;             ///< camera offset from `center` along the axis
  double targetHeight = 0;       ///< look-at = center + targetHeight * axis
  double startAngleDegrees = 0;  ///< angle at time 0; 0 = reference direction (see below)
  double degreesPerSecond = 36;  ///< positive: counter-clockwise seen from +axis
};

/// degreesPerSecond for `turns` full turns in `durationSeconds`.
double orbitDegreesPerSecond(double turns, double durationSeconds);

/// Angle 0 lies along world +x projected onto the orbit plane (world +y if the axis is along x),
/// angle 90 along axis x (angle-0 direction): for axis +z, 0 = +x and 90 = +y.
class CameraOrbit {
 public:
  /// Throws InputError unless radius > 0, the axis is non-zero and all values are finite.
  CameraOrbit(const OrbitDesc& desc, const CameraDesc& base);
  CameraDesc cameraAt(double time) const;

 private:
  OrbitDesc m_desc;
  CameraDesc m_base;
  Vec3 m_axis, m_e0, m_e90;
};

}  // namespace voxsurf
