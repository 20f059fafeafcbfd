// VTK XML .vtr: every malformed file gives an InputError naming the file and the problem.
#include <gtest/gtest.h>

#include "volumeio/VtrReader.h"
#include "volumeio/VtrTestFiles.h"
#include "volumeio/VtrWriter.h"

namespace voxsurf {
namespace {

using test::expectInputError;
using test::handVtr;
using test::Payload;
using test::testDir;
using test::TestLayout;
using test::writeFile;

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

/// Writes `text` and expects readVtr to throw an InputError with the path and every part.
void expectVtrError(const std::string& text, std::initializer_list<std::string> parts,
                    const std::string& array = "") {
  const auto file = writeFile(testDir() / "bad.vtr", text);
  test::expectFileError(
      file, [&] { readVtr(file, array); }, parts);
}

/// Offset of the first byte after the '_' of <AppendedData>.
std::size_t dataStart(const std::string& text) { return text.find('_', text.find("<AppendedData")) + 1; }

const TestLayout kAscii{VtrEncoding::Ascii};
const TestLayout kInline{VtrEncoding::Base64};
const TestLayout kInlineZlib{VtrEncoding::Base64, true};
const TestLayout kRaw{VtrEncoding::AppendedRaw};
const TestLayout kRawZlib{VtrEncoding::AppendedRaw, true, true, false, 20};  // 3 blocks: 20 + 20 + 8 bytes
const TestLayout k64{VtrEncoding::AppendedBase64};

// --- What the file is ------------------------------------------------------------------------

TEST(VtrReaderErrors, FileKind) {
  expectInputError([] { readVtr(testDir() / "missing.vtr"); }, {"missing.vtr", "file not found"});
  expectInputError([] { readVtr(testDir()); }, {"is a directory"});
  expectVtrError("", {"the file is empty"});
  expectVtrError("# vtk DataFile Version 3.0\nx\nASCII\n", {"legacy VTK file", "readVtkRectilinear"});
  expectVtrError("hello", {"not a VTK XML file"});
  // Bytes of a byte-order mark and white space only: read past the end before (fuzzing found
  // "\xBF", an out-of-bounds index under UBSan).
  for (const char* text : {"\xBF", "\xEF\xBB\xBF", " \xEF\xBB\xBF\n", "\xBB\xBF \t"})
    expectVtrError(text, {"only white space and byte-order-mark bytes"});
  expectVtrError("<?xml version=\"1.0\"?>\n<Other/>\n", {"line 2", "root element is <Other>"});
  expectVtrError(replaced(handVtr(kAscii), "type=\"RectilinearGrid\"", "type=\"ImageData\""),
                 {"'ImageData' data set, but only RectilinearGrid"});
  expectVtrError(replaced(handVtr(kAscii), "type=\"RectilinearGrid\"", "type=\"Collection\""), {"readPvd"});
  expectVtrError(replaced(handVtr(kRaw), "header_type=\"UInt64\"", "header_type=\"Int32\""),
                 {"header_type 'Int32' is not supported"});
  expectVtrError(replaced(handVtr(kRaw), "byte_order=\"LittleEndian\"", "byte_order=\"Middle\""),
                 {"byte_order 'Middle'"});
  expectVtrError(replaced(handVtr(kRawZlib), "vtkZLibDataCompressor", "vtkBrotliDataCompressor"),
                 {"compressor 'vtkBrotliDataCompressor' is not supported", "vtkZLibDataCompressor",
                  "vtkLZ4DataCompressor", "vtkLZMADataCompressor"});
  // zlib blocks labelled LZ4: decoded as LZ4, and refused as damaged LZ4 data.
  expectVtrError(replaced(handVtr(kRawZlib), "vtkZLibDataCompressor", "vtkLZ4DataCompressor"),
                 {"is not valid LZ4 data"});
  expectVtrError(replaced(handVtr(kRaw), "encoding=\"raw\"", "encoding=\"gzip\""),
                 {"encoding 'gzip' is not supported"});
}

TEST(VtrReaderErrors, MalformedXml) {
  const std::string good = handVtr(kAscii);
  expectVtrError(good.substr(0, good.find("</Coordinates>")),
                 {"the file ends inside <Coordinates>", "truncated"});
  expectVtrError(replaced(good, "</Coordinates>", "</Coords>"), {"</Coords> does not match <Coordinates>"});
  expectVtrError(replaced(good, "Name=\"density\"", "Name=density"), {"not in quotes"});
  expectVtrError(replaced(good, "Name=\"density\"", "Name=\"a&b\""), {"'&' without ';'"});
  expectVtrError(replaced(handVtr(kRaw), ">\n   _", ">\n   X"), {"must start with '_'"});
}

// --- Grid structure --------------------------------------------------------------------------

TEST(VtrReaderErrors, GridStructure) {
  const std::string good = handVtr(kAscii);
  const std::size_t c0 = good.find("      <Coordinates>"), c1 = good.find("</Coordinates>") + 15;
  expectVtrError(good.substr(0, c0) + good.substr(c1), {"no <Coordinates>", "x, y and z"});
  const std::size_t z = good.rfind("        <DataArray type=\"Int32\" Name=\"z\"");
  expectVtrError(good.substr(0, z) + good.substr(good.find("</DataArray>", z) + 13),
                 {"<Coordinates> has 2 DataArray(s), expected 3"});
  const std::size_t p = good.find("    <Piece"), pe = good.find("</Piece>") + 9;
  expectVtrError(good.substr(0, pe) + good.substr(p, pe - p) + good.substr(pe),
                 {"2 <Piece> elements", "single-piece"});
  expectVtrError(replaced(good, "<RectilinearGrid WholeExtent=\"0 2 0 1 0 1\"",
                          "<RectilinearGrid WholeExtent=\"0 2 0 1 0 3\""),
                 {"covers only part of the WholeExtent", ".pvtr"});
  expectVtrError(replaced(replaced(good, "0 2 0 1 0 1", "0 2 0 0 0 1"), "0 2 0 1 0 1", "0 2 0 0 0 1"),
                 {"ny = 1 nodes", "at least 2 nodes"});
  expectVtrError(
      replaced(good, "Extent=\"0 2 0 1 0 1\">\n      <PointData", "Extent=\"0 2 0 1\">\n      <PointData"),
      {"is not six integers"});
  expectVtrError(replaced(good, "Name=\"x\" NumberOfComponents=\"1\"", "Name=\"x\" NumberOfComponents=\"2\""),
                 {"x coordinates", "has 2 components"});
  expectVtrError(replaced(good, "0.5 2 ", "2.5 2 "),
                 {"x coordinates", "not strictly increasing", "x[2] = 2"});
  expectVtrError(replaced(good, "-1 1 ", "-1 inf "), {"y[1] = inf is not finite"});
}

TEST(VtrReaderErrors, CoordinateCountsMustMatchExtent) {
  expectVtrError(replaced(handVtr(kAscii), "0 0.5 2 ", "0 0.5 2 3 "),
                 {"x coordinates", "more values than the 3", "nx = 3 nodes"});
  expectVtrError(replaced(handVtr(kAscii), "0 0.5 2 ", "0 0.5 "),
                 {"x coordinates", "expected 3 values", "found 2"});
  // A binary coordinate array whose header and data hold 4 values for nx = 3.
  const std::string text = handVtr(kInline, [](Payload& p, std::size_t i) {
    if (i != 1) return;
    p.body += test::orderedBytes(3.0f, false);
    p.header[0] += 4;
  });
  expectVtrError(text, {"x coordinates", "16 bytes = 4 Float32 values", "nx = 3 nodes"});
}

// --- Point data selection and counts ----------------------------------------------------------

TEST(VtrReaderErrors, ArraySelection) {
  const std::string good = handVtr(kAscii);
  expectVtrError(good, {"no PointData array named 'rho'; available: 'density'"}, "rho");
  expectVtrError(replaced(good, "Scalars=\"density\"", "Scalars=\"rho\""),
                 {"Scalars=\"rho\" names no array"});
  expectVtrError(replaced(good, "Name=\"density\" NumberOfComponents=\"1\"",
                          "Name=\"density\" NumberOfComponents=\"3\""),
                 {"'density' has 3 components", "single-component"});
  expectVtrError(
      replaced(replaced(good, " Scalars=\"density\"", ""), "Name=\"density\" NumberOfComponents=\"1\"",
               "Name=\"density\" NumberOfComponents=\"4\""),
      {"no single-component array", "'density' (4 components)"});
  const std::size_t a = good.find("        <DataArray type=\"Float32\" Name=\"density\"");
  const std::size_t b = good.find("</DataArray>", a) + 13;
  const std::string cells = good.substr(0, a) + good.substr(b);
  expectVtrError(replaced(replaced(cells, "<PointData Scalars=\"density\">", "<CellData>"), "</PointData>",
                          "</CellData>"),
                 {"no PointData or CellData arrays"});
  expectVtrError(replaced(good, "type=\"Float32\" Name=\"density\"", "type=\"String\" Name=\"density\""),
                 {"unsupported data type 'String'", "Float32, Float64"});
  expectVtrError(replaced(good, "format=\"ascii\"", "format=\"hex\""), {"unsupported format 'hex'"});
}

TEST(VtrReaderErrors, AsciiDataCountMustMatchExtent) {
  expectVtrError(
      replaced(handVtr(kAscii), "11.5 ", "11.5 12 "),
      {"PointData array 'density'", "more values than the 12", "3 x 2 x 2 = 12 points", "'12' follows"});
  expectVtrError(replaced(handVtr(kAscii), "10 11.5 ", ""),
                 {"truncated data: expected 12 values", "found 10"});
  expectVtrError(replaced(handVtr(kAscii), "10 11.5 ", "10 x1 "),
                 {"value 12 is 'x1', which is not a number"});
}

// --- Lying headers ------------------------------------------------------------------------------

TEST(VtrReaderErrors, UncompressedHeaderThatDisagreesWithTheData) {
  for (const TestLayout& layout : {kInline, kRaw, k64}) {
    SCOPED_TRACE(int(layout.encoding));
    // Header smaller than the grid needs (data unchanged).
    expectVtrError(handVtr(layout,
                           [](Payload& p, std::size_t i) {
                             if (i == 0) p.header[0] = 44;
                           }),
                   {"'density'", "its header gives 44 bytes = 11 Float32 values", "12 points (48 bytes)",
                    "lying header"});
    // Header and data larger than the grid needs.
    expectVtrError(handVtr(layout,
                           [](Payload& p, std::size_t i) {
                             if (i != 0) return;
                             p.header[0] = 52;
                             p.body += "abcd";
                           }),
                   {"52 bytes = 13 Float32 values"});
    expectVtrError(handVtr(layout,
                           [](Payload& p, std::size_t i) {
                             if (i == 0) p.header[0] = 50;
                           }),
                   {"50 bytes, which is not a whole number of 4-byte Float32 values"});
  }
  // Inline: more data after what the header gives.
  expectVtrError(handVtr(kInline,
                         [](Payload& p, std::size_t i) {
                           if (i == 0) p.body += "abcd";
                         }),
                 {"more data follows the 48 bytes"});
}

TEST(VtrReaderErrors, CompressionHeaderThatDisagreesWithTheData) {
  for (const TestLayout& layout : {TestLayout{VtrEncoding::Base64, true, false, false, 20}, kRawZlib,
                                   TestLayout{VtrEncoding::AppendedBase64, true, true, true, 20}}) {
    SCOPED_TRACE(int(layout.encoding));
    // Block size larger than the data: 3 blocks of 32 bytes describe 72, not 48.
    expectVtrError(
        handVtr(layout,
                [](Payload& p, std::size_t i) {
                  if (i == 0) p.header[1] = 32;
                }),
        {"compression header describes 72 bytes", "3 block(s) of 32 bytes", "12 points (48 bytes)"});
    // Block size smaller than the data: blocks claim 3 x 16 = 48 but each holds 20 bytes.
    expectVtrError(handVtr(layout,
                           [](Payload& p, std::size_t i) {
                             if (i != 0) return;
                             p.header[1] = 16;
                             p.header[2] = 0;
                           }),
                   {"zlib block 1 of 3 inflates to more than the 16 bytes", "lying header"});
    // The last block holds 8 bytes but the header says 4 (total 44: not a whole grid).
    expectVtrError(handVtr(layout,
                           [](Payload& p, std::size_t i) {
                             if (i == 0) p.header[2] = 4;
                           }),
                   {"44 bytes", "11 Float32 values"});
    expectVtrError(handVtr(layout,
                           [](Payload& p, std::size_t i) {
                             if (i == 0) p.header[2] = 24;
                           }),
                   {"last block of 24 bytes, larger than the block size 20 bytes"});
  }
  // Consistent header but a block that inflates to less than it promises: re-split the data.
  expectVtrError(handVtr(kRawZlib,
                         [](Payload& p, std::size_t i) {
                           if (i != 0) return;
                           const std::string data = test::orderedBytes(test::handValues(), false);
                           const std::string a = test::zlibCompress(data.substr(0, 12)),
                                             b = test::zlibCompress(data.substr(12, 28)),
                                             c = test::zlibCompress(data.substr(40));
                           p.header = {3, 20, 8, a.size(), b.size(), c.size()};
                           p.body = a + b + c;
                         }),
                 {"zlib block 1 of 3 inflates to 12 bytes, but the compression header gives 20 bytes"});
  // A header that claims far more than its compressed bytes could ever hold.
  expectVtrError(handVtr(kRawZlib,
                         [](Payload& p, std::size_t i) {
                           if (i == 0) p.header[3] = p.header[4] = p.header[5] = 0;
                         }),
                 {"more than zlib can ever inflate to"});
}

// --- Truncation, corruption, base64 -------------------------------------------------------------

TEST(VtrReaderErrors, TruncatedData) {
  // Inline base64 shorter than its header says.
  const std::string inl = handVtr(kInline);
  const std::size_t d = inl.find("          ", inl.find("Name=\"density\"")) + 10;
  const std::size_t e = inl.find('\n', d);
  expectVtrError(inl.substr(0, d) + inl.substr(d, e - d - 12) + inl.substr(e),
                 {"'density'", "truncated data: its header gives 48 bytes but only", "inline base64"});
  // Files cut inside the appended data (no closing tags left).
  const std::string raw = handVtr(kRaw);
  expectVtrError(raw.substr(0, dataStart(raw) + 8 + 30),
                 {"'density'", "truncated data", "only 30 bytes follow", "appended data"});
  expectVtrError(raw.substr(0, dataStart(raw) + 60), {"x coordinates", "truncated data"});
  expectVtrError(raw.substr(0, dataStart(raw) + 4), {"truncated data: the data ends inside its header"});
  const std::string b64 = handVtr(k64);
  expectVtrError(b64.substr(0, dataStart(b64) + 40), {"truncated data", "appended base64 data"});
  const std::string z = handVtr(kRawZlib);
  expectVtrError(z.substr(0, dataStart(z) + 48 + 10), {"truncated data: zlib block 1 of 3"});
  expectVtrError(z.substr(0, dataStart(z) + 30),
                 {"truncated data: the data ends inside its compression header"});
  // An offset past the end, and appended arrays without an <AppendedData> block.
  expectVtrError(replaced(raw, "offset=\"0\"", "offset=\"100000\""),
                 {"offset 100000 is past the end of the appended data"});
  const std::string noBlock = raw.substr(0, raw.find("  <AppendedData")) + "</VTKFile>\n";
  expectVtrError(noBlock, {"format=\"appended\", but the file has no <AppendedData> block"});
}

TEST(VtrReaderErrors, CorruptZlib) {
  for (const TestLayout& layout : {kRawZlib, kInlineZlib}) {
    expectVtrError(handVtr(layout,
                           [](Payload& p, std::size_t i) {
                             if (i == 0) p.body[0] = '\0';
                           }),
                   {"'density'", "decompression failed: zlib block 1", "not valid zlib data", "re-export"});
    // Garbage in the middle of a block (the zlib checksum catches what inflate does not).
    expectVtrError(handVtr(layout,
                           [](Payload& p, std::size_t i) {
                             if (i != 0) return;
                             for (std::size_t k = 2; k + 4 < p.header[3]; ++k)
                               p.body[k] = char(p.body[k] ^ 0x5A);
                           }),
                   {"zlib block 1"});
  }
}

TEST(VtrReaderErrors, BadBase64) {
  const std::string inl = handVtr(kInline);
  const std::size_t d = inl.find("          ", inl.find("Name=\"density\"")) + 10;
  expectVtrError(std::string(inl).replace(d + 12, 1, "!"),
                 {"'density'", "bad base64: invalid base64 character '!' at character 12"});
  expectVtrError(std::string(inl).replace(d + 1, 1, "="), {"bad base64: misplaced '=' padding"});
  const std::string b64 = handVtr(k64);
  expectVtrError(std::string(b64).replace(dataStart(b64) + 4, 1, "*"),
                 {"bad base64", "'*'", "appended base64 data"});
}

}  // namespace
}  // namespace voxsurf
