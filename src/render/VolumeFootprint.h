#pragma once
// Where a frame's volume can show: the pixels whose primary ray may meet a visible volume
// sample. Outside it, a pixel's value does not depend on the step (rays are sampled only inside
// visible bricks, and nothing else a ray meets depends on the step), so the error estimate
// spends its pixels inside it (render/ErrorEstimate.h).
#include <cstdint>
#include <vector>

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

/// A union of pixel rectangles in a width x height image, exact to the pixel: a mask of
/// kCell x kCell-pixel cells, each a 16-bit mask of its pixels, so that filling a rectangle
/// costs its area / 16.
class Footprint {
 public:
  static constexpr int kCell = 4;

  Footprint() = default;             ///< empty
  Footprint(int width, int height);  ///< empty, for rectangles to be added
  static Footprint whole(int width, int height);

  /// Adds r (clipped to the image).
  void add(const PixelRect& r);

  bool empty() const { return m_area == 0; }
  /// The bounding rectangle of the rectangles added (clipped to the image).
  PixelRect bounds() const { return empty() ? PixelRect{} : m_bounds; }
  /// The number of pixels in the union.
  double area() const { return double(m_area); }
  bool contains(int x, int y) const;
  /// Whether r holds a pixel of the union.
  bool meets(const PixelRect& r) const;

 private:
  /// The bits of cell (cx, cy) that the clipped rectangle [x0, x1) x [y0, y1) covers.
  static std::uint16_t cellBits(int cx, int cy, int x0, int y0, int x1, int y1);
  int m_width = 0, m_height = 0, m_cellsX = 0, m_cellsY = 0;
  std::vector<std::uint16_t> m_cells;
  std::uint64_t m_area = 0;
  PixelRect m_bounds;
};

/// Where the visible volume can show: per box of BrickTable::visibleBoxes (the visible bricks of
/// one coarse block; without a table, each region of RenderScene::regions that is not closed,
/// or without those the lattice's box), the bounding rectangle of its projected
/// corners, one pixel wider on each side; their union, clipped to the image. The whole image
/// when some box has corners not in front of the eye (the camera inside or beside it); a box
/// wholly behind the eye adds nothing; empty when nothing in the volume is visible. Where the
/// rectangles' total area exceeds kMaxFill images, their bounding rectangle instead (a bound on
/// the cost; the footprint is then larger, never smaller).
Footprint volumeFootprint(const RenderScene& scene, const Camera& camera, int width, int height);
constexpr double kMaxFill = 16;

}  // namespace voxsurf
