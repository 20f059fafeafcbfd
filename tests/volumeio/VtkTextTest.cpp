// The text rules the legacy and XML readers share: one set of separators (the six bytes C's
// isspace accepts, which VTK's legacy reader skips and which agree with XML's white space on
// every well-formed document), whole-token numbers, and both readers applying them alike.
#include "volumeio/VtkText.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "volumeio/VtkRectilinear.h"
#include "volumeio/VtkTestFiles.h"
#include "volumeio/VtrReader.h"

namespace voxsurf {
namespace {

using detail::isSpace;

TEST(VtkText, SeparatorsAreExactlyTheSixOfCIsspace) {
  std::string separators;
  for (int c = 0; c < 256; ++c)
    if (isSpace(char(c))) separators.push_back(char(c));
  EXPECT_EQ(separators, "\t\n\v\f\r ");
  EXPECT_EQ(detail::kSpaceChars.size(), separators.size());
  for (const char c : detail::kSpaceChars) EXPECT_TRUE(isSpace(c)) << int(c);
  // XML's white space (#x20 | #x9 | #xD | #xA) is a subset.
  for (const char c : {' ', '\t', '\r', '\n'}) EXPECT_TRUE(isSpace(c)) << int(c);
  for (const char c : {'\0', '\x1c', '\x85', '\xa0', '_', '0'}) EXPECT_FALSE(isSpace(c)) << int(c);
}

TEST(VtkText, TokensAndTrimming) {
  const std::string_view text = " \f1\v\t-2.5\r\n x ";
  std::size_t pos = 0;
  EXPECT_EQ(detail::nextToken(text, pos), "1");
  EXPECT_EQ(detail::nextToken(text, pos), "-2.5");
  EXPECT_EQ(detail::nextToken(text, pos), "x");
  EXPECT_EQ(detail::nextToken(text, pos), "");
  EXPECT_EQ(pos, text.size());
  EXPECT_EQ(detail::trimmed(text), "1\v\t-2.5\r\n x");
  EXPECT_EQ(detail::trimmed("\v\f "), "");
}

TEST(VtkText, NumbersAreWholeTokens) {
  double d = 0;
  EXPECT_TRUE(detail::parseNumber("+1.5", d));
  EXPECT_EQ(d, 1.5);
  EXPECT_TRUE(detail::parseNumber("-1e400", d));
  EXPECT_EQ(d, -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(detail::parseNumber("1e-400", d));
  EXPECT_EQ(d, 0.0);
  EXPECT_TRUE(detail::parseNumber("nan", d));
  EXPECT_TRUE(std::isnan(d));
  for (const char* bad : {"", "+", "-", "+-1", "1.5x", " 1", "1 ", "0x10", "1,5"})
    EXPECT_FALSE(detail::parseNumber(bad, d)) << "'" << bad << "'";
  float f = 0;
  EXPECT_TRUE(detail::parseNumber("0.1", f));
  EXPECT_EQ(f, 0.1f);  // read at float precision, not rounded twice through double
  EXPECT_TRUE(detail::parseNumber("1e39", f));
  EXPECT_EQ(f, std::numeric_limits<float>::infinity());
  double asFloat = 0;
  EXPECT_TRUE(detail::parseNumberAs(true, "0.1", asFloat));
  EXPECT_EQ(asFloat, double(0.1f));

  long long i = 0;
  EXPECT_TRUE(detail::parseInteger("+42", i));
  EXPECT_EQ(i, 42);
  EXPECT_TRUE(detail::parseInteger("-7", i));
  EXPECT_EQ(i, -7);
  for (const char* bad : {"", "+", "+-1", "1.0", "12a", "99999999999999999999"})
    EXPECT_FALSE(detail::parseInteger(bad, i)) << "'" << bad << "'";
}

// Both readers split data with the same rule: form feeds and vertical tabs separate values in
// a legacy file and in an XML ascii DataArray alike.
TEST(VtkText, BothReadersSeparateValuesAlike) {
  const std::string legacy =
      "# vtk DataFile Version 3.0\nseparators\nASCII\nDATASET RECTILINEAR_GRID\n"
      "DIMENSIONS 2 2 2\nX_COORDINATES 2 float\n0\f1\nY_COORDINATES 2 float\n0\v2\n"
      "Z_COORDINATES 2 float\n0 \t0.5\nPOINT_DATA 8\nSCALARS v float\nLOOKUP_TABLE default\n"
      "0\f1\v2\t3\r\n4 5\f\f6\v7\n";
  const std::string xml =
      "<VTKFile type=\"RectilinearGrid\" version=\"1.0\">\n<RectilinearGrid WholeExtent=\"0 1 0 1 0 1\">\n"
      "<Piece Extent=\"0\t1 0 1 0 1\">\n<PointData Scalars=\"v\">\n"
      "<DataArray type=\"Float32\" Name=\"v\" format=\"ascii\">0\f1\v2\t3\r\n4 5\f\f6\v7</DataArray>\n"
      "</PointData>\n<Coordinates>\n"
      "<DataArray type=\"Float32\" format=\"ascii\">0\f1</DataArray>\n"
      "<DataArray type=\"Float32\" format=\"ascii\">0\v2</DataArray>\n"
      "<DataArray type=\"Float32\" format=\"ascii\">0 \t0.5</DataArray>\n"
      "</Coordinates>\n</Piece>\n</RectilinearGrid>\n</VTKFile>\n";
  const std::filesystem::path dir = test::testDir();
  for (const ScalarField& f : {readVtkRectilinear(test::writeFile(dir / "separators.vtk", legacy)),
                               readVtr(test::writeFile(dir / "separators.vtr", xml))}) {
    EXPECT_EQ(f.lattice().coords(0), (std::vector<double>{0, 1}));
    EXPECT_EQ(f.lattice().coords(1), (std::vector<double>{0, 2}));
    EXPECT_EQ(f.lattice().coords(2), (std::vector<double>{0, 0.5}));
    for (int n = 0; n < 8; ++n) EXPECT_EQ(f.value(n & 1, (n >> 1) & 1, n >> 2), float(n)) << n;
  }
}

}  // namespace
}  // namespace voxsurf
