#pragma once
// Internal to meshio: a PLY header parsed the way OpenMesh's PLY reader tokenises it, with the
// checks that reader lacks (it loops forever on a header cut before end_header, indexes an
// empty element list for a property before any element, and misplaces binary data after a
// comment or trailing blanks before end_header). Used by the PLY pre-check (PlyCheck.cpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "meshio/TextTokens.h"

namespace voxsurf::detail::ply {

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
std::size_t sizeOf(Type t);
bool isFloat(Type t);
bool isSigned(Type t);

/// How OpenMesh's ASCII reader reads a property's value(s) (`>> float`, `>> int`, `>> string`),
/// and which ones are vertex indices.
enum class Role { Coordinate, Color, Indices, TexcoordList, TexNumber, Skipped };

struct Property {
  std::string name;
  Type type = Type::Float32;      ///< value type; for a list, the entry type
  std::optional<Type> countType;  ///< set for a list
  Role role = Role::Skipped;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;  ///< of its 'element' line
  std::vector<Property> properties;
};

struct Header {
  enum class Format { Ascii, BinaryLittleEndian, BinaryBigEndian } format = Format::Ascii;
  std::vector<Element> elements;  ///< in file order, up to and including 'face' (OpenMesh stops there)
  std::uint64_t bodyOffset = 0;   ///< first byte after the end_header line
  std::optional<std::size_t> vertexElement, faceElement;
};

/// Parses the header from `in` (positioned at the start; `t` reads it). nullopt when the first
/// line is not "ply" (OpenMesh refuses such a file itself). Throws InputError naming `file`.
std::optional<Header> parseHeader(TokenReader& t, const std::filesystem::path& file);

}  // namespace voxsurf::detail::ply
