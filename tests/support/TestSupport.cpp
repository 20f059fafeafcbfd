#include "support/TestSupport.h"

#include <unistd.h>

#include <fstream>
#include <iterator>
#include <mutex>
#include <set>

namespace voxsurf::test {
namespace {

std::mutex g_mutex;
std::set<std::filesystem::path> g_made;  ///< directories testDir made in this process

/// Removes the directory of a test that passed or was skipped (a failed one stays for inspection).
class Cleanup : public ::testing::EmptyTestEventListener {
  void OnTestEnd(const ::testing::TestInfo& info) override {
    if (info.result()->Failed()) return;
    const std::lock_guard<std::mutex> lock(g_mutex);
    std::error_code ec;
    for (const auto& dir : g_made) std::filesystem::remove_all(dir, ec);
    g_made.clear();
  }
};

// Registered when this file is linked in, that is when a test uses testDir().
const bool g_cleanupRegistered = [] {
  ::testing::UnitTest::GetInstance()->listeners().Append(new Cleanup);
  return true;
}();

}  // namespace

std::filesystem::path testDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "global";
  for (char& c : name)
    if (c == '/') c = '_';  // parameterized tests: "Suite/Instance.Test/0"
  const std::filesystem::path dir =
      std::filesystem::path(VOXSURF_TEST_TMPDIR) / (name + "-" + std::to_string(::getpid()));
  const std::lock_guard<std::mutex> lock(g_mutex);
  if (g_made.insert(dir).second) {
    std::filesystem::remove_all(dir);  // a dead process of the same id may have left it
    std::filesystem::create_directories(dir);
  }
  return dir;
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::filesystem::path writeFile(const std::filesystem::path& file, std::string_view bytes) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  EXPECT_TRUE(out.good()) << "cannot write " << file;
  return file;
}

std::string inputErrorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return {};
}

std::string expectInputError(const std::function<void()>& fn, const std::vector<std::string>& parts) {
  try {
    fn();
    ADD_FAILURE() << "expected InputError containing '" << (parts.empty() ? "" : parts.front())
                  << "', nothing was thrown";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const auto& p : parts)
      EXPECT_NE(msg.find(p), std::string::npos) << "missing '" << p << "' in: " << msg;
    return msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
  }
  return {};
}

::testing::AssertionResult containsText(std::string_view text, std::string_view part) {
  if (contains(text, part)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\n  message: " << text << "\n  lacks:   " << part;
}

::testing::AssertionResult startsWithText(std::string_view text, std::string_view prefix) {
  if (text.substr(0, prefix.size()) == prefix) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\n  message:     " << text << "\n  should start: " << prefix;
}

}  // namespace voxsurf::test
