#pragma once
// A contact sheet: thumbnails of rendered frames in a grid, each labelled, under a title.
#include <string>
#include <vector>

#include "imageio/Rgb8Image.h"

namespace voxsurf {

struct Thumbnail {
  Rgb8Image picture;
  std::string label;  ///< e.g. "frame 25"
};

/// Thumbnails left to right, top to bottom, `columns` a row (>= 1), each cell the size of the
/// largest thumbnail plus a label strip.
Rgb8Image makeContactSheet(const std::vector<Thumbnail>& thumbnails, int columns, const std::string& title);

}  // namespace voxsurf
