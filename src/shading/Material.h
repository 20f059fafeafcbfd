#pragma once
// Optical attributes of a surface (paper figure 1 "optical attributes", eq. 4 and 5).
#include "base/Color.h"

namespace voxsurf {

struct Material {
  Rgb color{0.8f, 0.8f, 0.8f};  ///< c_s, linear
  float ambient = 0.2f;         ///< Ka
  float diffuse = 0.7f;         ///< Kd
  float specular = 0.3f;        ///< Ks
  float shininess = 20.0f;      ///< n, specular exponent
  /// Opaque: alpha = 1 and the ray ends. Translucent: alpha = 1 - Kt, eq. (5).
  bool translucent = false;
  float kt0 = 0.7f;      ///< transmittance when N is parallel to V (face-on)
  float kt1 = 0.1f;      ///< transmittance at 90 degrees (grazing)
  float ktPower = 2.0f;  ///< p, transmittance emphasis exponent
  /// c_s from the transfer function colour of the volume value at the hit (paper figure 8).
  bool colorMapped = false;
};

/// Shading coefficients for volume samples, eq. (1).
struct VolumeShading {
  bool enabled = true;      ///< false: C_i = c_i (emission only, no lighting)
  float emission = 0.3f;    ///< Ke
  float diffuse = 0.7f;     ///< Kd
  float specular = 0.2f;    ///< Ks
  float shininess = 20.0f;  ///< n
};

}  // namespace voxsurf
