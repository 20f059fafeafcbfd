#include "meshio/FilePositions.h"

#include <array>
#include <bit>
#include <charconv>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>

#include "meshio/PlyHeader.h"
#include "meshio/TextTokens.h"

namespace voxsurf::detail {

namespace {

namespace fs = std::filesystem;

std::optional<double> toDouble(std::string_view token) {
  double v = 0;
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
  if (r.ec != std::errc{} || r.ptr != token.data() + token.size()) return std::nullopt;
  return v;
}

/// The first three tokens of the current line of `t` as doubles.
std::optional<Vec3> threeOnLine(TokenReader& t) {
  Vec3 p;
  for (std::size_t k = 0; k < 3; ++k) {
    std::string_view token;
    if (!t.nextOnLine(token)) return std::nullopt;
    const auto v = toDouble(token);
    if (!v) return std::nullopt;
    p[k] = *v;
  }
  return p;
}

/// OBJ: every `v` line, in order (the pre-check refused those OpenMesh would skip).
std::optional<std::vector<Vec3>> objPositions(std::istream& in) {
  std::vector<Vec3> out;
  TokenReader t(in);
  for (std::string_view token; t.next(token);) {
    if (token == "v") {
      const auto p = threeOnLine(t);
      if (!p) return std::nullopt;
      out.push_back(*p);
    }
    t.skipRestOfLine();
  }
  return out;
}

/// OFF (and COFF, NOFF, CNOFF, STOFF ...): the first line's keyword, the counts, then one
/// vertex per line whose first three values are x y z. 4OFF, nOFF and BINARY: nullopt.
std::optional<std::vector<Vec3>> offPositions(std::istream& in) {
  TokenReader t(in);
  std::string_view token;
  if (!t.next(token)) return std::nullopt;
  const std::string keyword(token);
  if (keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0 ||
      keyword.find_first_of("4n") != std::string::npos)
    return std::nullopt;
  // The counts nV nF nE follow, on the keyword's line or after it (and '#' comment lines).
  long long counts[3] = {0, 0, 0};
  int k = 0;
  bool sameLine = true;
  while (k < 3) {
    if (!(sameLine ? t.nextOnLine(token) : t.next(token))) {
      if (sameLine) {
        sameLine = false;
        t.skipRestOfLine();
        continue;
      }
      return std::nullopt;
    }
    if (token == "BINARY") return std::nullopt;
    if (token.front() == '#') {
      t.skipRestOfLine();
      sameLine = false;
      continue;
    }
    const auto v = parseIntegerToken(token);
    if (!v) return std::nullopt;
    counts[k++] = *v;
    if (k == 2 && !t.lineHasMore()) break;  // nE may be missing
  }
  t.skipRestOfLine();
  std::vector<Vec3> out;
  while (static_cast<long long>(out.size()) < counts[0]) {
    if (!t.next(token)) return std::nullopt;
    if (token.front() == '#') {
      t.skipRestOfLine();
      continue;
    }
    const auto x = toDouble(token);
    std::string_view ty, tz;
    if (!x || !t.nextOnLine(ty) || !t.nextOnLine(tz)) return std::nullopt;
    const auto y = toDouble(ty), z = toDouble(tz);
    if (!y || !z) return std::nullopt;
    out.push_back({*x, *y, *z});
    t.skipRestOfLine();
  }
  return out;
}

/// ASCII STL: the vertices merged as OpenMesh's STL reader merges them (equal float triples
/// are one vertex, numbered in order of first appearance), each at its first double position.
std::optional<std::vector<Vec3>> stlPositions(std::istream& in) {
  TokenReader t(in);
  std::string_view token;
  if (!t.next(token) || token != "solid") return std::nullopt;
  std::map<std::array<float, 3>, std::size_t> seen;
  std::vector<Vec3> out;
  while (t.next(token)) {
    if (token == "vertex") {
      const auto p = threeOnLine(t);
      if (!p) return std::nullopt;
      const std::array<float, 3> key{float((*p)[0]), float((*p)[1]), float((*p)[2])};
      if (seen.emplace(key, out.size()).second) out.push_back(*p);
    }
    t.skipRestOfLine();
  }
  return out;
}

template <typename T>
double readBinary(const char* at, bool swap) {
  char b[sizeof(T)];
  std::memcpy(b, at, sizeof(T));
  if (swap)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  T v;
  std::memcpy(&v, b, sizeof(T));
  return double(v);
}

double readBinary(ply::Type type, const char* at, bool swap) {
  switch (type) {
    case ply::Type::Int8:
      return readBinary<std::int8_t>(at, swap);
    case ply::Type::UInt8:
      return readBinary<std::uint8_t>(at, swap);
    case ply::Type::Int16:
      return readBinary<std::int16_t>(at, swap);
    case ply::Type::UInt16:
      return readBinary<std::uint16_t>(at, swap);
    case ply::Type::Int32:
      return readBinary<std::int32_t>(at, swap);
    case ply::Type::UInt32:
      return readBinary<std::uint32_t>(at, swap);
    case ply::Type::Float32:
      return readBinary<float>(at, swap);
    case ply::Type::Float64:
      return readBinary<double>(at, swap);
  }
  return 0;
}

/// PLY with the vertex element first and only scalar vertex properties: x y z of each vertex,
/// ASCII or binary. Float32 coordinates in binary carry no more than OpenMesh keeps: nullopt.
std::optional<std::vector<Vec3>> plyPositions(std::istream& in, const fs::path& file) {
  TokenReader t(in);
  const std::optional<ply::Header> header = ply::parseHeader(t, file);
  if (!header || !header->vertexElement || *header->vertexElement != 0) return std::nullopt;
  const ply::Element& vertex = header->elements[0];
  int column[3] = {-1, -1, -1};
  std::size_t offset[3] = {0, 0, 0}, recordBytes = 0;
  for (std::size_t i = 0; i < vertex.properties.size(); ++i) {
    const ply::Property& p = vertex.properties[i];
    if (p.countType) return std::nullopt;
    for (int a = 0; a < 3; ++a)
      if (p.name == std::string(1, char('x' + a))) {
        column[a] = int(i);
        offset[a] = recordBytes;
      }
    recordBytes += ply::sizeOf(p.type);
  }
  if (column[0] < 0 || column[1] < 0 || column[2] < 0) return std::nullopt;
  std::vector<Vec3> out;
  out.reserve(std::size_t(std::min<std::uint64_t>(vertex.count, 1u << 20)));
  if (header->format == ply::Header::Format::Ascii) {
    for (std::uint64_t v = 0; v < vertex.count; ++v) {
      Vec3 p;
      for (int i = 0; i < int(vertex.properties.size()); ++i) {
        std::string_view token;
        if (!t.next(token)) return std::nullopt;
        for (int a = 0; a < 3; ++a)
          if (column[a] == i) {
            const auto d = toDouble(token);
            if (!d) return std::nullopt;
            p[std::size_t(a)] = *d;
          }
      }
      out.push_back(p);
    }
    return out;
  }
  if (vertex.properties[std::size_t(column[0])].type != ply::Type::Float64) return std::nullopt;
  const bool swap =
      (header->format == ply::Header::Format::BinaryBigEndian) != (std::endian::native == std::endian::big);
  in.clear();
  in.seekg(std::streamoff(header->bodyOffset));
  std::vector<char> record(recordBytes);
  for (std::uint64_t v = 0; v < vertex.count; ++v) {
    if (!in.read(record.data(), std::streamsize(recordBytes))) return std::nullopt;
    Vec3 p;
    for (int a = 0; a < 3; ++a)
      p[std::size_t(a)] =
          readBinary(vertex.properties[std::size_t(column[a])].type, record.data() + offset[a], swap);
    out.push_back(p);
  }
  return out;
}

}  // namespace

std::optional<std::vector<Vec3>> readFilePositions(const fs::path& file, const std::string& format) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  if (format == "OBJ") return objPositions(in);
  if (format == "OFF") return offPositions(in);
  if (format == "STL") return stlPositions(in);
  if (format == "PLY") return plyPositions(in, file);
  return std::nullopt;
}

}  // namespace voxsurf::detail
