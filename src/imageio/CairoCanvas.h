#pragma once
// Cairo over an Rgb8Image, for imageio's drawings (PreviewOverlay, PathPlot, ContactSheet).
// Internal to imageio: no Cairo type leaves the module. Text uses Cairo's toy font API with the
// fontconfig "sans-serif" face (DejaVu Sans on Debian, fonts-dejavu-core).
#include <cairo.h>

#include <array>
#include <functional>
#include <string>

#include "imageio/Rgb8Image.h"

namespace voxsurf::detail {

/// Copies `image` into a Cairo surface, runs `draw`, copies the result back. Throws RenderError
/// when Cairo reports an error.
void drawWithCairo(Rgb8Image& image, const std::function<void(cairo_t*)>& draw);

void setColor(cairo_t* cr, std::array<double, 3> srgb, double alpha = 1.0);
/// Text with its left baseline at (x, y); `anchor` 0 left, 0.5 centred, 1 right-aligned.
void drawText(cairo_t* cr, const std::string& text, double x, double y, double sizePx, double anchor = 0);
double textWidth(cairo_t* cr, const std::string& text, double sizePx);
/// A filled translucent dark box, the backdrop of labels over an image.
void drawBackdrop(cairo_t* cr, double x, double y, double w, double h);

}  // namespace voxsurf::detail
