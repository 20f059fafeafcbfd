#include "meshio/PlyHeader.h"

#include <fstream>
#include <limits>
#include <string_view>

#include "base/Error.h"
#include "meshio/MeshFileChecks.h"

namespace voxsurf::detail::ply {
namespace {

namespace fs = std::filesystem;

std::optional<Type> typeNamed(std::string_view s) {
  if (s == "char" || s == "int8") return Type::Int8;
  if (s == "uchar" || s == "uint8") return Type::UInt8;
  if (s == "short" || s == "int16") return Type::Int16;
  if (s == "ushort" || s == "uint16") return Type::UInt16;
  if (s == "int" || s == "int32") return Type::Int32;
  if (s == "uint" || s == "uint32") return Type::UInt32;
  if (s == "float" || s == "float32") return Type::Float32;
  if (s == "double" || s == "float64") return Type::Float64;
  return std::nullopt;
}

Role roleOf(const std::string& element, const std::string& name, bool list) {
  if (element == "vertex" && !list) {
    for (const char* c : {"x", "y", "z", "nx", "ny", "nz", "u", "s", "v", "t"})
      if (name == c) return Role::Coordinate;
    for (const char* c : {"red", "green", "blue", "diffuse_red", "diffuse_green", "diffuse_blue", "alpha"})
      if (name == c) return Role::Color;
  }
  if (element == "face") {
    if (list && (name == "vertex_indices" || name == "vertex_index")) return Role::Indices;
    if (list && name == "texcoord") return Role::TexcoordList;
    if (!list && (name == "red" || name == "green" || name == "blue" || name == "alpha")) return Role::Color;
    if (!list && name == "texnumber") return Role::TexNumber;
  }
  return Role::Skipped;
}

class HeaderParser {
 public:
  HeaderParser(TokenReader& t, const fs::path& file) : m_t(t), m_file(file) {}

  [[noreturn]] void fail(const std::string& what) {
    const bool cut = m_t.lastLine() && !m_t.lineHasMore();
    throw InputError(quotedMeshFile(m_file) + ": line " + std::to_string(m_t.line()) + ": " + what +
                     (cut ? "; the file ends there, before 'end_header' (truncated?)" : ""));
  }

  std::string_view word(const char* what) {
    std::string_view w;
    if (!m_t.nextOnLine(w)) fail("the header line ends before its " + std::string(what));
    return w;
  }
  void endOfLine() {
    std::string_view extra;
    if (m_t.nextOnLine(extra))
      fail("unexpected '" + excerpt(extra, 20) + "' at the end of the header line '" + excerpt(m_t.text()) +
           "'");
  }

  Header parse() {
    Header h;
    std::string_view keyword;
    if (!m_t.next(keyword) || keyword != "format")
      fail("the second header line must be 'format <ascii|binary_...> 1.0'");
    const std::string_view format = word("format");
    if (format == "ascii")
      h.format = Header::Format::Ascii;
    else if (format == "binary_little_endian")
      h.format = Header::Format::BinaryLittleEndian;
    else if (format == "binary_big_endian")
      h.format = Header::Format::BinaryBigEndian;
    else
      fail("unknown PLY format '" + excerpt(format, 30) +
           "' (ascii, binary_little_endian or binary_big_endian)");
    if (!parseFloatToken(word("version"))) fail("the PLY version is not a number");
    endOfLine();

    bool seenVertex = false, seenFace = false;
    for (;;) {
      const std::uint64_t keywordStart = m_t.offset();  // where OpenMesh's reader stands before `>> keyword`
      if (!m_t.next(keyword)) {
        throw InputError(quotedMeshFile(m_file) + ": the header ends (line " + std::to_string(m_t.line()) +
                         ") without 'end_header'; the file is truncated or not a complete PLY file");
      }
      if (keyword == "end_header") {
        endOfLine();
        m_t.skipRestOfLine();
        h.bodyOffset = m_t.offset();
        if (h.format != Header::Format::Ascii) checkBinaryStart(keywordStart, h.bodyOffset);
        break;
      }
      if (keyword == "comment") {
        m_t.skipRestOfLine();
      } else if (keyword == "obj_info") {
        std::string_view w;
        while (m_t.nextOnLine(w)) {
          if (w == "element" || w == "property" || w == "comment" || w == "end_header" || w == "obj_info")
            fail("OpenMesh's PLY reader would read '" + std::string(w) +
                 "' in this obj_info line as a header keyword; reword the line or make it a comment");
        }
      } else if (keyword == "element") {
        const std::string name(word("element name"));
        const std::string_view countWord = word("element count");
        const auto count = parseIntegerToken(countWord);
        if (!count || *count < 0 || *count > std::numeric_limits<std::uint32_t>::max())
          fail("element count '" + excerpt(countWord, 20) + "' is not a whole number in 0..4294967295");
        endOfLine();
        if (name == "vertex" || name == "face") {
          if (name == "vertex" ? seenVertex : seenFace)
            fail("a second '" + name + "' element; OpenMesh reads one of each");
          (name == "vertex" ? seenVertex : seenFace) = true;
        }
        m_ignoring = h.faceElement.has_value();  // OpenMesh stops reading after the faces
        if (m_ignoring) continue;
        if (name == "face" && !h.vertexElement)
          fail("element 'face' comes before element 'vertex'; OpenMesh's reader needs the vertices first");
        if (name == "vertex") h.vertexElement = h.elements.size();
        if (name == "face") h.faceElement = h.elements.size();
        h.elements.push_back({name, std::uint64_t(*count), m_t.line(), {}});
      } else if (keyword == "property") {
        if (h.elements.empty()) fail("a property before any 'element' line");
        parseProperty(h);
      } else {
        fail("unknown header keyword '" + excerpt(keyword, 20) +
             "' (expected element, property, comment, obj_info or end_header)");
      }
    }
    if (h.faceElement) {
      const Element& face = h.elements[*h.faceElement];
      bool indices = false;
      for (const Property& p : face.properties) indices = indices || p.role == Role::Indices;
      if (!indices) fail("element 'face' has no 'property list ... vertex_indices'");
    }
    return h;
  }

 private:
  void parseProperty(Header& h) {
    const std::string_view first = word("property type");
    Property p;
    const bool list = first == "list";
    if (list) {
      const std::string_view countWord = word("list count type");
      const std::string_view entryWord = word("list entry type");
      p.name = std::string(word("property name"));
      if (countWord != "uchar" && countWord != "uint8" && countWord != "uint16" && countWord != "int") {
        fail("list count type '" + excerpt(countWord, 20) +
             "' is not one OpenMesh's PLY reader supports (uchar, uint8, uint16 or int)");
      }
      p.countType = typeNamed(countWord);
      const auto entry = typeNamed(entryWord);
      if (!entry) fail("unknown list entry type '" + excerpt(entryWord, 20) + "'");
      p.type = *entry;
    } else {
      const std::string_view second = word("property name");
      // OpenMesh accepts "type name" and "name type".
      const auto type = typeNamed(first) ? typeNamed(first) : typeNamed(second);
      if (!type) fail("unknown property type in '" + excerpt(m_t.text()) + "'");
      p.type = *type;
      p.name = std::string(typeNamed(first) ? second : first);
    }
    endOfLine();
    if (m_ignoring) return;  // a property of an element after the faces
    Element& e = h.elements.back();
    p.role = roleOf(e.name, p.name, list);
    if (list && p.role != Role::Indices && p.role != Role::TexcoordList) {
      fail("list property '" + p.name + "' of element '" + e.name +
           "': OpenMesh's PLY reader cannot skip lists other than the face's vertex_indices and texcoord and "
           "would "
           "misread everything after it; remove the property");
    }
    if (p.role == Role::Indices && !e.properties.empty()) {
      fail("'" + p.name +
           "' must be the first property of element 'face'; OpenMesh's reader drops the properties before it "
           "and would misread the faces");
    }
    e.properties.push_back(p);
  }

  /// OpenMesh seeks to the binary data at 12 bytes ("\nend_header\n", 14 with "\r\n") past where
  /// it stood before reading the end_header keyword: right after the previous header token.
  void checkBinaryStart(std::uint64_t keywordStart, std::uint64_t bodyOffset) const {
    std::ifstream in(m_file, std::ios::binary);
    in.seekg(std::streamoff(keywordStart));
    char c[2] = {0, 0};
    in.read(c, 2);
    const std::uint64_t expected = keywordStart + (c[0] == '\r' && c[1] == '\n' ? 14 : 12);
    if (bodyOffset == expected) return;
    throw InputError(
        quotedMeshFile(m_file) + ": OpenMesh's PLY reader would start reading the binary data " +
        std::to_string((long long)(expected) - (long long)(bodyOffset)) +
        " byte(s) off: it expects the line before 'end_header' to be an element or property line "
        "with no trailing blanks, and 'end_header' alone on its line; move comments above the "
        "element lines and remove trailing spaces");
  }

  TokenReader& m_t;
  const fs::path& m_file;
  bool m_ignoring = false;
};

}  // namespace

std::size_t sizeOf(Type t) {
  switch (t) {
    case Type::Int8:
    case Type::UInt8:
      return 1;
    case Type::Int16:
    case Type::UInt16:
      return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32:
      return 4;
    case Type::Float64:
      return 8;
  }
  return 4;
}

bool isFloat(Type t) { return t == Type::Float32 || t == Type::Float64; }
bool isSigned(Type t) { return t == Type::Int8 || t == Type::Int16 || t == Type::Int32 || isFloat(t); }

std::optional<Header> parseHeader(TokenReader& t, const fs::path& file) {
  std::string_view magic;
  if (!t.next(magic) || t.line() != 1 || (magic != "ply" && magic != "PLY") || t.lineHasMore())
    return std::nullopt;
  t.skipRestOfLine();
  return HeaderParser(t, file).parse();
}

}  // namespace voxsurf::detail::ply
