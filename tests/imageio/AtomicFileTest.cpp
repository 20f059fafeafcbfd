#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "base/Error.h"
#include "imageio/AtomicFile.h"
#include "imageio/ImageioTestUtil.h"

namespace voxsurf {
namespace {

using detail::temporaryPathFor;
using detail::writeFileAtomically;
using test::filesIn;
using test::testDir;

std::string contents(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, TemporaryIsASiblingThatDoesNotKeepTheExtension) {
  const std::filesystem::path target = "out/frames/f.0001.exr";
  const auto a = temporaryPathFor(target);
  const auto b = temporaryPathFor(target);
  EXPECT_EQ(a.parent_path(), target.parent_path());
  EXPECT_EQ(a.filename().string().rfind("f.0001.exr.tmp-", 0), 0u) << a;
  EXPECT_NE(a.extension(), ".exr");
  EXPECT_NE(a, b);  // unique per call, so concurrent writers never share a temporary
}

TEST(AtomicFile, WritesThroughTheTemporaryThenRenames) {
  const auto dir = testDir();
  const auto target = dir / "new" / "out.txt";
  std::filesystem::path seen;
  writeFileAtomically(target, [&](const std::filesystem::path& temporary) {
    seen = temporary;
    EXPECT_FALSE(std::filesystem::exists(target));  // not visible under its name while written
    std::ofstream(temporary) << "payload";
  });
  EXPECT_EQ(seen.parent_path(), target.parent_path());
  EXPECT_EQ(contents(target), "payload");
  EXPECT_EQ(filesIn(dir / "new"), (std::set<std::string>{"out.txt"}));
}

TEST(AtomicFile, FailedWriteRemovesTemporaryAndKeepsOldTarget) {
  const auto dir = testDir();
  const auto target = dir / "out.txt";
  std::ofstream(target) << "old";
  try {
    writeFileAtomically(target, [&](const std::filesystem::path& temporary) {
      std::ofstream(temporary) << "half-written";
      throw std::runtime_error("disk on fire");
    });
    FAIL() << "no exception";
  } catch (const RenderError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write '" + target.string() + "': disk on fire");
  }
  EXPECT_EQ(contents(target), "old");
  EXPECT_EQ(filesIn(dir), (std::set<std::string>{"out.txt"}));
}

TEST(AtomicFile, NonStandardExceptionIsStillARenderError) {
  const auto dir = testDir();
  EXPECT_THROW(writeFileAtomically(dir / "x", [](const std::filesystem::path&) { throw 42; }), RenderError);
  EXPECT_TRUE(filesIn(dir).empty());
}

TEST(AtomicFile, DirectoryPathIsRejected) {
  const auto dir = testDir();
  bool called = false;
  EXPECT_THROW(writeFileAtomically(dir / "sub" / "", [&](const std::filesystem::path&) { called = true; }),
               RenderError);
  EXPECT_FALSE(called);
}

}  // namespace
}  // namespace voxsurf
