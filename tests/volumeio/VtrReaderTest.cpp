// VTK XML .vtr: round trips of every encoding through writeVtr, hand-made files in every layout
// and byte order, and ParaView-style files written out as text. Error cases are in
// VtrReaderErrorTest.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "volumeio/VtrReader.h"
#include "volumeio/VtrTestFiles.h"
#include "volumeio/VtrWriter.h"

namespace voxsurf {
namespace {

using test::analyticField;
using test::buildVtr;
using test::expectAnalytic;
using test::expectInputError;
using test::handVtr;
using test::readFile;
using test::testArray;
using test::testDir;
using test::TestLayout;
using test::writeFile;

const char* encodingName(VtrEncoding e) {
  switch (e) {
    case VtrEncoding::Ascii:
      return "ascii";
    case VtrEncoding::Base64:
      return "base64";
    case VtrEncoding::AppendedRaw:
      return "appraw";
    default:
      return "app64";
  }
}

// --- Round trips through writeVtr -----------------------------------------------------------

// 40 x 30 x 20 = 24000 values: 3 zlib blocks as Float32 (the last partial), 6 as Float64.
TEST(VtrReader, EveryEncodingRoundTripsAnalyticFieldExactly) {
  const auto dir = testDir();
  const ScalarField field = analyticField(40, 30, 20);
  int combos = 0;
  for (const auto enc :
       {VtrEncoding::Ascii, VtrEncoding::Base64, VtrEncoding::AppendedRaw, VtrEncoding::AppendedBase64}) {
    for (const auto header : {VtrHeaderType::UInt32, VtrHeaderType::UInt64}) {
      for (const bool zlib : {false, true}) {
        for (const auto type : {VtrValueType::Float32, VtrValueType::Float64}) {
          if (enc == VtrEncoding::Ascii && zlib) continue;  // VTK never compresses ASCII (see below)
          const std::string name =
              std::string(encodingName(enc)) + (header == VtrHeaderType::UInt64 ? "_u64" : "_u32") +
              (zlib ? "_zlib" : "") + (type == VtrValueType::Float64 ? "_f64" : "_f32") + ".vtr";
          SCOPED_TRACE(name);
          const auto file = dir / name;
          writeVtr(file, field, enc, zlib, header, type);
          const std::string text = readFile(file);
          EXPECT_NE(text.find(header == VtrHeaderType::UInt64 ? "header_type=\"UInt64\""
                                                              : "header_type=\"UInt32\""),
                    std::string::npos);
          EXPECT_EQ(text.find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos, zlib);
          EXPECT_NE(text.find(type == VtrValueType::Float64 ? "type=\"Float64\" Name=\"analytic\""
                                                            : "type=\"Float32\" Name=\"analytic\""),
                    std::string::npos);
          const char* format = enc == VtrEncoding::Ascii    ? "format=\"ascii\""
                               : enc == VtrEncoding::Base64 ? "format=\"binary\""
                                                            : "format=\"appended\"";
          EXPECT_NE(text.find(format), std::string::npos);
          const ScalarField f = readVtr(file);
          EXPECT_EQ(f.name(), "analytic");
          expectAnalytic(f, 40, 30, 20);
          ++combos;
        }
      }
    }
  }
  EXPECT_EQ(combos, 28);
}

TEST(VtrReader, AsciiIgnoresZlibAsVtkDoes) {
  const auto file = testDir() / "ascii_zlib.vtr";
  writeVtr(file, analyticField(5, 4, 3), VtrEncoding::Ascii, true);
  EXPECT_EQ(readFile(file).find("compressor"), std::string::npos);
  expectAnalytic(readVtr(file), 5, 4, 3);
}

TEST(VtrReader, WriterLaysOutZlibBlocksLikeVtk) {
  // 32 x 16 x 32 floats = 65536 bytes: exactly two full blocks, so lastBlockSize is 0.
  const auto file = testDir() / "blocks.vtr";
  writeVtr(file, analyticField(32, 16, 32), VtrEncoding::AppendedRaw, true, VtrHeaderType::UInt64);
  const std::string text = readFile(file);
  const std::size_t data = text.find('_', text.find("<AppendedData")) + 1;
  auto word = [&](int i) {
    std::uint64_t w = 0;
    for (int b = 7; b >= 0; --b) w = w << 8 | static_cast<unsigned char>(text[data + std::size_t(8 * i + b)]);
    return w;
  };
  EXPECT_EQ(word(0), 2u);
  EXPECT_EQ(word(1), 32768u);
  EXPECT_EQ(word(2), 0u);
  expectAnalytic(readVtr(file), 32, 16, 32);
}

TEST(VtrReader, NaNNameWithMarkupAndTwoNodeAxesRoundTrip) {
  const auto dir = testDir();
  std::vector<float> v(8, 1.0f);
  v[5] = std::numeric_limits<float>::quiet_NaN();
  const ScalarField field(Lattice({0, 1}, {0, 2}, {0, 3}), v, "a<b> & \"c\"");
  for (const auto enc : {VtrEncoding::Ascii, VtrEncoding::Base64, VtrEncoding::AppendedBase64}) {
    const auto file = dir / (std::string(encodingName(enc)) + ".vtr");
    writeVtr(file, field, enc);
    const ScalarField f = readVtr(file, "a<b> & \"c\"");
    EXPECT_EQ(f.name(), "a<b> & \"c\"");
    EXPECT_TRUE(std::isnan(f.value(1, 0, 1)));
    EXPECT_EQ(f.nonFiniteCount(), 1u);
    EXPECT_EQ(f.value(0, 1, 1), 1.0f);
  }
}

// --- Hand-made files: every layout, both byte orders, several zlib blocks -------------------

void expectHand(const ScalarField& f) {
  ASSERT_EQ(f.lattice().nodeCount(0), 3);
  ASSERT_EQ(f.lattice().nodeCount(1), 2);
  ASSERT_EQ(f.lattice().nodeCount(2), 2);
  EXPECT_EQ(f.lattice().coords(0), (std::vector<double>{0, 0.5, 2}));
  EXPECT_EQ(f.lattice().coords(1), (std::vector<double>{-1, 1}));
  EXPECT_EQ(f.lattice().coords(2), (std::vector<double>{10, 20}));
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i)
        EXPECT_EQ(f.value(i, j, k), (i == 2 && j == 1 && k == 1) ? 11.5f : float(i + 3 * j + 6 * k));
}

TEST(VtrReaderHandMade, EveryLayoutHeaderTypeAndByteOrder) {
  const auto dir = testDir();
  int n = 0;
  for (const auto enc :
       {VtrEncoding::Ascii, VtrEncoding::Base64, VtrEncoding::AppendedRaw, VtrEncoding::AppendedBase64})
    for (const bool zlib : {false, true})
      for (const bool header64 : {false, true})
        for (const bool big : {false, true})
          for (const std::size_t blockSize :
               {std::size_t(32768), std::size_t(20)}) {  // 48 bytes: 20 + 20 + 8
            if (enc == VtrEncoding::Ascii && (zlib || big || blockSize != 32768)) continue;
            const TestLayout layout{enc, zlib, header64, big, blockSize};
            const std::string name = std::to_string(n++) + ".vtr";
            SCOPED_TRACE(std::string(encodingName(enc)) + (zlib ? " zlib" : "") +
                         (header64 ? " UInt64" : " UInt32") + (big ? " BigEndian" : " LittleEndian") +
                         " block " + std::to_string(blockSize));
            expectHand(readVtr(writeFile(dir / name, handVtr(layout))));
          }
}

TEST(VtrReaderHandMade, IntegerAndFloat64ArraysConvertToFloat) {
  const auto dir = testDir();
  const std::vector<double> f64{0.1, 0.2, 0.3, 1e-50, 1e38 / 3, -0.0, 3, 4, 5, 6, 7, 8};
  const std::vector<std::int16_t> i16{-32768, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 32767};
  const std::vector<std::uint8_t> u8{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 255};
  const std::vector<std::int64_t> i64{-(std::int64_t(1) << 40), 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  const std::vector<std::uint32_t> u32{4000000000u, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  for (const bool big : {false, true}) {
    for (const auto enc : {VtrEncoding::Ascii, VtrEncoding::AppendedRaw}) {
      const std::string text =
          buildVtr(TestLayout{enc, false, true, big}, test::kHandExtent,
                   {testArray("Float64", "f64", f64, big), testArray("Int16", "i16", i16, big),
                    testArray("UInt8", "u8", u8, big), testArray("Int64", "i64", i64, big),
                    testArray("UInt32", "u32", u32, big)},
                   test::handCoords(big));
      const auto file =
          writeFile(dir / (std::string(big ? "be_" : "le_") + encodingName(enc) + ".vtr"), text);
      const ScalarField a = readVtr(file);  // no Scalars attribute: the first single-component array
      EXPECT_EQ(a.name(), "f64");
      for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(a.values()[i], float(f64[i])) << i;
      const ScalarField b = readVtr(file, "i16");
      for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(b.values()[i], float(i16[i])) << i;
      const ScalarField c = readVtr(file, "u8");
      for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(c.values()[i], float(u8[i])) << i;
      const ScalarField d = readVtr(file, "i64");
      for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(d.values()[i], float(i64[i])) << i;
      const ScalarField e = readVtr(file, "u32");
      for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(e.values()[i], float(u32[i])) << i;
    }
  }
}

// --- ParaView-style files written out as text ------------------------------------------------

// In the style of ParaView's ASCII output: field data, several point arrays (a vector first),
// information keys inside a DataArray, cell data, comments and a non-zero extent origin.
const std::string kParaViewAscii = R"(<?xml version="1.0"?>
<!-- written by hand in the style of ParaView 5.11 -->
<VTKFile type="RectilinearGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">
  <RectilinearGrid WholeExtent="4 6 -1 0 0 1">
    <FieldData>
      <DataArray type="Float64" Name="TimeValue" NumberOfTuples="1" format="ascii" RangeMin="0.5" RangeMax="0.5">
        0.5
      </DataArray>
    </FieldData>
    <Piece Extent="4 6 -1 0 0 1">
      <PointData Scalars="density">
        <DataArray type="Float32" Name="velocity" NumberOfComponents="3" format="ascii" RangeMin="0" RangeMax="1">
          <InformationKey name="L2_NORM_RANGE" location="vtkDataArray" length="2">
            <Value index="0">
              0
            </Value>
            <Value index="1">
              1
            </Value>
          </InformationKey>
          0 0 0 1 0 0 0 1 0 0 0 1 0 0 0 1 0 0 0 1 0 0 0 1 0 0 0 1 0 0 0 1 0 0 0 1
        </DataArray>
        <DataArray type="Float32" Name="density" format="ascii" RangeMin="0" RangeMax="11.5">
          0 1 2 3 4 5
          6 7 8 9 10 11.5
        </DataArray>
      </PointData>
      <CellData>
        <DataArray type="Int32" Name="cellId" format="ascii" RangeMin="0" RangeMax="1">
          0 1
        </DataArray>
      </CellData>
      <Coordinates>
        <DataArray type="Float32" Name="Array 0x55d0c8" format="ascii" RangeMin="0" RangeMax="2">
          0 0.5 2
        </DataArray>
        <DataArray type="Float64" Name="Array 0x55d0d0" format="ascii" RangeMin="-1" RangeMax="1">
          -1 1
        </DataArray>
        <DataArray type="Int32" Name="Array 0x55d0d8" format="ascii" RangeMin="10" RangeMax="20">
          10 20
        </DataArray>
      </Coordinates>
    </Piece>
  </RectilinearGrid>
</VTKFile>
)";

TEST(VtrReaderParaView, AsciiFileWithFieldDataVectorsAndInformationKeys) {
  const auto file = writeFile(testDir() / "paraview_ascii.vtr", kParaViewAscii);
  const ScalarField f = readVtr(file);
  EXPECT_EQ(f.name(), "density");
  expectHand(f);
  expectInputError([&] { readVtr(file, "velocity"); }, {file.string(), "'velocity' has 3 components"});
  expectInputError(
      [&] { readVtr(file, "cellId"); },
      {file.string(), "no PointData array named 'cellId'; available: 'velocity' (3 components), 'density'"});
}

// ParaView's "binary" (inline) output with zlib and UInt64 headers. The base64 text was made
// by an independent encoder (Python's zlib, base64 and struct) following vtkXMLWriter: the
// compression header is its own base64 stream, padded, followed by the blocks' stream.
// Node (i,j,k) of 'temperature' holds 100 + i + 10j + 100k + 0.25 (Float64).
const std::string kParaViewZlib = R"(<?xml version="1.0"?>
<VTKFile type="RectilinearGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64" compressor="vtkZLibDataCompressor">
  <RectilinearGrid WholeExtent="0 3 0 2 0 1">
    <FieldData>
      <DataArray type="Float64" Name="TimeValue" NumberOfTuples="1" format="binary" RangeMin="0.5" RangeMax="0.5">
        AQAAAAAAAAAAgAAAAAAAAAgAAAAAAAAADQAAAAAAAAA=eJxjYACBB/YAAgcBIA==
      </DataArray>
    </FieldData>
    <Piece Extent="0 3 0 2 0 1">
      <PointData Scalars="temperature">
        <DataArray type="Float32" Name="velocity" NumberOfComponents="3" format="binary" RangeMin="0" RangeMax="3.7416573868">
          AQAAAAAAAAAAgAAAAAAAACABAAAAAAAAQgAAAAAAAAA=eJxtjsEJADAIA92sN1pHLy1o7xFBjBKTVLn20oIgFXl3zg8fQ9Z6N3RD+sHDPtZA2Fx352l+ympe5xn9hw9/Exnn
        </DataArray>
        <DataArray type="Float64" Name="temperature" format="binary" RangeMin="100.25" RangeMax="223.25">
          AQAAAAAAAAAAgAAAAAAAAMAAAAAAAAAATgAAAAAAAAA=eJxjYAACgUgHEMUQAKUnQOkLMH40lA+lBWKg6qG0QByUD6UnQOkLUJojE0JrQGkPKJ0B42dB+VC6A0qvgPGzoXwofQJKv8h2AAALcxoj
        </DataArray>
      </PointData>
      <CellData>
        <DataArray type="Int32" Name="cellId" format="binary" RangeMin="0" RangeMax="5">
          AQAAAAAAAAAAgAAAAAAAABgAAAAAAAAAGAAAAAAAAAA=eJxjYGBgYARiJiBmBmIWIGYFYgAApAAQ
        </DataArray>
      </CellData>
      <Coordinates>
        <DataArray type="Float64" Name="x" format="binary" RangeMin="-1.5" RangeMax="2">
          AQAAAAAAAAAAgAAAAAAAACAAAAAAAAAAGQAAAAAAAAA=eJxjYACBH/vBFMMDKP3CHkIzOAAAU+0Evg==
        </DataArray>
        <DataArray type="Float32" Name="y" format="binary" RangeMin="0" RangeMax="2">
          AQAAAAAAAAAAgAAAAAAAAAwAAAAAAAAADwAAAAAAAAA=eJxjYAADeyB2AAABhwCA
        </DataArray>
        <DataArray type="Float64" Name="z" format="binary" RangeMin="10" RangeMax="12.5">
          AQAAAAAAAAAAgAAAAAAAABAAAAAAAAAAEgAAAAAAAAA=eJxjYAABFQcwxaDpAAAESgDO
        </DataArray>
      </Coordinates>
    </Piece>
  </RectilinearGrid>
</VTKFile>
)";

TEST(VtrReaderParaView, InlineZlibFileFromAnIndependentEncoder) {
  const auto file = writeFile(testDir() / "paraview_zlib.vtr", kParaViewZlib);
  const ScalarField f = readVtr(file);
  EXPECT_EQ(f.name(), "temperature");
  EXPECT_EQ(f.lattice().coords(0), (std::vector<double>{-1.5, -0.5, 0.75, 2}));
  EXPECT_EQ(f.lattice().coords(1), (std::vector<double>{0, 0.5, 2}));
  EXPECT_EQ(f.lattice().coords(2), (std::vector<double>{10, 12.5}));
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) EXPECT_EQ(f.value(i, j, k), float(100 + i + 10 * j + 100 * k + 0.25));
  expectInputError([&] { readVtr(file, "velocity"); }, {file.string(), "only single-component scalars"});
}

TEST(VtrReaderParaView, ScalarsAttributeWinsOverArrayOrderAndNameOverridesIt) {
  const auto dir = testDir();
  const std::vector<float> other(12, 7.0f);
  const std::string text = buildVtr(TestLayout{VtrEncoding::AppendedRaw}, test::kHandExtent,
                                    {testArray("Float32", "other", other, false),
                                     testArray("Float32", "density", test::handValues(), false)},
                                    test::handCoords(false), "density");
  const auto file = writeFile(dir / "scalars.vtr", text);
  expectHand(readVtr(file));
  EXPECT_EQ(readVtr(file, "other").value(2, 1, 1), 7.0f);
}

}  // namespace
}  // namespace voxsurf
