#include "meshio/Transform.h"

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "base/Error.h"

namespace voxsurf {
namespace {

using Matrix3 = std::array<Vec3, 3>;  // rows

Vec3 mul(const Matrix3& m, const Vec3& v) { return {dot(m[0], v), dot(m[1], v), dot(m[2], v)}; }

Matrix3 mul(const Matrix3& a, const Matrix3& b) {
  Matrix3 r;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  }
  return r;
}

/// cos and sin of an angle in degrees, exact at multiples of 90 (so a quarter turn maps axes
/// onto axes without 6e-17 residue).
std::pair<double, double> cosSinDegrees(double degrees) {
  const double turns = std::fmod(degrees, 360.0);
  if (turns == std::round(turns) && std::fmod(turns, 90.0) == 0.0) {
    switch ((int(turns) / 90 + 4) % 4) {
      case 0:
        return {1.0, 0.0};
      case 1:
        return {0.0, 1.0};
      case 2:
        return {-1.0, 0.0};
      default:
        return {0.0, -1.0};
    }
  }
  const double r = degrees * std::numbers::pi / 180.0;
  return {std::cos(r), std::sin(r)};
}

Matrix3 rotation(const Vec3& degrees) {
  const auto [cx, sx] = cosSinDegrees(degrees.x);
  const auto [cy, sy] = cosSinDegrees(degrees.y);
  const auto [cz, sz] = cosSinDegrees(degrees.z);
  const Matrix3 rx{{{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}}};
  const Matrix3 ry{{{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}}};
  const Matrix3 rz{{{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}}};
  return mul(rz, mul(ry, rx));
}

void validate(const Transform& t) {
  static constexpr const char* kAxis[3] = {"x", "y", "z"};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!std::isfinite(t.scale[i]) || t.scale[i] == 0.0) {
      throw InputError(
          std::string("transform: scale.") + kAxis[i] + " = " + std::to_string(t.scale[i]) +
          " must be finite and non-zero (a zero scale flattens the mesh and leaves its normals undefined)");
    }
  }
  if (!isFinite(t.rotateDegrees) || !isFinite(t.translate)) {
    throw InputError("transform: rotateDegrees and translate must be finite numbers");
  }
}

/// The linear parts: points use R*S, normals R*S^-1 (the inverse transpose, R orthonormal).
struct Linear {
  Matrix3 points, normals;
};

Linear linearParts(const Transform& t) {
  validate(t);
  const Matrix3 r = rotation(t.rotateDegrees);
  Linear l;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      l.points[i][j] = r[i][j] * t.scale[j];
      l.normals[i][j] = r[i][j] / t.scale[j];
    }
  }
  return l;
}

}  // namespace

Vec3 transformPoint(const Transform& t, const Vec3& p) { return mul(linearParts(t).points, p) + t.translate; }

Vec3 transformNormal(const Transform& t, const Vec3& n) { return normalize(mul(linearParts(t).normals, n)); }

void applyTransform(TriangleMesh& mesh, const Transform& t) {
  const Linear l = linearParts(t);
  for (Vec3& p : mesh.positions) p = mul(l.points, p) + t.translate;
  for (auto& corners : mesh.cornerNormals) {
    for (Vec3f& n : corners) {
      const Vec3 m = normalize(mul(l.normals, Vec3(n)));
      if (isFinite(m) && dot(m, m) > 0.5) n = Vec3f(m);  // a zero input normal stays zero
    }
  }
  const bool mirrors = ((t.scale.x < 0) != (t.scale.y < 0)) != (t.scale.z < 0);  // odd count
  if (mirrors) {
    for (auto& tri : mesh.triangles) std::swap(tri[1], tri[2]);
    for (auto& corners : mesh.cornerNormals) std::swap(corners[1], corners[2]);
  }
}

}  // namespace voxsurf
