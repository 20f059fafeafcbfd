#include "shading/ColorMap.h"

#include <algorithm>
#include <cmath>

namespace voxsurf {

float srgbToLinear(float encoded) {
  const double c = std::clamp(double(encoded), 0.0, 1.0);
  return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

std::array<float, 3> ColorMap::srgbAt(double u) const {
  const double last = double(m_table.size() - 1);
  const double x = std::isnan(u) ? 0.0 : std::clamp(u, 0.0, 1.0) * last;
  const std::size_t i = std::min(std::size_t(x), m_table.size() - 2);
  const float f = float(x - double(i));
  std::array<float, 3> c{};
  for (std::size_t k = 0; k < 3; ++k) c[k] = m_table[i][k] * (1 - f) + m_table[i + 1][k] * f;
  return c;
}

Rgb ColorMap::at(double u) const {
  const std::array<float, 3> c = srgbAt(u);
  return {srgbToLinear(c[0]), srgbToLinear(c[1]), srgbToLinear(c[2])};
}

namespace {
const std::array<ColorMap, 8>& allMaps() {
  namespace d = detail::colormaps;
  static const std::array<ColorMap, 8> maps{
      ColorMap("viridis", d::viridis),    ColorMap("magma", d::magma),     ColorMap("inferno", d::inferno),
      ColorMap("plasma", d::plasma),      ColorMap("cividis", d::cividis), ColorMap("turbo", d::turbo),
      ColorMap("cool_warm", d::coolWarm), ColorMap("rainbow", d::rainbow)};
  return maps;
}
}  // namespace

const ColorMap* findColorMap(std::string_view name) {
  for (const ColorMap& m : allMaps())
    if (m.name() == name) return &m;
  return nullptr;
}

std::vector<std::string> colorMapNames() {
  std::vector<std::string> names;
  for (const ColorMap& m : allMaps()) names.emplace_back(m.name());
  return names;
}

}  // namespace voxsurf
