// MappedFile: the bytes of any file, mapped or read; its messages name the file and what the
// caller expected, never a format of its own.
#include "volumeio/MappedFile.h"

#include <gtest/gtest.h>

#include "volumeio/VtkTestFiles.h"

namespace voxsurf {
namespace {

using detail::MappedFile;
using test::expectInputError;
using test::testDir;
using test::writeFile;

TEST(MappedFile, HoldsTheBytesOfAFile) {
  std::string bytes = "first line\n";
  for (int c = 0; c < 256; ++c) bytes.push_back(char(c));
  const auto file = writeFile(testDir() / "any.bin", bytes);
  EXPECT_EQ(MappedFile(file).bytes(), bytes);
  EXPECT_EQ(MappedFile(writeFile(testDir() / "empty.txt", "")).bytes(), "");
}

TEST(MappedFile, MissingFile) {
  const auto file = testDir() / "absent.dat";
  expectInputError([&] { MappedFile m(file); }, {file.string() + ": file not found"});
}

TEST(MappedFile, DirectoryMessageSaysWhatTheCallerExpected) {
  const auto dir = testDir();
  expectInputError([&] { MappedFile m(dir); }, {dir.string() + ": is a directory, not a file"});
  expectInputError([&] { MappedFile m(dir, "a .pvd file"); },
                   {dir.string() + ": is a directory, not a .pvd file; give the path of a .pvd file"});
  try {
    MappedFile m(dir);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("VTK"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find(".vtk"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace voxsurf
