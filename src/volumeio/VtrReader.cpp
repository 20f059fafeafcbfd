// Reader for VTK XML RectilinearGrid files: file-level attributes, grid structure, array
// selection and the build of the ScalarField. Array payloads are decoded in VtrDataArray.cpp.
#include "volumeio/VtrReader.h"

#include <array>
#include <climits>

#include "base/Error.h"
#include "volumeio/CellToNodes.h"
#include "base/FileBytes.h"
#include "volumeio/NodeCoordinates.h"
#include "volumeio/VtkText.h"
#include "volumeio/VtrDataArray.h"
#include "volumeio/VtrXml.h"

namespace voxsurf {
namespace detail {
namespace {

constexpr std::array<char, 3> kAxis{'x', 'y', 'z'};

using Extent = std::array<long long, 6>;

class VtrParser {
 public:
  VtrParser(const std::filesystem::path& file, std::string_view text, std::string wanted)
      : m_src(text, file), m_wanted(std::move(wanted)) {}

  RectilinearArray parse() {
    checkNotLegacy();
    m_doc = parseXml(m_src);
    const XmlElement& grid = parseFileElement();
    const XmlElement& piece = parsePiece(grid);
    const VtrArrayDecoder decoder(m_src, m_enc);
    // The point array first: ParaView stores it first, so a cut file is reported on it.
    // Point data if the piece has any, else cell data (finite-volume output) averaged to the
    // nodes (CellToNodes.h).
    const XmlElement* pd = piece.firstChild("PointData");
    const XmlElement* cd = piece.firstChild("CellData");
    const bool cells =
        !(pd && !pd->childrenNamed("DataArray").empty()) && cd && !cd->childrenNamed("DataArray").empty();
    const XmlElement& array = selectArray(piece, cells);
    const std::array<int, 3> n =
        cells ? std::array<int, 3>{m_dims[0] - 1, m_dims[1] - 1, m_dims[2] - 1} : m_dims;
    const std::size_t count = std::size_t(n[0]) * std::size_t(n[1]) * std::size_t(n[2]);
    VtrArrayRequest req{
        &array, std::string(cells ? "CellData" : "PointData") + " array '" + arrayName(array) + "'", count,
        "the Piece Extent \"" + m_extentText + "\" has " + std::to_string(n[0]) + " x " +
            std::to_string(n[1]) + " x " + std::to_string(n[2]) + " = " + std::to_string(count) +
            (cells ? " cells" : " points")};
    std::vector<float> values = decoder.readFloats(req);
    std::array<std::vector<double>, 3> coords = readCoordinates(piece, decoder);
    try {
      Lattice lattice(std::move(coords[0]), std::move(coords[1]), std::move(coords[2]));
      return RectilinearArray{std::move(lattice), std::move(values), cells,
                              arrayName(array).empty() ? "scalars" : arrayName(array)};
    } catch (const InputError& e) {
      m_src.fail(e.what());
    }
  }

 private:
  void checkNotLegacy() const {
    const std::string_view t = m_src.text();
    if (trimmed(t).empty()) m_src.fail("the file is empty; expected a VTK XML RectilinearGrid file (.vtr)");
    constexpr std::string_view kLegacy = "# vtk DataFile";
    if (t.size() >= kLegacy.size() && iequals(t.substr(0, kLegacy.size()), kLegacy)) {
      m_src.fail(
          "this is a legacy VTK file ('# vtk DataFile ...'), not VTK XML; name it .vtk so the "
          "legacy reader (readVtkRectilinear) reads it");
    }
    const std::size_t first = t.find_first_not_of(std::string(kSpaceChars) + "\xEF\xBB\xBF");  // BOM
    if (first == std::string_view::npos)  // white space and BOM bytes only (found by fuzzing)
      m_src.fail(
          "the file holds only white space and byte-order-mark bytes; expected a VTK XML "
          "RectilinearGrid file (.vtr)");
    if (t[first] != '<')
      m_src.fail("not a VTK XML file: it starts with " + quoteForMessage(t.substr(first, 20)) +
                 ", expected '<?xml' or '<VTKFile'");
  }

  const XmlElement& parseFileElement() {
    const XmlElement& root = m_doc.root;
    if (root.name != "VTKFile") {
      m_src.fail(root.offset,
                 "not a VTK XML file: the root element is <" + root.name + ">, expected <VTKFile>");
    }
    const std::string* type = root.attribute("type");
    if (!type) m_src.fail(root.offset, "<VTKFile> has no type attribute; expected type=\"RectilinearGrid\"");
    if (*type == "Collection") {
      m_src.fail(root.offset,
                 "this is a ParaView collection (.pvd), not a data set; read it with readPvd and "
                 "load the .vtr files it lists");
    }
    if (*type != "RectilinearGrid") {
      m_src.fail(root.offset,
                 "the file holds a VTK XML " + quoteForMessage(*type) +
                     " data set, but only RectilinearGrid (.vtr) is supported; re-export the "
                     "volume as a rectilinear grid (ParaView: Resample To Image, then save as .vtr)");
    }
    const std::string* order = root.attribute("byte_order");
    if (order && *order != "LittleEndian" && *order != "BigEndian")
      m_src.fail(root.offset, "byte_order " + quoteForMessage(*order) + " is not LittleEndian or BigEndian");
    m_enc.bigEndian = order && *order == "BigEndian";
    const std::string* header = root.attribute("header_type");
    if (header && *header != "UInt32" && *header != "UInt64") {
      m_src.fail(root.offset, "header_type " + quoteForMessage(*header) +
                                  " is not supported; VTK writes UInt32 or UInt64");
    }
    m_enc.header64 = header && *header == "UInt64";
    const std::string* compressor = root.attribute("compressor");
    const std::optional<VtrCompressor> codec = vtrCompressorNamed(compressor ? *compressor : std::string());
    if (!codec) {
      m_src.fail(
          root.offset,
          "compressor " + quoteForMessage(*compressor) +
              " is not supported; voxsurf reads vtkZLibDataCompressor, vtkLZ4DataCompressor and "
              "vtkLZMADataCompressor; re-save the file with one of those or none (ParaView: Save Data > "
              "Compressor Type)");
    }
    m_enc.compressor = *codec;
    if (m_doc.hasAppended) {
      const std::string& enc = m_doc.appendedEncoding;
      if (enc != "raw" && enc != "base64") {
        m_src.fail(m_doc.appendedOffset, "<AppendedData> encoding " + quoteForMessage(enc) +
                                             " is not supported; expected encoding=\"raw\" or \"base64\"");
      }
      m_enc.hasAppended = true;
      m_enc.appendedBase64 = enc == "base64";
      m_enc.appended = m_doc.appended;
    }
    const std::vector<const XmlElement*> grids = root.childrenNamed("RectilinearGrid");
    if (grids.size() != 1) {
      m_src.fail(root.offset, grids.empty()
                                  ? "<VTKFile type=\"RectilinearGrid\"> has no <RectilinearGrid> element"
                                  : "<VTKFile> has several <RectilinearGrid> elements; keep one");
    }
    return *grids[0];
  }

  Extent parseExtent(const XmlElement& e, const char* attr) const {
    const std::string* text = e.attribute(attr);
    if (!text)
      m_src.fail(e.offset, "<" + e.name + "> has no " + attr + " attribute; expected " + attr +
                               "=\"x0 x1 y0 y1 z0 z1\"");
    Extent ext{};
    std::size_t n = 0, i = 0;
    const std::string& s = *text;
    for (std::string_view token = nextToken(s, i); !token.empty(); token = nextToken(s, i)) {
      long long v = 0;
      if (n == 6 || !parseInteger(token, v)) n = 7;
      if (n < 6) ext[n] = v;
      ++n;
    }
    if (n != 6)
      m_src.fail(e.offset, std::string(attr) + "=\"" + s + "\" of <" + e.name +
                               "> is not six integers (x0 x1 y0 y1 z0 z1)");
    return ext;
  }

  const XmlElement& parsePiece(const XmlElement& grid) {
    const std::vector<const XmlElement*> pieces = grid.childrenNamed("Piece");
    if (pieces.empty()) m_src.fail(grid.offset, "<RectilinearGrid> has no <Piece>; the file holds no data");
    if (pieces.size() > 1) {
      m_src.fail(pieces[1]->offset, "<RectilinearGrid> has " + std::to_string(pieces.size()) +
                                        " <Piece> elements, but only single-piece files are supported; "
                                        "re-save the data set as one piece (vtkXMLRectilinearGridWriter "
                                        "NumberOfPieces = 1)");
    }
    const XmlElement& piece = *pieces[0];
    const Extent ext = parseExtent(piece, "Extent");
    m_extentText = *piece.attribute("Extent");
    if (grid.attribute("WholeExtent") && parseExtent(grid, "WholeExtent") != ext) {
      m_src.fail(piece.offset, "the Piece Extent \"" + m_extentText +
                                   "\" covers only part of the WholeExtent \"" +
                                   *grid.attribute("WholeExtent") +
                                   "\"; the other pieces are in other files (a .pvtr data set); merge them "
                                   "into one .vtr");
    }
    for (int a = 0; a < 3; ++a) {
      const long long lo = ext[std::size_t(2 * a)], hi = ext[std::size_t(2 * a + 1)];
      const long long n = hi - lo + 1;
      const std::string axis = std::string("n") + kAxis[std::size_t(a)] + " = " + std::to_string(n);
      if (hi < lo || n < 2 || n > INT_MAX) {
        m_src.fail(piece.offset, "the Piece Extent \"" + m_extentText + "\" gives " + axis +
                                     " nodes, but every axis needs at least 2 nodes (and at most " +
                                     std::to_string(INT_MAX) + ")");
      }
      m_dims[std::size_t(a)] = int(n);
    }
    std::size_t nodes = 0;
    if (__builtin_mul_overflow(std::size_t(m_dims[0]), std::size_t(m_dims[1]), &nodes) ||
        __builtin_mul_overflow(nodes, std::size_t(m_dims[2]), &nodes) || nodes > SIZE_MAX / 8)
      m_src.fail(piece.offset, "the Piece Extent \"" + m_extentText + "\" has too many points");
    return piece;
  }

  std::array<std::vector<double>, 3> readCoordinates(const XmlElement& piece,
                                                     const VtrArrayDecoder& decoder) const {
    const XmlElement* c = piece.firstChild("Coordinates");
    if (!c) {
      m_src.fail(piece.offset,
                 "<Piece> has no <Coordinates>; a RectilinearGrid needs three DataArrays "
                 "with the x, y and z node coordinates");
    }
    const std::vector<const XmlElement*> arrays = c->childrenNamed("DataArray");
    if (arrays.size() != 3) {
      m_src.fail(c->offset, "<Coordinates> has " + std::to_string(arrays.size()) +
                                " DataArray(s), expected 3 (x, y and z node coordinates)");
    }
    std::array<std::vector<double>, 3> coords;
    for (std::size_t a = 0; a < 3; ++a) {
      const XmlElement& e = *arrays[a];
      const char letter = kAxis[a];
      const std::string what = std::string(1, letter) + " coordinates (Coordinates DataArray " +
                               std::to_string(a + 1) + " '" + arrayName(e) + "')";
      if (components(e) != 1) {
        m_src.fail(e.offset,
                   what + " has " + std::to_string(components(e)) + " components; coordinates have 1");
      }
      const VtrArrayRequest req{&e, what, std::size_t(m_dims[a]),
                                "the Piece Extent \"" + m_extentText + "\" gives n" + letter + " = " +
                                    std::to_string(m_dims[a]) + " nodes"};
      coords[a] = decoder.readDoubles(req);
      if (const std::string problem = coordinateProblem(coords[a], int(a), what); !problem.empty())
        m_src.fail(e.offset, problem);
    }
    return coords;
  }

  const XmlElement& selectArray(const XmlElement& piece, bool cells) const {
    const std::string section = cells ? "CellData" : "PointData";
    const XmlElement* pd = piece.firstChild(section);
    const std::vector<const XmlElement*> arrays =
        pd ? pd->childrenNamed("DataArray") : std::vector<const XmlElement*>{};
    if (arrays.empty())
      m_src.fail(pd ? pd->offset : piece.offset,
                 "the piece has no PointData or CellData arrays; there is no scalar field to read");
    const std::string* scalars = pd->attribute("Scalars");
    const std::string name = !m_wanted.empty() ? m_wanted : scalars ? *scalars : std::string();
    const XmlElement* chosen = nullptr;
    if (!name.empty()) {
      for (const XmlElement* e : arrays)
        if (arrayName(*e) == name) chosen = e;
      if (!chosen) {
        m_src.fail(pd->offset, (m_wanted.empty() ? section + " Scalars=\"" + name + "\" names no array"
                                                 : "no " + section + " array named '" + name + "'") +
                                   "; available: " + describeArrays(arrays));
      }
    } else {
      for (const XmlElement* e : arrays)
        if (!chosen && components(*e) == 1) chosen = e;
      if (!chosen) {
        m_src.fail(pd->offset, section + " has no single-component array (found " + describeArrays(arrays) +
                                   "); only scalar fields can be read");
      }
    }
    if (components(*chosen) != 1) {
      m_src.fail(chosen->offset,
                 section + " array '" + name + "' has " + std::to_string(components(*chosen)) +
                     " components, but only single-component scalars are supported; pick a scalar "
                     "array (available: " +
                     describeArrays(arrays) + ")");
    }
    return *chosen;
  }

  int components(const XmlElement& e) const {
    const std::string* n = e.attribute("NumberOfComponents");
    if (!n) return 1;
    long long v = 0;
    if (!parseInteger(*n, v) || v < 1 || v > INT_MAX) {
      m_src.fail(e.offset, describeElement(e) + ": NumberOfComponents " + quoteForMessage(*n) +
                               " is not a positive integer");
    }
    return int(v);
  }

  std::string describeArrays(const std::vector<const XmlElement*>& arrays) const {
    std::string out;
    for (const XmlElement* e : arrays) {
      const int n = components(*e);
      out += (out.empty() ? "'" : ", '") + arrayName(*e) + "'" +
             (n == 1 ? std::string() : " (" + std::to_string(n) + " components)");
    }
    return out;
  }

  static std::string arrayName(const XmlElement& e) {
    const std::string* n = e.attribute("Name");
    return n ? *n : std::string();
  }

  XmlSource m_src;
  std::string m_wanted;
  XmlDocument m_doc;
  VtrEncodingInfo m_enc;
  std::array<int, 3> m_dims{};
  std::string m_extentText;
};

}  // namespace
}  // namespace detail

namespace detail {
RectilinearArray readVtrArray(const std::filesystem::path& file, const std::string& arrayName) {
  const FileBytes bytes(file, "a .vtr file");
  return VtrParser(file, bytes.bytes(), arrayName).parse();
}
}  // namespace detail

ScalarField readVtr(const std::filesystem::path& file, const std::string& arrayName) {
  return detail::nodeField(detail::readVtrArray(file, arrayName));
}

}  // namespace voxsurf
