#pragma once
// vdb_render's default perspective camera and the voxsurf camera that matches it.
//
// vdb_render (openvdb_cmd/vdb_render, tools::PerspectiveCamera in openvdb/tools/RayTracer.h):
//  - focal length 50 mm and horizontal aperture 41.2136 mm: the image-plane half WIDTH at unit
//    distance is 0.5 * aperture / focal = 0.412136, i.e. a 44.80 degree HORIZONTAL field of
//    view; the half height is that times H / W (square pixels);
//  - -translate is the eye in world space, -lookat a world-space target, -up (default 0,1,0)
//    the vertical: the camera looks down its -z axis, x = up x (eye - target) points right,
//    y up; raster row 0 is the top of the image (screen y = 1 - 2 j / H), pixel centres at +0.5;
//  - only the sampling step is in voxels (index space); with voxel size 1 it is world units too.
// voxsurf takes the full VERTICAL field of view, so
//     fov_y = 2 atan(0.5 * aperture / focal * H / W)     (34.36 degrees at 4:3, 26.10 at 16:9)
// with the same eye, target and up (voxsurf's right = forward x up, row 0 at the top too).
#include <string>

#include <openvdb/openvdb.h>

#include "render/Camera.h"

namespace voxsurf::peer {

struct VdbRenderCamera {
  openvdb::Vec3d translate{0, 0, 0};  ///< eye, world space (-translate)
  openvdb::Vec3d lookAt{0, 0, 0};     ///< target, world space (-lookat)
  openvdb::Vec3d up{0, 1, 0};         ///< -up (vdb_render's default)
  double focalMm = 50.0;              ///< vdb_render default -focal
  double apertureMm = 41.2136;        ///< vdb_render default -aperture (frame width)

  double horizontalFovDegrees() const;
  /// voxsurf's camera.fov_y for a W x H image.
  double fovYDegrees(int width, int height) const;
  CameraDesc toVoxsurf(int width, int height) const;
  /// "x,y,z" as vdb_render parses it (full precision).
  static std::string arg(const openvdb::Vec3d& v);
};

/// Looks at `centre` from `distance` world units away on +z (vdb_render's default up +y).
VdbRenderCamera cameraOnPlusZ(const openvdb::Vec3d& centre, double distance);

}  // namespace voxsurf::peer
