#include "meshio/MeshLoader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <numbers>
#include <span>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "base/Error.h"
#include "base/HugePages.h"
#include "meshio/PolygonMeshReader.h"
#include "meshio/Triangulate.h"

namespace voxsurf {
namespace {

namespace fs = std::filesystem;

std::string quoted(const fs::path& file) { return "mesh file '" + file.string() + "'"; }

float srgbToLinear(float encoded) {
  const double c = encoded;
  return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

/// Triangles of all polygons, as corner indices into soup.cornerVertex.
struct Triangulation {
  std::vector<Vec3> polygonNormal;  ///< unit Newell normal; zero for a dropped polygon
  std::vector<double> polygonArea;  ///< 0 for a dropped polygon
  std::vector<std::uint32_t> trianglePolygon;
  std::vector<std::array<std::uint32_t, 3>> triangleCorners;
};

/// Polygons per parallel task of the loader's per-polygon loops.
constexpr std::size_t kPolygonBlock = 16384;

Triangulation triangulateAll(const detail::PolygonSoup& soup, MeshLoadInfo& info) {
  Triangulation out;
  const std::size_t polygons = soup.polygonCount();
  resizeHuge(out.polygonNormal, polygons);
  resizeHuge(out.polygonArea, polygons);
  // Fixed blocks of polygons in parallel, each with its own triangles and counts, joined in
  // block order: the same triangles in the same order as one pass over the polygons.
  struct Block {
    std::vector<std::uint32_t> trianglePolygon;
    std::vector<std::array<std::uint32_t, 3>> triangleCorners;
    std::size_t nonFinite = 0, zeroArea = 0, degenerate = 0;
  };
  const std::size_t blocks = (polygons + kPolygonBlock - 1) / kPolygonBlock;
  std::vector<Block> parts(blocks);
  tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
    Block& part = parts[b];
    const std::size_t end = std::min(polygons, (b + 1) * kPolygonBlock);
    part.trianglePolygon.reserve(end - b * kPolygonBlock);
    part.triangleCorners.reserve(end - b * kPolygonBlock);
    std::vector<Vec3> points;
    for (std::size_t p = b * kPolygonBlock; p < end; ++p) {
      const std::uint32_t first = soup.polygonStart[p], last = soup.polygonStart[p + 1];
      points.clear();
      for (std::uint32_t c = first; c < last; ++c) points.push_back(soup.positions[soup.cornerVertex[c]]);
      PolygonTriangles t;
      if (points.size() == 3) {  // a triangle is its own triangulation when it has no defect
        t.defect = polygonDefect(points, t.normal);
        if (t.defect == PolygonDefect::None) {
          part.trianglePolygon.push_back(std::uint32_t(p));
          part.triangleCorners.push_back({first, first + 1, first + 2});
        }
      } else {
        t = triangulatePolygon(points);
      }
      switch (t.defect) {
        case PolygonDefect::None:
          break;
        case PolygonDefect::NonFinite:
          ++part.nonFinite;
          continue;
        case PolygonDefect::TooFewVertices:
        case PolygonDefect::ZeroArea:
          ++part.zeroArea;
          continue;
      }
      part.degenerate += t.degenerateTriangles;
      out.polygonNormal[p] = normalize(t.normal);
      out.polygonArea[p] = 0.5 * length(t.normal);
      for (const auto& tri : t.triangles) {
        part.trianglePolygon.push_back(std::uint32_t(p));
        part.triangleCorners.push_back({first + tri[0], first + tri[1], first + tri[2]});
      }
    }
  });
  std::size_t triangles = 0;
  for (const Block& part : parts) triangles += part.triangleCorners.size();
  reserveHuge(out.trianglePolygon, triangles);
  reserveHuge(out.triangleCorners, triangles);
  for (Block& part : parts) {
    info.nonFinitePolygons += part.nonFinite;
    info.zeroAreaPolygons += part.zeroArea;
    info.degenerateTriangles += part.degenerate;
    out.trianglePolygon.insert(out.trianglePolygon.end(), part.trianglePolygon.begin(),
                               part.trianglePolygon.end());
    out.triangleCorners.insert(out.triangleCorners.end(), part.triangleCorners.begin(),
                               part.triangleCorners.end());
    part = Block{};
  }
  return out;
}

double signedVolume(const detail::PolygonSoup& soup, const Triangulation& t) {
  const Vec3 origin = soup.positions[soup.cornerVertex[t.triangleCorners[0][0]]];
  double sixTimes = 0;
  for (const auto& c : t.triangleCorners) {
    const Vec3 a = soup.positions[soup.cornerVertex[c[0]]] - origin;
    const Vec3 b = soup.positions[soup.cornerVertex[c[1]]] - origin;
    const Vec3 d = soup.positions[soup.cornerVertex[c[2]]] - origin;
    sixTimes += dot(a, cross(b, d));
  }
  return sixTimes / 6.0;
}

void reverseWinding(Triangulation& t) {
  for (auto& c : t.triangleCorners) std::swap(c[1], c[2]);
  for (Vec3& n : t.polygonNormal) n = -n;
}

/// Unit normal of a corner of a kept polygon: the file's where usable, else the area-weighted
/// average of the faces around the vertex within the crease angle of the corner's own face,
/// else that face's normal. Evaluated per triangle corner (a const method, so in parallel).
class CornerNormals {
 public:
  CornerNormals(const detail::PolygonSoup& soup, const Triangulation& t, const MeshLoadOptions& options)
      : m_soup(soup),
        m_t(t),
        // A hair of slack so exactly coplanar neighbours count despite rounding (crease 0 = flat).
        m_cosCrease(std::cos(options.creaseAngleDegrees * std::numbers::pi / 180.0) - 1e-9),
        m_useFile(options.useFileNormals && !soup.cornerNormals.empty()) {
    // Kept polygons around each vertex, compressed rows.
    const std::size_t polygons = soup.polygonCount();
    m_rowStart.assign(soup.positions.size() + 1, 0);
    for (std::size_t p = 0; p < polygons; ++p) {
      if (t.polygonArea[p] <= 0) continue;
      for (std::uint32_t c = soup.polygonStart[p]; c < soup.polygonStart[p + 1]; ++c)
        ++m_rowStart[soup.cornerVertex[c] + 1];
    }
    for (std::size_t v = 0; v < soup.positions.size(); ++v) m_rowStart[v + 1] += m_rowStart[v];
    resizeHuge(m_around, m_rowStart.back());
    std::vector<std::uint32_t> fill(m_rowStart.begin(), m_rowStart.end() - 1);
    for (std::size_t p = 0; p < polygons; ++p) {
      if (t.polygonArea[p] <= 0) continue;
      for (std::uint32_t c = soup.polygonStart[p]; c < soup.polygonStart[p + 1]; ++c)
        m_around[fill[soup.cornerVertex[c]]++] = std::uint32_t(p);
    }
  }

  /// Corner c (index into soup.cornerVertex) of kept polygon p; fromFile says whose it is.
  Vec3f at(std::uint32_t p, std::uint32_t c, bool& fromFile) const {
    fromFile = false;
    if (m_useFile) {
      const Vec3 n = normalize(m_soup.cornerNormals[c]);
      if (isFinite(n) && dot(n, n) > 0.5) {
        fromFile = true;
        return Vec3f(n);
      }
    }
    const Vec3& own = m_t.polygonNormal[p];
    const std::uint32_t v = m_soup.cornerVertex[c];
    Vec3 sum{};
    for (std::uint32_t k = m_rowStart[v]; k < m_rowStart[v + 1]; ++k) {
      const std::uint32_t g = m_around[k];
      if (dot(m_t.polygonNormal[g], own) >= m_cosCrease) sum += m_t.polygonNormal[g] * m_t.polygonArea[g];
    }
    const Vec3 n = normalize(sum);
    return Vec3f(isFinite(n) && dot(n, n) > 0.5 ? n : own);
  }

 private:
  const detail::PolygonSoup& m_soup;
  const Triangulation& m_t;
  double m_cosCrease;
  bool m_useFile;
  std::vector<std::uint32_t> m_rowStart, m_around;
};

void addWarnings(const fs::path& file, const detail::PolygonSoup& soup, MeshLoadInfo& info) {
  auto warn = [&](std::size_t count, const std::string& what) {
    if (count > 0) info.warnings.push_back(quoted(file) + ": " + std::to_string(count) + " " + what);
  };
  warn(info.rejectedFaces,
       "face(s) refused by OpenMesh (a repeated vertex index or fewer than 3 corners); mesh treated as open");
  warn(info.nonManifoldFaces,
       "face(s) are non-manifold or wound against their neighbours (OpenMesh 'complex edge/vertex'); kept "
       "detached, "
       "mesh treated as open");
  warn(info.nonFinitePolygons, "polygon(s) with NaN or infinite coordinates dropped; mesh treated as open");
  warn(info.readerSkippedFaces, "face record(s) with fewer than 3 distinct vertices skipped by the reader");
  warn(info.zeroAreaPolygons,
       "zero-area polygon(s) dropped (collinear or coincident corners, or a self-intersecting polygon "
       "whose lobes cancel, such as a bowtie quad)");
  warn(info.degenerateTriangles, "zero-area triangle(s) from triangulating polygons dropped");
  warn(soup.uncoloredPolygons, "face(s) without a colour in a file that colours other faces; shown white");
  for (const std::string& said : soup.readerMessages) info.warnings.push_back(quoted(file) + ": " + said);
  if (info.flippedInsideOut) {
    info.warnings.push_back(
        quoted(file) + ": closed mesh is wound inside-out (negative signed volume); every triangle reversed");
  }
}

}  // namespace

MeshLoadResult loadMeshWithInfo(const fs::path& file, const MeshLoadOptions& options) {
  if (!(options.creaseAngleDegrees >= 0.0 && options.creaseAngleDegrees <= 180.0)) {
    throw InputError(quoted(file) + ": crease angle " + std::to_string(options.creaseAngleDegrees) +
                     " degrees is outside [0, 180]");
  }
  detail::PolygonSoup soup = detail::readPolygonMesh(file);
  MeshLoadResult result;
  MeshLoadInfo& info = result.info;
  info.format = soup.format;
  info.faceRecords = soup.faceRecords;
  info.polygons = soup.polygonCount();
  info.readerSkippedFaces = soup.readerSkippedFaces;
  info.rejectedFaces = soup.rejectedFaces;
  info.nonManifoldFaces = soup.nonManifoldFaces;
  info.boundaryEdges = soup.boundaryEdges;
  if (info.polygons == 0) {
    throw InputError(quoted(file) + ": contains no faces" +
                     (info.faceRecords > 0 ? " OpenMesh could build (" + std::to_string(info.faceRecords) +
                                                 " face record(s) all refused)"
                                           : ""));
  }

  Triangulation t = triangulateAll(soup, info);
  if (t.triangleCorners.empty()) {
    throw InputError(quoted(file) + ": no usable triangles: all " + std::to_string(info.polygons) +
                     " polygon(s) have zero area or non-finite coordinates");
  }
  // Closed: OpenMesh sees no boundary edge and nothing that could hide a hole was lost.
  // Zero-area drops cannot open a surface; a refused, detached or non-finite face can.
  TriangleMesh& mesh = result.mesh;
  mesh.name = file.string();
  mesh.closed = soup.boundaryEdges == 0 && info.rejectedFaces == 0 && info.nonManifoldFaces == 0 &&
                info.nonFinitePolygons == 0;
  if (mesh.closed && options.orientClosedOutward && signedVolume(soup, t) < 0) {
    reverseWinding(t);
    info.flippedInsideOut = true;
  }
  const CornerNormals normals(soup, t, options);

  // Keep only used vertices, in file order.
  std::vector<char> used(soup.positions.size(), 0);
  for (const auto& c : t.triangleCorners) {
    for (const std::uint32_t k : c) used[soup.cornerVertex[k]] = 1;
  }
  const bool allUsed = std::find(used.begin(), used.end(), char(0)) == used.end();
  std::vector<std::uint32_t> remap;  // file vertex -> mesh vertex; empty when all are used
  if (allUsed) {
    mesh.positions = std::move(soup.positions);  // not read below
  } else {
    remap.assign(soup.positions.size(), 0);
    for (std::size_t v = 0; v < used.size(); ++v) {
      if (!used[v]) continue;
      remap[v] = std::uint32_t(mesh.positions.size());
      mesh.positions.push_back(soup.positions[v]);
    }
  }
  const auto meshVertex = [&](std::uint32_t corner) {
    const std::uint32_t v = soup.cornerVertex[corner];
    return allUsed ? v : remap[v];
  };
  const bool colored = !soup.polygonColorsSrgb.empty();
  info.fileColors = colored;
  const std::size_t triangles = t.triangleCorners.size();
  resizeHuge(mesh.triangles, triangles);
  resizeHuge(mesh.cornerNormals, triangles);
  if (colored) resizeHuge(mesh.faceColors, triangles);
  // Each triangle writes only its own entries; the count is a sum of integers.
  info.fileNormalCorners = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, triangles, kPolygonBlock), std::size_t(0),
      [&](const tbb::blocked_range<std::size_t>& range, std::size_t fileCorners) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
          const auto& c = t.triangleCorners[i];
          mesh.triangles[i] = {meshVertex(c[0]), meshVertex(c[1]), meshVertex(c[2])};
          const std::uint32_t p = t.trianglePolygon[i];
          bool f0 = false, f1 = false, f2 = false;
          mesh.cornerNormals[i] = {normals.at(p, c[0], f0), normals.at(p, c[1], f1), normals.at(p, c[2], f2)};
          fileCorners += std::size_t(f0) + std::size_t(f1) + std::size_t(f2);
          if (colored) {
            const Rgb& s = soup.polygonColorsSrgb[t.trianglePolygon[i]];
            mesh.faceColors[i] = {srgbToLinear(s.r), srgbToLinear(s.g), srgbToLinear(s.b)};
          }
        }
        return fileCorners;
      },
      std::plus<>());
  addWarnings(file, soup, info);
  return result;
}

TriangleMesh loadMesh(const fs::path& file, const MeshLoadOptions& options) {
  return std::move(loadMeshWithInfo(file, options).mesh);
}

void saveMeshObj(const fs::path& file, const TriangleMesh& mesh) {
  std::ofstream out(file);
  if (!out) throw RenderError("cannot open '" + file.string() + "' for writing the OBJ mesh");
  out << "# voxsurf mesh" << (mesh.name.empty() ? "" : ": " + mesh.name) << "\n" << std::setprecision(17);
  for (const Vec3& p : mesh.positions) out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (const std::uint32_t v : tri) {
      if (v >= mesh.positions.size()) {
        throw RenderError("cannot write '" + file.string() + "': triangle " + std::to_string(t) +
                          " uses vertex " + std::to_string(v) + " of " +
                          std::to_string(mesh.positions.size()));
      }
    }
    out << "f " << tri[0] + 1 << ' ' << tri[1] + 1 << ' ' << tri[2] + 1 << '\n';
  }
  out.flush();
  if (!out) throw RenderError("failed writing OBJ mesh '" + file.string() + "' (disk full or I/O error?)");
}

}  // namespace voxsurf
