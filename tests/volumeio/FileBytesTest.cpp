// FileBytes: the bytes of any file, read into memory; its messages name the file and what the
// caller expected, never a format of its own.
#include "base/FileBytes.h"

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>

#include <gtest/gtest.h>

#include "volumeio/VtkTestFiles.h"

namespace voxsurf {
namespace {

using test::expectInputError;
using test::testDir;
using test::writeFile;

TEST(FileBytes, HoldsTheBytesOfAFile) {
  std::string bytes = "first line\n";
  for (int c = 0; c < 256; ++c) bytes.push_back(char(c));
  const auto file = writeFile(testDir() / "any.bin", bytes);
  EXPECT_EQ(FileBytes(file).bytes(), bytes);
  EXPECT_EQ(FileBytes(writeFile(testDir() / "empty.txt", "")).bytes(), "");
}

TEST(FileBytes, MissingFile) {
  const auto file = testDir() / "absent.dat";
  expectInputError([&] { FileBytes m(file); }, {file.string() + ": file not found"});
}

TEST(FileBytes, DirectoryMessageSaysWhatTheCallerExpected) {
  const auto dir = testDir();
  expectInputError([&] { FileBytes m(dir); }, {dir.string() + ": is a directory, not a file"});
  expectInputError([&] { FileBytes m(dir, "a .pvd file"); },
                   {dir.string() + ": is a directory, not a .pvd file; give the path of a .pvd file"});
  try {
    FileBytes m(dir);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("VTK"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find(".vtk"), std::string::npos) << e.what();
  }
}

// Regression: the bytes were memory-mapped, so a file truncated in place while voxsurf held it
// (a solver rewriting its output) killed the process with SIGBUS on the next read of a page
// that was gone. The bytes are read now: they stay valid whatever happens to the file. Runs in
// a child so that a regression shows as a failed test, not a dead test binary.
TEST(FileBytes, FileTruncatedInPlaceWhileHeldKeepsItsBytes) {
  const std::string bytes(1 << 20, 'v');
  const auto file = writeFile(testDir() / "shrinks.vtk", bytes);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const FileBytes held(file);
    std::filesystem::resize_file(file, 0);
    std::size_t vs = 0;
    for (const char c : held.bytes()) vs += c == 'v' ? 1 : 0;
    ::_exit(vs == bytes.size() ? 0 : 3);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_FALSE(WIFSIGNALED(status)) << "killed by signal " << WTERMSIG(status)
                                    << (WTERMSIG(status) == SIGBUS ? " (SIGBUS: the file is mapped)" : "");
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the bytes changed with the file";
}

TEST(FileBytes, ReadsAPipe) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const std::string bytes(200000, 'p');  // more than one buffer, more than the pipe holds
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(fds[0]);
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(fds[1], bytes.data() + done, bytes.size() - done);
      if (n <= 0) ::_exit(1);
      done += std::size_t(n);
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  const std::string path = "/dev/fd/" + std::to_string(fds[0]);
  EXPECT_EQ(FileBytes(path).bytes(), bytes);
  ::close(fds[0]);
  ::waitpid(pid, nullptr, 0);
}

}  // namespace
}  // namespace voxsurf
