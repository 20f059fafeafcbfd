#pragma once
// What every test executable shares (library voxsurf_test_support): a directory of the running
// test's own, whole-file reads and writes, and checks of error messages. One copy here instead
// of one per test directory, so the temporary-directory scheme cannot drift apart again.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "base/Error.h"

namespace voxsurf::test {

/// <VOXSURF_TEST_TMPDIR>/<Suite>.<Test>-<pid>, created empty on the first call in a test process
/// and the same directory on later calls. The process id keeps parallel ctest processes (and two
/// runs of one executable) from sharing file names; the directory is removed when its test
/// passes and kept for inspection when it fails.
std::filesystem::path testDir();

/// The whole file as bytes (empty if it cannot be read).
std::string readFile(const std::filesystem::path& file);
/// Writes `bytes` as the whole file, creating its directory; fails the test if that fails.
/// Returns `file`.
std::filesystem::path writeFile(const std::filesystem::path& file, std::string_view bytes);

/// The message of the InputError `fn` throws; fails the test (and returns "") when it throws
/// nothing or something else.
std::string inputErrorOf(const std::function<void()>& fn);
/// Expects `fn` to throw InputError whose message contains every one of `parts`; returns the
/// message ("" when nothing was thrown).
std::string expectInputError(const std::function<void()>& fn, const std::vector<std::string>& parts);

inline bool contains(std::string_view text, std::string_view part) {
  return text.find(part) != std::string_view::npos;
}
::testing::AssertionResult containsText(std::string_view text, std::string_view part);
::testing::AssertionResult startsWithText(std::string_view text, std::string_view prefix);

}  // namespace voxsurf::test

#define EXPECT_CONTAINS(text, part) EXPECT_TRUE(::voxsurf::test::containsText((text), (part)))
#define EXPECT_STARTS_WITH(text, prefix) EXPECT_TRUE(::voxsurf::test::startsWithText((text), (prefix)))
