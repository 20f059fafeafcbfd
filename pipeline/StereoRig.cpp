#include "pipeline/StereoRig.h"

#include <cmath>
#include <numbers>
#include <string>

#include "base/Error.h"

namespace voxsurf {

std::string_view viewName(Eye eye) { return eye == Eye::Left ? "left" : "right"; }

StereoRig::StereoRig(double interaxial, double convergence)
    : m_interaxial(interaxial), m_convergence(convergence) {
  if (!(interaxial >= 0) || !std::isfinite(interaxial))
    throw InputError("stereo: interaxial distance must be >= 0, got " + std::to_string(interaxial));
  if (!(convergence > 0) || !std::isfinite(convergence))
    throw InputError("stereo: convergence distance must be > 0, got " + std::to_string(convergence));
}

CameraDesc StereoRig::eye(const CameraDesc& centre, Eye which) const {
  if (centre.projection != CameraDesc::Projection::Perspective)
    throw InputError("stereo: needs a perspective camera (parallel orthographic views have no parallax)");
  // The Camera validates the centre camera and defines the right vector the eyes move along.
  const Camera basis(centre, 1, 1);
  const double side = which == Eye::Left ? -1.0 : 1.0;
  const Vec3 offset = basis.right() * (side * 0.5 * m_interaxial);
  const double halfHeight = std::tan(centre.fovYDegrees * std::numbers::pi / 360.0);
  CameraDesc d = centre;
  d.position = centre.position + offset;
  d.lookAt = centre.lookAt + offset;
  d.shiftX = centre.shiftX - side * (0.5 * m_interaxial) / (m_convergence * halfHeight);
  return d;
}

}  // namespace voxsurf
