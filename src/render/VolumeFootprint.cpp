#include "render/VolumeFootprint.h"

#include <algorithm>
#include <cmath>

#include "render/RegionTable.h"

namespace voxsurf {

Footprint::Footprint(int width, int height)
    : m_width(std::max(0, width)),
      m_height(std::max(0, height)),
      m_cellsX((m_width + kCell - 1) / kCell),
      m_cellsY((m_height + kCell - 1) / kCell),
      m_cells(std::size_t(m_cellsX) * std::size_t(m_cellsY), 0),
      m_bounds{m_width, m_height, 0, 0} {}

Footprint Footprint::whole(int width, int height) {
  Footprint f(width, height);
  f.add({0, 0, width, height});
  return f;
}

std::uint16_t Footprint::cellBits(int cx, int cy, int x0, int y0, int x1, int y1) {
  const int xs = std::max(x0, cx * kCell) - cx * kCell, xe = std::min(x1, cx * kCell + kCell) - cx * kCell;
  const int ys = std::max(y0, cy * kCell) - cy * kCell, ye = std::min(y1, cy * kCell + kCell) - cy * kCell;
  if (xs >= xe || ys >= ye) return 0;
  const unsigned row = ((1u << unsigned(xe - xs)) - 1u) << unsigned(xs);  // bit x of a row
  unsigned bits = 0;
  for (int y = ys; y < ye; ++y) bits |= row << unsigned(kCell * y);
  return std::uint16_t(bits);
}

void Footprint::add(const PixelRect& r) {
  const int x0 = std::max(r.x0, 0), y0 = std::max(r.y0, 0), x1 = std::min(r.x1, m_width),
            y1 = std::min(r.y1, m_height);
  if (x0 >= x1 || y0 >= y1) return;
  for (int cy = y0 / kCell; cy <= (y1 - 1) / kCell; ++cy)
    for (int cx = x0 / kCell; cx <= (x1 - 1) / kCell; ++cx) {
      std::uint16_t& c = m_cells[std::size_t(cy) * std::size_t(m_cellsX) + std::size_t(cx)];
      const std::uint16_t more = std::uint16_t(cellBits(cx, cy, x0, y0, x1, y1) & ~c);
      m_area += std::uint64_t(__builtin_popcount(more));
      c = std::uint16_t(c | more);
    }
  m_bounds = {std::min(m_bounds.x0, x0), std::min(m_bounds.y0, y0), std::max(m_bounds.x1, x1),
              std::max(m_bounds.y1, y1)};
}

bool Footprint::contains(int x, int y) const {
  if (x < 0 || y < 0 || x >= m_width || y >= m_height) return false;
  const std::uint16_t c = m_cells[std::size_t(y / kCell) * std::size_t(m_cellsX) + std::size_t(x / kCell)];
  return (c >> unsigned(kCell * (y % kCell) + x % kCell)) & 1u;
}

bool Footprint::meets(const PixelRect& r) const {
  const int x0 = std::max(r.x0, 0), y0 = std::max(r.y0, 0), x1 = std::min(r.x1, m_width),
            y1 = std::min(r.y1, m_height);
  if (x0 >= x1 || y0 >= y1 || empty()) return false;
  for (int cy = y0 / kCell; cy <= (y1 - 1) / kCell; ++cy)
    for (int cx = x0 / kCell; cx <= (x1 - 1) / kCell; ++cx)
      if (m_cells[std::size_t(cy) * std::size_t(m_cellsX) + std::size_t(cx)] &
          cellBits(cx, cy, x0, y0, x1, y1))
        return true;
  return false;
}

Footprint volumeFootprint(const RenderScene& scene, const Camera& camera, int width, int height) {
  if (!scene.volume) return {};
  const Lattice& L = scene.volume->lattice();
  std::vector<Box3> latticeBoxes;
  if (!(scene.bricks && !scene.bricks->empty())) {
    if (scene.regions && scene.regions->closedCount() > 0) {
      // Without a brick table: the regions that are not closed (RegionTable.h). No sample in a
      // closed region adds anything, so the open ones hold every visible sample: a few blobs
      // in a huge box are a few patches, not the whole box (whose stride put no subset pixel
      // on them: an estimated RMSE 4 400 times below the truth).
      const RegionTable& t = *scene.regions;
      const int K = RegionTable::kSize;
      for (int z = 0; z < t.count(2); ++z)
        for (int y = 0; y < t.count(1); ++y)
          for (int x = 0; x < t.count(0); ++x) {
            if (t.closed(t.id({x, y, z}))) continue;
            const int r[3] = {x, y, z};
            Vec3 lo, hi;
            for (int a = 0; a < 3; ++a) {
              lo[std::size_t(a)] = L.coord(a, r[a] * K);
              hi[std::size_t(a)] = L.coord(a, std::min((r[a] + 1) * K, L.cellCount(a)));
            }
            Box3 box;
            box.extend(lo);
            box.extend(hi);
            latticeBoxes.push_back(box);
          }
    } else {
      latticeBoxes.push_back(L.bounds());
    }
  }
  const std::vector<Box3>& boxes =
      scene.bricks && !scene.bricks->empty() ? scene.bricks->visibleBoxes() : latticeBoxes;
  const Affine3& toVolume = scene.volume->worldToVolume();
  const bool identity = toVolume.isIdentity();
  const Affine3 toWorld = identity ? toVolume : toVolume.inverse();
  // Pixel x's ray passes through x + 0.5; one pixel more on each side covers the rounding of the
  // projection and of the ray's own arithmetic. Clamped in double before the conversion to int.
  auto clampTo = [](double v, int n) { return int(std::clamp(v, 0.0, double(n))); };
  std::vector<PixelRect> rects;
  rects.reserve(boxes.size());
  double fill = 0;
  for (const Box3& box : boxes) {
    if (box.empty()) continue;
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
    // No corner in front: the (convex) box lies behind the eye and no ray meets it. Some but
    // not all: the box reaches behind the eye and its projection is unbounded.
    if (inFront == 0) continue;
    if (inFront < 8) return Footprint::whole(width, height);
    const PixelRect r{clampTo(std::floor(xlo) - 1, width), clampTo(std::floor(ylo) - 1, height),
                      clampTo(std::ceil(xhi) + 1, width), clampTo(std::ceil(yhi) + 1, height)};
    if (r.empty()) continue;
    rects.push_back(r);
    fill += r.area();
  }
  Footprint f(width, height);
  if (fill > kMaxFill * double(width) * double(height)) {
    PixelRect b{width, height, 0, 0};
    for (const PixelRect& r : rects)
      b.x0 = std::min(b.x0, r.x0), b.y0 = std::min(b.y0, r.y0), b.x1 = std::max(b.x1, r.x1),
      b.y1 = std::max(b.y1, r.y1);
    f.add(b);
    return f;
  }
  for (const PixelRect& r : rects) f.add(r);
  return f;
}

}  // namespace voxsurf
