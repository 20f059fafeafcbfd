#pragma once
// Where a frame's volume can show: the pixels whose primary ray may meet a visible volume
// sample. Outside it, a pixel's value does not depend on the step (rays are sampled only inside
// visible bricks, and nothing else a ray meets depends on the step), so the error estimate
// spends its pixels inside it (render/ErrorEstimate.h).
#include "render/Camera.h"
#include "render/RenderScene.h"

namespace voxsurf {

/// A rectangle of pixels [x0, x1) x [y0, y1); empty when x0 >= x1 or y0 >= y1.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
  double area() const { return empty() ? 0.0 : double(x1 - x0) * double(y1 - y0); }
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

/// The bounding rectangle, one pixel wider on each side, of the projected corners of the visible
/// bricks' box (BrickTable::visibleBounds; the lattice's box without a table), clipped to the
/// image. The whole image when some corners are not in front of the eye (the camera inside or
/// beside the box); empty when none is (the box behind the eye) or nothing in the volume is
/// visible.
PixelRect volumeFootprint(const RenderScene& scene, const Camera& camera, int width, int height);

}  // namespace voxsurf
