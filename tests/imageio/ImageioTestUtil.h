#pragma once
// Fixtures shared by the imageio tests: exactly known images and OpenEXR-level read-back that does
// not go through the module's own reader.
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>

#include <filesystem>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "base/Image.h"
#include "support/TestSupport.h"

namespace voxsurf::test {

/// File names in `dir` (not recursive), to check that no temporary was left behind.
inline std::set<std::string> filesIn(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.insert(entry.path().filename().string());
  return names;
}

/// Every pixel distinct so swapped rows, columns or channels show. Values are exact in float;
/// `seed` shifts them so two views differ. Depth: finite except every third pixel, which is +inf.
inline Image makeTestImage(int width, int height, float seed = 0.0f) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float i = float(y * width + x);
      image.at(x, y) =
          Rgba{seed + 0.25f + i, -0.5f * (i + 1.0f), 1e-3f * (i + 1.0f) + seed, 1.0f / (i + 2.0f)};
      image.depthAt(x, y) =
          (y * width + x) % 3 == 2 ? std::numeric_limits<float>::infinity() : 100.125f + seed + 3.0f * i;
    }
  }
  return image;
}

/// Names of all channels in the file's header.
inline std::set<std::string> channelNames(const Imf::Header& header) {
  std::set<std::string> names;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) names.insert(it.name());
  return names;
}

/// One channel of an EXR file as floats, row-major from the data window's top-left, read with
/// OpenEXR directly. Fails the test (returns empty) if the channel is missing.
inline std::vector<float> readChannel(const std::filesystem::path& path, const std::string& channel) {
  Imf::InputFile file(path.c_str());
  const Imath::Box2i dw = file.header().dataWindow();
  const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  if (file.header().channels().findChannel(channel) == nullptr) {
    ADD_FAILURE() << "no channel " << channel << " in " << path;
    return {};
  }
  std::vector<float> values(std::size_t(w) * std::size_t(h));
  Imf::FrameBuffer buffer;
  buffer.insert(channel, Imf::Slice::Make(Imf::FLOAT, values.data(), dw, sizeof(float), sizeof(float) * w));
  file.setFrameBuffer(buffer);
  file.readPixels(dw.min.y, dw.max.y);
  return values;
}

inline std::vector<float> component(const Image& image, float Rgba::*member) {
  std::vector<float> out;
  for (const Rgba& p : image.pixels) out.push_back(p.*member);
  return out;
}

}  // namespace voxsurf::test
