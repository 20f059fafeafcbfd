#include "meshio/PolygonMeshReader.h"

// OpenMesh's colour vectors default-construct uninitialised and its property arrays copy them
// on resize; GCC's -Wmaybe-uninitialized flags that inside OpenMesh's templates. The values
// are never read unless set (RecordingImporter tracks which are).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "base/Error.h"

namespace voxsurf::detail {
namespace {

namespace fs = std::filesystem;

struct OmTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;  // keep double-precision OM/PLY coordinates
  using Normal = OpenMesh::Vec3d;
};
using OmMesh = OpenMesh::PolyMesh_ArrayKernelT<OmTraits>;
using OpenMesh::FaceHandle;
using OpenMesh::VertexHandle;

std::string quoted(const fs::path& file) { return "mesh file '" + file.string() + "'"; }

/// OpenMesh's ImporterT plus bookkeeping the readers do not report: how many faces were
/// handed over, refused or detached as non-manifold, and which normals and colours the file
/// really set (OpenMesh leaves unset property values uninitialised). Also guards face colour
/// writes: the OFF reader colours the invalid handle of a refused face.
class RecordingImporter final : public OpenMesh::IO::ImporterT<OmMesh> {
 public:
  /// perVertexNormals: normals set before the first face belong to the vertex (PLY, OFF, OM).
  /// Otherwise (OBJ) a normal belongs only to the corners of the next face added.
  RecordingImporter(OmMesh& mesh, bool perVertexNormals)
      : ImporterT(mesh), m_mesh(mesh), m_perVertexNormals(perVertexNormals) {}

  using ImporterT::add_face;
  using ImporterT::set_color;
  using ImporterT::set_normal;

  FaceHandle add_face(const VHandles& corners) override {
    ++faceCalls;
    const std::size_t verticesBefore = m_mesh.n_vertices();
    const FaceHandle fh = ImporterT::add_face(corners);
    m_facesStarted = true;
    if (!fh.is_valid()) {
      ++rejected;
      m_pendingNormals.clear();
      return fh;
    }
    if (m_mesh.n_vertices() > verticesBefore) {  // ImporterT re-added it on fresh vertices
      ++nonManifold;
      for (std::size_t j = 0; j < corners.size(); ++j) m_originOf[int(verticesBefore + j)] = corners[j].idx();
    }
    if (!m_pendingNormals.empty()) {
      auto& list = m_faceCornerNormals[fh.idx()];
      for (const VertexHandle c : corners) {
        if (const auto it = m_pendingNormals.find(c.idx()); it != m_pendingNormals.end())
          list.emplace_back(c.idx(), it->second);
      }
      m_pendingNormals.clear();
    }
    return fh;
  }
  FaceHandle add_face(OpenMesh::HalfedgeHandle heh) override {  // OM topology chunks
    ++faceCalls;
    m_facesStarted = true;
    return ImporterT::add_face(heh);
  }

  void set_normal(VertexHandle vh, const OpenMesh::Vec3f& n) override {
    recordNormal(vh, Vec3(n[0], n[1], n[2]));
    ImporterT::set_normal(vh, n);
  }
  void set_normal(VertexHandle vh, const OpenMesh::Vec3d& n) override {
    recordNormal(vh, Vec3(n[0], n[1], n[2]));
    ImporterT::set_normal(vh, n);
  }

  void set_color(FaceHandle fh, const OpenMesh::Vec3uc& c) override { colorFace(fh, c, 255.0f); }
  void set_color(FaceHandle fh, const OpenMesh::Vec4uc& c) override { colorFace(fh, c, 255.0f); }
  void set_color(FaceHandle fh, const OpenMesh::Vec3f& c) override { colorFace(fh, c, 1.0f); }
  void set_color(FaceHandle fh, const OpenMesh::Vec4f& c) override { colorFace(fh, c, 1.0f); }

  /// The file's normal for corner `v` of face `f` (OpenMesh indices), or the zero vector.
  Vec3 cornerNormal(int f, int v) const {
    const auto origin = m_originOf.find(v);
    const int vertex = origin == m_originOf.end() ? v : origin->second;
    if (const auto it = m_faceCornerNormals.find(f); it != m_faceCornerNormals.end()) {
      for (const auto& [corner, n] : it->second) {
        if (corner == vertex) return n;
      }
    }
    return std::size_t(vertex) < m_vertexNormals.size() ? m_vertexNormals[std::size_t(vertex)] : Vec3{};
  }
  bool anyNormal() const { return !m_vertexNormals.empty() || !m_faceCornerNormals.empty(); }

  std::vector<Rgb> faceColors;  ///< by face index; meaningful where faceHasColor
  std::vector<char> faceHasColor;
  std::size_t faceCalls = 0;
  std::size_t rejected = 0;
  std::size_t nonManifold = 0;

 private:
  void recordNormal(VertexHandle vh, const Vec3& n) {
    if (m_perVertexNormals && !m_facesStarted) {
      if (m_vertexNormals.size() <= std::size_t(vh.idx())) m_vertexNormals.resize(std::size_t(vh.idx()) + 1);
      m_vertexNormals[std::size_t(vh.idx())] = n;
    } else {
      m_pendingNormals[vh.idx()] = n;
    }
  }

  template <typename Color>
  void colorFace(FaceHandle fh, const Color& c, float fullScale) {
    if (!fh.is_valid() || std::size_t(fh.idx()) >= m_mesh.n_faces()) return;
    const auto i = std::size_t(fh.idx());
    if (faceColors.size() <= i) {
      faceColors.resize(i + 1);
      faceHasColor.resize(i + 1, 0);
    }
    auto channel = [&](int k) { return std::clamp(float(c[k]) / fullScale, 0.0f, 1.0f); };
    faceColors[i] = Rgb{channel(0), channel(1), channel(2)};
    faceHasColor[i] = 1;
    ImporterT::set_color(fh, c);
  }

  OmMesh& m_mesh;
  bool m_perVertexNormals;
  bool m_facesStarted = false;
  std::vector<Vec3> m_vertexNormals;                                               ///< zero = unset
  std::unordered_map<int, Vec3> m_pendingNormals;                                  ///< for the next face
  std::unordered_map<int, std::vector<std::pair<int, Vec3>>> m_faceCornerNormals;  ///< face -> (vertex, n)
  std::unordered_map<int, int> m_originOf;  ///< duplicated vertex of a detached face -> file vertex
};

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

/// Next line with content, without a '#' comment; false at end of file.
bool nextContentLine(std::istream& in, std::vector<std::string>& out) {
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find('#'));
    out = tokens(line);
    if (!out.empty()) return true;
  }
  return false;
}

std::optional<std::size_t> parseCount(const std::string& s) {
  try {
    std::size_t used = 0;
    const long long v = std::stoll(s, &used);
    if (used == s.size() && v >= 0) return std::size_t(v);
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

std::optional<std::size_t> countObjFaces(std::istream& in) {
  std::size_t count = 0;
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line[first] == 'f' && first + 1 < line.size() &&
        std::isspace((unsigned char)line[first + 1]))
      ++count;
  }
  return count;
}

std::optional<std::size_t> countStlFaces(std::istream& in, std::uintmax_t fileSize) {
  std::array<unsigned char, 84> header{};
  if (fileSize >= 84 && in.read(reinterpret_cast<char*>(header.data()), 84)) {
    const std::size_t n = std::size_t(header[80]) | std::size_t(header[81]) << 8 |
                          std::size_t(header[82]) << 16 | std::size_t(header[83]) << 24;
    if (fileSize == 84 + 50 * std::uintmax_t(n)) return n;  // binary STL
  }
  in.clear();
  in.seekg(0);
  std::size_t count = 0;
  for (std::string line; std::getline(in, line);) {
    const auto t = tokens(line);
    if (!t.empty() && t[0] == "facet") ++count;
  }
  return count;
}

std::optional<std::size_t> countPlyFaces(std::istream& in) {
  for (std::string line; std::getline(in, line);) {
    const auto t = tokens(line);
    if (t.size() == 1 && t[0] == "end_header") break;
    if (t.size() == 3 && t[0] == "element" && t[1] == "face") return parseCount(t[2]);
  }
  return 0;
}

/// Face count from an ASCII OFF header. Also rejects face colours under a plain "OFF" header:
/// OpenMesh reads per-face colours only after "COFF" and otherwise misparses every later face.
std::optional<std::size_t> countOffFaces(std::istream& in, const fs::path& file) {
  std::vector<std::string> t;
  if (!nextContentLine(in, t)) return std::nullopt;
  const std::string keyword = t[0];
  std::vector<std::string> counts(t.begin() + 1, t.end());
  if (!counts.empty() && counts[0] == "BINARY") return std::nullopt;
  if (counts.empty() && !nextContentLine(in, counts)) return std::nullopt;
  if (counts.size() < 2) return std::nullopt;
  const auto vertices = parseCount(counts[0]);
  const auto faces = parseCount(counts[1]);
  if (!vertices || !faces) return std::nullopt;
  if (keyword.find('C') == std::string::npos && *faces > 0) {
    for (std::size_t i = 0; i < *vertices; ++i) {
      if (!nextContentLine(in, t)) return faces;
    }
    if (nextContentLine(in, t)) {
      const auto corners = parseCount(t[0]);
      if (corners && t.size() > *corners + 1) {
        throw InputError(
            quoted(file) + ": the first face line has " + std::to_string(t.size() - *corners - 1) +
            " value(s) after its vertex indices (a face colour?) but the header is '" + keyword +
            "'; OpenMesh reads per-face colours only with a 'COFF' header, so change the first line to COFF");
      }
    }
  }
  return faces;
}

std::optional<std::size_t> countFaceRecords(const fs::path& file, const std::string& format) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  if (format == "OBJ") return countObjFaces(in);
  if (format == "STL") return countStlFaces(in, fs::file_size(file));
  if (format == "PLY") return countPlyFaces(in);
  if (format == "OFF") return countOffFaces(in, file);
  return std::nullopt;  // OM: binary chunks; trust the reader's own count
}

std::string formatForExtension(std::string ext) {
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".obj") return "OBJ";
  if (ext == ".off") return "OFF";
  if (ext == ".ply") return "PLY";
  if (ext == ".stl") return "STL";
  if (ext == ".om") return "OM";
  return {};
}

}  // namespace

const char* supportedMeshExtensions() { return ".obj, .off, .ply, .stl, .om"; }

PolygonSoup readPolygonMesh(const fs::path& file) {
  PolygonSoup soup;
  soup.format = formatForExtension(file.extension().string());
  if (soup.format.empty()) {
    const std::string ext = file.extension().string();
    throw InputError(quoted(file) + ": unsupported extension '" +
                     (ext.empty() ? std::string("(none)") : ext) +
                     "'; supported mesh formats: " + supportedMeshExtensions());
  }
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(quoted(file) + ": file not found");
  if (!fs::is_regular_file(file, ec)) throw InputError(quoted(file) + ": not a regular file");

  const std::optional<std::size_t> records = countFaceRecords(file, soup.format);

  OmMesh mesh;
  mesh.request_vertex_normals();
  mesh.request_face_colors();
  OpenMesh::IO::Options options = OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::FaceColor;
  RecordingImporter importer(mesh, soup.format != "OBJ");
  if (!OpenMesh::IO::IOManager().read(file.string(), importer, options)) {
    throw InputError(quoted(file) + ": OpenMesh could not read it as " + soup.format +
                     " (malformed, truncated, or not " + soup.format + " despite the extension)");
  }

  soup.faceRecords = records.value_or(importer.faceCalls);
  soup.readerSkippedFaces = records && *records > importer.faceCalls ? *records - importer.faceCalls : 0;
  soup.rejectedFaces = importer.rejected;
  soup.nonManifoldFaces = importer.nonManifold;

  soup.positions.reserve(mesh.n_vertices());
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    soup.positions.push_back({p[0], p[1], p[2]});
  }
  const bool hasNormals = importer.anyNormal();
  const bool hasColors = !importer.faceHasColor.empty();
  for (const auto f : mesh.faces()) {
    for (const auto v : f.vertices()) {
      soup.cornerVertex.push_back(std::uint32_t(v.idx()));
      if (hasNormals) soup.cornerNormals.push_back(importer.cornerNormal(f.idx(), v.idx()));
    }
    soup.polygonStart.push_back(std::uint32_t(soup.cornerVertex.size()));
    if (hasColors) {
      const auto i = std::size_t(f.idx());
      const bool colored = i < importer.faceHasColor.size() && importer.faceHasColor[i];
      soup.polygonColorsSrgb.push_back(colored ? importer.faceColors[i] : Rgb{1, 1, 1});
      soup.uncoloredPolygons += colored ? 0 : 1;
    }
  }
  for (const auto e : mesh.edges()) soup.boundaryEdges += mesh.is_boundary(e) ? 1 : 0;
  return soup;
}

}  // namespace voxsurf::detail
