#include "meshio/RecordingImporter.h"

#include <algorithm>

namespace voxsurf::detail {

RecordingImporter::RecordingImporter(OmMesh& mesh, std::string format, bool perVertexNormals, int indexBase,
                                     std::uint64_t fileSize)
    : ImporterT(mesh),
      m_mesh(mesh),
      m_format(std::move(format)),
      m_perVertexNormals(perVertexNormals),
      m_indexBase(indexBase),
      m_fileSize(fileSize) {}

// --- checks ------------------------------------------------------------------------------------

void RecordingImporter::abort(const std::string& kind, int index, std::size_t count, const char* what) const {
  const long long shown = (long long)index + (kind == "vertex" ? m_indexBase : 0);
  throw ImportAbort{"OpenMesh's " + m_format + " reader handed on " + kind + " index " +
                    std::to_string(shown) + " (" + what + ") but the mesh has " + std::to_string(count) +
                    " " + kind + "(s) at that point; the file refers to a " + kind + " that does not exist"};
}

void RecordingImporter::requireVertex(VertexHandle vh, const char* what) const {
  if (!vh.is_valid() || std::size_t(vh.idx()) >= m_mesh.n_vertices())
    abort("vertex", vh.idx(), m_mesh.n_vertices(), what);
}

bool RecordingImporter::acceptFace(FaceHandle fh, const char* what) const {
  if (!fh.is_valid()) return false;
  if (std::size_t(fh.idx()) >= m_mesh.n_faces()) abort("face", fh.idx(), m_mesh.n_faces(), what);
  return true;
}

void RecordingImporter::requireHalfedge(HalfedgeHandle heh, const char* what) const {
  if (!heh.is_valid() || std::size_t(heh.idx()) >= m_mesh.n_halfedges())
    abort("halfedge", heh.idx(), m_mesh.n_halfedges(), what);
}

void RecordingImporter::requireEdge(EdgeHandle eh, const char* what) const {
  if (!eh.is_valid() || std::size_t(eh.idx()) >= m_mesh.n_edges())
    abort("edge", eh.idx(), m_mesh.n_edges(), what);
}

void RecordingImporter::reserve(unsigned int nV, unsigned int nE, unsigned int nF) {
  // Every element the reader will add takes at least a byte of the file (3 * vertices edges).
  if (nV > m_fileSize || nF > m_fileSize) {
    throw ImportAbort{"the header declares " + std::to_string(nV) + " vertices and " + std::to_string(nF) +
                      " faces but the file has only " + std::to_string(m_fileSize) +
                      " bytes; it is truncated or its counts are wrong"};
  }
  ImporterT::reserve(nV, unsigned(std::min<std::uint64_t>(nE, 3 * m_fileSize)), nF);
}

// --- faces -------------------------------------------------------------------------------------

RecordingImporter::FaceHandle RecordingImporter::add_face(const VHandles& corners) {
  ++faceCalls;
  for (const VertexHandle c : corners) {
    if (!c.is_valid() || std::size_t(c.idx()) >= m_mesh.n_vertices()) {
      const long long shown = (long long)c.idx() + m_indexBase;
      throw ImportAbort{"face record " + std::to_string(faceCalls) + " refers to vertex " +
                        std::to_string(shown) + ", but the file has " + std::to_string(m_mesh.n_vertices()) +
                        " vertices (" + m_format + " indices start at " + std::to_string(m_indexBase) +
                        "); fix the face's vertex indices"};
    }
  }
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

RecordingImporter::FaceHandle RecordingImporter::add_face(HalfedgeHandle heh) {
  ++faceCalls;
  m_facesStarted = true;
  return ImporterT::add_face(heh);
}

void RecordingImporter::add_face_texcoords(FaceHandle fh, VertexHandle vh,
                                           const std::vector<OpenMesh::Vec2f>& t) {
  if (!acceptFace(fh, "texture coordinates")) return;
  requireVertex(vh, "face texture coordinates");
  ImporterT::add_face_texcoords(fh, vh, t);
}
void RecordingImporter::add_face_texcoords(FaceHandle fh, VertexHandle vh,
                                           const std::vector<OpenMesh::Vec3f>& t) {
  if (!acceptFace(fh, "texture coordinates")) return;
  requireVertex(vh, "face texture coordinates");
  ImporterT::add_face_texcoords(fh, vh, t);
}
void RecordingImporter::set_face_texindex(FaceHandle fh, int texId) {
  if (acceptFace(fh, "a texture index")) ImporterT::set_face_texindex(fh, texId);
}
void RecordingImporter::set_normal(FaceHandle fh, const OpenMesh::Vec3f& n) {
  if (acceptFace(fh, "a face normal")) ImporterT::set_normal(fh, n);
}
void RecordingImporter::set_normal(FaceHandle fh, const OpenMesh::Vec3d& n) {
  if (acceptFace(fh, "a face normal")) ImporterT::set_normal(fh, n);
}
void RecordingImporter::set_status(FaceHandle fh, const Status& s) {
  if (acceptFace(fh, "a face status")) ImporterT::set_status(fh, s);
}

namespace {
// A float colour as OpenMesh may convert it: each channel in [0, 1], NaN as 0. OpenMesh's
// color_cast turns float channels into unsigned char by x * 255 without a range check, which is
// undefined behaviour for a channel of a malformed file such as 5100.5 (found by UBSan on a
// mutated OFF). The mesh's own colours are not used for rendering (faceColors are), so clamping
// changes no image.
template <typename V>
V unitChannels(const V& c) {
  V out = c;
  for (std::size_t k = 0; k < V::size(); ++k) out[k] = c[k] >= 0.0f ? std::min(c[k], 1.0f) : 0.0f;
  return out;
}
OpenMesh::Vec3uc unitChannels(const OpenMesh::Vec3uc& c) { return c; }
OpenMesh::Vec4uc unitChannels(const OpenMesh::Vec4uc& c) { return c; }
}  // namespace

template <typename C>
void RecordingImporter::colorFace(FaceHandle fh, const C& c, float fullScale) {
  if (!acceptFace(fh, "a face colour")) return;  // the OFF/PLY readers colour refused faces too
  const auto i = std::size_t(fh.idx());
  if (faceColors.size() <= i) {
    faceColors.resize(i + 1);
    faceHasColor.resize(i + 1, 0);
  }
  auto channel = [&](int k) { return std::clamp(float(c[k]) / fullScale, 0.0f, 1.0f); };
  faceColors[i] = Rgb{channel(0), channel(1), channel(2)};
  faceHasColor[i] = 1;
  ImporterT::set_color(fh, unitChannels(c));
}

void RecordingImporter::set_color(FaceHandle fh, const OpenMesh::Vec3uc& c) { colorFace(fh, c, 255.0f); }
void RecordingImporter::set_color(FaceHandle fh, const OpenMesh::Vec4uc& c) { colorFace(fh, c, 255.0f); }
void RecordingImporter::set_color(FaceHandle fh, const OpenMesh::Vec3f& c) { colorFace(fh, c, 1.0f); }
void RecordingImporter::set_color(FaceHandle fh, const OpenMesh::Vec4f& c) { colorFace(fh, c, 1.0f); }

// --- vertices ----------------------------------------------------------------------------------

void RecordingImporter::set_point(VertexHandle vh, const OpenMesh::Vec3f& p) {
  requireVertex(vh, "a position");
  ImporterT::set_point(vh, p);
}
void RecordingImporter::set_halfedge(VertexHandle vh, HalfedgeHandle heh) {
  requireVertex(vh, "a vertex's halfedge");
  ImporterT::set_halfedge(vh, heh);
}
void RecordingImporter::set_normal(VertexHandle vh, const OpenMesh::Vec3f& n) {
  requireVertex(vh, "a normal");
  recordNormal(vh, Vec3(n[0], n[1], n[2]));
  ImporterT::set_normal(vh, n);
}
void RecordingImporter::set_normal(VertexHandle vh, const OpenMesh::Vec3d& n) {
  requireVertex(vh, "a normal");
  recordNormal(vh, Vec3(n[0], n[1], n[2]));
  ImporterT::set_normal(vh, n);
}
void RecordingImporter::set_color(VertexHandle vh, const OpenMesh::Vec3uc& c) {
  requireVertex(vh, "a vertex colour");
  ImporterT::set_color(vh, c);
}
void RecordingImporter::set_color(VertexHandle vh, const OpenMesh::Vec4uc& c) {
  requireVertex(vh, "a vertex colour");
  ImporterT::set_color(vh, c);
}
void RecordingImporter::set_color(VertexHandle vh, const OpenMesh::Vec3f& c) {
  requireVertex(vh, "a vertex colour");
  ImporterT::set_color(vh, unitChannels(c));
}
void RecordingImporter::set_color(VertexHandle vh, const OpenMesh::Vec4f& c) {
  requireVertex(vh, "a vertex colour");
  ImporterT::set_color(vh, unitChannels(c));
}
void RecordingImporter::set_texcoord(VertexHandle vh, const OpenMesh::Vec2f& t) {
  requireVertex(vh, "a texture coordinate");
  ImporterT::set_texcoord(vh, t);
}
void RecordingImporter::set_texcoord(VertexHandle vh, const OpenMesh::Vec3f& t) {
  requireVertex(vh, "a texture coordinate");
  ImporterT::set_texcoord(vh, t);
}
void RecordingImporter::set_status(VertexHandle vh, const Status& s) {
  requireVertex(vh, "a vertex status");
  ImporterT::set_status(vh, s);
}

void RecordingImporter::recordNormal(VertexHandle vh, const Vec3& n) {
  if (m_perVertexNormals && !m_facesStarted) {
    if (m_vertexNormals.size() <= std::size_t(vh.idx())) m_vertexNormals.resize(std::size_t(vh.idx()) + 1);
    m_vertexNormals[std::size_t(vh.idx())] = n;
  } else {
    m_pendingNormals[vh.idx()] = n;
  }
}

Vec3 RecordingImporter::cornerNormal(int f, int v) const {
  const auto origin = m_originOf.find(v);
  const int vertex = origin == m_originOf.end() ? v : origin->second;
  if (const auto it = m_faceCornerNormals.find(f); it != m_faceCornerNormals.end()) {
    for (const auto& [corner, n] : it->second) {
      if (corner == vertex) return n;
    }
  }
  return std::size_t(vertex) < m_vertexNormals.size() ? m_vertexNormals[std::size_t(vertex)] : Vec3{};
}

// --- halfedges and edges (OM) ------------------------------------------------------------------

void RecordingImporter::set_next(HalfedgeHandle heh, HalfedgeHandle next) {
  requireHalfedge(heh, "a next halfedge");
  requireHalfedge(next, "a next halfedge");  // OpenMesh also sets next's previous halfedge
  ImporterT::set_next(heh, next);
}
void RecordingImporter::set_face(HalfedgeHandle heh, FaceHandle fh) {
  requireHalfedge(heh, "a halfedge's face");
  ImporterT::set_face(heh, fh);
}
void RecordingImporter::set_texcoord(HalfedgeHandle heh, const OpenMesh::Vec2f& t) {
  requireHalfedge(heh, "a texture coordinate");
  ImporterT::set_texcoord(heh, t);
}
void RecordingImporter::set_texcoord(HalfedgeHandle heh, const OpenMesh::Vec3f& t) {
  requireHalfedge(heh, "a texture coordinate");
  ImporterT::set_texcoord(heh, t);
}
void RecordingImporter::set_status(HalfedgeHandle heh, const Status& s) {
  requireHalfedge(heh, "a halfedge status");
  ImporterT::set_status(heh, s);
}
void RecordingImporter::set_color(EdgeHandle eh, const OpenMesh::Vec3uc& c) {
  requireEdge(eh, "an edge colour");
  ImporterT::set_color(eh, c);
}
void RecordingImporter::set_color(EdgeHandle eh, const OpenMesh::Vec4uc& c) {
  requireEdge(eh, "an edge colour");
  ImporterT::set_color(eh, c);
}
void RecordingImporter::set_color(EdgeHandle eh, const OpenMesh::Vec3f& c) {
  requireEdge(eh, "an edge colour");
  ImporterT::set_color(eh, unitChannels(c));
}
void RecordingImporter::set_color(EdgeHandle eh, const OpenMesh::Vec4f& c) {
  requireEdge(eh, "an edge colour");
  ImporterT::set_color(eh, unitChannels(c));
}
void RecordingImporter::set_status(EdgeHandle eh, const Status& s) {
  requireEdge(eh, "an edge status");
  ImporterT::set_status(eh, s);
}

// --- stored references -------------------------------------------------------------------------

std::string connectivityProblem(const OmMesh& mesh) {
  const std::size_t nV = mesh.n_vertices(), nH = mesh.n_halfedges(), nF = mesh.n_faces();
  const auto in = [](auto h, std::size_t n) { return h.is_valid() && std::size_t(h.idx()) < n; };
  for (const auto v : mesh.all_vertices()) {
    const auto h = mesh.halfedge_handle(v);
    if (h.is_valid() && !in(h, nH))
      return "vertex " + std::to_string(v.idx()) + " names halfedge " + std::to_string(h.idx());
  }
  for (const auto h : mesh.all_halfedges()) {
    const std::string at = "halfedge " + std::to_string(h.idx());
    if (!in(mesh.to_vertex_handle(h), nV))
      return at + " points to vertex " + std::to_string(mesh.to_vertex_handle(h).idx());
    if (!in(mesh.next_halfedge_handle(h), nH))
      return at + " names next halfedge " + std::to_string(mesh.next_halfedge_handle(h).idx());
    const auto f = mesh.face_handle(h);
    if (f.is_valid() && !in(f, nF)) return at + " names face " + std::to_string(f.idx());
  }
  for (const auto f : mesh.all_faces()) {
    const auto start = mesh.halfedge_handle(f);
    const std::string at = "face " + std::to_string(f.idx());
    if (!in(start, nH)) return at + " names halfedge " + std::to_string(start.idx());
    auto h = start;
    for (std::size_t steps = 0;; ++steps) {
      if (mesh.face_handle(h) != f)
        return at + "'s halfedge loop passes halfedge " + std::to_string(h.idx()) + " of another face";
      if (steps > nH) return at + "'s halfedge loop does not close";
      h = mesh.next_halfedge_handle(h);
      if (h == start) break;
    }
  }
  return {};
}

}  // namespace voxsurf::detail
