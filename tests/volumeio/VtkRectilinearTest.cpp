#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "volumeio/VtkRectilinear.h"
#include "volumeio/VtkTestFiles.h"

namespace voxsurf {
namespace {

using test::analytic;
using test::analyticField;
using test::axisX;
using test::axisY;
using test::axisZ;
using test::bigEndian;
using test::expectAnalytic;
using test::expectInputError;
using test::readFile;
using test::sequence;
using test::testDir;
using test::VtkBuilder;
using test::writeFile;

TEST(VtkRectilinear, AsciiRoundTripOfAnalyticField) {
  const auto file = testDir() / "analytic_ascii.vtk";
  writeVtkRectilinear(file, analyticField(7, 5, 4), VtkEncoding::Ascii);
  EXPECT_EQ(readFile(file).substr(0, 26), "# vtk DataFile Version 3.0");
  EXPECT_NE(readFile(file).find("\nASCII\n"), std::string::npos);
  const ScalarField f = readVtkRectilinear(file);
  EXPECT_EQ(f.name(), "analytic");
  expectAnalytic(f, 7, 5, 4);
}

TEST(VtkRectilinear, BinaryRoundTripOfAnalyticField) {
  const auto file = testDir() / "analytic_binary.vtk";
  writeVtkRectilinear(file, analyticField(7, 5, 4), VtkEncoding::Binary);
  const ScalarField f = readVtkRectilinear(file);
  EXPECT_EQ(f.name(), "analytic");
  expectAnalytic(f, 7, 5, 4);
}

TEST(VtkRectilinear, BinaryWriterEmitsBigEndianDoublesAndFloats) {
  const auto file = testDir() / "layout.vtk";
  writeVtkRectilinear(file, analyticField(7, 5, 4), VtkEncoding::Binary);
  const std::string bytes = readFile(file);
  const std::string xKey = "X_COORDINATES 7 double\n";
  const std::size_t xAt = bytes.find(xKey);
  ASSERT_NE(xAt, std::string::npos);
  EXPECT_EQ(bytes.substr(xAt + xKey.size() + 8, 8), bigEndian(axisX(7)[1]));
  const std::string sKey = "SCALARS analytic float 1\nLOOKUP_TABLE default\n";
  const std::size_t sAt = bytes.find(sKey);
  ASSERT_NE(sAt, std::string::npos);
  const std::size_t data = sAt + sKey.size();
  EXPECT_EQ(bytes.substr(data, 4), bigEndian(analytic(axisX(7)[0], axisY(5)[0], axisZ(4)[0])));
  EXPECT_EQ(bytes.substr(data + 4, 4),
            bigEndian(analytic(axisX(7)[1], axisY(5)[0], axisZ(4)[0])));  // x fastest
  EXPECT_EQ(bytes.size(), data + 7 * 5 * 4 * 4 + 1);                      // data and one trailing newline
}

TEST(VtkRectilinear, NaNAndNameWithSpacesRoundTrip) {
  const auto dir = testDir();
  std::vector<float> v(8, 1.0f);
  v[5] = std::numeric_limits<float>::quiet_NaN();
  const ScalarField field(Lattice({0, 1}, {0, 2}, {0, 3}), v, "my field");
  for (const auto enc : {VtkEncoding::Ascii, VtkEncoding::Binary}) {
    const auto file = dir / (enc == VtkEncoding::Ascii ? "nan_a.vtk" : "nan_b.vtk");
    writeVtkRectilinear(file, field, enc);
    EXPECT_NE(readFile(file).find("SCALARS my%20field float 1"), std::string::npos);
    const ScalarField f = readVtkRectilinear(file, "my field");
    EXPECT_EQ(f.name(), "my field");
    EXPECT_TRUE(std::isnan(f.value(1, 0, 1)));
    EXPECT_EQ(f.nonFiniteCount(), 1u);
    EXPECT_EQ(f.value(0, 1, 1), 1.0f);
  }
}

// --- Hand-written files with known values ---------------------------------------------------

// Node (i,j,k) holds i + 3j + 6k, except (2,1,1) which holds 11.5.
const std::string kHand =
    "# vtk DataFile Version 3.0\n"
    "hand written\n"
    "ASCII\n"
    "DATASET RECTILINEAR_GRID\n"
    "DIMENSIONS 3 2 2\n"
    "X_COORDINATES 3 float\n"
    "0 0.5 2\n"
    "Y_COORDINATES 2 double\n"
    "-1 1\n"
    "Z_COORDINATES 2 int\n"
    "10 20\n"
    "POINT_DATA 12\n"
    "SCALARS density float\n"
    "LOOKUP_TABLE default\n"
    "0 1 2\n"
    "3 4 5 6 7\n"
    "8 9 10 11.5\n";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

void expectHandValues(const ScalarField& f) {
  EXPECT_EQ(f.name(), "density");
  EXPECT_EQ(f.lattice().coords(0), (std::vector<double>{0, 0.5, 2}));
  EXPECT_EQ(f.lattice().coords(1), (std::vector<double>{-1, 1}));
  EXPECT_EQ(f.lattice().coords(2), (std::vector<double>{10, 20}));
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i)
        EXPECT_EQ(f.value(i, j, k), (i == 2 && j == 1 && k == 1) ? 11.5f : float(i + 3 * j + 6 * k));
}

TEST(VtkRectilinear, ReadsHandWrittenAsciiFile) {
  expectHandValues(readVtkRectilinear(writeFile(testDir() / "hand.vtk", kHand)));
}

TEST(VtkRectilinear, ReadsCrLfLineEndingsAndLowerCaseKeywords) {
  std::string crlf;
  for (const char c : replaced(replaced(kHand, "POINT_DATA", "point_data"), "LOOKUP_TABLE", "lookup_table")) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  expectHandValues(readVtkRectilinear(writeFile(testDir() / "crlf.vtk", crlf)));
}

TEST(VtkRectilinear, ReadsAsciiDoubleScalarsWithNaNAndInf) {
  const std::string text = replaced(replaced(kHand, "SCALARS density float", "SCALARS density double 1"),
                                    "8 9 10 11.5", "0.1 +inf -nan 1e400");
  const ScalarField f = readVtkRectilinear(writeFile(testDir() / "double.vtk", text));
  EXPECT_EQ(f.value(2, 0, 1), float(0.1));
  EXPECT_TRUE(std::isnan(f.value(0, 1, 1)));  // +inf: stored as NaN by ScalarField's policy
  EXPECT_TRUE(std::isnan(f.value(1, 1, 1)));
  EXPECT_TRUE(std::isnan(f.value(2, 1, 1)));  // 1e400 overflows to inf
  EXPECT_EQ(f.nonFiniteCount(), 3u);
  EXPECT_EQ(f.value(1, 1, 0), 4.0f);
}

TEST(VtkRectilinear, ReadsBinaryDoubleScalarsAndMixedCoordinateTypes) {
  // Values chosen so their big-endian bytes include '\n', ' ' and '\r'.
  const double tricky = std::bit_cast<double>(std::uint64_t(0x400A0A200A200D0AULL));
  std::vector<double> s = sequence<double>(12, 0.1, 0.1);
  s[3] = tricky;
  s[5] = std::numeric_limits<double>::quiet_NaN();
  s[6] = -std::numeric_limits<double>::infinity();
  VtkBuilder b{true};
  b.header();
  b.line("DIMENSIONS 3 2 2");
  b.line("X_COORDINATES 3 float").values(std::vector<float>{0, 0.25f, 1});
  b.line("Y_COORDINATES 2 double").values(std::vector<double>{0, 2});
  b.line("Z_COORDINATES 2 short").values(std::vector<std::int16_t>{-3, 4});
  b.line("POINT_DATA 12");
  b.line("VECTORS wind float").values(std::vector<float>(36, std::bit_cast<float>(0x0A200A0Au)));
  b.line("SCALARS rho double 1").line("LOOKUP_TABLE default").values(s);
  const ScalarField f = readVtkRectilinear(writeFile(testDir() / "double.vtk", b.text));
  EXPECT_EQ(f.name(), "rho");
  EXPECT_EQ(f.lattice().coords(0), (std::vector<double>{0, 0.25, 1}));
  EXPECT_EQ(f.lattice().coords(2), (std::vector<double>{-3, 4}));
  EXPECT_EQ(f.value(0, 0, 0), float(0.1));
  EXPECT_EQ(f.value(0, 1, 0), float(tricky));
  EXPECT_TRUE(std::isnan(f.value(2, 1, 0)));
  EXPECT_TRUE(std::isnan(f.value(0, 0, 1)));
  EXPECT_EQ(f.value(2, 1, 1), float(s[11]));
  EXPECT_EQ(f.nonFiniteCount(), 2u);
}

TEST(VtkRectilinear, ReadsBinaryUnsignedCharScalarsWhoseBytesLookLikeWhitespace) {
  VtkBuilder b{true};
  b.header();
  b.line("DIMENSIONS 2 2 2");
  for (const char* axis : {"X", "Y", "Z"})
    b.line(std::string(axis) + "_COORDINATES 2 int").values(std::vector<int>{0, 1});
  b.line("POINT_DATA 8").line("SCALARS mask unsigned_char").line("LOOKUP_TABLE default");
  b.text += std::string("\x0a\x20\x00\x0d\x09\xff\xc8\x01", 8) + "\n";
  const ScalarField f = readVtkRectilinear(writeFile(testDir() / "uchar.vtk", b.text));
  const std::vector<float> expected{10, 32, 0, 13, 9, 255, 200, 1};
  EXPECT_EQ(f.values(), expected);
}

// --- Skipping other arrays and selecting by name ---------------------------------------------

std::vector<float> pressure() { return sequence<float>(12, -5.5f, 1.25f); }

// A file with every kind of array around the SCALARS we want, in either encoding.
std::string fileWithManyArrays(bool binary) {
  VtkBuilder b{binary};
  b.line("# vtk DataFile Version 5.1").line("arrays to skip").line(binary ? "BINARY" : "ASCII");
  b.line("DATASET RECTILINEAR_GRID");
  b.line("FIELD FieldData 2").line("TIME 1 1 double").values(std::vector<double>{1.5});
  b.line("CYCLE 1 1 int").values(std::vector<int>{3});
  b.line("DIMENSIONS 2 3 2");
  b.line("X_COORDINATES 2 float").values(std::vector<float>{0, 1});
  b.line("METADATA").line("INFORMATION 0").line("");
  b.line("Y_COORDINATES 3 double").values(std::vector<double>{0, 0.5, 2});
  b.line("Z_COORDINATES 2 vtktypeint64").values(std::vector<std::int64_t>{-1, 1});
  b.line("CELL_DATA 2")
      .line("SCALARS cellval float 1")
      .line("LOOKUP_TABLE default")
      .values(std::vector<float>{42, 43});
  b.line("VECTORS cellvec double").values(sequence<double>(6, 1, 1));
  b.line("POINT_DATA 12").line("FIELD FieldData 3").line("labels 1 12 string");
  const std::string longLabel(70, 'L');
  for (int i = 0; i < 12; ++i) {
    const std::string s = i == 3 ? "" : i == 7 ? longLabel : "label" + std::to_string(i);
    if (!binary)
      b.text += (i == 5 ? "two%20words" : s) + "\n";
    else if (s.size() < 64)
      b.text += char(0xC0 | s.size()) + s;
    else
      b.text += std::string{char(0x80), char(s.size())} + s;
  }
  if (binary) b.text += "\n";
  b.line("NULL_ARRAY");
  b.line("temperature 1 12 double").values(sequence<double>(12, 300, 0.5));
  b.line("VECTORS velocity double").values(sequence<double>(36, -1, 0.25));
  b.line("NORMALS normals float").values(sequence<float>(36, 0, 1));
  b.line("TENSORS stress float").values(sequence<float>(108, 0, 1));
  b.line("TEXTURE_COORDINATES uv 2 float").values(sequence<float>(24, 0, 0.5));
  b.line("COLOR_SCALARS rgba 4");
  binary ? (void)(b.text += std::string(48, '\n') + "\n") : (void)b.values(std::vector<float>(48, 0.5f));
  b.line("LOOKUP_TABLE mytable 2");
  binary ? (void)(b.text += std::string(8, ' ') + "\n") : (void)b.values(std::vector<float>(8, 1.0f));
  b.line("GLOBAL_IDS ids vtkIdType").values(sequence<std::int32_t>(12, 0, 1));
  b.line("SCALARS pressure float").line("LOOKUP_TABLE default").values(pressure());
  b.line("SCALARS vec3 float 3").line("LOOKUP_TABLE default").values(sequence<float>(36, 0, 1));
  b.line("METADATA").line("COMPONENT_NAMES").line("X").line("Y").line("Z").line("");
  b.line("SCALARS later unsigned_short 1")
      .line("LOOKUP_TABLE default")
      .values(sequence<std::uint16_t>(12, 1000, 7));
  b.line("CELL_DATA 2")
      .line("SCALARS tail float")
      .line("LOOKUP_TABLE default")
      .values(std::vector<float>{1, 2});
  return b.text;
}

class ManyArrays : public ::testing::TestWithParam<bool> {
 protected:
  std::filesystem::path write() {
    return writeFile(testDir() / (GetParam() ? "many_binary.vtk" : "many_ascii.vtk"),
                     fileWithManyArrays(GetParam()));
  }
};

TEST_P(ManyArrays, FirstPointScalarsIsTheDefault) {
  const ScalarField f = readVtkRectilinear(write());
  EXPECT_EQ(f.name(), "pressure");
  EXPECT_EQ(f.values(), pressure());
  EXPECT_EQ(f.lattice().coords(1), (std::vector<double>{0, 0.5, 2}));
  EXPECT_EQ(f.lattice().coords(2), (std::vector<double>{-1, 1}));
}

TEST_P(ManyArrays, SelectsScalarsByName) {
  const ScalarField f = readVtkRectilinear(write(), "later");
  EXPECT_EQ(f.name(), "later");
  EXPECT_EQ(f.values(), sequence<float>(12, 1000, 7));
  EXPECT_EQ(readVtkRectilinear(write(), "pressure").values(), pressure());
}

TEST_P(ManyArrays, SelectsSingleComponentFieldArrayByName) {
  EXPECT_EQ(readVtkRectilinear(write(), "temperature").values(), sequence<float>(12, 300, 0.5f));
}

TEST_P(ManyArrays, MissingNameListsAvailableArrays) {
  const auto file = write();
  expectInputError([&] { readVtkRectilinear(file, "absent"); },
                   {file.string(), "no POINT_DATA array named 'absent'", "CELL_DATA SCALARS 'cellval'",
                    "SCALARS 'pressure'", "SCALARS 'vec3' (3 components)", "SCALARS 'later'",
                    "FIELD array 'temperature'"});
}

TEST_P(ManyArrays, RejectsMultiComponentAndStringSelections) {
  const auto file = write();
  expectInputError([&] { readVtkRectilinear(file, "vec3"); },
                   {file.string(), "SCALARS 'vec3' has 3 components"});
  expectInputError([&] { readVtkRectilinear(file, "labels"); },
                   {file.string(), "unsupported data type 'string'"});
}

INSTANTIATE_TEST_SUITE_P(Encodings, ManyArrays, ::testing::Values(false, true),
                         [](const auto& p) { return p.param ? "Binary" : "Ascii"; });

// --- Errors ------------------------------------------------------------------------------------

void expectHandError(const std::string& fileName, const std::string& text,
                     std::initializer_list<std::string> parts) {
  const auto file = writeFile(testDir() / fileName, text);
  SCOPED_TRACE(fileName);
  expectInputError([&] { readVtkRectilinear(file); }, parts);
  expectInputError([&] { readVtkRectilinear(file); }, {file.string()});
}

TEST(VtkRectilinearErrors, MissingFileAndDirectory) {
  const auto dir = testDir();
  expectInputError([&] { readVtkRectilinear(dir / "absent.vtk"); }, {"absent.vtk", "file not found"});
  expectInputError([&] { readVtkRectilinear(dir); }, {dir.string(), "is a directory"});
}

TEST(VtkRectilinearErrors, NotAVtkFile) {
  expectHandError("empty.vtk", "", {"the file is empty"});
  expectHandError("text.vtk", "hello world\n", {"not a legacy VTK file", "'hello world'"});
  expectHandError("xml.vtr", "<?xml version=\"1.0\"?>\n<VTKFile>\n", {"XML VTK file"});
  expectHandError("format.vtk", replaced(kHand, "ASCII\n", "ASCI\n"), {"expected ASCII or BINARY", "'ASCI'"});
  expectHandError("unknown.vtk", replaced(kHand, "POINT_DATA 12", "FOO 12"),
                  {"line 12", "unexpected keyword 'FOO'"});
}

TEST(VtkRectilinearErrors, WrongDatasetTypeIsNamed) {
  expectHandError("points.vtk", replaced(kHand, "RECTILINEAR_GRID", "STRUCTURED_POINTS"),
                  {"data set type is STRUCTURED_POINTS", "only RECTILINEAR_GRID"});
}

TEST(VtkRectilinearErrors, BadDimensions) {
  expectHandError("dim1.vtk", replaced(kHand, "DIMENSIONS 3 2 2", "DIMENSIONS 3 1 2"),
                  {"ny = 1", "at least 2 nodes"});
  expectHandError("dim0.vtk", replaced(kHand, "DIMENSIONS 3 2 2", "DIMENSIONS 3 2 0"),
                  {"nz = 0 is not positive"});
  expectHandError("dimneg.vtk", replaced(kHand, "DIMENSIONS 3 2 2", "DIMENSIONS -3 2 2"),
                  {"nx = -3 is not positive"});
  expectHandError("dimreal.vtk", replaced(kHand, "DIMENSIONS 3 2 2", "DIMENSIONS 3 2.5 2"),
                  {"'2.5' is not an integer"});
  expectHandError("dimlate.vtk",
                  replaced(replaced(kHand, "DIMENSIONS 3 2 2\n", ""), "Y_COORD", "DIMENSIONS 3 2 2\nY_COORD"),
                  {"X_COORDINATES comes before DIMENSIONS"});
}

TEST(VtkRectilinearErrors, CoordinateCountMismatch) {
  expectHandError("count.vtk",
                  replaced(kHand, "X_COORDINATES 3 float\n0 0.5 2", "X_COORDINATES 4 float\n0 0.5 2 3"),
                  {"line 6", "X_COORDINATES has 4 values but DIMENSIONS gives nx = 3"});
}

TEST(VtkRectilinearErrors, CoordinatesNotStrictlyIncreasing) {
  expectHandError("flat.vtk", replaced(kHand, "0 0.5 2", "0 0.5 0.5"),
                  {"X_COORDINATES are not strictly increasing", "x[2] = 0.5 is not greater than x[1] = 0.5"});
  expectHandError("down.vtk", replaced(kHand, "10 20", "20 10"), {"z[1] = 10 is not greater than z[0] = 20"});
}

TEST(VtkRectilinearErrors, NonFiniteCoordinates) {
  expectHandError("nan.vtk", replaced(kHand, "0 0.5 2", "0 nan 2"),
                  {"X_COORDINATES", "x[1] = nan is not finite"});
  VtkBuilder b{true};
  b.header().line("DIMENSIONS 2 2 2").line("X_COORDINATES 2 double").values(std::vector<double>{0, 1});
  b.line("Y_COORDINATES 2 double").values(std::vector<double>{0, std::numeric_limits<double>::infinity()});
  expectHandError("inf.vtk", b.text, {"Y_COORDINATES", "y[1] = inf is not finite"});
}

TEST(VtkRectilinearErrors, PointCountMismatch) {
  expectHandError("points.vtk", replaced(kHand, "POINT_DATA 12", "POINT_DATA 10"),
                  {"POINT_DATA 10 does not match DIMENSIONS 3 x 2 x 2 = 12"});
}

TEST(VtkRectilinearErrors, TruncatedData) {
  expectHandError("ascii.vtk", replaced(kHand, "8 9 10 11.5\n", "8 9\n"),
                  {"line 13", "SCALARS 'density'", "truncated",
                   "expected 12 values, found 10 before the end of the file"});
  expectHandError("coords.vtk", replaced(kHand, "0 0.5 2", "0 0.5"),
                  {"X_COORDINATES", "expected 3 values, found 2 before 'Y_COORDINATES'"});
  expectHandError("garbage.vtk", replaced(kHand, "3 4 5", "3 x 5"),
                  {"found 4 before 'x', which is not a number"});
  VtkBuilder b{true};
  b.header().line("DIMENSIONS 2 2 2");
  for (const char* axis : {"X", "Y", "Z"})
    b.line(std::string(axis) + "_COORDINATES 2 float").values(std::vector<float>{0, 1});
  b.line("POINT_DATA 8").line("SCALARS s float").line("LOOKUP_TABLE default");
  b.text += std::string(7 * 4 + 2, '\x01');  // 7 values and half of the eighth
  expectHandError("binary.vtk", b.text,
                  {"SCALARS 's'", "expected 8 values, found 7 before the end of the file"});
}

TEST(VtkRectilinearErrors, ExtraValuesAfterTheSelectedArray) {
  expectHandError("extra.vtk", kHand + "12 13\n",
                  {"SCALARS 'density'", "unexpected '12' after its 12 values"});
}

TEST(VtkRectilinearErrors, UnsupportedTypes) {
  expectHandError("half.vtk", replaced(kHand, "density float", "density float16"),
                  {"unsupported data type 'float16'"});
  expectHandError("string.vtk", replaced(kHand, "density float", "density string"),
                  {"unsupported data type 'string'"});
  expectHandError("coords.vtk", replaced(kHand, "Y_COORDINATES 2 double", "Y_COORDINATES 2 bit"),
                  {"Y_COORDINATES", "unsupported data type 'bit'"});
}

TEST(VtkRectilinearErrors, MultiComponentScalars) {
  expectHandError("comp.vtk", replaced(kHand, "density float", "density float 3"),
                  {"SCALARS 'density' has 3 components", "single-component"});
}

TEST(VtkRectilinearErrors, MissingPointData) {
  const std::string grid = kHand.substr(0, kHand.find("POINT_DATA"));
  // Cell data is read (CellDataTest.cpp); its count must be the grid's cells.
  expectHandError("cells.vtk", grid + "CELL_DATA 3\nSCALARS c float\nLOOKUP_TABLE default\n1 2 3\n",
                  {"CELL_DATA 3 does not match DIMENSIONS 3 x 2 x 2, which has 2 x 1 x 1 = 2 cells"});
  expectHandError("nodata.vtk", grid, {"no POINT_DATA section"});
  expectHandError("noz.vtk", replaced(kHand, "Z_COORDINATES 2 int\n10 20\n", ""),
                  {"Z_COORDINATES is missing; it must come before POINT_DATA"});
  expectHandError("novalues.vtk",
                  replaced(kHand, "SCALARS density float\nLOOKUP_TABLE default", "FIELD f 1\nv 1 12 float"),
                  {"POINT_DATA has no SCALARS array (point arrays found: FIELD array 'v')"});
  const auto file = writeFile(testDir() / "named.vtk", kHand);
  expectInputError([&] { readVtkRectilinear(file, "nope"); },
                   {file.string(), "no POINT_DATA array named 'nope'; available: SCALARS 'density'"});
}

TEST(VtkRectilinearErrors, WriterReportsUnwritablePathAndEmptyField) {
  const auto dir = testDir();
  EXPECT_THROW(writeVtkRectilinear(dir / "no-such-dir" / "f.vtk", analyticField(2, 2, 2)), RenderError);
  expectInputError([&] { writeVtkRectilinear(dir / "empty.vtk", ScalarField()); },
                   {"empty.vtk", "empty scalar field"});
}

// --- Speed -----------------------------------------------------------------------------------

TEST(VtkRectilinear, TypicalVolumeLoadsInMilliseconds) {
  const auto dir = testDir();
  const ScalarField field = analyticField(45, 37, 37);
  for (const auto enc : {VtkEncoding::Binary, VtkEncoding::Ascii}) {
    const auto file = dir / (enc == VtkEncoding::Ascii ? "a.vtk" : "b.vtk");
    writeVtkRectilinear(file, field, enc);
    const auto t0 = std::chrono::steady_clock::now();
    const ScalarField f = readVtkRectilinear(file);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    RecordProperty(enc == VtkEncoding::Ascii ? "ascii_ms" : "binary_ms", std::to_string(ms));
    expectAnalytic(f, 45, 37, 37);
    EXPECT_LT(ms, 500.0);  // loose on purpose (sanitizer/debug builds); expected well under 50 ms
  }
}

}  // namespace
}  // namespace voxsurf
