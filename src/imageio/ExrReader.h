#pragma once
// Reads one view of an RGBA(+Z) OpenEXR file back into an Image: the inverse of writeExr, used by
// tests and pipeline checks. Not a general EXR importer (no tiles-as-tiles, deep or multi-part).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "base/Image.h"

namespace voxsurf {

struct ExrReadResult {
  /// RGBA of the view as stored (premultiplied; half values widened to float). Size is the data
  /// window's; its origin is dropped.
  Image image;
  bool hasDepth = false;  ///< the view has a Z channel; otherwise image.depth is all +inf
  std::string view;       ///< the view that was read; "" for a file without multiView
  std::vector<std::string>
      views;  ///< multiView attribute in file order (default view first); empty for a plain file
  std::map<std::string, std::string> stringAttributes;  ///< every string-typed header attribute
  std::map<std::string, double> numberAttributes;       ///< every int, float and double attribute
};

/// Reads view `view` of `path`; "" means the default view (or the only image of a plain file).
/// Channels R, G, B, A must exist; Z is optional. Throws InputError naming the file when it is
/// missing or unreadable, the view does not exist (listing those that do) or a channel is missing.
ExrReadResult readExr(const std::filesystem::path& path, const std::string& view = "");

}  // namespace voxsurf
