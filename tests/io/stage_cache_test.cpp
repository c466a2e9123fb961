// The stage cache of `seareq check` (io/stage_cache.hpp): a check that takes stages 1–3 and the threshold from
// the cache gives the uncached check's result bit for bit and its files byte for byte; another config misses;
// a damaged file is started afresh and an unusable directory only switches the cache off; old files go.
#include "seareq/io/stage_cache.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "seareq/core/units.hpp"
#include "seareq/io/check_results.hpp"
#include "seareq/study/check.hpp"
#include "support/files.hpp"
#include "support/small_study.hpp"

namespace seareq::io {
namespace {
namespace fs = std::filesystem;

class StageCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("seareq_stage_cache_test_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// 24 gaits of the paper's study (its round I sets the threshold) and a slow SEA with a binding torque limit, so
// the gaits differ in RMSE and reason.
study::StudyConfig small_study() { return test::small_paper_study(24, 2); }
sim::ActuatorSet slow_actuators(const study::StudyConfig& config) {
  sim::ActuatorSet set = sim::paper_actuators({hz_to_rad_s(20.0), 0.5, 100.0, 5.0}, {hz_to_rad_s(20.0), 0.5, 100.0, 5.0},
                                              config.sea_initial);
  set.joints[1].parametric.limits = {8.0, 0.0, 0.0};  // the knee needs more: the limit acts
  return set;
}

std::string key_of(const study::StudyConfig& config) {
  return stage_cache_key(config, "test", "rev", running_executable());
}

void expect_same(const study::CheckResult& a, const study::CheckResult& b) {
  EXPECT_EQ(a.threshold_m, b.threshold_m);
  EXPECT_EQ(a.threshold_source, b.threshold_source);
  EXPECT_EQ(a.pooled_rmse_m, b.pooled_rmse_m);
  EXPECT_EQ(a.statistic_m, b.statistic_m);
  EXPECT_EQ(a.n_pass, b.n_pass);
  EXPECT_EQ(a.reason_counts, b.reason_counts);
  ASSERT_EQ(a.gaits.size(), b.gaits.size());
  for (std::size_t s = 0; s < a.gaits.size(); ++s) {
    EXPECT_EQ(a.gaits[s].id, b.gaits[s].id);
    EXPECT_EQ(a.gaits[s].stance_time_s, b.gaits[s].stance_time_s);
    EXPECT_EQ(a.gaits[s].rmse_m, b.gaits[s].rmse_m) << "gait " << a.gaits[s].id;
    EXPECT_EQ(a.gaits[s].reason, b.gaits[s].reason);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(a.gaits[s].usage[j].peak_motor_speed_rad_s, b.gaits[s].usage[j].peak_motor_speed_rad_s);
  }
}

TEST_F(StageCacheTest, ACachedCheckIsTheUncachedOneBitForBit) {
  const study::StudyConfig config = small_study();
  const sim::ActuatorSet actuators = slow_actuators(config);
  const study::CheckResult plain = study::run_check(config, actuators);
  ASSERT_GE(plain.gaits.size(), 4u);
  ASSERT_GT(plain.reason_counts.size(), 0u) << "the limit must act, or the comparison is weak";
  write_check(plain, actuators, std::nullopt, dir_ / "plain");

  for (int pass = 0; pass < 2; ++pass) {
    StageCache cache(dir_ / "cache", key_of(config));
    ASSERT_TRUE(cache.usable()) << cache.warning();
    study::CheckOptions options;
    options.store = &cache;
    const study::CheckResult cached = study::run_check(config, actuators, options);
    // Chunks: the design (1), stages 2–3 of 24 samples (1), the threshold's trials (1).
    EXPECT_EQ(cache.found(), pass == 0 ? 0 : 3) << "pass " << pass;
    EXPECT_EQ(cache.stored(), pass == 0 ? 3 : 0) << "pass " << pass;
    expect_same(plain, cached);
    const fs::path out = dir_ / ("cached" + std::to_string(pass));
    write_check(cached, actuators, std::nullopt, out);
    for (const char* file : {"check.json", "check.csv"})
      EXPECT_EQ(test::read_file(out / file), test::read_file(dir_ / "plain" / file)) << file << ", pass " << pass;
  }

  // Another actuator reuses the same chunks (they do not depend on it) and is still its own result.
  sim::ActuatorSet fast = sim::paper_actuators({hz_to_rad_s(60.0), 1.0, 100.0, 5.0}, {hz_to_rad_s(60.0), 1.0, 100.0, 5.0},
                                               config.sea_initial);
  StageCache cache(dir_ / "cache", key_of(config));
  study::CheckOptions options;
  options.store = &cache;
  expect_same(study::run_check(config, fast), study::run_check(config, fast, options));
  EXPECT_EQ(cache.found(), 3);
}

TEST_F(StageCacheTest, TheKeyFollowsTheConfigAndTheBuildNotTheOutputDirectory) {
  const study::StudyConfig config = small_study();
  const std::string key = key_of(config);
  ASSERT_FALSE(key.empty()) << "the test binary is an executable: it can be identified";
  study::StudyConfig elsewhere = config;
  elsewhere.output_dir = "somewhere/else";
  EXPECT_EQ(key_of(elsewhere), key);
  study::StudyConfig reseeded = config;
  reseeded.sampling.seed += 1;
  EXPECT_NE(key_of(reseeded), key);
  study::StudyConfig stricter = config;
  stricter.rounds.front().criterion.value = 0.95;  // the threshold's chunk depends on it
  EXPECT_NE(key_of(stricter), key);
  EXPECT_NE(stage_cache_key(config, "test", "other", running_executable()), key);
  // Another binary (a stand-in file), or none that can be found.
  std::ofstream(dir_ / "other binary") << "another build";
  const std::string other_build = stage_cache_key(config, "test", "rev", dir_ / "other binary");
  EXPECT_FALSE(other_build.empty());
  EXPECT_NE(other_build, key);
  EXPECT_EQ(stage_cache_key(config, "test", "rev", dir_ / "no such binary"), "");
  EXPECT_EQ(stage_cache_key(config, "test", "rev", {}), "");

  // Another config's check finds nothing of this one's.
  {
    StageCache cache(dir_, key);
    study::CheckOptions options;
    options.store = &cache;
    study::run_check(config, slow_actuators(config), options);
  }
  StageCache other(dir_, key_of(reseeded));
  study::CheckOptions options;
  options.store = &other;
  expect_same(study::run_check(reseeded, slow_actuators(reseeded)),
              study::run_check(reseeded, slow_actuators(reseeded), options));
  EXPECT_EQ(other.found(), 0);
}

TEST_F(StageCacheTest, ADamagedFileIsStartedAfreshAndABadDirectoryOnlySwitchesTheCacheOff) {
  const study::StudyConfig config = small_study();
  const sim::ActuatorSet actuators = slow_actuators(config);
  const study::CheckResult plain = study::run_check(config, actuators);
  const fs::path file = StageCache(dir_, key_of(config)).path();
  fs::remove(file);
  std::ofstream(file) << "not an SQLite file, and long enough to look like a header of one .................";
  {
    StageCache cache(dir_, key_of(config));
    ASSERT_TRUE(cache.usable()) << cache.warning();
    study::CheckOptions options;
    options.store = &cache;
    expect_same(plain, study::run_check(config, actuators, options));
    EXPECT_EQ(cache.found(), 0);
    EXPECT_EQ(cache.stored(), 3);
  }
  // A directory that cannot be made (a file is in its way): no cache, a warning, no exception.
  std::ofstream(dir_ / "in_the_way") << "x";
  const StageCache off(dir_ / "in_the_way" / "cache", key_of(config));
  EXPECT_FALSE(off.usable());
  EXPECT_NE(off.warning().find("cannot create"), std::string::npos) << off.warning();
}

// Caches opened together on one empty file (as checks started together) share it: none removes the file the
// others have open, so every chunk each of them stores is in the file afterwards, and none warns.
TEST_F(StageCacheTest, CachesOpenedTogetherShareOneFile) {
  constexpr int kRounds = 20;
  constexpr int kCaches = 8;
  for (int round = 0; round < kRounds; ++round) {
    const fs::path dir = dir_ / ("round" + std::to_string(round));
    std::vector<std::string> warnings(kCaches);
    {
      std::vector<std::thread> threads;
      for (int k = 0; k < kCaches; ++k)
        threads.emplace_back([&, k] {
          StageCache cache(dir, "a key");
          cache.put("stage", k, k + 1, {static_cast<double>(k)});
          warnings[k] = cache.warning();
        });
      for (std::thread& t : threads) t.join();
    }
    for (int k = 0; k < kCaches; ++k) EXPECT_EQ(warnings[k], "") << "round " << round << ", cache " << k;
    StageCache cache(dir, "a key");
    for (int k = 0; k < kCaches; ++k) {
      const std::optional<std::vector<double>> chunk = cache.find("stage", k, k + 1);
      ASSERT_TRUE(chunk.has_value()) << "round " << round << ": cache " << k << "'s chunk is lost";
      EXPECT_EQ(*chunk, std::vector<double>{static_cast<double>(k)});
    }
  }
}

// A file another process holds locked (here an sqlite3 connection's exclusive transaction) is busy, not
// damaged: the cache is switched off with a warning and the file is left as it is (same inode, same bytes).
TEST_F(StageCacheTest, ALockedFileSwitchesTheCacheOffAndIsLeftAlone) {
  fs::path file;
  {
    StageCache cache(dir_, "a key");
    cache.put("stage", 0, 1, {1.5});
    file = cache.path();
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  struct stat before {};
  ASSERT_EQ(stat(file.c_str(), &before), 0);
  const std::string bytes = test::read_file(file);
  {
    const StageCache locked(dir_, "a key");
    EXPECT_FALSE(locked.usable());
    EXPECT_NE(locked.warning().find("the stage cache is off"), std::string::npos) << locked.warning();
    EXPECT_NE(locked.warning().find("locked"), std::string::npos) << locked.warning();
  }
  struct stat after {};
  ASSERT_EQ(stat(file.c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, before.st_ino) << "the locked file was replaced";
  EXPECT_EQ(test::read_file(file), bytes);
  sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  StageCache cache(dir_, "a key");
  ASSERT_TRUE(cache.usable()) << cache.warning();
  EXPECT_EQ(cache.find("stage", 0, 1), std::vector<double>{1.5}) << "the chunk stored before the lock is kept";
}

TEST_F(StageCacheTest, OnlyTheMostRecentlyUsedFilesAreKept) {
  const auto now = fs::file_time_type::clock::now();
  for (int k = 0; k < 12; ++k) {
    const fs::path old = dir_ / ("check-old" + std::to_string(k) + ".sqlite");
    std::ofstream(old) << "x";
    fs::last_write_time(old, now - std::chrono::hours(24 * (k + 1)));
  }
  std::ofstream(dir_ / "unrelated.txt") << "kept: not a cache file";
  const StageCache cache(dir_, "a key");
  ASSERT_TRUE(cache.usable()) << cache.warning();
  int cache_files = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir_))
    if (e.path().filename().string().rfind("check-", 0) == 0 && e.path().extension() == ".sqlite") ++cache_files;
  EXPECT_EQ(cache_files, StageCache::kKeptFiles);
  EXPECT_TRUE(fs::exists(cache.path()));
  EXPECT_TRUE(fs::exists(dir_ / "check-old0.sqlite"));   // the newest of the old ones
  EXPECT_FALSE(fs::exists(dir_ / "check-old11.sqlite"));  // the oldest
  EXPECT_TRUE(fs::exists(dir_ / "unrelated.txt"));
}

// A file another check has open is not evicted, however old (docs/check.md: concurrent checks share the cache).
TEST_F(StageCacheTest, EvictionLeavesAFileInUseAlone) {
  StageCache busy(dir_, "another check's key");
  ASSERT_TRUE(busy.usable()) << busy.warning();
  busy.put("stage", 0, 1, {2.5});
  const auto now = fs::file_time_type::clock::now();
  fs::last_write_time(busy.path(), now - std::chrono::hours(24 * 100));  // the oldest of all
  for (int k = 0; k < 12; ++k) {
    const fs::path old = dir_ / ("check-old" + std::to_string(k) + ".sqlite");
    std::ofstream(old) << "x";
    fs::last_write_time(old, now - std::chrono::hours(24 * (k + 1)));
  }
  const StageCache cache(dir_, "a key");
  ASSERT_TRUE(cache.usable()) << cache.warning();
  EXPECT_TRUE(fs::exists(busy.path())) << "a file in use was evicted";
  EXPECT_EQ(busy.find("stage", 0, 1), std::vector<double>{2.5});
  EXPECT_TRUE(busy.warning().empty()) << busy.warning();
  EXPECT_FALSE(fs::exists(dir_ / "check-old11.sqlite"));  // the oldest not in use still goes, with its lock file
  EXPECT_FALSE(fs::exists(dir_ / "check-old11.sqlite.lock"));
  EXPECT_TRUE(fs::exists(dir_ / "check-old0.sqlite"));
}

// Under ctest each test has its own cache directory (tests/support/cache_dir_per_test.cpp), named by the test,
// so tests that ctest -j runs side by side never share one.
TEST(CacheDirPerTest, EachTestHasItsOwnCacheDirectory) {
  const char* dir = std::getenv("SEAREQ_CACHE_DIR");
  if (dir == nullptr) GTEST_SKIP() << "not run by ctest: SEAREQ_CACHE_DIR is unset";
  EXPECT_EQ(fs::path(dir).filename(), "CacheDirPerTest.EachTestHasItsOwnCacheDirectory");
  EXPECT_EQ(fs::path(dir).parent_path().filename(), "seareq_io_tests");
}

}  // namespace
}  // namespace seareq::io
