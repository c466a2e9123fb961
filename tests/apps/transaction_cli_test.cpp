// `seareq run` as a transaction (issue 12): a results directory holds one run's complete files or is as it was —
// across stale files of an earlier run, a crash in the middle of the writes (fault injection), a full disk
// (RLIMIT_FSIZE), a second run holding the lock, signals, and a study that finds nothing. Runs the built binary.
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "apps/run_binary.hpp"

namespace {

namespace fs = std::filesystem;
using seareq::test::lines_of;
using seareq::test::read_file;
using seareq::test::run_seareq;

class RunTransaction : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = seareq::test::fresh_test_directory("seareq_transaction_");
    out_ = dir_ / "out";
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  // A tiny study (seconds would be too slow): n samples, one or two 2 × 2 rounds.
  fs::path config(const std::string& name, int seed, bool two_rounds, int n = 12) const {
    std::string text = "[sampling]\nn = " + std::to_string(n) + "\nseed = " + std::to_string(seed) +
                       "\n[sea]\nrmse_points = 20\n"
                       "[[rounds]]\nname = \"I\"\nx = { param = \"omega_n_hz\", min = 10.0, max = 60.0, points = 2 }\n"
                       "y = { param = \"xi\", min = 0.3, max = 1.0, points = 2 }\nfixed = { ks = 100.0, rho = 5.0 }\n";
    if (two_rounds)
      text += "[[rounds]]\nname = \"II\"\nx = { param = \"ks\", min = 10.0, max = 500.0, points = 2 }\n"
              "y = { param = \"rho\", min = 1.0, max = 10.0, points = 2 }\nfixed = { omega_n_hz = \"I\", xi = \"I\" }\n"
              "criterion = { kind = \"rmse_of_round\", round = \"I\" }\n";
    return write(name, text);
  }
  seareq::test::RunResult run(const fs::path& config_file, const std::string& prefix = "") const {
    return run_seareq_with(prefix, "run '" + config_file.string() + "' -o '" + out_.string() + "' --quiet");
  }
  static seareq::test::RunResult run_seareq_with(const std::string& prefix, const std::string& args) {
    if (prefix.empty()) return run_seareq(args);
    // The prefix (environment, ulimit) goes before the binary: run_seareq quotes the binary first.
    return run_seareq("--version >/dev/null; " + prefix + " '" + SEAREQ_BINARY + "' " + args);
  }
  static std::map<std::string, std::string> snapshot(const fs::path& dir) { return seareq::test::files_of(dir); }
  // Entries of the test directory left by seareq beside out/ (staging or set-aside directories).
  std::vector<std::string> leftovers() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) {
      const std::string name = e.path().filename().string();
      if (name.find(".seareq-staging-") != std::string::npos || name.find(".seareq-old-") != std::string::npos)
        names.push_back(name);
    }
    return names;
  }
  fs::path dir_, out_;
};

TEST_F(RunTransaction, ARunLeavesExactlyItsOwnFilesAndKeepsTheUsersOthers) {
  ASSERT_EQ(run(config("two.toml", 3, true)).status, 0);
  EXPECT_TRUE(fs::exists(out_ / "round-II.csv"));
  EXPECT_TRUE(fs::exists(out_ / ".seareq-results"));
  std::ofstream(out_ / "notes.txt") << "mine\n";
  const auto second = run(config("one.toml", 3, false));
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_FALSE(fs::exists(out_ / "round-II.csv")) << "a stale file of the earlier run survived";
  EXPECT_EQ(read_file(out_ / "notes.txt"), "mine\n") << "a file seareq did not write was lost";
  const auto marked = lines_of(read_file(out_ / ".seareq-results"));
  EXPECT_EQ(std::count(marked.begin(), marked.end(), "notes.txt"), 0);
  EXPECT_EQ(std::count(marked.begin(), marked.end(), "round-I.csv"), 1);
  for (const auto& [name, text] : snapshot(out_)) EXPECT_EQ(name.find(".partial"), std::string::npos) << name;
  EXPECT_TRUE(leftovers().empty());
}

TEST_F(RunTransaction, RefusesBeforeAnyWorkADirectoryThatIsNotSeareqs) {
  fs::create_directories(out_);
  std::ofstream(out_ / "thesis.tex") << "precious\n";
  const auto refused = run(config("one.toml", 3, false));
  EXPECT_EQ(refused.status, 2);
  ASSERT_EQ(lines_of(refused.err).size(), 1u) << refused.err;
  EXPECT_NE(refused.err.find("-o"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find(".seareq-results"), std::string::npos) << refused.err;
  EXPECT_EQ(snapshot(out_).size(), 1u);

  fs::remove_all(out_);
  std::ofstream(out_) << "a file\n";  // DIR is a file
  const auto file = run(config("one.toml", 3, false));
  EXPECT_EQ(file.status, 2);
  EXPECT_EQ(lines_of(file.err).size(), 1u) << file.err;
  EXPECT_NE(file.err.find("not a directory"), std::string::npos) << file.err;

  // A parent that cannot be created (root may write anywhere else; /proc refuses everyone).
  const auto proc = run_seareq("run '" + config("one.toml", 3, false).string() + "' -o /proc/seareq/out --quiet");
  EXPECT_EQ(proc.status, 2);
  EXPECT_EQ(lines_of(proc.err).size(), 1u) << proc.err;
  EXPECT_TRUE(proc.out.empty());
}

TEST_F(RunTransaction, ACrashDuringTheWritesLeavesTheDirectoryAsItWas) {
  ASSERT_EQ(run(config("a.toml", 3, true)).status, 0);
  const auto before = snapshot(out_);
  for (int after_files : {1, 3, 6}) {
    SCOPED_TRACE(after_files);
    const auto killed = run(config("b.toml", 4, false), "SEAREQ_FAULT_AFTER_FILES=" + std::to_string(after_files));
    // SIGKILL: the shell reports 128 + 9 (or the binary was the shell's last exec: no normal exit).
    EXPECT_TRUE(killed.status == 137 || killed.status == -1) << killed.status << ": " << killed.err;
    EXPECT_EQ(snapshot(out_), before) << "the directory changed";
  }
  EXPECT_FALSE(leftovers().empty()) << "a killed run leaves its staging directory";
  ASSERT_EQ(run(config("b.toml", 4, false)).status, 0);
  EXPECT_TRUE(leftovers().empty()) << "the next run removes stale staging directories";
  EXPECT_FALSE(fs::exists(out_ / "round-II.csv"));
}

TEST_F(RunTransaction, AFullDiskIsAnEnvironmentErrorAndChangesNothing) {
  ASSERT_EQ(run(config("a.toml", 3, true)).status, 0);
  const auto before = snapshot(out_);
  // RLIMIT_FSIZE of 8 blocks: samples.csv does not fit; write() fails with EFBIG (seareq ignores SIGXFSZ).
  const auto full = run(config("b.toml", 4, false), "ulimit -f 8;");
  EXPECT_EQ(full.status, 3) << full.err;
  ASSERT_EQ(lines_of(full.err).size(), 1u) << full.err;
  EXPECT_EQ(full.err.rfind("seareq: cannot write ", 0), 0u) << full.err;
  EXPECT_EQ(snapshot(out_), before);
  EXPECT_TRUE(leftovers().empty()) << "a failed run removes its staging directory";
}

TEST_F(RunTransaction, ASecondRunOnALockedDirectoryIsRefused) {
  const fs::path lock = dir_ / ".out.seareq-lock";
  const int fd = open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_EX | LOCK_NB), 0);  // as a running seareq holds it
  const auto refused = run(config("a.toml", 3, false));
  close(fd);
  EXPECT_EQ(refused.status, 3);
  ASSERT_EQ(lines_of(refused.err).size(), 1u) << refused.err;
  EXPECT_NE(refused.err.find("another seareq command"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(out_));
  EXPECT_EQ(run(config("a.toml", 3, false)).status, 0);  // released
}

TEST_F(RunTransaction, AStudyThatFindsNothingIsACompleteResultWithItsStatus) {
  // No gravity: no SLIP stance is symmetric, so no sample reaches the SEA stage.
  const fs::path file = write("nothing.toml", read_file(config("c.toml", 3, true)) + "[robot]\ng_m_s2 = 0.0\n");
  const auto nothing = run(file);
  EXPECT_EQ(nothing.status, 4) << nothing.err;
  EXPECT_NE(nothing.out.find("status: no_feasible_sample"), std::string::npos) << nothing.out;
  const std::string text = read_file(out_ / "requirements.json");
  const auto requirements = nlohmann::json::parse(text);
  EXPECT_EQ(requirements.at("status"), "no_feasible_sample");
  EXPECT_EQ(text.find("null"), std::string::npos) << "a number left as null";
  EXPECT_TRUE(fs::exists(out_ / "report.html"));
  EXPECT_TRUE(fs::exists(out_ / "manifest.json"));
  // Reported from the files as well.
  EXPECT_EQ(run_seareq("report '" + out_.string() + "'").status, 0);
}

TEST_F(RunTransaction, SignalsStopTheRunPromptlyAndLeaveTheDirectoryAsItWas) {
  ASSERT_EQ(run(config("a.toml", 3, false)).status, 0);
  const auto before = snapshot(out_);
  // A study of several seconds even on an idle machine (3000 samples, a 20 × 20 round); it is stopped long before.
  std::string big = "[sampling]\nn = 3000\n[[rounds]]\nname = \"I\"\n"
                    "x = { param = \"omega_n_hz\", min = 10.0, max = 60.0, points = 20 }\n"
                    "y = { param = \"xi\", min = 0.3, max = 1.0, points = 20 }\nfixed = { ks = 100.0, rho = 5.0 }\n";
  const fs::path file = write("big.toml", big);
  for (int signal : {SIGTERM, SIGINT}) {
    SCOPED_TRACE(signal);
    const pid_t pid = seareq::test::spawn_seareq({"run", file.string(), "-o", out_.string(), "--quiet"});
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    const seareq::test::Stopped stopped = seareq::test::stop_with(pid, signal);
    ASSERT_TRUE(stopped.exited()) << "killed by the signal instead of stopping";
    EXPECT_EQ(stopped.exit_status(), 128 + signal);
    EXPECT_LT(stopped.waited_s, 1.5) << "the run took " << stopped.waited_s << " s to stop";
    EXPECT_EQ(snapshot(out_), before);
    EXPECT_TRUE(leftovers().empty());
  }
}

}  // namespace
