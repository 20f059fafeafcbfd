// Reader for legacy VTK RECTILINEAR_GRID files: file header, grid structure and the build of
// the ScalarField. See docs/formats/vtk-rectilinear.md.
#include "volumeio/VtkRectilinear.h"

#include <climits>

#include "base/Error.h"
#include "volumeio/CellToNodes.h"
#include "base/FileBytes.h"
#include "volumeio/NodeCoordinates.h"
#include "volumeio/VtkRectilinearParser.h"
#include "volumeio/VtkText.h"

namespace voxsurf {
namespace detail {
namespace {
constexpr std::array<char, 3> kAxis{'x', 'y', 'z'};
}  // namespace

RectilinearArray RectilinearParser::parse() {
  parsePreamble();
  for (;;) {
    const Tokens t = m_in.nextLineTokens();
    if (t.empty()) break;
    const std::string_view kw = t[0];
    if (iequals(kw, "DIMENSIONS")) {
      parseDimensions(t);
    } else if (iequals(kw, kCoordKeyword[0]) || iequals(kw, kCoordKeyword[1]) ||
               iequals(kw, kCoordKeyword[2])) {
      parseCoordinates(iequals(kw, kCoordKeyword[0]) ? 0 : iequals(kw, kCoordKeyword[1]) ? 1 : 2, t);
    } else if (iequals(kw, "FIELD")) {
      parseField(t, 0, false);
    } else if (iequals(kw, "METADATA")) {
      skipMetadata();
    } else if (iequals(kw, "POINT_DATA")) {
      if (parseSection(parseSectionHeader(t, true), true)) {
        checkAfterSelection();
        break;
      }
    } else if (iequals(kw, "CELL_DATA")) {
      parseSection(parseSectionHeader(t, false), false);
    } else {
      m_in.fail("unexpected keyword " + quoteForMessage(kw) +
                " in the RECTILINEAR_GRID data set; expected DIMENSIONS, X_COORDINATES, "
                "Y_COORDINATES, Z_COORDINATES, FIELD, POINT_DATA or CELL_DATA");
    }
  }
  if (!m_selected && !m_cellValues.empty()) {
    // Cell-centred data (finite-volume output): averaged to the nodes (CellToNodes.h) or
    // constant per cell, as the caller chooses.
    m_values = std::move(m_cellValues);
    m_cells = true;
    m_selected = true;
    m_selectedName = m_cellName;
  }
  if (!m_selected) failNoArray();
  return build();
}

void RectilinearParser::parsePreamble() {
  std::string_view line;
  if (!m_in.nextRawLine(line))
    m_in.fail("the file is empty; expected a legacy VTK file starting with '# vtk DataFile Version 3.0'");
  constexpr std::string_view kMagic = "# vtk DataFile Version";
  if (line.size() < kMagic.size() || !iequals(line.substr(0, kMagic.size()), kMagic)) {
    if (line.find("<?xml") != std::string_view::npos || line.find("<VTKFile") != std::string_view::npos) {
      m_in.fail(
          "not a legacy VTK file: this is an XML VTK file; a RectilinearGrid is read as .vtr, so "
          "give the file the .vtr extension (.vti image data is not supported)");
    }
    m_in.fail("not a legacy VTK file: the first line is " + quoteForMessage(line) +
              ", expected '# vtk DataFile Version x.y'");
  }
  if (!m_in.nextRawLine(line)) m_in.fail("the file ends after the header line; expected a title line");
  const Tokens format = m_in.nextLineTokens();
  if (format.size() != 1 || !(iequals(format[0], "ASCII") || iequals(format[0], "BINARY"))) {
    m_in.fail("expected ASCII or BINARY on the line after the title, found " +
              (format.empty() ? std::string("the end of the file") : quoteForMessage(format[0])));
  }
  m_in.setBinary(iequals(format[0], "BINARY"));
  const Tokens dataset = m_in.nextLineTokens();
  if (dataset.empty() || !iequals(dataset[0], "DATASET") || dataset.size() != 2) {
    m_in.fail("expected 'DATASET RECTILINEAR_GRID', found " +
              (dataset.empty() ? std::string("the end of the file") : quoteForMessage(dataset[0])));
  }
  if (!iequals(dataset[1], "RECTILINEAR_GRID")) {
    m_in.fail("the data set type is " + std::string(dataset[1]) +
              ", but only RECTILINEAR_GRID is supported; re-export the volume as a rectilinear grid");
  }
}

void RectilinearParser::parseDimensions(const Tokens& t) {
  expectTokens(t, 4, "DIMENSIONS nx ny nz");
  if (m_haveDims) m_in.fail("DIMENSIONS appears twice; keep one");
  const std::string dims =
      "DIMENSIONS " + std::string(t[1]) + " " + std::string(t[2]) + " " + std::string(t[3]);
  for (int a = 0; a < 3; ++a) {
    long long n = 0;
    if (!parseInteger(t[std::size_t(a) + 1], n))
      m_in.fail(dims + ": " + quoteForMessage(t[std::size_t(a) + 1]) + " is not an integer");
    const std::string axis = std::string("n") + kAxis[std::size_t(a)] + " = " + std::to_string(n);
    if (n <= 0) m_in.fail(dims + ": " + axis + " is not positive; every axis needs at least 2 nodes");
    if (n == 1) {
      m_in.fail(dims + ": " + axis +
                ", but every axis needs at least 2 nodes (a volume needs at least "
                "one cell along each axis)");
    }
    if (n > INT_MAX) m_in.fail(dims + ": " + axis + " is too large");
    m_dims[std::size_t(a)] = int(n);
  }
  multiply(multiply(std::size_t(m_dims[0]), std::size_t(m_dims[1]), dims), std::size_t(m_dims[2]), dims);
  m_haveDims = true;
}

void RectilinearParser::parseCoordinates(int axis, const Tokens& t) {
  const std::string kw = kCoordKeyword[std::size_t(axis)];
  const char letter = kAxis[std::size_t(axis)];
  expectTokens(t, 3, (kw + " n type").c_str());
  if (!m_haveDims) m_in.fail(kw + " comes before DIMENSIONS; DIMENSIONS must come first");
  if (m_haveCoords[std::size_t(axis)]) m_in.fail(kw + " appears twice; keep one");
  const std::size_t n = parseCount(t[1], kw);
  const VtkType type = parseType(t[2], kw);
  if (!isNumericVtkType(type)) {
    m_in.fail(kw + ": unsupported data type " + quoteForMessage(t[2]) + "; use one of " +
              numericVtkTypeNames());
  }
  const int expected = m_dims[std::size_t(axis)];
  if (n != std::size_t(expected)) {
    m_in.fail(kw + " has " + std::to_string(n) + " values but DIMENSIONS gives n" + letter + " = " +
              std::to_string(expected) + "; the counts must match");
  }
  std::vector<double>& c = m_coords[std::size_t(axis)];
  c.resize(n);
  m_in.readValues(type, n, c.data(), kw);
  if (const std::string problem = coordinateProblem(c, axis, kw); !problem.empty()) m_in.fail(problem);
  m_haveCoords[std::size_t(axis)] = true;
  skipMetadataIfPresent();
}

void RectilinearParser::requireGrid(const char* before) const {
  if (!m_haveDims) m_in.fail(std::string("DIMENSIONS is missing; it must come before ") + before);
  for (int a = 0; a < 3; ++a) {
    if (!m_haveCoords[std::size_t(a)])
      m_in.fail(std::string(kCoordKeyword[std::size_t(a)]) + " is missing; it must come before " + before);
  }
}

std::size_t RectilinearParser::parseSectionHeader(const Tokens& t, bool pointData) {
  const char* kw = pointData ? "POINT_DATA" : "CELL_DATA";
  expectTokens(t, 2, pointData ? "POINT_DATA n" : "CELL_DATA n");
  const std::size_t count = parseCount(t[1], kw);
  if (!pointData) {
    m_sawCellData = true;
    requireGrid("CELL_DATA");
    const std::size_t cells =
        std::size_t(m_dims[0] - 1) * std::size_t(m_dims[1] - 1) * std::size_t(m_dims[2] - 1);
    if (count != cells) {
      m_in.fail("CELL_DATA " + std::to_string(count) + " does not match DIMENSIONS " +
                std::to_string(m_dims[0]) + " x " + std::to_string(m_dims[1]) + " x " +
                std::to_string(m_dims[2]) + ", which has " + std::to_string(m_dims[0] - 1) + " x " +
                std::to_string(m_dims[1] - 1) + " x " + std::to_string(m_dims[2] - 1) + " = " +
                std::to_string(cells) + " cells; the cell count must be (nx-1)*(ny-1)*(nz-1)");
    }
    return count;
  }
  requireGrid("POINT_DATA");
  const std::size_t nodes = std::size_t(m_dims[0]) * std::size_t(m_dims[1]) * std::size_t(m_dims[2]);
  if (count != nodes) {
    m_in.fail("POINT_DATA " + std::to_string(count) + " does not match DIMENSIONS " +
              std::to_string(m_dims[0]) + " x " + std::to_string(m_dims[1]) + " x " +
              std::to_string(m_dims[2]) + " = " + std::to_string(nodes) +
              " nodes; the point count must be nx*ny*nz");
  }
  m_sawPointData = true;
  return count;
}

// METADATA (VTK >= 8) follows an array: lines up to the next blank line.
void RectilinearParser::skipMetadata() {
  std::string_view line;
  while (m_in.nextRawLine(line)) {
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) return;
  }
}

void RectilinearParser::skipMetadataIfPresent() {
  if (!iequals(m_in.peekToken(), "METADATA")) return;
  m_in.nextLineTokens();
  skipMetadata();
}

RectilinearArray RectilinearParser::build() {
  try {
    Lattice lattice(std::move(m_coords[0]), std::move(m_coords[1]), std::move(m_coords[2]));
    return RectilinearArray{std::move(lattice), std::move(m_values), m_cells, m_selectedName};
  } catch (const InputError& e) {
    throw InputError(path() + ": " + e.what());
  }
}

std::size_t RectilinearParser::parseCount(std::string_view token, const std::string& what) const {
  long long n = 0;
  if (!parseInteger(token, n) || n < 0)
    m_in.fail(what + ": the count " + quoteForMessage(token) + " is not a non-negative integer");
  return std::size_t(n);
}

std::size_t RectilinearParser::multiply(std::size_t a, std::size_t b, const std::string& what) const {
  std::size_t r = 0;
  if (__builtin_mul_overflow(a, b, &r))
    m_in.fail(what + ": the value count " + std::to_string(a) + " x " + std::to_string(b) + " is too large");
  return r;
}

VtkType RectilinearParser::parseType(std::string_view token, const std::string& what) const {
  VtkType type;
  if (!parseVtkType(token, type)) {
    m_in.fail(what + ": unsupported data type " + quoteForMessage(token) + "; use one of " +
              numericVtkTypeNames());
  }
  return type;
}

void RectilinearParser::expectTokens(const Tokens& t, std::size_t n, const char* usage) const {
  if (t.size() == n) return;
  std::string line;
  for (auto tok : t) line += (line.empty() ? "" : " ") + std::string(tok);
  m_in.fail("malformed line " + quoteForMessage(line) + "; expected '" + usage + "'");
}

}  // namespace detail

namespace detail {
RectilinearArray readVtkRectilinearArray(const std::filesystem::path& file, const std::string& arrayName) {
  const FileBytes bytes(file, "a .vtk file");
  return RectilinearParser(file, bytes.bytes(), arrayName).parse();
}
}  // namespace detail

ScalarField readVtkRectilinear(const std::filesystem::path& file, const std::string& arrayName) {
  return detail::nodeField(detail::readVtkRectilinearArray(file, arrayName));
}

}  // namespace voxsurf
