#include "meshio/PolygonMeshReader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <utility>

#include "base/Error.h"
#include "meshio/FilePositions.h"
#include "meshio/MeshFileChecks.h"
#include "meshio/OpenMeshLog.h"
#include "meshio/PlyDirectReader.h"
#include "meshio/RecordingImporter.h"

namespace voxsurf::detail {
namespace {

namespace fs = std::filesystem;

std::string quoted(const fs::path& file) { return quotedMeshFile(file); }

/// The pre-check for `format` (MeshFileChecks.h): throws InputError where OpenMesh's reader
/// would crash, hang, over-allocate or silently misread; returns the face records.
std::optional<std::size_t> checkFile(const fs::path& file, const std::string& format) {
  if (format == "OBJ") return checkObjFile(file);
  if (format == "STL") return checkStlFile(file);
  if (format == "PLY") return checkPlyFile(file);
  if (format == "OFF") return checkOffFile(file);
  checkOmFile(file);
  return std::nullopt;  // OM: binary chunks; trust the reader's own count
}

/// Lines OpenMesh prints that the soup's counts already report (or that say nothing).
bool alreadyReported(const std::string& line) {
  for (const char* known : {"complex edge", "complex vertex", "Face has equal vertices", "invalid faces",
                            "Unsupported keyword", "PLY header unsupported element type"}) {
    if (line.find(known) != std::string::npos) return true;
  }
  return false;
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

/// OpenMesh's points are the file's coordinates rounded to float: replaces them with the
/// file's own doubles (FilePositions.h) when those are one per vertex and each rounds to the
/// point OpenMesh made, so a vertex order the parser got wrong can never move a vertex.
void useFilePositions(const fs::path& file, PolygonSoup& soup) {
  const auto exact = readFilePositions(file, soup.format);
  if (!exact || exact->size() != soup.positions.size()) return;
  for (std::size_t i = 0; i < exact->size(); ++i)
    for (std::size_t a = 0; a < 3; ++a) {
      const double e = (*exact)[i][a], p = soup.positions[i][a];
      if (!(std::abs(e - p) <= 1e-6 * std::max(1.0, std::abs(p)))) return;
    }
  soup.positions = *exact;
}

}  // namespace

const char* supportedMeshExtensions() { return ".obj, .off, .ply, .stl, .om"; }

PolygonSoup readPolygonMesh(const fs::path& file) { return readPolygonMesh(file, MeshReadRoute::Fastest); }

PolygonSoup readPolygonMesh(const fs::path& file, MeshReadRoute route) {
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

  if (route == MeshReadRoute::Fastest && soup.format == "PLY") {
    if (std::optional<PolygonSoup> direct = readPlyDirect(file)) return std::move(*direct);
  }
  const std::optional<std::size_t> records = checkFile(file, soup.format);

  OmMesh mesh;
  mesh.request_vertex_normals();
  mesh.request_face_colors();
  OpenMesh::IO::Options options = OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::FaceColor;
  RecordingImporter importer(mesh, soup.format, soup.format != "OBJ", soup.format == "OBJ" ? 1 : 0,
                             fs::file_size(file));
  {
    const OpenMeshLogCapture log;
    const auto said = [&] {
      const std::string d = describe(log.lines());
      return d.empty() ? std::string() : " (" + d + ")";
    };
    bool ok = false;
    try {
      ok = OpenMesh::IO::IOManager().read(file.string(), importer, options);
    } catch (const ImportAbort& e) {
      throw InputError(quoted(file) + ": " + e.message);
    }
    if (!ok) {
      throw InputError(quoted(file) + ": OpenMesh could not read it as " + soup.format +
                       " (malformed, truncated, or not " + soup.format + " despite the extension)" + said());
    }
    if (const std::string problem = connectivityProblem(mesh); !problem.empty()) {
      throw InputError(quoted(file) + ": its connectivity is corrupt (" + problem + "); re-export the mesh" +
                       said());
    }
    for (const LoggedLine& l : log.lines()) {
      if (!alreadyReported(l.text)) soup.readerMessages.push_back(describe({l}));
    }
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
  useFilePositions(file, soup);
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
