#include "imageio/ExrReader.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMultiView.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <algorithm>
#include <system_error>

#include "base/Error.h"

namespace voxsurf {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out.empty() ? "(none)" : out;
}

/// Index of `view` in `views` (0 for "" = default view); throws InputError if absent.
int viewIndex(const std::vector<std::string>& views, const std::string& view) {
  if (view.empty()) return 0;
  const auto it = std::find(views.begin(), views.end(), view);
  if (it == views.end()) {
    throw InputError("has no view '" + view + "'; its views are: " + joined(views));
  }
  return int(it - views.begin());
}

ExrReadResult readOpen(Imf::InputFile& file, const std::string& view) {
  const Imf::Header& header = file.header();
  ExrReadResult result;
  if (Imf::hasMultiView(header)) result.views = Imf::multiView(header);
  const int index = viewIndex(result.views, view);
  result.view = result.views.empty() ? std::string() : result.views[std::size_t(index)];
  for (auto it = header.begin(); it != header.end(); ++it) {
    if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
      result.stringAttributes.emplace(it.name(), s->value());
    else if (const auto* i = dynamic_cast<const Imf::IntAttribute*>(&it.attribute()))
      result.numberAttributes.emplace(it.name(), double(i->value()));
    else if (const auto* f = dynamic_cast<const Imf::FloatAttribute*>(&it.attribute()))
      result.numberAttributes.emplace(it.name(), double(f->value()));
    else if (const auto* d = dynamic_cast<const Imf::DoubleAttribute*>(&it.attribute()))
      result.numberAttributes.emplace(it.name(), d->value());
  }

  const auto channel = [&](const char* base) {
    return result.views.empty() ? std::string(base) : Imf::insertViewName(base, result.views, index);
  };
  for (const char* c : {"R", "G", "B", "A"}) {
    if (header.channels().findChannel(channel(c)) == nullptr)
      throw InputError("has no channel '" + channel(c) + "'");
  }
  result.hasDepth = header.channels().findChannel(channel("Z")) != nullptr;

  const Imath::Box2i dw = header.dataWindow();
  result.image = Image(dw.max.x - dw.min.x + 1, dw.max.y - dw.min.y + 1);
  Image& image = result.image;
  const std::size_t xStride = sizeof(Rgba);
  const std::size_t yStride = xStride * std::size_t(image.width);
  Imf::FrameBuffer buffer;
  Rgba* px = image.pixels.data();
  buffer.insert(channel("R"), Imf::Slice::Make(Imf::FLOAT, &px->r, dw, xStride, yStride));
  buffer.insert(channel("G"), Imf::Slice::Make(Imf::FLOAT, &px->g, dw, xStride, yStride));
  buffer.insert(channel("B"), Imf::Slice::Make(Imf::FLOAT, &px->b, dw, xStride, yStride));
  buffer.insert(channel("A"), Imf::Slice::Make(Imf::FLOAT, &px->a, dw, xStride, yStride));
  if (result.hasDepth) {
    buffer.insert(channel("Z"), Imf::Slice::Make(Imf::FLOAT, image.depth.data(), dw, sizeof(float),
                                                 sizeof(float) * std::size_t(image.width)));
  }
  file.setFrameBuffer(buffer);
  file.readPixels(dw.min.y, dw.max.y);
  return result;
}

}  // namespace

ExrReadResult readExr(const std::filesystem::path& path, const std::string& view) {
  const std::string where = "EXR file '" + path.string() + "' ";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(where + "does not exist or is not a file");
  try {
    Imf::InputFile file(path.c_str());
    return readOpen(file, view);
  } catch (const InputError& e) {
    throw InputError(where + e.what());
  } catch (const std::exception& e) {
    throw InputError(where + "cannot be read: " + e.what());
  }
}

}  // namespace voxsurf
