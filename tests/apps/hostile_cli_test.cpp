// Hostile input to the commands that came after `seareq run`'s transaction (issue 12): `check` (its actuator
// file, --study, -o, signals), `converge` (its flags, -o) and `report`, fed devices, FIFOs, directories, hostile
// JSON and directories that are not theirs. Each case: exit status 2 with one line naming what is wrong, before
// any work, nothing written; or a result with numbers only. Runs the built binary.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/run_binary.hpp"
#include "support/sanitized.hpp"

namespace {

namespace fs = std::filesystem;
using seareq::test::lines_of;
using seareq::test::read_file;
using seareq::test::RunResult;

class Hostile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = seareq::test::fresh_test_directory("seareq_hostile_");
    actuator_ = write("fast.toml",
                      "[all]\nmodel = \"parametric\"\nomega_n_hz = 60\nxi = 1.0\nks_nm_per_rad = 100\nrho_per_s = 5\n");
    study_ = write("small.toml", "[sampling]\nn = 12\n[sea]\nrmse_points = 20\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path fifo(const std::string& name) const {
    const fs::path p = dir_ / name;
    EXPECT_EQ(mkfifo(p.c_str(), 0644), 0);
    return p;
  }
  // `seareq args` with a private stage cache, under `timeout 30` (status 124: it hung).
  RunResult seareq(const std::string& args, const std::string& prefix = "") const {
    return seareq::test::run_seareq("--version >/dev/null; " + prefix + " SEAREQ_CACHE_DIR='" +
                                    (dir_ / "cache").string() + "' timeout 30 '" + SEAREQ_BINARY + "' " + args);
  }
  std::string check_args(const fs::path& actuator, const fs::path& out, const std::string& more = "") const {
    return "check '" + actuator.string() + "' '" + study_.string() + "' -o '" + out.string() + "' " + more;
  }
  static std::map<std::string, std::string> snapshot(const fs::path& dir) { return seareq::test::files_of(dir); }
  // Bad input: status 2, one line on stderr containing `text`, nothing on stdout.
  static void expect_refused(const RunResult& r, const std::string& text) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  fs::path dir_, actuator_, study_;
};

// /dev/zero never ends and opening a FIFO waits for a writer: both hung `check` and `report` (timeout). They are
// refused before they are opened, as a directory is.
TEST_F(Hostile, DevicesFifosAndDirectoriesAreNotReadAsInput) {
  const fs::path out = dir_ / "out";
  for (const std::string& file : {std::string("/dev/zero"), fifo("actuator.toml").string(), dir_.string()}) {
    SCOPED_TRACE(file);
    expect_refused(seareq(check_args(file, out)), "ACTUATOR: " + file + " is not allowed");
  }
  fs::create_directories(dir_ / "study");
  fifo("study/requirements.json");
  expect_refused(seareq(check_args(actuator_, out, "--study '" + (dir_ / "study").string() + "'")),
                 "not a regular file");
  EXPECT_FALSE(fs::exists(out));

  // report: a results directory whose samples.csv, then requirements.json, is a FIFO or /dev/zero.
  const fs::path results = dir_ / "results";
  ASSERT_EQ(seareq("run '" + study_.string() + "' -o '" + results.string() + "' --quiet").status, 0);
  for (const char* name : {"samples.csv", "requirements.json"}) {
    SCOPED_TRACE(name);
    const std::string kept = read_file(results / name);
    fs::remove(results / name);
    ASSERT_EQ(mkfifo((results / name).c_str(), 0644), 0);
    expect_refused(seareq("report '" + results.string() + "'"), name + std::string(": cannot read"));
    fs::remove(results / name);
    fs::create_symlink("/dev/zero", results / name);
    expect_refused(seareq("report '" + results.string() + "'"), "not a regular file");
    fs::remove(results / name);
    std::ofstream(results / name) << kept;
  }
  EXPECT_EQ(seareq("report '" + results.string() + "'").status, 0);
  expect_refused(seareq("report '" + results.string() + "' --actuator /dev/zero"), "--actuator: /dev/zero is not allowed");
}

// --study's requirements.json is input: a string, negative, enormous or missing threshold, a bound that is no
// number, a statistic of another name were exit 70 (nlohmann's type_error), a threshold of "inf mm", or taken.
TEST_F(Hostile, AHostileStudyRequirementsFileIsBadInput) {
  const fs::path study = dir_ / "study", out = dir_ / "out";
  fs::create_directories(study);
  const auto round = [](const std::string& criterion) {
    return "{\"rounds\":[{\"ran\":true,\"name\":\"I\",\"criterion\":{" + criterion + "}}]";
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {round("\"threshold_m\":\"x\"") + "}", "threshold_m is \"x\""},
      {round("\"threshold_m\":-0.001") + "}", "threshold_m is -0.001"},
      {round("\"threshold_m\":1e308") + "}", "not a number in (0, 1] m"},
      {round("\"threshold_m\":null") + "}", "threshold_m is null"},
      {round("\"threshold_m\":0.001,\"statistic\":7") + "}", "'statistic' of the last round is not a string"},
      {round("\"threshold_m\":0.001,\"statistic\":\"median\"") + "}", "'median' is not pooled, p95 or max"},
      {round("\"threshold_m\":0.001") + ",\"requirements\":{\"omega_n_hz\":{\"min\":\"a\"}}}",
       "requirements.omega_n_hz.min is \"a\""},
      {round("\"threshold_m\":0.001") + ",\"requirements\":{\"ks\":{\"max\":0}}}", "requirements.ks.max is 0"},
      {round("\"threshold_m\":0.001") + ",\"requirements\":[1,2]}", "'requirements' is not an object"},
      {"{\"rounds\":[{\"ran\":true,\"name\":7,\"criterion\":{\"threshold_m\":0.001}}]}", "'name' of the last round"},
      {"[1]", "a study with a round that ran"},
      {"{\"rounds\":[{\"ran\":true,\"name\":\"I\",\"criter", "a readable requirements.json"},
  };
  for (const auto& [text, message] : cases) {
    SCOPED_TRACE(text);
    std::ofstream(study / "requirements.json") << text;
    const RunResult r = seareq(check_args(actuator_, out, "--study '" + study.string() + "'"));
    expect_refused(r, message);
    EXPECT_EQ(r.err.rfind("seareq: --study: ", 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

// An actuator of Ks = 0 against a maximum on Ks meets it with an infinite margin, which check.json wrote as null.
TEST_F(Hostile, AZeroStiffnessUnderAMaximumHasNoNullMargin) {
  const fs::path study = dir_ / "study", out = dir_ / "out";
  fs::create_directories(study);
  std::ofstream(study / "requirements.json")
      << "{\"rounds\":[{\"ran\":true,\"name\":\"I\",\"criterion\":{\"threshold_m\":0.001}}],"
         "\"requirements\":{\"ks\":{\"max\":100},\"omega_n_hz\":{\"min\":40}}}";
  const fs::path soft = write("soft.toml", "[all]\nmodel = \"parametric\"\nomega_n_hz = 60\nxi = 1.0\n"
                                           "ks_nm_per_rad = 0\nrho_per_s = 5\n");
  const RunResult r = seareq(check_args(soft, out, "--study '" + study.string() + "'"));
  ASSERT_TRUE(r.status == 0 || r.status == 1) << r.err;
  const std::string text = read_file(out / "check.json");
  EXPECT_EQ(text.find("null"), std::string::npos);
  const auto margins = nlohmann::json::parse(text).at("margins").at("knee");
  EXPECT_TRUE(margins.at("ks").at("meets").get<bool>());
  EXPECT_FALSE(margins.at("ks").contains("margin"));
  EXPECT_DOUBLE_EQ(margins.at("omega_n_hz").at("margin").get<double>(), 1.5);
  EXPECT_EQ(read_file(out / "check.html").find("data-margin=\"inf\""), std::string::npos);
}

// check -o: a file was exit 3 after the whole check ("filesystem error"); a directory of a user's files got
// check.* mixed in; a run's results directory would lose its files. All refused before any work.
TEST_F(Hostile, CheckRefusesAnOutputDirectoryThatIsNotItsOwnBeforeAnyWork) {
  write("a-file", "x");
  expect_refused(seareq(check_args(actuator_, dir_ / "a-file")), "it exists and is not a directory");
  fs::create_directories(dir_ / "mine");
  write("mine/notes.txt", "my notes");
  expect_refused(seareq(check_args(actuator_, dir_ / "mine")), "seareq does not touch other programs' files");
  EXPECT_EQ(snapshot(dir_ / "mine").size(), 1u);
  const fs::path results = dir_ / "results";
  ASSERT_EQ(seareq("run '" + study_.string() + "' -o '" + results.string() + "' --quiet").status, 0);
  const auto before = snapshot(results);
  expect_refused(seareq(check_args(actuator_, results)), "another seareq command's results");
  expect_refused(seareq(check_args(actuator_, results, "--study '" + results.string() + "'")),
                 "another seareq command's results");
  EXPECT_EQ(snapshot(results), before);
  // Its own directory, twice: the second check replaces the first's files; a check's directory from before the
  // marker (check.* alone) is taken as its own.
  const fs::path out = dir_ / "out";
  ASSERT_EQ(seareq(check_args(actuator_, out)).status, 0);
  EXPECT_TRUE(fs::exists(out / ".seareq-results"));
  fs::remove(out / ".seareq-results");
  ASSERT_EQ(seareq(check_args(actuator_, out)).status, 0);
  EXPECT_EQ(snapshot(out).size(), 4u);
}

// A check killed between its files (fault injection: SIGKILL after the first, the second file) left check.json of
// one check beside check.html of another; the directory is now a transaction.
TEST_F(Hostile, ACheckKilledDuringItsWritesLeavesTheDirectoryAsItWas) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(seareq(check_args(actuator_, out)).status, 0);
  const auto before = snapshot(out);
  const fs::path slow = write("slow.toml", "[all]\nmodel = \"parametric\"\nomega_n_hz = 20\nxi = 0.5\n"
                                           "ks_nm_per_rad = 100\nrho_per_s = 5\n");
  for (int after_files : {1, 2}) {
    SCOPED_TRACE(after_files);
    const RunResult killed = seareq(check_args(slow, out), "SEAREQ_FAULT_AFTER_FILES=" + std::to_string(after_files));
    EXPECT_EQ(killed.status, 137) << killed.err;
    EXPECT_EQ(snapshot(out), before) << "the directory changed";
  }
  // A full disk (RLIMIT_FSIZE of 8 kB: check.html does not fit; write() fails with EFBIG): an environment error
  // naming the file, the directory as it was (check.csv and check.json were written by unchecked ofstreams).
  const RunResult full = seareq(check_args(slow, out, "--no-cache"), "ulimit -f 8;");  // the cache would warn
  EXPECT_EQ(full.status, 3) << full.err;
  ASSERT_EQ(lines_of(full.err).size(), 1u) << full.err;
  EXPECT_EQ(full.err.rfind("seareq: cannot write ", 0), 0u) << full.err;
  EXPECT_EQ(snapshot(out), before);
  ASSERT_EQ(seareq(check_args(slow, out)).status, 1);
  EXPECT_NE(snapshot(out), before);
}

// SIGINT and SIGTERM during a check (3000 gaits without the cache, one thread: seconds) and during a converge: exit 130 / 143 within about a second, the output directory as it was. check took the default action
// (its files were written one by one), converge ran on.
TEST_F(Hostile, SignalsStopCheckAndConvergePromptlyAndLeaveTheDirectoryAsItWas) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(seareq(check_args(actuator_, out)).status, 0);
  ASSERT_EQ(seareq("converge '" + study_.string() + "' --n 2,3 --replicates 2 -o '" + (dir_ / "conv").string() + "'")
                .status,
            0);
  const auto check_before = snapshot(out), converge_before = snapshot(dir_ / "conv");
  const std::vector<std::vector<std::string>> commands = {
      {"check", actuator_.string(), write("big.toml", "[sampling]\nn = 3000\n").string(), "-o", out.string(),
       "--no-cache", "--threads", "1"},
      {"converge", "--n", "300,400", "--replicates", "3", "--threads", "1", "-o", (dir_ / "conv").string()}};
  for (const auto& command : commands) {
    for (int signal : {SIGTERM, SIGINT}) {
      SCOPED_TRACE(command[0] + " " + std::to_string(signal));
      const pid_t pid = seareq::test::spawn_seareq(command, {{"SEAREQ_CACHE_DIR", (dir_ / "cache").string()}});
      ASSERT_GT(pid, 0);
      std::this_thread::sleep_for(std::chrono::milliseconds(700));
      const seareq::test::Stopped stopped = seareq::test::stop_with(pid, signal);
      ASSERT_TRUE(stopped.exited()) << "killed by the signal instead of stopping";
      EXPECT_EQ(stopped.exit_status(), 128 + signal);
      EXPECT_LT(stopped.waited_s, 1.5) << "it took " << stopped.waited_s << " s to stop";
    }
  }
  EXPECT_EQ(snapshot(out), check_before);
  EXPECT_EQ(snapshot(dir_ / "conv"), converge_before);
}

// check's own lock: a second check into the -o of one still running is refused at once (exit 3, one line saying
// that another seareq command is writing it), and the first completes with its own files. Without the lock both
// ran and the second's files replaced the first's.
TEST_F(Hostile, ASecondCheckIntoTheSameDirectoryIsRefusedAndTheFirstCompletes) {
  const fs::path out = dir_ / "out";
  const fs::path slow = write("slow.toml", "[all]\nmodel = \"parametric\"\nomega_n_hz = 20\nxi = 0.5\n"
                                           "ks_nm_per_rad = 100\nrho_per_s = 5\n");
  // Seconds of work on one thread without the cache (the sanitized binary is ~20 times slower: fewer gaits).
  const fs::path big =
      write("big.toml", "[sampling]\nn = " + std::to_string(seareq::test::case_count(3000, 400)) + "\n");
  const pid_t first = seareq::test::spawn_seareq(
      {"check", slow.string(), big.string(), "-o", out.string(), "--no-cache", "--threads", "1"});
  ASSERT_GT(first, 0);
  // The lock is taken before the staging directory is made: once that exists, the first check holds DIR.
  const auto staging_exists = [&] {
    for (const auto& e : fs::directory_iterator(dir_))
      if (e.path().filename().string().starts_with(".out.seareq-staging-")) return true;
    return false;
  };
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!staging_exists() && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(staging_exists()) << "the first check never started writing";

  const auto start = std::chrono::steady_clock::now();
  const RunResult second = seareq(check_args(actuator_, out));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0) << "it waited";
  EXPECT_EQ(second.status, 3) << second.err;
  ASSERT_EQ(lines_of(second.err).size(), 1u) << second.err;
  EXPECT_EQ(second.err.rfind("seareq: " + out.string() + ": another seareq command", 0), 0u) << second.err;
  EXPECT_TRUE(second.out.empty()) << second.out;

  int status = 0;
  ASSERT_EQ(waitpid(first, &status, 0), first);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1) << "the slow actuator fails the study: a result";
  const auto json = nlohmann::json::parse(read_file(out / "check.json"));
  EXPECT_EQ(json.at("pass"), false);
  EXPECT_GT(json.at("gaits").at("checked").get<int>(), 12) << "the files are not the first check's (its big study)";
  for (const char* name : {"check.json", "check.csv", "check.html"}) EXPECT_TRUE(fs::exists(out / name)) << name;
}

// A stage-cache file (SEAREQ_CACHE_DIR) that is garbage, cut short, or whose pages after the first are
// overwritten: the check computes stages 1-3 afresh, warns in one line naming the file, and writes the bytes of
// an uncached check; the file is started afresh, so the next check takes its chunks from it without a warning.
// A file whose b-tree roots SQLite still reads went unnoticed until a chunk's read failed, and then only switched
// the cache off, in this check and every later one.
TEST_F(Hostile, ADamagedStageCacheFileIsRecomputedWithAWarning) {
  const fs::path slow = write("slow.toml", "[all]\nmodel = \"parametric\"\nomega_n_hz = 20\nxi = 0.5\n"
                                           "ks_nm_per_rad = 100\nrho_per_s = 5\n");
  const RunResult plain = seareq(check_args(slow, dir_ / "plain", "--no-cache"));
  ASSERT_TRUE(plain.status == 0 || plain.status == 1) << plain.err;
  ASSERT_EQ(seareq(check_args(slow, dir_ / "filled")).status, plain.status);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir_ / "cache"))
    if (e.path().extension() == ".sqlite") files.push_back(e.path());
  ASSERT_EQ(files.size(), 1u);
  const fs::path file = files.front();
  const std::string whole = read_file(file);
  // 4096-byte pages: 1 the schema, 2-5 the roots of meta, chunks and their keys (the order the tables are made
  // in), then the overflow pages of the stage 2-3 chunk (12 samples: 11.5 kB).
  constexpr std::size_t kPage = 4096, kRoots = 5;
  ASSERT_GT(whole.size(), (kRoots + 1) * kPage) << "no overflow page to damage: the last case tests nothing";
  const std::vector<std::pair<std::string, std::string>> damages = {
      {"garbage", std::string(whole.size(), 'x')},
      {"cut in half", whole.substr(0, whole.size() / 2)},
      {"cut after its first pages", whole.substr(0, 2 * kPage)},
      {"overwritten after its first page", whole.substr(0, kPage) + std::string(whole.size() - kPage, '\x5a')},
      // Opens, and reads its key, as a whole file does: only a chunk's read would fail (quick_check finds it).
      {"overflow pages overwritten", whole.substr(0, kRoots * kPage) + std::string(whole.size() - kRoots * kPage, '\x5a')}};
  for (const auto& [damage, bytes] : damages) {
    SCOPED_TRACE(damage);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
    const fs::path out = dir_ / "damaged";
    fs::remove_all(out);
    const RunResult damaged = seareq(check_args(slow, out));
    EXPECT_EQ(damaged.status, plain.status) << damaged.err;
    ASSERT_EQ(lines_of(damaged.err).size(), 1u) << damaged.err;
    EXPECT_EQ(damaged.err.rfind("seareq: warning: the stage cache file " + file.string() + " was damaged", 0), 0u)
        << damaged.err;
    for (const char* name : {"check.json", "check.csv"})
      EXPECT_EQ(read_file(out / name), read_file(dir_ / "plain" / name)) << name;
    // Started afresh: the next check finds the design, stages 2-3 and the threshold there, and says nothing.
    const RunResult again = seareq(check_args(slow, dir_ / "again", "--timings"));
    EXPECT_EQ(again.status, plain.status);
    EXPECT_TRUE(again.err.empty()) << again.err;
    EXPECT_NE(again.out.find("stage cache: 3 chunks found, 0 stored"), std::string::npos) << again.out;
    fs::remove_all(dir_ / "again");
  }
}

// converge's flags bound its work and are checked before any (--replicates 1e9 ran on; --n 2,30000 failed after
// the first N; --tolerance inf was taken); -o is its own directory, never a run's (its default was output.dir:
// it wrote into the run's results).
TEST_F(Hostile, ConvergeBoundsItsWorkAndItsDirectoryBeforeAnyWork) {
  const std::string base = "converge '" + study_.string() + "' ";
  const fs::path out = dir_ / "conv";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--n 2 --replicates 1000000000", "--replicates: 1000000000 is not allowed; expected 2 to 100"},
      {"--n 2 --replicates 1", "--replicates: 1 is not allowed"},
      {"--n 2,30000", "--n: 30000 is not allowed; expected sample counts in [2, 22360]"},
      {"--n 2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22", "--n: 21 counts is not allowed"},
      {"--n 2 --tolerance inf", "--tolerance: inf is not allowed; expected a finite relative spread > 0"},
      {"--n 2 --tolerance 0", "--tolerance: 0 is not allowed"},
  };
  for (const auto& [flags, message] : cases) {
    SCOPED_TRACE(flags);
    const auto start = std::chrono::steady_clock::now();
    expect_refused(seareq(base + flags + " -o '" + out.string() + "'"), message);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
    EXPECT_FALSE(fs::exists(out));
  }
  write("a-file", "x");
  expect_refused(seareq(base + "--n 2 -o '" + (dir_ / "a-file").string() + "'"), "it exists and is not a directory");
  const fs::path results = dir_ / "results";
  ASSERT_EQ(seareq("run '" + study_.string() + "' -o '" + results.string() + "' --quiet").status, 0);
  const auto before = snapshot(results);
  expect_refused(seareq(base + "--n 2 --replicates 2 -o '" + results.string() + "'"),
                 "another seareq command's results");
  // The default directory: output.dir with -converge appended, beside the run's.
  const fs::path config = write("beside.toml", read_file(study_) + "[output]\ndir = \"" + results.string() + "/\"\n");
  const RunResult r = seareq("converge '" + config.string() + "' --n 2,3 --replicates 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("results: " + results.string() + "-converge\n"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(results.string() + "-converge/converge.json"));
  EXPECT_EQ(snapshot(results), before);
}

// With 2 and 3 gaits no design finds a bound, or one does: the statistics that do not exist were printed as
// "nan" and written as null.
TEST_F(Hostile, ConvergeWritesNoNonNumberForAStatisticThatDoesNotExist) {
  const fs::path out = dir_ / "conv";
  const RunResult r = seareq("converge '" + study_.string() + "' --n 2,3 --replicates 2 -o '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("inf"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(read_file(out / "converge.json"));
  bool some_undefined = false;
  for (const auto& row : j.at("rows")) {
    for (const auto& [param, b] : row.at("bounds").items()) {
      SCOPED_TRACE(param);
      for (const char* key : {"mean", "sd", "spread95_rel", "mean_ci95_half_width"}) {
        if (!b.contains(key)) {
          some_undefined = true;
          continue;
        }
        EXPECT_TRUE(b.at(key).is_number()) << key << ": " << b.at(key);
      }
      EXPECT_EQ(b.contains("sd"), b.at("found").get<int>() >= 2);
      EXPECT_EQ(b.contains("mean"), b.at("found").get<int>() >= 1);
      // Per design: found, and its value only when found (was: null in place of the value).
      int found = 0;
      ASSERT_EQ(b.at("per_design").size(), 2u);
      for (const auto& d : b.at("per_design")) {
        EXPECT_EQ(d.at("found").get<bool>(), d.contains("value")) << d;
        if (d.contains("value")) {
          EXPECT_TRUE(d.at("value").is_number()) << d;
        }
        found += d.at("found").get<bool>() ? 1 : 0;
      }
      EXPECT_EQ(found, b.at("found").get<int>());
    }
  }
  EXPECT_TRUE(some_undefined) << "the case this test is about did not occur";
  EXPECT_EQ(j.at("settled").get<bool>(), j.contains("chosen_n"));
  EXPECT_EQ(read_file(out / "converge.json").find("null"), std::string::npos) << "a null in converge.json";
}

// A chained round whose range comes out reversed (round II from round I's ωn bound, about 47 Hz, up to 12 Hz)
// silently found nothing (issue 12); it is skipped with its reason, and the study's status says so (exit 4).
TEST_F(Hostile, AChainedRoundWhoseRangeComesOutReversedIsSkippedWithItsReason) {
  const std::string axes = "y = { param = \"xi\", min = 0.3, max = 1.0, points = 2 }\nfixed = { ks = 100.0, rho = 5.0 }\n";
  const fs::path config = write(
      "reversed.toml", "[sampling]\nn = 24\n[sea]\nrmse_points = 20\n[[rounds]]\nname = \"I\"\n"
                       "x = { param = \"omega_n_hz\", min = 10.0, max = 60.0, points = 3 }\n" + axes +
                       "[[rounds]]\nname = \"II\"\nx = { param = \"omega_n_hz\", min = \"I\", max = 12.0, points = 2 }\n" +
                       axes);
  const fs::path out = dir_ / "out";
  const RunResult r = seareq("run '" + config.string() + "' -o '" + out.string() + "' --quiet");
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.out.find("round II skipped: its omega_n_hz range from earlier rounds is empty"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("status: no_admissible_point"), std::string::npos) << r.out;
  const std::string text = read_file(out / "requirements.json");
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j.at("status"), "no_admissible_point");
  bool found = false;
  for (const auto& round : j.at("rounds"))
    if (round.value("name", "") == "II") {
      found = true;
      EXPECT_FALSE(round.value("ran", true));
      EXPECT_EQ(round.value("skipped_because", ""), "its omega_n_hz range from earlier rounds is empty");
    }
  EXPECT_TRUE(found);
}

}  // namespace
