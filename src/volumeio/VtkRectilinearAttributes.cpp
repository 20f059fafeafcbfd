// Legacy VTK attribute sections (POINT_DATA / CELL_DATA): selecting the wanted point array
// and stepping over every other kind of array.
#include "base/Error.h"
#include "base/FileBytes.h"
#include "base/HugePages.h"
#include "volumeio/VtkRectilinearParser.h"
#include "volumeio/VtkText.h"

namespace voxsurf::detail {
namespace {

// Keywords that may legitimately follow an attribute array.
constexpr std::array<const char*, 15> kAttributeKeywords{
    "SCALARS",       "VECTORS",      "NORMALS",  "TENSORS",  "TENSORS6",   "TEXTURE_COORDINATES",
    "COLOR_SCALARS", "LOOKUP_TABLE", "FIELD",    "METADATA", "GLOBAL_IDS", "PEDIGREE_IDS",
    "EDGE_FLAGS",    "POINT_DATA",   "CELL_DATA"};

}  // namespace

/// Attribute arrays up to the next POINT_DATA/CELL_DATA or the end of the file. Returns true
/// as soon as the wanted array has been read (the rest of the file is not parsed).
bool RectilinearParser::parseSection(std::size_t count, bool pointData) {
  const char* section = pointData ? "POINT_DATA" : "CELL_DATA";
  for (;;) {
    const std::string_view next = m_in.peekToken();
    if (next.empty() || iequals(next, "POINT_DATA") || iequals(next, "CELL_DATA")) return false;
    const Tokens t = m_in.nextLineTokens();
    if (iequals(t[0], "SCALARS")) {
      if (parseScalars(t, count, pointData)) return true;
    } else if (iequals(t[0], "FIELD")) {
      if (parseField(t, count, pointData)) return true;
    } else if (iequals(t[0], "METADATA")) {
      skipMetadata();
    } else {
      skipAttribute(t, count, section);
    }
  }
}

bool RectilinearParser::parseScalars(const Tokens& t, std::size_t count, bool pointData) {
  constexpr const char* kUsage = "SCALARS name type [numComp]";
  if (t.size() < 3) expectTokens(t, 3, kUsage);
  const std::string name = decodeVtkName(t[1]);
  const std::string what = "SCALARS " + quoteForMessage(name);
  std::size_t next = 3;
  long long numComp = 1;
  if (t.size() > next && !iequals(t[next], "LOOKUP_TABLE")) {
    if (!parseInteger(t[next], numComp) || numComp < 1)
      m_in.fail(what + ": the component count " + quoteForMessage(t[next]) + " is not a positive integer");
    ++next;
  }
  bool haveTable = false;
  if (t.size() > next) {
    if (!iequals(t[next], "LOOKUP_TABLE") || t.size() != next + 2) expectTokens(t, next, kUsage);
    haveTable = true;
  }
  const VtkType type = parseType(t[2], what);
  // "LOOKUP_TABLE name" normally sits on its own line; VTK requires it, we tolerate its absence.
  if (!haveTable && iequals(m_in.peekToken(), "LOOKUP_TABLE")) {
    const std::size_t scalarsLine = m_in.lineMark();
    const Tokens table = m_in.nextLineTokens();
    if (table.size() != 2) expectTokens(table, 2, "LOOKUP_TABLE name (after SCALARS)");
    m_in.setLineMark(scalarsLine);  // data errors cite the SCALARS line
  }
  const std::size_t components = std::size_t(numComp);
  if (pointData) {
    m_available.push_back(what + (components == 1 ? "" : " (" + std::to_string(components) + " components)"));
  }
  if (!pointData) m_available.push_back("CELL_DATA " + what);
  // The first (or the named) single-component cell array, used if no point array is selected.
  const bool keepCells = !pointData && components == 1 && m_cellValues.empty() && !m_selected &&
                         (m_wanted.empty() || name == m_wanted) && isNumericVtkType(type);
  if (keepCells) {
    m_in.requireRoom(type, count, what);
    m_cellValues.resize(count);
    m_in.readValues(type, count, m_cellValues.data(), what);
    m_cellName = name;
    return false;
  }
  const bool select = pointData && !m_selected && (m_wanted.empty() || name == m_wanted);
  if (!select) {
    m_in.skipValues(type, multiply(count, components, what), what);
    return false;
  }
  if (components != 1) {
    m_in.fail(what + " has " + std::to_string(components) +
              " components, but only single-component scalars are supported; select a "
              "single-component array by name or extract one component and save again");
  }
  readSelected(type, count, name, what);
  return true;
}

bool RectilinearParser::parseField(const Tokens& t, std::size_t count, bool pointData) {
  expectTokens(t, 3, "FIELD name numArrays");
  const std::string fieldWhat = "FIELD " + quoteForMessage(decodeVtkName(t[1]));
  const std::size_t arrays = parseCount(t[2], fieldWhat);
  for (std::size_t a = 0; a < arrays; ++a) {
    const Tokens h = m_in.nextLineTokens();
    if (h.empty()) {
      m_in.fail(fieldWhat + ": truncated data: expected " + std::to_string(arrays) + " arrays, found " +
                std::to_string(a) + " before the end of the file");
    }
    if (h.size() == 1 && iequals(h[0], "NULL_ARRAY")) continue;
    expectTokens(h, 4, "arrayName numComponents numTuples type (an array of a FIELD)");
    const std::string name = decodeVtkName(h[0]);
    const std::string what = "FIELD array " + quoteForMessage(name);
    const std::size_t components = parseCount(h[1], what);
    const std::size_t tuples = parseCount(h[2], what);
    const VtkType type = parseType(h[3], what);
    if (pointData && tuples == count) {
      m_available.push_back(what +
                            (components == 1 ? "" : " (" + std::to_string(components) + " components)"));
    }
    if (pointData && !m_selected && !m_wanted.empty() && name == m_wanted) {
      if (tuples != count) {
        m_in.fail(what + " has " + std::to_string(tuples) + " tuples but POINT_DATA has " +
                  std::to_string(count) + " points; choose an array with one value per node");
      }
      if (components != 1) {
        m_in.fail(what + " has " + std::to_string(components) +
                  " components, but only single-component scalars are supported");
      }
      readSelected(type, count, name, what);
      m_checkTail = a + 1 == arrays;
      return true;
    }
    m_in.skipValues(type, multiply(components, tuples, what), what);
    skipMetadataIfPresent();
  }
  return false;
}

void RectilinearParser::skipAttribute(const Tokens& t, std::size_t count, const char* section) {
  const std::string_view kw = t[0];
  const std::string what = std::string(kw) + (t.size() > 1 ? " " + quoteForMessage(decodeVtkName(t[1])) : "");
  std::size_t perTuple = 0;  // values per point/cell, for the typed attributes
  if (iequals(kw, "LOOKUP_TABLE") || iequals(kw, "COLOR_SCALARS")) {
    // Stored as floats in ASCII and as unsigned bytes in BINARY.
    expectTokens(t, 3, iequals(kw, "LOOKUP_TABLE") ? "LOOKUP_TABLE name size" : "COLOR_SCALARS name nValues");
    const std::size_t n = iequals(kw, "LOOKUP_TABLE") ? multiply(parseCount(t[2], what), 4, what)
                                                      : multiply(count, parseCount(t[2], what), what);
    if (m_in.binary())
      m_in.skipBytes(n, what);
    else
      m_in.skipValues(VtkType::Float, n, what);
    return;
  }
  if (iequals(kw, "VECTORS") || iequals(kw, "NORMALS"))
    perTuple = 3;
  else if (iequals(kw, "TENSORS"))
    perTuple = 9;
  else if (iequals(kw, "TENSORS6"))
    perTuple = 6;
  else if (iequals(kw, "GLOBAL_IDS") || iequals(kw, "PEDIGREE_IDS") || iequals(kw, "EDGE_FLAGS"))
    perTuple = 1;
  if (perTuple > 0) {
    expectTokens(t, 3, (std::string(kw) + " name type").c_str());
    m_in.skipValues(parseType(t[2], what), multiply(count, perTuple, what), what);
    return;
  }
  if (iequals(kw, "TEXTURE_COORDINATES")) {
    expectTokens(t, 4, "TEXTURE_COORDINATES name dim type");
    const std::size_t n = multiply(count, parseCount(t[2], what), what);
    m_in.skipValues(parseType(t[3], what), n, what);
    return;
  }
  m_in.fail("unexpected keyword " + quoteForMessage(kw) + " in the " + section +
            " section; expected SCALARS, VECTORS, NORMALS, TENSORS, TEXTURE_COORDINATES, "
            "COLOR_SCALARS, LOOKUP_TABLE, FIELD, POINT_DATA or CELL_DATA");
}

void RectilinearParser::readSelected(VtkType type, std::size_t count, const std::string& name,
                                     const std::string& what) {
  if (!isNumericVtkType(type)) {
    m_in.fail(what + ": unsupported data type '" + vtkTypeName(type) + "' for scalars; use one of " +
              numericVtkTypeNames());
  }
  m_in.requireRoom(type, count, what);
  m_values.reserve(count);
  adviseHugePages(m_values.data(), count * sizeof(float));
  m_values.resize(count);
  m_in.readValues(type, count, m_values.data(), what);
  m_selected = true;
  m_selectedName = name;
  m_selectedWhat = what;
}

/// After the selected array only whitespace or a keyword may follow; anything else means the
/// array holds more values than declared (or the counts in the header are wrong).
void RectilinearParser::checkAfterSelection() const {
  if (!m_checkTail) return;
  const std::string_view next = m_in.peekToken();
  if (next.empty()) return;
  for (const char* kw : kAttributeKeywords)
    if (iequals(next, kw)) return;
  m_in.fail(m_selectedWhat + ": unexpected " + quoteForMessage(next) + " after its " +
            std::to_string(m_values.size()) + " values; the array holds more values than POINT_DATA " +
            "declares, or the file is corrupt");
}

void RectilinearParser::failNoArray() const {
  std::string problem;
  if (!m_sawPointData && m_sawCellData) {
    problem =
        "the file has CELL_DATA but no POINT_DATA; point data (one value per grid node) is required. "
        "Convert the cell data to point data (e.g. ParaView's 'Cell Data to Point Data') and save again";
  } else if (!m_sawPointData) {
    if (!m_haveDims) problem = "DIMENSIONS is missing";
    for (int a = 0; a < 3 && problem.empty(); ++a)
      if (!m_haveCoords[std::size_t(a)]) problem = std::string(kCoordKeyword[std::size_t(a)]) + " is missing";
    if (problem.empty())
      problem = "the file has no POINT_DATA section; a POINT_DATA SCALARS array is required";
  } else {
    std::string list;
    for (const auto& a : m_available) list += (list.empty() ? "" : ", ") + a;
    if (list.empty()) list = "none";
    if (m_wanted.empty()) {
      problem = "POINT_DATA has no SCALARS array (point arrays found: " + list +
                "); select a FIELD array by name "
                "or save the values as SCALARS";
    } else {
      problem = "no POINT_DATA array named " + quoteForMessage(m_wanted) + "; available: " + list;
    }
  }
  throw InputError(path() + ": " + problem);
}

}  // namespace voxsurf::detail
