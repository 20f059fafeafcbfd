#pragma once
// Test helpers for the volumeio tests: writing hand-made legacy VTK files byte by byte, with
// big-endian binary blocks produced independently of the reader and writer under test, and an
// analytic field on a non-uniform grid for round trips of every format.
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "field/ScalarField.h"
#include "support/TestSupport.h"

namespace voxsurf::test {

/// Big-endian bytes of `v`, assembled from its bit pattern with shifts (no byteswap helpers).
template <class T>
std::string bigEndian(T v) {
  static_assert(sizeof(T) <= 8);
  std::uint64_t bits = 0;
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &v, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    const std::size_t significance = std::endian::native == std::endian::little ? i : sizeof(T) - 1 - i;
    bits |= std::uint64_t(raw[i]) << (8 * significance);
  }
  std::string out(sizeof(T), '\0');
  for (std::size_t i = 0; i < sizeof(T); ++i) out[i] = char((bits >> (8 * (sizeof(T) - 1 - i))) & 0xff);
  return out;
}

/// Builds a legacy VTK file: keyword lines plus data blocks in ASCII or big-endian BINARY.
struct VtkBuilder {
  explicit VtkBuilder(bool binaryEncoding = false) : binary(binaryEncoding) {}

  bool binary;
  std::string text;

  VtkBuilder& line(const std::string& s) {
    text += s + "\n";
    return *this;
  }
  template <class T>
  VtkBuilder& values(const std::vector<T>& v) {
    if (binary) {
      for (const T x : v) text += bigEndian(x);
      text += "\n";
    } else {
      char buf[64];
      for (std::size_t i = 0; i < v.size(); ++i) {
        const auto r = std::to_chars(buf, buf + sizeof buf, v[i]);
        text.append(buf, r.ptr);
        text += (i % 7 == 6 || i + 1 == v.size()) ? "\n" : " ";
      }
    }
    return *this;
  }
  VtkBuilder& header(const char* title = "test file") {
    line("# vtk DataFile Version 3.0").line(title).line(binary ? "BINARY" : "ASCII");
    return line("DATASET RECTILINEAR_GRID");
  }
};

template <class T>
std::vector<T> sequence(std::size_t n, T start, T step) {
  std::vector<T> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = T(start + T(i) * step);
  return v;
}

/// Expects `read` to throw InputError starting with "<file>: " and containing every one of `parts`.
inline void expectFileError(const std::filesystem::path& file, const std::function<void()>& read,
                            std::vector<std::string> parts) {
  parts.insert(parts.begin(), file.string());
  const std::string msg = expectInputError(read, parts);
  if (!msg.empty()) {
    EXPECT_EQ(msg.rfind(file.string() + ": ", 0), 0u) << "message must start with the path: " << msg;
  }
}

// --- Analytic field on a non-uniform grid ---------------------------------------------------

inline std::vector<double> axisX(int n) {
  std::vector<double> c;
  for (int i = 0; i < n; ++i) c.push_back(0.1 * i + 0.07 * i * i);
  return c;
}
inline std::vector<double> axisY(int n) {
  std::vector<double> c;
  for (int j = 0; j < n; ++j) c.push_back(-2.0 + 0.5 * j + 0.01 * j * j * j);
  return c;
}
inline std::vector<double> axisZ(int n) {
  std::vector<double> c;
  for (int k = 0; k < n; ++k) c.push_back(std::exp(0.3 * k));
  return c;
}
inline float analytic(double x, double y, double z) { return float(std::sin(x) * std::cos(y) + 0.5 * z); }

inline ScalarField analyticField(int nx, int ny, int nz) {
  const auto x = axisX(nx), y = axisY(ny), z = axisZ(nz);
  std::vector<float> v;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) v.push_back(analytic(x[i], y[j], z[k]));
  return ScalarField(Lattice(x, y, z), v, "analytic");
}

/// `f` is analyticField(nx, ny, nz) bit for bit.
inline void expectAnalytic(const ScalarField& f, int nx, int ny, int nz) {
  const auto x = axisX(nx), y = axisY(ny), z = axisZ(nz);
  ASSERT_EQ(f.lattice().nodeCount(0), nx);
  ASSERT_EQ(f.lattice().nodeCount(1), ny);
  ASSERT_EQ(f.lattice().nodeCount(2), nz);
  EXPECT_EQ(f.lattice().coords(0), x);  // exact: doubles must survive bit for bit
  EXPECT_EQ(f.lattice().coords(1), y);
  EXPECT_EQ(f.lattice().coords(2), z);
  int bad = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) bad += f.value(i, j, k) != analytic(x[i], y[j], z[k]);
  EXPECT_EQ(bad, 0);
}

}  // namespace voxsurf::test
