#pragma once
// Test helpers for the volumeio tests: writing hand-made legacy VTK files byte by byte, with
// big-endian binary blocks produced independently of the reader and writer under test.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "base/Error.h"

namespace voxsurf::test {

/// A fresh directory for the running test: <VOXSURF_TEST_TMPDIR>/volumeio/<Suite>.<Test>.
inline std::filesystem::path testDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::path(VOXSURF_TEST_TMPDIR) / "volumeio" /
                                    (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path writeBytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  EXPECT_TRUE(out.good()) << file;
  return file;
}

inline std::string readBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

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

/// Expects `call` to throw InputError whose message contains every one of `parts`.
inline void expectInputError(const std::function<void()>& call, std::initializer_list<std::string> parts) {
  try {
    call();
    ADD_FAILURE() << "expected InputError containing '" << *parts.begin() << "', nothing was thrown";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const auto& p : parts)
      EXPECT_NE(msg.find(p), std::string::npos) << "missing '" << p << "' in: " << msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
  }
}

}  // namespace voxsurf::test
