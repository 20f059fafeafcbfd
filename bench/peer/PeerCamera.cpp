#include "peer/PeerCamera.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace voxsurf::peer {

double VdbRenderCamera::horizontalFovDegrees() const {
  return 360.0 / std::numbers::pi * std::atan(0.5 * apertureMm / focalMm);
}

double VdbRenderCamera::fovYDegrees(int width, int height) const {
  const double halfWidth = 0.5 * apertureMm / focalMm;  // tan(fov_x / 2)
  return 360.0 / std::numbers::pi * std::atan(halfWidth * double(height) / double(width));
}

CameraDesc VdbRenderCamera::toVoxsurf(int width, int height) const {
  CameraDesc c;
  c.projection = CameraDesc::Projection::Perspective;
  c.position = Vec3{translate.x(), translate.y(), translate.z()};
  c.lookAt = Vec3{lookAt.x(), lookAt.y(), lookAt.z()};
  c.up = Vec3{up.x(), up.y(), up.z()};
  c.fovYDegrees = fovYDegrees(width, height);
  c.nearClip = 0;
  return c;
}

std::string VdbRenderCamera::arg(const openvdb::Vec3d& v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g", v.x(), v.y(), v.z());
  return buf;
}

VdbRenderCamera cameraOnPlusZ(const openvdb::Vec3d& centre, double distance) {
  VdbRenderCamera c;
  c.lookAt = centre;
  c.translate = centre + openvdb::Vec3d(0, 0, distance);
  return c;
}

}  // namespace voxsurf::peer
