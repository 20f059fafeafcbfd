#include "imageio/ContactSheet.h"

#include <algorithm>

#include "base/Error.h"
#include "imageio/CairoCanvas.h"

namespace voxsurf {

Rgb8Image makeContactSheet(const std::vector<Thumbnail>& thumbnails, int columns, const std::string& title) {
  if (thumbnails.empty()) throw RenderError("contact sheet: no thumbnails");
  columns = std::clamp(columns, 1, int(thumbnails.size()));
  int cellW = 0, cellH = 0;
  for (const Thumbnail& t : thumbnails) {
    cellW = std::max(cellW, t.picture.width);
    cellH = std::max(cellH, t.picture.height);
  }
  const int gap = 6, label = 16, titleHeight = 28;
  const int rows = (int(thumbnails.size()) + columns - 1) / columns;
  const int width = std::max(gap + columns * (cellW + gap), 240);
  Rgb8Image sheet(width, titleHeight + rows * (cellH + label + gap) + gap, {32, 32, 36});
  for (std::size_t i = 0; i < thumbnails.size(); ++i) {
    const Rgb8Image& p = thumbnails[i].picture;
    const int x0 = gap + int(i % std::size_t(columns)) * (cellW + gap);
    const int y0 = titleHeight + int(i / std::size_t(columns)) * (cellH + label + gap) + label;
    for (int y = 0; y < p.height; ++y)
      std::copy_n(p.rgb.begin() + std::ptrdiff_t(std::size_t(y) * std::size_t(p.width) * 3),
                  std::size_t(p.width) * 3,
                  sheet.rgb.begin() +
                      std::ptrdiff_t((std::size_t(y0 + y) * std::size_t(width) + std::size_t(x0)) * 3));
  }
  detail::drawWithCairo(sheet, [&](cairo_t* cr) {
    detail::setColor(cr, {1, 1, 1});
    detail::drawText(cr, title, gap, 19, 14);
    detail::setColor(cr, {0.85, 0.85, 0.85});
    for (std::size_t i = 0; i < thumbnails.size(); ++i) {
      const int x0 = gap + int(i % std::size_t(columns)) * (cellW + gap);
      const int y0 = titleHeight + int(i / std::size_t(columns)) * (cellH + label + gap);
      detail::drawText(cr, thumbnails[i].label, x0 + 1, y0 + label - 4, 11);
    }
  });
  return sheet;
}

}  // namespace voxsurf
