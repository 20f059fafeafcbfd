// .vtr compressed with LZ4 and LZMA, the compressors VTK's XML writer offers beside zlib
// (vtkLZ4DataCompressor, vtkLZMADataCompressor): they read bit-identically to the zlib and raw
// encodings of the same data, in every binary layout; a hand-made LZ4 block (built from the
// LZ4 block format by hand, not by liblz4) reads; damaged blocks give a clear message.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "volumeio/VtrReader.h"
#include "volumeio/VtrTestFiles.h"
#include "volumeio/VtrWriter.h"

namespace voxsurf {
namespace {

using test::analyticField;
using test::expectInputError;
using test::readFile;
using test::testDir;
using test::writeFile;

bool sameBits(const ScalarField& a, const ScalarField& b) {
  return a.values().size() == b.values().size() &&
         std::memcmp(a.values().data(), b.values().data(), a.values().size() * sizeof(float)) == 0 &&
         a.lattice().coords(0) == b.lattice().coords(0) && a.lattice().coords(1) == b.lattice().coords(1) &&
         a.lattice().coords(2) == b.lattice().coords(2);
}

// 40 x 30 x 20 values: several 32 KiB blocks, the last one partial.
TEST(VtrCompressor, Lz4AndLzmaReadBitIdenticalToZlibAndRaw) {
  const ScalarField field = analyticField(40, 30, 20);
  int files = 0;
  for (const auto enc : {VtrEncoding::Base64, VtrEncoding::AppendedRaw, VtrEncoding::AppendedBase64})
    for (const auto header : {VtrHeaderType::UInt32, VtrHeaderType::UInt64})
      for (const auto type : {VtrValueType::Float32, VtrValueType::Float64}) {
        const std::string stem = "e" + std::to_string(int(enc)) + "h" + std::to_string(int(header)) + "t" +
                                 std::to_string(int(type));
        writeVtr(testDir() / (stem + "_raw.vtr"), field, enc, VtrCompression::None, header, type);
        const ScalarField raw = readVtr(testDir() / (stem + "_raw.vtr"));
        for (const auto& [c, attr] : {std::pair{VtrCompression::ZLib, "vtkZLibDataCompressor"},
                                      std::pair{VtrCompression::LZ4, "vtkLZ4DataCompressor"},
                                      std::pair{VtrCompression::LZMA, "vtkLZMADataCompressor"}}) {
          const auto file = testDir() / (stem + "_" + std::to_string(int(c)) + ".vtr");
          SCOPED_TRACE(file.filename().string());
          writeVtr(file, field, enc, c, header, type);
          EXPECT_NE(readFile(file).find(std::string("compressor=\"") + attr + "\""), std::string::npos);
          EXPECT_TRUE(sameBits(readVtr(file), raw));
          ++files;
        }
      }
  EXPECT_EQ(files, 36);
}

/// A .vtr with one inline (format="binary") Float32 array of 8 values compressed by `codec`
/// as one block whose bytes are `block`.
std::string oneBlockVtr(const std::string& codec, const std::string& block) {
  std::string header;
  for (const std::uint32_t w : {1u, 32u, 32u, std::uint32_t(block.size())})
    header.append(reinterpret_cast<const char*>(&w), 4);
  const std::string data = test::toBase64(header) + test::toBase64(block);
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"RectilinearGrid\" version=\"0.1\" "
         "byte_order=\"LittleEndian\" "
         "compressor=\"" +
         codec +
         "\">\n<RectilinearGrid WholeExtent=\"0 1 0 1 0 1\">\n<Piece Extent=\"0 1 0 1 0 1\">\n"
         "<PointData Scalars=\"d\">\n<DataArray type=\"Float32\" Name=\"d\" format=\"binary\">" +
         data +
         "</DataArray>\n</PointData>\n<Coordinates>\n"
         "<DataArray type=\"Float32\" format=\"ascii\">0 1</DataArray>\n"
         "<DataArray type=\"Float32\" format=\"ascii\">0 1</DataArray>\n"
         "<DataArray type=\"Float32\" format=\"ascii\">0 1</DataArray>\n"
         "</Coordinates>\n</Piece>\n</RectilinearGrid>\n</VTKFile>\n";
}

// The LZ4 block format: a sequence is a token (high nibble: literal count; low nibble: match
// length - 4, where 15 means more length bytes follow), the literals, a 2-byte little-endian
// match offset and the extra length bytes. The block ends with a literals-only sequence of at
// least 5 bytes. Here 32 bytes of 1.5f: 8 literal bytes, a match of 19 at offset 8 (repeating
// the pattern), then the last 5 bytes as literals.
TEST(VtrCompressor, HandMadeLz4BlockReads) {
  const float one5 = 1.5f;
  char pattern[4];
  std::memcpy(pattern, &one5, 4);
  std::string block;
  block.push_back(char(0x8F));  // 8 literals; match length 4 + 15 + next byte
  for (int i = 0; i < 8; ++i) block.push_back(pattern[i % 4]);
  block.push_back(char(8));  // offset 8, little endian
  block.push_back(char(0));
  block.push_back(char(0));     // extra match length 0: 19 in all, output now 27 bytes
  block.push_back(char(0x50));  // last sequence: 5 literals
  for (int i = 27; i < 32; ++i) block.push_back(pattern[i % 4]);
  const auto file = writeFile(testDir() / "hand_lz4.vtr", oneBlockVtr("vtkLZ4DataCompressor", block));
  const ScalarField f = readVtr(file);
  ASSERT_EQ(f.values().size(), 8u);
  for (const float x : f.values()) EXPECT_EQ(x, 1.5f);
}

TEST(VtrCompressor, DamagedBlocksSayWhichCodecAndBlock) {
  expectInputError(
      [&] { readVtr(writeFile(testDir() / "bad_lz4.vtr", oneBlockVtr("vtkLZ4DataCompressor", "\xff\xff"))); },
      {"bad_lz4.vtr", "decompression failed: LZ4 block 1 of 1 is not valid LZ4 data"});
  expectInputError(
      [&] {
        readVtr(writeFile(testDir() / "bad_lzma.vtr", oneBlockVtr("vtkLZMADataCompressor", "not xz at all")));
      },
      {"bad_lzma.vtr", "decompression failed: LZMA block 1 of 1 is not valid LZMA data (not an .xz stream"});
}

}  // namespace
}  // namespace voxsurf
