#pragma once
// Off-axis parallel stereo: two cameras side by side with parallel view directions (no toe-in,
// so no keystone distortion or vertical parallax), each with its image window shifted so that
// the convergence plane has zero parallax.
//
// Derivation (render/Camera.cpp): a ray through pixel x leaves the eye along
// forward + right * sx with sx = (2x/W - 1) * halfWidth + shiftX * halfHeight and
// halfHeight = tan(fovY/2). A point at depth Z (along forward) and lateral offset X from the
// centre camera is seen by the left eye (at -e/2 along right) at sx = (X + e/2) / Z and by the
// right eye at sx = (X - e/2) / Z. Both eyes put the points of the plane Z = C on the same pixel
// exactly when shiftX_left - shiftX_right = e / (C * halfHeight); the symmetric choice is
//   shiftX_left = shiftX + (e/2) / (C * tan(fovY/2)),  shiftX_right = shiftX - (e/2) / (C * tan(fovY/2)).
// A point at depth Z then has screen parallax (right-eye x minus left-eye x, in pixels of an
// image H pixels high) e (1/C - 1/Z) H / (2 tan(fovY/2)): positive (uncrossed, behind the
// screen) for Z > C, zero on the convergence plane, negative (crossed, in front) for Z < C. The
// shift is in units of the image half height, so it does not depend on the aspect ratio or size.
// The centre camera's own shiftX / shiftY are kept (added to), so an off-axis centre works too.
#include <string_view>

#include "render/Camera.h"

namespace voxsurf {

enum class Eye { Left, Right };

/// View names for %V / %v in output patterns: "left" / "right".
std::string_view viewName(Eye eye);

struct StereoPair {
  CameraDesc left, right;
};

class StereoRig {
 public:
  /// interaxial: eye separation in world units (>= 0; 0 gives two identical views).
  /// convergence: distance along the view direction of the zero-parallax plane (> 0).
  /// Throws InputError otherwise.
  StereoRig(double interaxial, double convergence);

  /// The camera of one eye for the centre camera `centre`. Only perspective cameras: a parallel
  /// rig of orthographic cameras has no parallax at all, so that throws InputError, as does a
  /// centre camera the Camera would reject.
  CameraDesc eye(const CameraDesc& centre, Eye which) const;
  StereoPair pair(const CameraDesc& centre) const {
    return {eye(centre, Eye::Left), eye(centre, Eye::Right)};
  }

  double interaxial() const { return m_interaxial; }
  double convergence() const { return m_convergence; }

 private:
  double m_interaxial, m_convergence;
};

}  // namespace voxsurf
