// ParaView collections (.pvd): parsing, path resolution, sorting, errors, and the writer.
#include <gtest/gtest.h>

#include <limits>

#include "volumeio/PvdReader.h"
#include "volumeio/VtkTestFiles.h"
#include "volumeio/VtrReader.h"
#include "volumeio/VtrWriter.h"

namespace voxsurf {
namespace {

using test::expectInputError;
using test::testDir;
using test::writeFile;

std::string collection(const std::string& dataSets) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n"
         "  <Collection>\n" +
         dataSets + "  </Collection>\n</VTKFile>\n";
}

void expectPvdError(const std::string& text, std::initializer_list<std::string> parts) {
  const auto file = writeFile(testDir() / "bad.pvd", text);
  test::expectFileError(
      file, [&] { readPvd(file); }, parts);
}

// In the style ParaView writes (group and part attributes, files next to the .pvd), listed out
// of order, with a subdirectory, "./", an absolute path and a comment.
TEST(PvdReader, ParsesSortsAndResolvesPaths) {
  const auto dir = testDir();
  const std::string text = collection(
      "    <!-- frames -->\n"
      "    <DataSet timestep=\"2.5\" group=\"\" part=\"0\" file=\"frames/f_2.vtr\"/>\n"
      "    <DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"f_0.vtr\"/>\n"
      "    <DataSet timestep=\"1e-3\" group=\"\" part=\"0\" file=\"./f_1.vtr\"/>\n"
      "    <DataSet timestep=\"-1\" group=\"\" part=\"0\" file=\"/abs/olddata.vtr\"/>\n");
  const auto file = writeFile(dir / "series.pvd", text);
  const std::vector<PvdEntry> e = readPvd(file);
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].time, -1.0);
  EXPECT_EQ(e[0].file, std::filesystem::path("/abs/olddata.vtr"));
  EXPECT_EQ(e[1].time, 0.0);
  EXPECT_EQ(e[1].file, dir / "f_0.vtr");
  EXPECT_EQ(e[2].time, 1e-3);
  EXPECT_EQ(e[2].file, dir / "f_1.vtr");
  EXPECT_EQ(e[3].time, 2.5);
  EXPECT_EQ(e[3].file, dir / "frames" / "f_2.vtr");
  for (const auto& x : e) EXPECT_EQ(x.part, 0);
}

TEST(PvdReader, PartsAtOneTimeSortByPartAndPartDefaultsToZero) {
  const auto file = writeFile(testDir() / "parts.pvd",
                              collection("    <DataSet timestep=\"1\" part=\"2\" file=\"b2.vtr\"/>\n"
                                         "    <DataSet timestep=\"1\" part=\"1\" file=\"b1.vtr\"/>\n"
                                         "    <DataSet timestep=\"0.5\" file=\"a.vtr\"/>\n"
                                         "    <DataSet timestep=\"1\" file=\"b0.vtr\"/>\n"));
  const std::vector<PvdEntry> e = readPvd(file);
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].file.filename(), "a.vtr");
  EXPECT_EQ(e[1].file.filename(), "b0.vtr");
  EXPECT_EQ(e[2].file.filename(), "b1.vtr");
  EXPECT_EQ(e[2].part, 1);
  EXPECT_EQ(e[3].file.filename(), "b2.vtr");
  EXPECT_EQ(e[3].part, 2);
}

TEST(PvdReader, RelativePvdPathResolvesFilesRelativeToItsDirectory) {
  const auto dir = testDir();
  writeFile(dir / "rel.pvd", collection("    <DataSet timestep=\"0\" file=\"f.vtr\"/>\n"));
  const auto rel = std::filesystem::relative(dir / "rel.pvd");
  EXPECT_EQ(readPvd(rel)[0].file, (rel.parent_path() / "f.vtr").lexically_normal());
}

TEST(PvdReader, Errors) {
  expectInputError([] { readPvd(testDir() / "none.pvd"); }, {"none.pvd", "file not found"});
  expectPvdError("", {"the file is empty"});
  expectPvdError("<VTKFile type=\"RectilinearGrid\"/>",
                 {"not a ParaView collection", "type=\"RectilinearGrid\"", "data set file"});
  expectPvdError("<VTKFile type=\"Collection\"/>", {"no <Collection> element"});
  expectPvdError(collection(""), {"no <DataSet> entries"});
  expectPvdError(collection("    <DataSet file=\"a.vtr\"/>\n"), {"line 4", "no timestep attribute"});
  expectPvdError(collection("    <DataSet timestep=\"0\"/>\n"), {"no file attribute"});
  expectPvdError(collection("    <DataSet timestep=\"0\" file=\"\"/>\n"), {"empty file attribute"});
  expectPvdError(collection("    <DataSet timestep=\"zero\" file=\"a.vtr\"/>\n"),
                 {"timestep 'zero' is not a number"});
  expectPvdError(collection("    <DataSet timestep=\"1.5x\" file=\"a.vtr\"/>\n"),
                 {"timestep '1.5x' is not a number"});
  for (const char* t : {"nan", "inf", "-inf", "1e999"})
    expectPvdError(collection(std::string("    <DataSet timestep=\"") + t + "\" file=\"a.vtr\"/>\n"),
                   {"is not finite"});
  expectPvdError(collection("    <DataSet timestep=\"0\" part=\"-1\" file=\"a.vtr\"/>\n"),
                 {"part '-1' is not a non-negative integer"});
  expectPvdError(collection("    <DataSet timestep=\"0.5\" file=\"a.vtr\"/>\n"
                            "    <DataSet timestep=\"1\" file=\"b.vtr\"/>\n"
                            "    <DataSet timestep=\"0.50\" part=\"0\" file=\"c.vtr\"/>\n"),
                 {"line 6", "repeats timestep 0.5 part 0 of the DataSet at line 4", "a.vtr"});
  expectPvdError(collection("    <DataSet timestep=\"0\" file=\"a.vtr\">\n"),
                 {"</Collection> does not match <DataSet>"});
}

TEST(PvdReader, WriterRoundTripsEntriesExactly) {
  const auto dir = testDir();
  const std::vector<PvdEntry> in{{0.1, "frames/f_0.vtr", 0},
                                 {0.2, "frames/f_1.vtr", 0},
                                 {0.2, "a&b \"q\".vtr", 3},
                                 {1e-300, "/abs/x.vtr", 1}};
  writePvd(dir / "out.pvd", in);
  const std::vector<PvdEntry> out = readPvd(dir / "out.pvd");
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0].time, 1e-300);
  EXPECT_EQ(out[0].file, std::filesystem::path("/abs/x.vtr"));
  EXPECT_EQ(out[0].part, 1);
  EXPECT_EQ(out[1].time, 0.1);
  EXPECT_EQ(out[1].file, dir / "frames/f_0.vtr");
  EXPECT_EQ(out[2].file, dir / "frames/f_1.vtr");
  EXPECT_EQ(out[3].time, 0.2);
  EXPECT_EQ(out[3].file, dir / "a&b \"q\".vtr");
  EXPECT_EQ(out[3].part, 3);
  expectInputError(
      [&] {
        writePvd(dir / "nan.pvd", {{std::numeric_limits<double>::quiet_NaN(), "a.vtr", 0}});
      },
      {"nan.pvd", "non-finite time"});
  expectInputError([&] { writePvd(dir / "empty.pvd", {{0, "", 0}}); }, {"empty file name"});
}

TEST(PvdReader, TimeSeriesOfVtrFramesEndToEnd) {
  const auto dir = testDir();
  std::filesystem::create_directories(dir / "frames");
  std::vector<PvdEntry> entries;
  for (int t = 0; t < 3; ++t) {
    std::vector<float> v(8, float(t));
    const std::string name = "frames/f_" + std::to_string(t) + ".vtr";
    writeVtr(dir / name, ScalarField(Lattice({0, 1}, {0, 0.5}, {0, 2}), v, "rho"), VtrEncoding::AppendedRaw,
             true);
    entries.push_back({0.25 * (2 - t), name, 0});  // written in reverse time order
  }
  writePvd(dir / "series.pvd", entries);
  const std::vector<PvdEntry> e = readPvd(dir / "series.pvd");
  ASSERT_EQ(e.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(e[std::size_t(i)].time, 0.25 * i);
    EXPECT_EQ(readVtr(e[std::size_t(i)].file).value(1, 1, 1), float(2 - i));
  }
  expectInputError([&] { readVtr(dir / "series.pvd"); }, {"series.pvd", "readPvd"});
}

}  // namespace
}  // namespace voxsurf
