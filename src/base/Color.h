#pragma once
// Linear RGB colour (scene-linear, not sRGB) and premultiplied RGBA.
namespace voxsurf {

struct Rgb {
  float r = 0, g = 0, b = 0;
  constexpr Rgb operator+(const Rgb& o) const { return {r + o.r, g + o.g, b + o.b}; }
  constexpr Rgb operator*(const Rgb& o) const { return {r * o.r, g * o.g, b * o.b}; }
  constexpr Rgb operator*(float s) const { return {r * s, g * s, b * s}; }
  constexpr Rgb& operator+=(const Rgb& o) {
    r += o.r;
    g += o.g;
    b += o.b;
    return *this;
  }
  constexpr bool operator==(const Rgb&) const = default;
};

/// Premultiplied colour with coverage alpha.
struct Rgba {
  float r = 0, g = 0, b = 0, a = 0;
  constexpr bool operator==(const Rgba&) const = default;
};

}  // namespace voxsurf
