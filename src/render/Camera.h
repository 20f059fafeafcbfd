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
};

}  // namespace voxsurf
