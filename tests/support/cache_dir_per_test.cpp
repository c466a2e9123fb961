// Each test's own stage cache (io/stage_cache.hpp): ctest sets SEAREQ_CACHE_DIR to the test binary's directory
// in the build tree (cmake/SeareqLayer.cmake), and ctest -j runs that binary's tests side by side, one process
// each; before every test this points SEAREQ_CACHE_DIR at a subdirectory named by the test, so a test never
// sees what another one cached. Linked into every test binary; does nothing when SEAREQ_CACHE_DIR is unset.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

class CacheDirPerTest final : public ::testing::EmptyTestEventListener {
 public:
  explicit CacheDirPerTest(std::string root) : root_(std::move(root)) {}
  void OnTestStart(const ::testing::TestInfo& test) override {
    std::string name = std::string(test.test_suite_name()) + "." + test.name();
    std::replace(name.begin(), name.end(), '/', '_');  // parameterized tests: Suite/Name/0
    setenv("SEAREQ_CACHE_DIR", (std::filesystem::path(root_) / name).c_str(), 1);
  }

 private:
  std::string root_;
};

const bool kRegistered = [] {
  const char* root = std::getenv("SEAREQ_CACHE_DIR");
  if (root == nullptr || *root == '\0') return false;
  ::testing::UnitTest::GetInstance()->listeners().Append(new CacheDirPerTest(root));  // gtest owns it
  return true;
}();

}  // namespace
