#include "render/VolumeFootprint.h"

#include <algorithm>
#include <cmath>

namespace voxsurf {

PixelRect volumeFootprint(const RenderScene& scene, const Camera& camera, int width, int height) {
  const PixelRect whole{0, 0, width, height};
  if (!scene.volume) return {};
  const Box3 box = scene.bricks && !scene.bricks->empty() ? scene.bricks->visibleBounds()
                                                          : scene.volume->lattice().bounds();
  if (box.empty()) return {};
  const Affine3& toVolume = scene.volume->worldToVolume();
  const bool identity = toVolume.isIdentity();
  const Affine3 toWorld = identity ? toVolume : toVolume.inverse();
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  int inFront = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 v{(corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
                 (corner & 4) ? box.hi.z : box.lo.z};
    double px = 0, py = 0;
    if (!camera.project(identity ? v : toWorld.apply(v), px, py)) continue;
    ++inFront;
    xlo = std::min(xlo, px), xhi = std::max(xhi, px), ylo = std::min(ylo, py), yhi = std::max(yhi, py);
  }
  // No corner in front: the (convex) box lies behind the eye and no ray meets it. Some but not
  // all: the box reaches behind the eye and its projection is unbounded.
  if (inFront == 0) return {};
  if (inFront < 8) return whole;
  // Pixel x's ray passes through x + 0.5; one pixel more on each side covers the rounding of the
  // projection and of the ray's own arithmetic. Clamped in double before the conversion to int.
  auto clampTo = [](double v, int n) { return int(std::clamp(v, 0.0, double(n))); };
  PixelRect r{clampTo(std::floor(xlo) - 1, width), clampTo(std::floor(ylo) - 1, height),
              clampTo(std::ceil(xhi) + 1, width), clampTo(std::ceil(yhi) + 1, height)};
  if (r.empty()) return {};
  return r;
}

}  // namespace voxsurf
