#pragma once
// Pinhole perspective or orthographic camera from position / look-at / up.
#include "base/Vec3.h"

namespace voxsurf {

struct CameraDesc {
  enum class Projection { Perspective, Orthographic };
  Projection projection = Projection::Perspective;
  Vec3 position{0, -10, 0};
  Vec3 lookAt{0, 0, 0};
  Vec3 up{0, 0, 1};
  double fovYDegrees = 40.0;  ///< perspective: full vertical field of view
  double orthoHeight = 10.0;  ///< orthographic: world height of the image
  double nearClip = 0.0;      ///< rays start this world distance from the eye (along the ray)
  /// Off-axis (asymmetric) frustum: the image window is shifted by (shiftX, shiftY) in units of
  /// the image-plane half height at unit distance (perspective) or of half the ortho height.
  /// Parallel stereo rigs shift each eye's window instead of toeing the cameras in.
  double shiftX = 0.0, shiftY = 0.0;
};

}  // namespace voxsurf

namespace voxsurf {

/// A CameraDesc resolved for an image size: the primary ray of each pixel.
class Camera {
 public:
  /// Throws InputError if position == lookAt, up is parallel to the view direction, a value is
  /// not finite, or the fov / ortho height is out of range.
  Camera(const CameraDesc& desc, int width, int height);

  /// Primary ray through image point (px, py) in pixels, (0,0) the top-left corner of the image
  /// (pixel centres at +0.5). dir is unit length, so ray t is a world distance.
  void ray(double px, double py, Vec3& origin, Vec3& dir) const;
  double nearClip() const { return m_desc.nearClip; }
  /// The image point (pixels, as ray's px, py) whose primary ray passes through world point p:
  /// the inverse of ray(). False when p is not in front of the eye (perspective: at or behind
  /// the plane through the eye normal to the view direction); ortho is always true.
  bool project(const Vec3& p, double& px, double& py) const;
  const CameraDesc& desc() const { return m_desc; }
  const Vec3& forward() const { return m_forward; }
  const Vec3& right() const { return m_right; }
  const Vec3& up() const { return m_up; }

 private:
  CameraDesc m_desc;
  int m_width, m_height;
  Vec3 m_forward, m_right, m_up;
  double m_halfHeight = 1, m_halfWidth = 1;  ///< image-plane half extents at distance 1 (or world, ortho)
};

}  // namespace voxsurf
