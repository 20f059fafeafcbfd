#include "render/Camera.h"

#include <cmath>
#include <numbers>

#include "base/Error.h"

namespace voxsurf {

Camera::Camera(const CameraDesc& desc, int width, int height)
    : m_desc(desc), m_width(width), m_height(height) {
  if (width < 1 || height < 1) throw InputError("image width and height must be >= 1");
  if (!isFinite(desc.position) || !isFinite(desc.lookAt) || !isFinite(desc.up))
    throw InputError("camera position, look_at and up must be finite");
  const Vec3 f = desc.lookAt - desc.position;
  if (dot(f, f) == 0.0) throw InputError("camera look_at must differ from camera position");
  m_forward = normalize(f);
  const Vec3 r = cross(m_forward, desc.up);
  if (length(r) <= 1e-9 * length(desc.up) || dot(desc.up, desc.up) == 0.0)
    throw InputError("camera up must not be zero or parallel to the view direction (look_at - position)");
  m_right = normalize(r);
  m_up = cross(m_right, m_forward);
  const double aspect = double(width) / double(height);
  if (desc.projection == CameraDesc::Projection::Perspective) {
    if (!(desc.fovYDegrees > 0 && desc.fovYDegrees < 180))
      throw InputError("camera fov_y must be in (0, 180) degrees");
    m_halfHeight = std::tan(desc.fovYDegrees * std::numbers::pi / 360.0);
  } else {
    if (!(desc.orthoHeight > 0)) throw InputError("camera ortho_height must be > 0");
    m_halfHeight = desc.orthoHeight * 0.5;
  }
  m_halfWidth = m_halfHeight * aspect;
  if (!(desc.nearClip >= 0) || !std::isfinite(desc.nearClip)) throw InputError("camera near must be >= 0");
  if (!std::isfinite(desc.shiftX) || !std::isfinite(desc.shiftY))
    throw InputError("camera shift must be finite");
}

void Camera::ray(double px, double py, Vec3& origin, Vec3& dir) const {
  const double sx = (2.0 * px / double(m_width) - 1.0) * m_halfWidth + m_desc.shiftX * m_halfHeight;
  const double sy = (1.0 - 2.0 * py / double(m_height)) * m_halfHeight + m_desc.shiftY * m_halfHeight;
  if (m_desc.projection == CameraDesc::Projection::Perspective) {
    origin = m_desc.position;
    dir = normalize(m_forward + m_right * sx + m_up * sy);
  } else {
    origin = m_desc.position + m_right * sx + m_up * sy;
    dir = m_forward;
  }
}

bool Camera::project(const Vec3& p, double& px, double& py) const {
  const Vec3 d = p - m_desc.position;
  double sx = dot(d, m_right), sy = dot(d, m_up);
  if (m_desc.projection == CameraDesc::Projection::Perspective) {
    const double z = dot(d, m_forward);
    if (!(z > 0)) return false;
    sx /= z, sy /= z;
  }
  px = ((sx - m_desc.shiftX * m_halfHeight) / m_halfWidth + 1.0) * 0.5 * double(m_width);
  py = (1.0 - (sy - m_desc.shiftY * m_halfHeight) / m_halfHeight) * 0.5 * double(m_height);
  return std::isfinite(px) && std::isfinite(py);
}

}  // namespace voxsurf
