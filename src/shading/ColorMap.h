#pragma once
// Named scientific colour maps, carried over from their published tables (docs/colormaps.md):
// matplotlib's 256-entry viridis, magma, inferno, plasma and cividis (van der Walt & Smith;
// cividis by Nuñez, Anderton & Renslow), Google's 256-entry turbo (Mikhailov 2019), Moreland's
// diverging cool-warm (2009) and the blue-cyan-green-yellow-red rainbow of the paper's figure 8.
//
// The tables hold sRGB-encoded components in [0, 1], as published. at() interpolates linearly
// between entries in that encoding (the published look) and returns scene-linear RGB, which is
// what transfer functions and materials hold, so an sRGB preview shows the published colours.
#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "base/Color.h"

namespace voxsurf {

class ColorMap {
 public:
  ColorMap(std::string_view name, std::span<const std::array<float, 3>> srgbTable)
      : m_name(name), m_table(srgbTable) {}

  std::string_view name() const { return m_name; }
  /// The published entries, sRGB-encoded.
  std::span<const std::array<float, 3>> table() const { return m_table; }
  /// Scene-linear colour at u in [0, 1] (clamped; NaN gives the first entry).
  Rgb at(double u) const;
  /// sRGB-encoded colour at u, interpolated in the encoding (what at() linearises).
  std::array<float, 3> srgbAt(double u) const;

 private:
  std::string_view m_name;
  std::span<const std::array<float, 3>> m_table;
};

/// The colour map called `name`, or nullptr.
const ColorMap* findColorMap(std::string_view name);
/// Every name findColorMap knows, in documentation order.
std::vector<std::string> colorMapNames();

/// IEC 61966-2-1 sRGB decoding of one component in [0, 1].
float srgbToLinear(float encoded);

namespace detail::colormaps {
// The tables, one translation unit per source (ColorMapsMatplotlib.cpp, ColorMapTurbo.cpp,
// ColorMapsDiverging.cpp).
extern const std::array<std::array<float, 3>, 256> viridis, magma, inferno, plasma, cividis, turbo;
extern const std::array<std::array<float, 3>, 33> coolWarm;
extern const std::array<std::array<float, 3>, 5> rainbow;
}  // namespace detail::colormaps

}  // namespace voxsurf
