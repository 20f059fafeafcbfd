#include "meshio/PlyDirectReader.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "base/FileBytes.h"
#include "base/HugePages.h"
#include "meshio/PlyHeader.h"

namespace voxsurf::detail {
namespace {

namespace fs = std::filesystem;
using ply::Type;

/// Largest polygon the direct route takes (its repeated-corner check is quadratic).
constexpr std::uint64_t kMaxCorners = 64;

template <typename T>
T load(const char* at, bool swap) {
  char b[sizeof(T)];
  std::memcpy(b, at, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

struct Layout {
  std::uint64_t vertices = 0, faces = 0;
  std::size_t vertexBytes = 0;  ///< per vertex record
  std::size_t offset[3] = {0, 0, 0};
  bool doubles = false;
  Type countType = Type::UInt8, indexType = Type::Int32;
  bool swap = false;
  std::uint64_t bodyOffset = 0;
};

/// The layout when the header is one the direct route reads, else nullopt.
std::optional<Layout> layoutOf(const ply::Header& h) {
  if (h.format == ply::Header::Format::Ascii || h.elements.size() != 2 || h.vertexElement != 0u ||
      h.faceElement != 1u)
    return std::nullopt;
  const ply::Element& vertex = h.elements[0];
  const ply::Element& face = h.elements[1];
  Layout l;
  l.vertices = vertex.count;
  l.faces = face.count;
  if (l.vertices == 0 || l.faces == 0) return std::nullopt;
  int found[3] = {0, 0, 0};
  std::optional<Type> coordType;
  for (const ply::Property& p : vertex.properties) {
    if (p.countType) return std::nullopt;
    const int axis = p.name == "x" ? 0 : p.name == "y" ? 1 : p.name == "z" ? 2 : -1;
    if (axis >= 0) {
      if (!ply::isFloat(p.type) || (coordType && *coordType != p.type)) return std::nullopt;
      coordType = p.type;
      ++found[axis];
      l.offset[axis] = l.vertexBytes;
    } else if (p.role != ply::Role::Skipped) {
      return std::nullopt;  // normals, colours, texture coordinates: OpenMesh's route
    }
    l.vertexBytes += ply::sizeOf(p.type);
  }
  if (found[0] != 1 || found[1] != 1 || found[2] != 1) return std::nullopt;
  l.doubles = *coordType == Type::Float64;
  if (face.properties.size() != 1) return std::nullopt;
  const ply::Property& indices = face.properties[0];
  if (indices.role != ply::Role::Indices || !indices.countType) return std::nullopt;
  if (*indices.countType != Type::UInt8 && *indices.countType != Type::Int32) return std::nullopt;
  if (indices.type != Type::Int32 && indices.type != Type::UInt32) return std::nullopt;
  l.countType = *indices.countType;
  l.indexType = indices.type;
  l.swap = (h.format == ply::Header::Format::BinaryBigEndian) != (std::endian::native == std::endian::big);
  l.bodyOffset = h.bodyOffset;
  return l;
}

bool readVertices(const Layout& l, const char* body, std::vector<Vec3>& positions) {
  resizeHuge(positions, std::size_t(l.vertices));
  std::atomic<bool> ok{true};
  const double floatMax = std::numeric_limits<float>::max();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, positions.size(), 16384),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      bool good = true;
                      for (std::size_t v = r.begin(); v < r.end(); ++v) {
                        const char* rec = body + v * l.vertexBytes;
                        Vec3& p = positions[v];
                        for (std::size_t a = 0; a < 3; ++a) {
                          const double c = l.doubles ? load<double>(rec + l.offset[a], l.swap)
                                                     : double(load<float>(rec + l.offset[a], l.swap));
                          // OpenMesh keeps floats; useFilePositions takes the doubles only where
                          // every one is finite in float range.
                          good = good && std::isfinite(c) && std::abs(c) <= floatMax;
                          p[a] = c;
                        }
                      }
                      if (!good) ok = false;
                    });
  return ok;
}

template <typename T, bool Swap>
T loadAs(const char* at) {
  T v;
  std::memcpy(&v, at, sizeof(T));
  if constexpr (Swap && sizeof(T) > 1) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    std::reverse(b, b + sizeof(T));
    std::memcpy(&v, b, sizeof(T));
  }
  return v;
}

/// The face records with list count type `Count` and index type `Index`: false at anything the
/// OpenMesh route must handle (a short file, < 3 or > kMaxCorners corners, an index out of range,
/// a repeated corner).
template <typename Count, typename Index, bool Swap>
bool readFacesAs(const Layout& l, const char* at, const char* end, PolygonSoup& soup) {
  constexpr std::size_t kCount = sizeof(Count), kIndex = sizeof(Index);
  const std::uint64_t faces = l.faces, vertices = l.vertices;
  soup.polygonStart.clear();
  resizeHuge(soup.polygonStart, std::size_t(faces) + 1);
  soup.polygonStart[0] = 0;
  std::vector<std::uint32_t>& corners = soup.cornerVertex;
  resizeHuge(corners, std::size_t(std::min<std::uint64_t>(faces * 3, std::uint64_t(end - at) / kIndex)));
  std::size_t used = 0;
  for (std::uint64_t f = 0; f < faces; ++f) {
    if (std::size_t(end - at) < kCount) return false;
    const std::int64_t n = std::int64_t(loadAs<Count, Swap>(at));
    at += kCount;
    if (n < 3 || std::uint64_t(n) > kMaxCorners || std::uint64_t(end - at) < std::uint64_t(n) * kIndex)
      return false;
    if (used + std::size_t(n) > corners.size()) {
      if (used + std::size_t(n) > std::numeric_limits<std::uint32_t>::max()) return false;
      corners.resize(std::max(used + std::size_t(n), corners.size() * 2));
    }
    std::uint32_t* out = corners.data() + used;
    for (std::int64_t k = 0; k < n; ++k, at += kIndex) {
      const std::int64_t index = std::int64_t(loadAs<Index, Swap>(at));
      if (index < 0 || std::uint64_t(index) >= vertices) return false;
      out[k] = std::uint32_t(index);
      for (std::int64_t j = 0; j < k; ++j)
        if (out[j] == out[k]) return false;  // OpenMesh refuses the face
    }
    used += std::size_t(n);
    soup.polygonStart[std::size_t(f) + 1] = std::uint32_t(used);
  }
  corners.resize(used);
  return true;
}

bool readFaces(const Layout& l, const char* at, const char* end, PolygonSoup& soup) {
  const auto bySwap = [&]<typename Count, typename Index>() {
    return l.swap ? readFacesAs<Count, Index, true>(l, at, end, soup)
                  : readFacesAs<Count, Index, false>(l, at, end, soup);
  };
  const auto byIndex = [&]<typename Count>() {
    return l.indexType == Type::Int32 ? bySwap.template operator()<Count, std::int32_t>()
                                      : bySwap.template operator()<Count, std::uint32_t>();
  };
  return l.countType == Type::UInt8 ? byIndex.template operator()<std::uint8_t>()
                                    : byIndex.template operator()<std::int32_t>();
}

}  // namespace

bool isClosedOrientedManifold(const PolygonSoup& soup) {
  // For each vertex v, the arcs (previous, next corner) of the faces around it. Closed,
  // oriented and manifold at v <=> following arc -> the arc whose previous is its next visits
  // every arc once and returns: each directed edge (v, next) is unique, its reverse is there,
  // and the faces make one fan.
  const std::size_t nv = soup.positions.size(), polygons = soup.polygonCount();
  std::vector<std::uint32_t> start(nv + 1, 0);
  for (const std::uint32_t v : soup.cornerVertex) ++start[v + 1];
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs;
  resizeHuge(arcs, soup.cornerVertex.size());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t p = 0; p < polygons; ++p) {
      const std::uint32_t b = soup.polygonStart[p], e = soup.polygonStart[p + 1], n = e - b;
      for (std::uint32_t c = 0; c < n; ++c) {
        const std::uint32_t v = soup.cornerVertex[b + c];
        arcs[fill[v]++] = {soup.cornerVertex[b + (c + n - 1) % n], soup.cornerVertex[b + (c + 1) % n]};
      }
    }
  }
  std::atomic<bool> ok{true};
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, nv, 8192), [&](const tbb::blocked_range<std::size_t>& r) {
        std::vector<std::pair<std::uint32_t, std::uint32_t>> sorted;
        for (std::size_t v = r.begin(); v < r.end() && ok.load(std::memory_order_relaxed); ++v) {
          const std::size_t d = start[v + 1] - start[v];
          if (d == 0) continue;  // unused vertex
          using Arc = std::pair<std::uint32_t, std::uint32_t>;
          const Arc* a = arcs.data() + start[v];
          if (d > 16) {  // high valence: sort by previous vertex, then binary search
            sorted.assign(a, a + d);
            std::sort(sorted.begin(), sorted.end());
            a = sorted.data();
          }
          // The arc whose previous vertex is `target`, or d.
          const auto find = [&](std::uint32_t target) -> std::size_t {
            if (d <= 16) {
              std::size_t k = 0;
              while (k < d && a[k].first != target) ++k;
              return k;
            }
            const Arc* it = std::lower_bound(a, a + d, Arc(target, 0));
            return it != a + d && it->first == target ? std::size_t(it - a) : d;
          };
          std::size_t steps = 0, at = 0;
          do {
            at = find(a[at].second);
            ++steps;
          } while (at != d && at != 0 && steps <= d);
          if (at != 0 || steps != d) ok = false;
        }
      });
  return ok;
}

std::optional<PolygonSoup> readPlyDirect(const fs::path& file) {
  std::optional<Layout> layout;
  try {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    TokenReader t(in);
    const std::optional<ply::Header> header = ply::parseHeader(t, file);
    if (!header) return std::nullopt;
    layout = layoutOf(*header);
  } catch (const std::exception&) {
    return std::nullopt;  // OpenMesh's route reports it
  }
  if (!layout) return std::nullopt;
  const Layout& l = *layout;
  // Read, not mapped: a mapped file truncated in place meanwhile would kill us with SIGBUS
  // (base/FileBytes.h). A file that changed since its header was parsed reads short or long
  // and fails the size checks below; OpenMesh's route then reports it.
  std::optional<FileBytes> bytes;
  try {
    bytes.emplace(file, "a .ply file");
  } catch (const std::exception&) {
    return std::nullopt;
  }
  const std::uint64_t size = bytes->bytes().size();
  if (size < l.bodyOffset) return std::nullopt;
  const std::uint64_t bodyBytes = size - l.bodyOffset;
  // The smallest body the counts need (as the pre-check's checkCounts).
  const std::uint64_t vertexBytes = l.vertices * l.vertexBytes;
  if (vertexBytes + l.faces * ply::sizeOf(l.countType) > bodyBytes) return std::nullopt;

  const char* body = bytes->bytes().data() + l.bodyOffset;
  PolygonSoup soup;
  soup.format = "PLY";
  if (!readVertices(l, body, soup.positions)) return std::nullopt;
  if (!readFaces(l, body + vertexBytes, body + bodyBytes, soup)) return std::nullopt;
  if (!isClosedOrientedManifold(soup)) return std::nullopt;
  soup.faceRecords = std::size_t(l.faces);
  return soup;
}

}  // namespace voxsurf::detail
