#pragma once
// Internal to volumeio: the legacy VTK RECTILINEAR_GRID parser. Grid structure (header,
// DIMENSIONS, coordinates) is in VtkRectilinear.cpp; POINT_DATA/CELL_DATA attribute sections
// (selection and skipping of arrays) are in VtkRectilinearAttributes.cpp.
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "field/ScalarField.h"
#include "volumeio/CellToNodes.h"
#include "volumeio/VtkCursor.h"

namespace voxsurf::detail {

using Tokens = std::vector<std::string_view>;

inline constexpr std::array<const char*, 3> kCoordKeyword{"X_COORDINATES", "Y_COORDINATES", "Z_COORDINATES"};

/// Parses one file held in memory; `wanted` is the point array to read (empty: the first
/// POINT_DATA SCALARS). Parsing stops right after the wanted array.
class RectilinearParser {
 public:
  RectilinearParser(const std::filesystem::path& file, std::string_view text, std::string wanted)
      : m_in(text, file), m_wanted(std::move(wanted)) {}
  RectilinearArray parse();

 private:
  void parsePreamble();
  void parseDimensions(const Tokens& t);
  void parseCoordinates(int axis, const Tokens& t);
  void requireGrid(const char* before) const;
  std::size_t parseSectionHeader(const Tokens& t, bool pointData);
  bool parseSection(std::size_t count, bool pointData);
  bool parseScalars(const Tokens& t, std::size_t count, bool pointData);
  bool parseField(const Tokens& t, std::size_t count, bool pointData);
  void skipAttribute(const Tokens& t, std::size_t count, const char* section);
  void readSelected(VtkType type, std::size_t count, const std::string& name, const std::string& what);
  void skipMetadata();
  void skipMetadataIfPresent();
  void checkAfterSelection() const;
  [[noreturn]] void failNoArray() const;
  RectilinearArray build();

  std::size_t parseCount(std::string_view token, const std::string& what) const;
  std::size_t multiply(std::size_t a, std::size_t b, const std::string& what) const;
  VtkType parseType(std::string_view token, const std::string& what) const;
  void expectTokens(const Tokens& t, std::size_t n, const char* usage) const;
  std::string path() const { return m_in.file().string(); }

  VtkCursor m_in;
  std::string m_wanted;  ///< empty: the first POINT_DATA SCALARS array
  std::array<int, 3> m_dims{};
  bool m_haveDims = false;
  std::array<std::vector<double>, 3> m_coords;
  std::array<bool, 3> m_haveCoords{};
  bool m_sawPointData = false;
  bool m_sawCellData = false;
  std::vector<std::string> m_available;  ///< point arrays seen, described for messages
  bool m_selected = false;
  bool m_checkTail = true;  ///< false when the selection stopped inside a FIELD block
  std::string m_selectedName;
  std::string m_selectedWhat;
  std::vector<float> m_values;
  std::vector<float> m_cellValues;  ///< the CELL_DATA array used when no point array is selected
  bool m_cells = false;             ///< m_values holds m_cellValues (no point array selected)
  std::string m_cellName;
};

}  // namespace voxsurf::detail
