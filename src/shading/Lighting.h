#pragma once
// The m directional lights of eq. (1)/(4), an optional headlight and depth cueing.
#include <vector>

#include "base/Color.h"
#include "base/Vec3.h"

namespace voxsurf {

struct DirectionalLight {
  Vec3 toLight{0, 0, 1};   ///< unit vector from the shaded point towards the light (L_j)
  Rgb intensity{1, 1, 1};  ///< I_j
};

struct Lighting {
  std::vector<DirectionalLight> lights;
  bool headlight = false;  ///< extra light along the view ray, from the eye
  Rgb headlightIntensity{1, 1, 1};
  /// Depth cueing 1 / (k1 + k2 t), t the world distance from the eye to the shaded point.
  double depthCueK1 = 1.0;
  double depthCueK2 = 0.0;
};

}  // namespace voxsurf
