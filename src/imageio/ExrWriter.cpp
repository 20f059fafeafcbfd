#include "imageio/ExrWriter.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfFramesPerSecond.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfMultiView.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStdIO.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <set>
#include <utility>

#include "base/Error.h"
#include "imageio/AtomicFile.h"

namespace voxsurf {

namespace {

constexpr std::array<std::pair<std::string_view, ExrCompression>, 10> kCompressionNames{{
    {"none", ExrCompression::None},
    {"rle", ExrCompression::RLE},
    {"zips", ExrCompression::ZIPS},
    {"zip", ExrCompression::ZIP},
    {"piz", ExrCompression::PIZ},
    {"pxr24", ExrCompression::PXR24},
    {"b44", ExrCompression::B44},
    {"b44a", ExrCompression::B44A},
    {"dwaa", ExrCompression::DWAA},
    {"dwab", ExrCompression::DWAB},
}};

Imf::Compression toImf(ExrCompression c) {
  switch (c) {
    case ExrCompression::None:
      return Imf::NO_COMPRESSION;
    case ExrCompression::RLE:
      return Imf::RLE_COMPRESSION;
    case ExrCompression::ZIPS:
      return Imf::ZIPS_COMPRESSION;
    case ExrCompression::ZIP:
      return Imf::ZIP_COMPRESSION;
    case ExrCompression::PIZ:
      return Imf::PIZ_COMPRESSION;
    case ExrCompression::PXR24:
      return Imf::PXR24_COMPRESSION;
    case ExrCompression::B44:
      return Imf::B44_COMPRESSION;
    case ExrCompression::B44A:
      return Imf::B44A_COMPRESSION;
    case ExrCompression::DWAA:
      return Imf::DWAA_COMPRESSION;
    case ExrCompression::DWAB:
      return Imf::DWAB_COMPRESSION;
  }
  return Imf::ZIP_COMPRESSION;
}

/// Checks everything that does not need the file system, so a bad frame fails before any
/// temporary file exists. Returns the common image size.
std::pair<int, int> validateFrame(const ExrFrame& frame, const ExrOptions& options) {
  if (frame.views.empty()) throw RenderError("the frame has no views");
  const bool multiView = frame.views.size() > 1;
  std::set<std::string> names;
  const Image* first = frame.views.front().image;
  for (const ExrView& view : frame.views) {
    const std::string label = "view '" + view.name + "'";
    if (view.image == nullptr) throw RenderError(label + " has no image");
    const Image& image = *view.image;
    if (image.width <= 0 || image.height <= 0)
      throw RenderError(label + " is empty (" + std::to_string(image.width) + "x" +
                        std::to_string(image.height) + ")");
    const std::size_t count = std::size_t(image.width) * std::size_t(image.height);
    if (image.pixels.size() != count) throw RenderError(label + ": pixel count does not match its size");
    if (options.writeDepth && image.depth.size() != count)
      throw RenderError(label + ": depth count does not match its size");
    if (image.width != first->width || image.height != first->height)
      throw RenderError(label + " differs in size from view '" + frame.views.front().name +
                        "'; all views of a multi-view file share one size");
    if (multiView) {
      if (view.name.empty()) throw RenderError("a view of a multi-view frame has an empty name");
      if (view.name.find('.') != std::string::npos)
        throw RenderError(label + ": view names must not contain '.'");
      if (!names.insert(view.name).second) throw RenderError("view name '" + view.name + "' is used twice");
    }
  }
  return {first->width, first->height};
}

void insertFreeAttribute(Imf::Header& header, const std::string& name, const ExrAttribute& value) {
  if (name.empty()) throw RenderError("an attribute has an empty name");
  // Standard attributes the writer owns (whether or not this frame sets them) or that OpenEXR
  // gives a fixed type; a free attribute of the same name would be misread by other tools.
  static const std::set<std::string> reserved{"multiView",  "worldToCamera", "worldToNDC", "framesPerSecond",
                                              "name",       "type",          "view",       "tiles",
                                              "chunkCount", "version"};
  if (header.find(name) != header.end() || reserved.count(name) != 0)
    throw RenderError("attribute '" + name + "' clashes with one the writer sets itself");
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, int>)
          header.insert(name, Imf::IntAttribute(v));
        else if constexpr (std::is_same_v<T, float>)
          header.insert(name, Imf::FloatAttribute(v));
        else if constexpr (std::is_same_v<T, double>)
          header.insert(name, Imf::DoubleAttribute(v));
        else
          header.insert(name, Imf::StringAttribute(v));
      },
      value);
}

/// Imf::Slice takes a mutable pointer even for output; OutputFile only reads through it.
char* sliceBase(const float* p) { return const_cast<char*>(reinterpret_cast<const char*>(p)); }

Imf::Header makeHeader(const ExrFrame& frame, const ExrOptions& options, int width, int height) {
  Imf::Header header(width, height);
  header.compression() = toImf(options.compression);

  const Imf::PixelType colorType = options.pixelType == ExrPixelType::Half ? Imf::HALF : Imf::FLOAT;
  Imf::StringVector viewNames;
  if (frame.views.size() > 1) {
    for (const ExrView& view : frame.views) viewNames.push_back(view.name);
    Imf::addMultiView(header, viewNames);
  }
  for (std::size_t v = 0; v < frame.views.size(); ++v) {
    const auto channel = [&](const char* base) {
      return viewNames.empty() ? std::string(base) : Imf::insertViewName(base, viewNames, int(v));
    };
    for (const char* c : {"R", "G", "B", "A"}) header.channels().insert(channel(c), Imf::Channel(colorType));
    if (options.writeDepth) header.channels().insert(channel("Z"), Imf::Channel(Imf::FLOAT));
  }

  if (frame.worldToCamera) Imf::addWorldToCamera(header, *frame.worldToCamera);
  if (frame.worldToNDC) Imf::addWorldToNDC(header, *frame.worldToNDC);
  if (!viewNames.empty()) {
    for (const ExrView& view : frame.views) {
      if (view.worldToCamera)
        header.insert(view.name + ".worldToCamera", Imf::M44fAttribute(*view.worldToCamera));
      if (view.worldToNDC) header.insert(view.name + ".worldToNDC", Imf::M44fAttribute(*view.worldToNDC));
    }
  }
  if (frame.framesPerSecond) {
    if (frame.framesPerSecond->denominator == 0) throw RenderError("framesPerSecond has denominator 0");
    Imf::addFramesPerSecond(
        header, Imf::Rational(frame.framesPerSecond->numerator, frame.framesPerSecond->denominator));
  }
  for (const auto& [name, value] : frame.attributes) insertFreeAttribute(header, name, value);
  return header;
}

/// Pixel data in the types the file stores: OutputFile does not convert between frame-buffer
/// and file pixel types. Float slices point straight into the Images (Rgba is four packed
/// floats); for Half, `halves` owns interleaved RGBA copies, converted with Imath's
/// round-to-nearest (|v| >= 65520 becomes +-inf, NaN stays NaN).
struct PixelData {
  Imf::FrameBuffer buffer;
  std::vector<std::vector<Imath::half>> halves;
};

void makeFrameBuffer(const ExrFrame& frame, const Imf::Header& header, const ExrOptions& options,
                     PixelData& data) {
  const Imf::StringVector viewNames =
      Imf::hasMultiView(header) ? Imf::multiView(header) : Imf::StringVector{};
  const bool half = options.pixelType == ExrPixelType::Half;
  for (std::size_t v = 0; v < frame.views.size(); ++v) {
    const Image& image = *frame.views[v].image;
    const auto channel = [&](const char* base) {
      return viewNames.empty() ? std::string(base) : Imf::insertViewName(base, viewNames, int(v));
    };
    const std::size_t width = std::size_t(image.width);
    const std::array<const char*, 4> rgba{"R", "G", "B", "A"};
    if (half) {
      std::vector<Imath::half>& h = data.halves.emplace_back(image.pixels.size() * 4);
      for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        const Rgba& p = image.pixels[i];
        h[4 * i + 0] = Imath::half(p.r);
        h[4 * i + 1] = Imath::half(p.g);
        h[4 * i + 2] = Imath::half(p.b);
        h[4 * i + 3] = Imath::half(p.a);
      }
      const std::size_t xStride = 4 * sizeof(Imath::half);
      for (std::size_t c = 0; c < 4; ++c) {
        data.buffer.insert(channel(rgba[c]), Imf::Slice(Imf::HALF, reinterpret_cast<char*>(h.data() + c),
                                                        xStride, xStride * width));
      }
    } else {
      const Rgba* px = image.pixels.data();
      const std::array<const float*, 4> bases{&px->r, &px->g, &px->b, &px->a};
      for (std::size_t c = 0; c < 4; ++c) {
        data.buffer.insert(channel(rgba[c]),
                           Imf::Slice(Imf::FLOAT, sliceBase(bases[c]), sizeof(Rgba), sizeof(Rgba) * width));
      }
    }
    if (options.writeDepth) {
      data.buffer.insert(channel("Z"), Imf::Slice(Imf::FLOAT, sliceBase(image.depth.data()), sizeof(float),
                                                  sizeof(float) * width));
    }
  }
}

void writeExrStream(const std::filesystem::path& file, const Imf::Header& header,
                    const Imf::FrameBuffer& buffer, int height) {
  std::ofstream os(file, std::ios::binary | std::ios::trunc);
  if (!os) throw RenderError("cannot create '" + file.string() + "'");
  {
    Imf::StdOFStream stream(os, file.c_str());
    Imf::OutputFile out(stream, header);
    out.setFrameBuffer(buffer);
    out.writePixels(height);
  }  // ~OutputFile writes the line offset table and swallows errors; the stream state keeps them.
  os.close();
  if (!os) throw RenderError("I/O error writing '" + file.string() + "'");
}

}  // namespace

ExrCompression parseCompression(std::string_view name) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const auto& [n, c] : kCompressionNames)
    if (n == lower) return c;
  std::string valid;
  for (const auto& [n, c] : kCompressionNames) valid += (valid.empty() ? "" : ", ") + std::string(n);
  throw InputError("unknown EXR compression '" + std::string(name) + "'; valid names are: " + valid);
}

std::string_view compressionName(ExrCompression c) {
  for (const auto& [n, value] : kCompressionNames)
    if (value == c) return n;
  return "zip";
}

FrameRate FrameRate::fromDouble(double fps) {
  const Imf::Rational r = Imf::guessExactFps(fps);
  return {r.n, r.d};
}

void writeExr(const std::filesystem::path& path, const ExrFrame& frame, const ExrOptions& options) {
  Imf::Header header;
  PixelData data;
  int height = 0;
  try {
    const auto [w, h] = validateFrame(frame, options);
    height = h;
    header = makeHeader(frame, options, w, h);
    makeFrameBuffer(frame, header, options, data);
  } catch (const std::exception& e) {
    throw RenderError("cannot write '" + path.string() + "': " + e.what());
  }
  detail::writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
    writeExrStream(temporary, header, data.buffer, height);
  });
}

void writeExr(const std::filesystem::path& path, const Image& image, const ExrOptions& options) {
  writeExr(path, ExrFrame{{ExrView{"", &image}}, {}, {}, {}, {}}, options);
}

}  // namespace voxsurf
