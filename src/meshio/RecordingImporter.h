#pragma once
// Internal to meshio: the importer OpenMesh's readers fill. With PolygonMeshReader.cpp and
// OpenMeshLog.cpp the only code that sees OpenMesh types.
//
// OpenMesh's ImporterT writes through every handle a reader gives it without a range check, and
// the readers pass on what the file says: the OBJ reader turns a non-numeric corner index into
// vertex -1 and sets that vertex's normal (a write before the normal array: heap corruption);
// the OFF reader colours the invalid handle of a refused face; the OM reader stores halfedge,
// face and vertex ids straight from the file. So every callback here checks the handle it is
// given against the mesh before anything is written, and stops the read with ImportAbort when
// it is out of range; connectivityProblem() then checks the ids stored as references.

// OpenMesh's colour vectors default-construct uninitialised and its property arrays copy them
// on resize; GCC's -Wmaybe-uninitialized flags that inside OpenMesh's templates. The values
// are never read unless set (RecordingImporter tracks which are).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "base/Color.h"
#include "base/Vec3.h"

namespace voxsurf::detail {

struct OmTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;  // keep double-precision OM/PLY coordinates
  using Normal = OpenMesh::Vec3d;
};
using OmMesh = OpenMesh::PolyMesh_ArrayKernelT<OmTraits>;

/// Thrown from inside OpenMesh's reader when it hands the importer a handle outside the mesh or
/// an implausible size; the read stops before anything is written. Not a std::exception.
struct ImportAbort {
  std::string message;  ///< what was wrong, without the file name
};

/// OpenMesh's ImporterT plus bookkeeping the readers do not report: how many faces were
/// handed over, refused or detached as non-manifold, and which normals and colours the file
/// really set (OpenMesh leaves unset property values uninitialised).
class RecordingImporter final : public OpenMesh::IO::ImporterT<OmMesh> {
 public:
  using VertexHandle = OpenMesh::VertexHandle;
  using FaceHandle = OpenMesh::FaceHandle;
  using HalfedgeHandle = OpenMesh::HalfedgeHandle;
  using EdgeHandle = OpenMesh::EdgeHandle;
  using Status = OpenMesh::Attributes::StatusInfo;

  /// perVertexNormals: normals set before the first face belong to the vertex (PLY, OFF, OM).
  /// Otherwise (OBJ) a normal belongs only to the corners of the next face added.
  /// indexBase: how the file numbers vertices (1 for OBJ), for messages. fileSize bounds reserve().
  RecordingImporter(OmMesh& mesh, std::string format, bool perVertexNormals, int indexBase,
                    std::uint64_t fileSize);

  FaceHandle add_face(const VHandles& corners) override;
  FaceHandle add_face(HalfedgeHandle heh) override;  // OM topology chunks: checked afterwards
  void add_face_texcoords(FaceHandle fh, VertexHandle vh, const std::vector<OpenMesh::Vec2f>& t) override;
  void add_face_texcoords(FaceHandle fh, VertexHandle vh, const std::vector<OpenMesh::Vec3f>& t) override;
  void set_face_texindex(FaceHandle fh, int texId) override;

  void set_point(VertexHandle vh, const OpenMesh::Vec3f& p) override;
  void set_halfedge(VertexHandle vh, HalfedgeHandle heh) override;
  void set_normal(VertexHandle vh, const OpenMesh::Vec3f& n) override;
  void set_normal(VertexHandle vh, const OpenMesh::Vec3d& n) override;
  void set_color(VertexHandle vh, const OpenMesh::Vec3uc& c) override;
  void set_color(VertexHandle vh, const OpenMesh::Vec4uc& c) override;
  void set_color(VertexHandle vh, const OpenMesh::Vec3f& c) override;
  void set_color(VertexHandle vh, const OpenMesh::Vec4f& c) override;
  void set_texcoord(VertexHandle vh, const OpenMesh::Vec2f& t) override;
  void set_texcoord(VertexHandle vh, const OpenMesh::Vec3f& t) override;
  void set_status(VertexHandle vh, const Status& s) override;

  void set_next(HalfedgeHandle heh, HalfedgeHandle next) override;
  void set_face(HalfedgeHandle heh, FaceHandle fh) override;
  void set_texcoord(HalfedgeHandle heh, const OpenMesh::Vec2f& t) override;
  void set_texcoord(HalfedgeHandle heh, const OpenMesh::Vec3f& t) override;
  void set_status(HalfedgeHandle heh, const Status& s) override;

  void set_color(EdgeHandle eh, const OpenMesh::Vec3uc& c) override;
  void set_color(EdgeHandle eh, const OpenMesh::Vec4uc& c) override;
  void set_color(EdgeHandle eh, const OpenMesh::Vec3f& c) override;
  void set_color(EdgeHandle eh, const OpenMesh::Vec4f& c) override;
  void set_status(EdgeHandle eh, const Status& s) override;

  void set_normal(FaceHandle fh, const OpenMesh::Vec3f& n) override;
  void set_normal(FaceHandle fh, const OpenMesh::Vec3d& n) override;
  void set_color(FaceHandle fh, const OpenMesh::Vec3uc& c) override;
  void set_color(FaceHandle fh, const OpenMesh::Vec4uc& c) override;
  void set_color(FaceHandle fh, const OpenMesh::Vec3f& c) override;
  void set_color(FaceHandle fh, const OpenMesh::Vec4f& c) override;
  void set_status(FaceHandle fh, const Status& s) override;

  void reserve(unsigned int nV, unsigned int nE, unsigned int nF) override;

  /// The file's normal for corner `v` of face `f` (OpenMesh indices), or the zero vector.
  Vec3 cornerNormal(int f, int v) const;
  bool anyNormal() const { return !m_vertexNormals.empty() || !m_faceCornerNormals.empty(); }

  std::vector<Rgb> faceColors;  ///< by face index; meaningful where faceHasColor
  std::vector<char> faceHasColor;
  std::size_t faceCalls = 0;
  std::size_t rejected = 0;
  std::size_t nonManifold = 0;

 private:
  void requireVertex(VertexHandle vh, const char* what) const;
  /// False for the invalid handle (OpenMesh's readers pass a refused face's handle on to
  /// colours, normals and texture indices: skipped); aborts when past the faces.
  bool acceptFace(FaceHandle fh, const char* what) const;
  void requireHalfedge(HalfedgeHandle heh, const char* what) const;
  void requireEdge(EdgeHandle eh, const char* what) const;
  [[noreturn]] void abort(const std::string& kind, int index, std::size_t count, const char* what) const;

  void recordNormal(VertexHandle vh, const Vec3& n);
  template <typename C>
  void colorFace(FaceHandle fh, const C& c, float fullScale);

  OmMesh& m_mesh;
  std::string m_format;
  bool m_perVertexNormals;
  int m_indexBase;
  std::uint64_t m_fileSize;
  bool m_facesStarted = false;
  std::vector<Vec3> m_vertexNormals;                                               ///< zero = unset
  std::unordered_map<int, Vec3> m_pendingNormals;                                  ///< for the next face
  std::unordered_map<int, std::vector<std::pair<int, Vec3>>> m_faceCornerNormals;  ///< face -> (vertex, n)
  std::unordered_map<int, int> m_originOf;  ///< duplicated vertex of a detached face -> file vertex
};

/// "" when every stored reference of `mesh` is in range and every face's halfedge loop closes
/// through halfedges of that face; else what is wrong. OpenMesh's OM reader stores these ids
/// straight from the file, and iterating a face with a broken loop never ends.
std::string connectivityProblem(const OmMesh& mesh);

}  // namespace voxsurf::detail
