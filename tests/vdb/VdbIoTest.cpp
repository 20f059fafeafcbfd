// Reading float grids from .vdb files: grid listing, default and named grids, and the error
// messages for every way the input can be wrong.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>

#include "VdbFixtures.h"
#include "base/Error.h"
#include "vdb/VdbFileCheck.h"

namespace voxsurf::test {
namespace {

// Written as vel (vec3s), temperature (float), mask (bool), density (float).
std::filesystem::path mixedFile() {
  const auto path = tmpPath("mixed.vdb");
  auto vel = openvdb::Vec3SGrid::create();
  vel->setName("vel");
  vel->tree().setValueOn(Coord(1, 2, 3), openvdb::Vec3s(1, 0, 0));
  FloatGrid::Ptr density = boxGrid(Coord(0, 0, 0), Coord(3, 4, 5), 0.25f, rotatedScaledTransform());
  density->tree().setValueOn(Coord(2, 2, 2), 7.0f);
  auto mask = openvdb::BoolGrid::create();
  mask->setName("mask");
  mask->tree().setValueOn(Coord(0, 0, 0), true);
  FloatGrid::Ptr temperature =
      boxGrid(Coord(-2, -2, -2), Coord(2, 2, 2), 300.0f, axisAlignedTransform(0.5, {}));
  temperature->setName("temperature");
  writeVdb(path, {vel, temperature, mask, density});
  return path;
}

TEST(VdbIo, ListsFloatGridsByName) {
  EXPECT_EQ(listFloatGrids(mixedFile()), (std::vector<std::string>{"density", "temperature"}));
}

TEST(VdbIo, DefaultGridIsTheFirstFloatGridByNameWithValuesAndTransformPreserved) {
  const auto v = loadVdbVolume(mixedFile());
  ASSERT_TRUE(v);
  EXPECT_EQ(v->name(), "density");
  EXPECT_EQ(v->stats().activeVoxels, 4u * 5u * 6u);
  EXPECT_EQ(v->origin(), Coord(-1, -1, -1)) << "one voxel before the active box (0, 0, 0)";
  const auto acc = v->makeAccessor();
  CellData d;
  ASSERT_TRUE(v->loadCell(cellOf(*v, Coord(1, 1, 1)), d, acc.get()));
  EXPECT_EQ(d.value[0], 0.25f);
  EXPECT_EQ(d.value[7], 7.0f);  // voxel (2,2,2)
  const Affine3 expect =
      VdbVolume(boxGrid(Coord(0), Coord(1), 1.0f, rotatedScaledTransform())).worldToVolume();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(v->worldToVolume().a[i][j], expect.a[i][j]);
    EXPECT_DOUBLE_EQ(v->worldToVolume().b[std::size_t(i)], expect.b[std::size_t(i)]);
  }
}

TEST(VdbIo, NamedGrid) {
  const auto v = loadVdbVolume(mixedFile(), "temperature");
  EXPECT_EQ(v->name(), "temperature");
  EXPECT_EQ(v->origin(), Coord(-3, -3, -3));
  EXPECT_EQ(v->lattice().cellCount(0), 6);  // the voxels -2..2 and one more on each side
  EXPECT_FLOAT_EQ(v->valueAt({0.5, 0.5, 0.5}, nullptr), 300.0f);
}

TEST(VdbIo, MissingFile) {
  const std::string e = inputErrorOf([] { loadVdbVolume(tmpPath("nope.vdb")); });
  EXPECT_CONTAINS(e, "nope.vdb' does not exist");
  EXPECT_CONTAINS(inputErrorOf([] { listFloatGrids(tmpPath("nope.vdb")); }), "does not exist");
}

TEST(VdbIo, NotAVdbFile) {
  const auto path = tmpPath("text.vdb");
  std::ofstream(path) << "this is not a VDB file\n";
  EXPECT_CONTAINS(inputErrorOf([&] { loadVdbVolume(path); }), "text.vdb' is not a readable OpenVDB file");
  EXPECT_CONTAINS(inputErrorOf([] { loadVdbVolume(testDir()); }), "is not a regular file");
}

TEST(VdbIo, NoFloatGridListsTheGridsAndTheirTypes) {
  const auto path = tmpPath("nofloat.vdb");
  auto vel = openvdb::Vec3SGrid::create();
  vel->setName("vel");
  auto mask = openvdb::BoolGrid::create();
  mask->setName("mask");
  writeVdb(path, {vel, mask});
  const std::string e = inputErrorOf([&] { loadVdbVolume(path); });
  EXPECT_CONTAINS(e, "nofloat.vdb' has no float grid");
  EXPECT_CONTAINS(e, "'mask' (bool), 'vel' (vec3s)");
  EXPECT_TRUE(listFloatGrids(path).empty());
}

TEST(VdbIo, MissingNamedGridSuggestsTheClosestFloatGrid) {
  const auto path = mixedFile();
  const std::string e = inputErrorOf([&] { loadVdbVolume(path, "temprature"); });
  EXPECT_CONTAINS(e, "has no grid named 'temprature'; did you mean 'temperature'?");
  EXPECT_CONTAINS(e, "Float grids in the file: 'density', 'temperature'");
  const std::string far = inputErrorOf([&] { loadVdbVolume(path, "xyzzy"); });
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
  EXPECT_CONTAINS(inputErrorOf([&] { loadVdbVolume(path, "vel"); }),
                  "grid 'vel' in '" + path.string() + "' holds vec3s values, not float");
}

TEST(VdbIo, EmptyGridIsAnErrorUnlessAnEmptyVolumeIsAsked) {
  const auto path = tmpPath("empty.vdb");
  FloatGrid::Ptr g = FloatGrid::create(0.0f);
  g->setName("density");
  writeVdb(path, {g});
  EXPECT_CONTAINS(inputErrorOf([&] { loadVdbVolume(path); }),
                  "grid 'density' in '" + path.string() + "' has no active voxels");
  const auto v = loadVdbVolume(path, "", EmptyGridPolicy::EmptyVolume);
  ASSERT_TRUE(v);
  EXPECT_TRUE(v->empty());
}

TEST(VdbIo, LoadedGridNoLongerNeedsTheFile) {
  const auto path = tmpPath("removed.vdb");
  writeVdb(path, {boxGrid(Coord(0), Coord(9), 2.0f, axisAlignedTransform(1.0, {}))});
  const auto v = loadVdbVolume(path);
  std::filesystem::remove(path);
  std::ofstream(path) << "overwritten";
  const auto acc = v->makeAccessor();
  CellData d;
  for (int i = 0; i < 9; ++i) {
    ASSERT_TRUE(v->loadCell(cellOf(*v, Coord(i, i, i)), d, acc.get()));
    EXPECT_EQ(d.value[0], 2.0f);
  }
}

// The leaves are read in parallel from a mapped file (delayed loading, then every leaf at once):
// none may still be on disk when loadVdbVolume returns. Truncating the file in place (the same
// inode, so a mapping would see it) would make a leaf read afterwards fail or crash.
TEST(VdbIo, EveryLeafIsInMemoryWhenTheLoadReturns) {
  const auto path = tmpPath("leaves.vdb");
  const auto value = [](const Coord& c) { return 0.25f + 0.001f * float(c.x() + 3 * c.y() + 7 * c.z()); };
  writeVdb(path, {gridFrom(CoordBBox(Coord(0), Coord(47)), value, axisAlignedTransform(1.0, {}))});
  const auto v = loadVdbVolume(path);
  std::ofstream(path, std::ios::trunc) << "truncated";
  std::size_t leaves = 0, outOfCore = 0;
  for (auto it = v->grid().tree().cbeginLeaf(); it; ++it, ++leaves) outOfCore += it->buffer().isOutOfCore();
  EXPECT_EQ(leaves, 216u);  // 48^3 voxels in 8^3 leaves
  EXPECT_EQ(outOfCore, 0u);
  const auto acc = v->makeAccessor();
  CellData d;
  for (int i = 0; i < 47; i += 5) {
    ASSERT_TRUE(v->loadCell(cellOf(*v, Coord(i, 46 - i, i / 2)), d, acc.get()));
    EXPECT_EQ(d.value[0], value(Coord(i, 46 - i, i / 2)));
  }
}

// A .vdb cut short anywhere is refused before OpenVDB reads it: past the end of the file
// OpenVDB's reader takes lengths it never read (a cut inside the header made it allocate
// 5-24 GB; a cut inside the magic number read as a file with no grids). Every cut of a
// two-grid file with metadata must give an InputError
// at once, naming the file and saying it is truncated, and the process's peak memory must not
// grow by more than 64 MB over all of them (512 MB under AddressSanitizer, whose quarantine of
// freed blocks counts).
std::string fileBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void writeBytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
}
// The bound on the peak memory the cuts may take: a cut read without the check took 6.5 GB.
// AddressSanitizer keeps up to 256 MB of freed blocks in quarantine, all counted in the RSS.
#if defined(__SANITIZE_ADDRESS__)
#define VOXSURF_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VOXSURF_TEST_ASAN 1
#endif
#endif
#ifdef VOXSURF_TEST_ASAN
constexpr long kCutsPeakKb = 512 * 1024;
#else
constexpr long kCutsPeakKb = 64 * 1024;
#endif

long peakRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

std::filesystem::path twoGridsWithMetadata() {
  const auto path = tmpPath("framed.vdb");
  FloatGrid::Ptr density = boxGrid(Coord(0), Coord(12), 0.5f, axisAlignedTransform(0.5, {}));
  density->insertMeta("time", openvdb::FloatMetadata(0.25f));
  density->insertMeta("source", openvdb::StringMetadata("a plume run"));
  FloatGrid::Ptr temperature = boxGrid(Coord(-3), Coord(3), 300.0f, rotatedScaledTransform());
  temperature->setName("temperature");
  writeVdb(path, {density, temperature});
  return path;
}

TEST(VdbIo, EveryCutOfTheFileIsRefusedBeforeOpenVdbReadsIt) {
  const std::string whole = fileBytes(twoGridsWithMetadata());
  ASSERT_GT(whole.size(), 1000u);
  const auto cut = tmpPath("cut.vdb");
  const long rssBefore = peakRssKb();
  // Every byte through the headers, the descriptors and the grids' metadata (the first 4 KiB),
  // then every 61st through the trees and leaf data (each cut there is one the end offset of
  // the grid it falls in finds).
  for (std::size_t n = 0; n < whole.size(); n += n < 4096 ? 1 : 61) {
    writeBytes(cut, whole.substr(0, n));
    const std::string e = inputErrorOf([&] { loadVdbVolume(cut); });
    EXPECT_CONTAINS(e, "'" + cut.string() + "' is truncated or damaged: ") << n << " bytes";
    EXPECT_CONTAINS(e, "the file has " + std::to_string(n) + " bytes") << n << " bytes";
    if (HasFailure()) break;
  }
  EXPECT_LT(peakRssKb() - rssBefore, kCutsPeakKb) << "KiB of peak memory taken by reading cut files";
  // The whole file passes and loads.
  writeBytes(cut, whole);
  EXPECT_NO_THROW(checkVdbFileFraming(cut));
  EXPECT_EQ(loadVdbVolume(cut, "temperature")->grid().activeVoxelCount(), 7u * 7u * 7u);
}

// Damaged framing that is not a cut: offsets out of order, a count or a length larger than the
// file can hold. Each is refused with what is wrong.
TEST(VdbIo, DamagedFramingIsRefusedWithWhatIsWrong) {
  const std::string whole = fileBytes(twoGridsWithMetadata());
  const auto damaged = tmpPath("damaged.vdb");
  // Header: magic 8, version 4, library 8, offsets flag 1, UUID 36; file metadata count at 57.
  ASSERT_EQ(whole.compare(0, 4, std::string("\x20\x42\x44\x56", 4)), 0);
  const auto put32 = [](std::string s, std::size_t at, std::uint32_t v) {
    std::memcpy(s.data() + at, &v, 4);
    return s;
  };
  writeBytes(damaged, put32(whole, 57, 0x7fffffffu));
  EXPECT_CONTAINS(inputErrorOf([&] { checkVdbFileFraming(damaged); }),
                  "the metadata of the file claims 2147483647 entries at byte 61");
  std::uint32_t fileMeta = 0;
  std::memcpy(&fileMeta, whole.data() + 57, 4);
  ASSERT_EQ(fileMeta, 0u) << "writeVdb writes no file metadata";
  // The grid count follows at 61, then the first descriptor: its name's length at 65.
  writeBytes(damaged, put32(whole, 61, 1u << 30));
  EXPECT_CONTAINS(inputErrorOf([&] { checkVdbFileFraming(damaged); }), "the header claims 1073741824 grids");
  writeBytes(damaged, put32(whole, 65, 0xfffffff0u));
  EXPECT_CONTAINS(inputErrorOf([&] { checkVdbFileFraming(damaged); }),
                  "it ends before the name of grid 1 of 2 (4294967280 bytes)");
  // The first descriptor's offsets: after its three strings, the start, data and end offsets.
  std::uint32_t nameLength = 0, typeLength = 0, parentLength = 0;
  std::memcpy(&nameLength, whole.data() + 65, 4);
  std::size_t at = 69 + nameLength;
  std::memcpy(&typeLength, whole.data() + at, 4);
  at += 4 + typeLength;
  std::memcpy(&parentLength, whole.data() + at, 4);
  at += 4 + parentLength;
  std::int64_t start = 0, data = 0, end = 0;
  std::memcpy(&start, whole.data() + at, 8);
  std::memcpy(&data, whole.data() + at + 8, 8);
  std::memcpy(&end, whole.data() + at + 16, 8);
  ASSERT_EQ(start, std::int64_t(at + 24));
  ASSERT_TRUE(start < data && data < end && end < std::int64_t(whole.size()));
  std::string swapped = whole;
  std::memcpy(swapped.data() + at + 8, &end, 8);
  std::memcpy(swapped.data() + at + 16, &data, 8);
  writeBytes(damaged, swapped);
  EXPECT_CONTAINS(inputErrorOf([&] { loadVdbVolume(damaged); }), "are not in order after its descriptor");
  // The first grid's metadata count, just after its compression flags, claiming more entries
  // than fit before its data.
  writeBytes(damaged, put32(whole, std::size_t(start) + 4, 5000));
  EXPECT_CONTAINS(inputErrorOf([&] { loadVdbVolume(damaged); }), "the metadata of grid 1 of 2 ('");
}

}  // namespace
}  // namespace voxsurf::test
