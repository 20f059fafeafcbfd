// OM pre-check: walks the chunks of an OpenMesh .om file as OpenMesh's OM reader will, using
// OpenMesh's own header and chunk decoding. That reader loops over the header's element counts
// (several loops without an end-of-file test), asserts on chunk dimensions it does not expect
// (an abort: the library is built with assertions), and restores a custom chunk into any mesh
// property of the same name. So the counts are bounded by the file size, and a chunk the
// reader would assert on, that runs past the end of the file or that names one of the mesh's
// own properties is an InputError. Chunks the reader refuses itself are left to it.
#include "meshio/RecordingImporter.h"  // first: OmMesh and its warning pragma

#include <OpenMesh/Core/IO/OMFormat.hh>
#include <OpenMesh/Core/IO/writer/OMWriter.hh>
#include <fstream>
#include <string>

#include "base/Error.h"
#include "meshio/MeshFileChecks.h"

namespace voxsurf::detail {
namespace {

namespace fs = std::filesystem;
namespace OMF = OpenMesh::IO::OMFormat;
using Chunk = OMF::Chunk;

class OmWalk {
 public:
  OmWalk(const fs::path& file, std::ifstream& in, std::uint64_t size) : m_file(file), m_in(in), m_size(size) {
    m_probe.request_vertex_normals();
    m_probe.request_face_colors();
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(quotedMeshFile(m_file) + ": " + what + "; the file is corrupt or truncated");
  }

  void run() {
    if (OpenMesh::IO::restore(m_in, m_header, false) == 0 || m_header.magic_[0] != 'O' ||
        m_header.magic_[1] != 'M')
      return;  // OpenMesh refuses it itself
    const char* names[3] = {"vertices", "faces", "edges"};
    const std::uint64_t counts[3] = {m_header.n_vertices_, m_header.n_faces_, m_header.n_edges_};
    for (int k = 0; k < 3; ++k) {
      if (counts[k] > m_size) {
        fail("the OM header declares " + std::to_string(counts[k]) + " " + names[k] +
             " but the file has only " + std::to_string(m_size) + " bytes");
      }
    }
    if (m_header.version_ > OpenMesh::IO::_OMWriter_::get_version()) return;  // refused by the reader
    for (int chunk = 0;; ++chunk) {
      Chunk::Header ch;
      OpenMesh::IO::restore(m_in, ch, false);
      if (m_in.eof()) return;
      m_where = "chunk " + std::to_string(chunk) + " (entity " + std::to_string(unsigned(ch.entity_)) +
                ", type " + std::to_string(unsigned(ch.type_)) + ")";
      if (ch.name_) {
        readName(m_name);
      } else {
        m_name.clear();
      }
      if (!chunkData(ch)) return;  // the reader stops here by itself
    }
  }

 private:
  void readName(std::string& name) {
    unsigned char length = 0;
    if (!m_in.read(reinterpret_cast<char*>(&length), 1)) fail(m_where + " ends in its name");
    name.assign(length, '\0');
    if (length > 0 && !m_in.read(name.data(), length)) fail(m_where + " ends in its name");
  }
  void skip(std::uint64_t bytes) {
    const auto at = std::uint64_t(m_in.tellg());
    if (bytes > m_size - std::min(m_size, at)) fail(m_where + " runs past the end of the file");
    m_in.seekg(std::streamoff(at + bytes));
  }
  void requireDims(const Chunk::Header& ch, std::size_t dims) const {
    if (OMF::dimensions(ch) != dims) {
      fail(m_where + " has " + std::to_string(OMF::dimensions(ch)) +
           "-dimensional values where OpenMesh's reader "
           "expects " +
           std::to_string(dims) + " (it would abort)");
    }
  }
  std::uint64_t integerBytes(const Chunk::Header& ch) const { return std::uint64_t(1) << ch.bits_; }
  /// Bytes of 3-vectors of float (bits 0) or double (bits 1); 0 when neither (the reader stops).
  std::uint64_t vec3Bytes(const Chunk::Header& ch) const {
    if (ch.bits_ == OMF::bits(0.0f)) return 12;
    if (ch.bits_ == OMF::bits(0.0)) return 24;
    return 0;
  }

  bool custom(bool exists) {
    if (m_header.version_ > OMF::mk_version(2, 1)) {
      std::string type;
      readName(type);
    }
    if (exists) {
      fail(m_where + " stores custom data under the name of the mesh's own property '" + m_name +
           "', which OpenMesh's reader would overwrite");
    }
    std::uint32_t block = 0;
    if (!m_in.read(reinterpret_cast<char*>(&block), 4)) fail(m_where + " ends in its size");
    skip(block);
    return true;
  }

  bool chunkData(const Chunk::Header& ch) {
    const std::uint64_t nV = m_header.n_vertices_, nF = m_header.n_faces_, nE = m_header.n_edges_;
    const std::uint64_t status = OpenMesh::IO::binary<OpenMesh::Attributes::StatusInfo>::size_of();
    switch (ch.entity_) {
      case Chunk::Entity_Vertex:
        switch (ch.type_) {
          case Chunk::Type_Pos:
          case Chunk::Type_Normal:
            if (vec3Bytes(ch) == 0) return false;
            requireDims(ch, 3);
            skip(nV * vec3Bytes(ch));
            return true;
          case Chunk::Type_Texcoord:
            requireDims(ch, 2);
            skip(nV * 8);
            return true;
          case Chunk::Type_Color:
            requireDims(ch, 3);
            skip(nV * 3);
            return true;
          case Chunk::Type_Status:
            requireDims(ch, 1);
            skip(nV * status);
            return true;
          case Chunk::Type_Custom:
            return custom(m_probe._get_vprop(m_name) != nullptr);
          case Chunk::Type_Topology:
            skip(nV * integerBytes(ch));
            return true;
          default:
            skip(OMF::chunk_data_size(m_header, const_cast<Chunk::Header&>(ch)));
            return true;
        }
      case Chunk::Entity_Face:
        switch (ch.type_) {
          case Chunk::Type_Topology:
            if (m_header.version_ >= OMF::mk_version(2, 0)) {
              skip(nF * integerBytes(ch));
            } else if (m_header.mesh_ == 'P') {
              for (std::uint64_t f = 0; f < nF; ++f) {
                std::uint16_t corners = 0;
                if (!m_in.read(reinterpret_cast<char*>(&corners), 2))
                  fail(m_where + " ends in face " + std::to_string(f));
                skip(corners * integerBytes(ch));
              }
            } else {
              skip(nF * (m_header.mesh_ == 'T' ? 3 : 4) * integerBytes(ch));
            }
            return true;
          case Chunk::Type_Normal:
            requireDims(ch, 3);
            skip(nF * vec3Bytes(ch));
            return vec3Bytes(ch) != 0;
          case Chunk::Type_Color:
            requireDims(ch, 3);
            skip(nF * 3);
            return true;
          case Chunk::Type_Status:
            requireDims(ch, 1);
            skip(nF * status);
            return true;
          case Chunk::Type_Custom:
            return custom(m_probe._get_fprop(m_name) != nullptr);
          default:
            skip(OMF::chunk_data_size(m_header, const_cast<Chunk::Header&>(ch)));
            return true;
        }
      case Chunk::Entity_Edge:
        switch (ch.type_) {
          case Chunk::Type_Custom:
            return custom(m_probe._get_eprop(m_name) != nullptr);
          case Chunk::Type_Status:
            requireDims(ch, 1);
            skip(nE * status);
            return true;
          default:
            skip(OMF::chunk_data_size(m_header, const_cast<Chunk::Header&>(ch)));
            return true;
        }
      case Chunk::Entity_Halfedge:
        switch (ch.type_) {
          case Chunk::Type_Custom:
            return custom(m_probe._get_hprop(m_name) != nullptr);
          case Chunk::Type_Texcoord:
            requireDims(ch, 2);
            skip(2 * nE * 8);
            return true;
          case Chunk::Type_Topology:
            skip(nE * 6 * integerBytes(ch));
            return true;
          case Chunk::Type_Status:
            requireDims(ch, 1);
            skip(2 * nE * status);
            return true;
          default:
            skip(OMF::chunk_data_size(m_header, const_cast<Chunk::Header&>(ch)));
            return true;
        }
      case Chunk::Entity_Mesh:
        if (ch.type_ == Chunk::Type_Custom) return custom(m_probe._get_mprop(m_name) != nullptr);
        skip(OMF::chunk_data_size(m_header, const_cast<Chunk::Header&>(ch)));
        return true;
      default:
        return false;  // the sentinel, or an entity the reader refuses
    }
  }

  const fs::path& m_file;
  std::ifstream& m_in;
  std::uint64_t m_size;
  OMF::Header m_header{};
  OmMesh m_probe;  ///< has the properties the real read's mesh has, by name
  std::string m_where, m_name;
};

}  // namespace

void checkOmFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return;
  OmWalk(file, in, fs::file_size(file)).run();
}

}  // namespace voxsurf::detail
