// `seareq check` end to end: exit status (0 pass, 1 fail, 2 bad input with nothing written), the files and the
// one-line verdict.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/run_binary.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("seareq_check_cli_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

// A small study (24 gaits) so the test stays quick.
const char* kSmallStudy = "[sampling]\nn = 24\n";

TEST(CheckCli, AFastActuatorPassesWithStatusZero) {
  const fs::path dir = scratch("pass");
  const fs::path actuator = write(dir, "fast.toml",
                                  "[all]\nmodel = \"parametric\"\nomega_n_hz = 60\nxi = 1.0\nks_nm_per_rad = 100\n"
                                  "rho_per_s = 5\n");
  const fs::path config = write(dir, "study.toml", kSmallStudy);
  const auto run = seareq::test::run_seareq("check '" + actuator.string() + "' '" + config.string() + "' -o '" +
                                            (dir / "out").string() + "'");
  EXPECT_EQ(run.status, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("PASS: pooled RMSE"), std::string::npos) << run.out;
  const auto json = nlohmann::json::parse(seareq::test::read_file(dir / "out" / "check.json"));
  EXPECT_TRUE(json.at("pass").get<bool>());
  const auto lines = seareq::test::lines_of(seareq::test::read_file(dir / "out" / "check.csv"));
  ASSERT_GE(lines.size(), 2u);
  EXPECT_EQ(lines[0].rfind("id,status,rmse_m,pass,reason,stance_time_s,ankle_peak_motor_torque_nm", 0), 0u) << lines[0];
  EXPECT_EQ(static_cast<int>(lines.size()) - 1, json.at("gaits").at("checked").get<int>());
}

TEST(CheckCli, AFailingActuatorIsAResultWithStatusOne) {
  const fs::path dir = scratch("fail");
  const fs::path actuator = write(dir, "slow.toml",
                                  "[all]\nmodel = \"parametric\"\nomega_n_hz = 10\nxi = 0.3\nks_nm_per_rad = 100\n"
                                  "rho_per_s = 5\npeak_torque_nm = 3\n");
  const fs::path config = write(dir, "study.toml", kSmallStudy);
  const auto run = seareq::test::run_seareq("check '" + actuator.string() + "' '" + config.string() + "' -o '" +
                                            (dir / "out").string() + "'");
  EXPECT_EQ(run.status, 1) << run.out << run.err;
  EXPECT_NE(run.out.find("FAIL: pooled RMSE"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("torque"), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(dir / "out" / "check.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "check.json"));
  const std::string page = seareq::test::read_file(dir / "out" / "check.html");
  EXPECT_NE(page.find("<p id=\"verdict\" class=\"verdict fail\">FAIL: pooled RMSE"), std::string::npos);
  EXPECT_NE(page.find("slow.toml"), std::string::npos);
}

// --help lists check's own exit statuses (a failing actuator is 1, a result), not the other commands' list, whose
// 4 is run's "no requirement" and which has no 1.
TEST(CheckCli, HelpListsChecksOwnExitStatuses) {
  const auto run = seareq::test::run_seareq("check --help");
  EXPECT_EQ(run.status, 0) << run.err;
  const std::size_t at = run.out.find("Exit status:");
  ASSERT_NE(at, std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("Exit status:", at + 1), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("0 the actuator passes; 1 it does not", at), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("without a requirement"), std::string::npos) << run.out;
}

// With --study the terminal states the margin to the requirement: the actuator's ωn against ωn_min at its own Ks
// (round IV's lookup) and every other lookup panel it lies on, the lines check.html lists.
TEST(CheckCli, WithAStudyTheTerminalStatesTheLookupMargins) {
  const fs::path dir = scratch("margins");
  const fs::path config = write(dir, "study.toml", std::string(kSmallStudy) + "[frontier]\nbootstrap_resamples = 0\n");
  const auto study = seareq::test::run_seareq("run --quiet '" + config.string() + "' -o '" + (dir / "study").string() + "'");
  ASSERT_TRUE(study.status == 0 || study.status == 4) << study.out << study.err;
  const fs::path actuator = write(dir, "a.toml",
                                  "[all]\nmodel = \"parametric\"\nomega_n_hz = 35\nxi = 0.65\nks_nm_per_rad = 100\n"
                                  "rho_per_s = 5\n");
  const auto run = seareq::test::run_seareq("check '" + actuator.string() + "' '" + config.string() + "' -o '" +
                                            (dir / "out").string() + "' --study '" + (dir / "study").string() + "'");
  ASSERT_TRUE(run.status == 0 || run.status == 1) << run.out << run.err;
  const std::string page = seareq::test::read_file(dir / "out" / "check.html");
  std::size_t items = 0, lines = 0;
  for (std::size_t at = 0; (at = page.find("<li class=\"lookup-margin\"", at)) != std::string::npos; ++at) ++items;
  for (std::size_t at = 0; (at = run.out.find("\nmargin, round ", at)) != std::string::npos; ++at) ++lines;
  EXPECT_GT(items, 0u) << page;
  EXPECT_EQ(lines, items) << run.out;
  EXPECT_NE(run.out.find("\nmargin, round IV: ankle and knee: ωn 35 against ωn_min "), std::string::npos) << run.out;
  // check.json holds the same margins, each with the page's value.
  const auto json = nlohmann::json::parse(seareq::test::read_file(dir / "out" / "check.json"));
  const auto& lookup = json.at("lookup_margins");
  ASSERT_EQ(lookup.size(), items) << lookup.dump();
  for (const auto& m : lookup) {
    EXPECT_NE(page.find("data-round=\"" + m.at("round").get<std::string>() + "\" data-param=\"" +
                        m.at("param").get<std::string>() + "\""),
              std::string::npos) << m.dump();
    if (m.at("margin").is_number()) {
      EXPECT_EQ(m.at("meets").get<bool>(), m.at("margin").get<double>() >= 1.0) << m.dump();
    }
  }
  EXPECT_EQ(lookup.at(0).at("round"), "IV") << lookup.dump();
  EXPECT_EQ(lookup.at(0).at("value").get<double>(), 35.0);
  EXPECT_NEAR(lookup.at(0).at("margin").get<double>(), 35.0 / lookup.at(0).at("bound").get<double>(), 1e-12);
  // Without --study, none.
  const auto plain = seareq::test::run_seareq("check '" + actuator.string() + "' '" + config.string() + "' -o '" +
                                              (dir / "plain").string() + "'");
  EXPECT_EQ(plain.out.find("margin, round"), std::string::npos) << plain.out;
  EXPECT_FALSE(nlohmann::json::parse(seareq::test::read_file(dir / "plain" / "check.json")).contains("lookup_margins"));
}

// A lookup margin is interpolated only between two neighbouring lines that both crossed: across a line where no
// ωn in range suffices it stated a bound that does not hold there. check.json leaves an absent bound or margin
// out (never null), and an actuator at Ks = 0 under Ks_max meets it with no finite margin (it wrote null and
// "meets": false).
TEST(CheckCli, ALookupMarginIsNeitherInterpolatedAcrossAnUncrossedLineNorNull) {
  const fs::path dir = scratch("uncrossed");
  const fs::path config = write(dir, "study.toml", std::string(kSmallStudy) + "[frontier]\nbootstrap_resamples = 0\n");
  const auto study = seareq::test::run_seareq("run --quiet '" + config.string() + "' -o '" + (dir / "study").string() + "'");
  ASSERT_TRUE(study.status == 0 || study.status == 4) << study.out << study.err;
  // Round IV's second ωn line (by Ks) made uncrossed; the actuator's Ks halfway between the first two lines.
  const fs::path frontier = dir / "study" / "round-IV-frontier.csv";
  std::vector<std::vector<std::string>> rows;
  {
    std::ifstream in(frontier);
    for (std::string line; std::getline(in, line);) {
      std::vector<std::string> fields(1);
      for (char ch : line) {
        if (ch == ',') fields.emplace_back();
        else fields.back().push_back(ch);
      }
      rows.push_back(fields);
    }
  }
  ASSERT_GT(rows.size(), 1u);
  const auto column = [&](const std::string& name) {
    for (std::size_t c = 0; c < rows[0].size(); ++c)
      if (rows[0][c] == name) return c;
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  const std::size_t param = column("param"), fixed = column("fixed_value"), status = column("status"),
                    crossing = column("crossing");
  std::vector<std::size_t> lines;
  for (std::size_t r = 1; r < rows.size(); ++r)
    if (rows[r][param] == "omega_n_hz" && rows[r][status] == "crossed") lines.push_back(r);
  ASSERT_GE(lines.size(), 3u) << "round IV needs three crossed ωn lines for this test";
  const double ks = (std::stod(rows[lines[0]][fixed]) + std::stod(rows[lines[1]][fixed])) / 2.0;
  rows[lines[1]][status] = "holds_nowhere";
  rows[lines[1]][crossing].clear();
  {
    std::ofstream out(frontier);
    for (const auto& fields : rows) {
      for (std::size_t c = 0; c < fields.size(); ++c) out << (c ? "," : "") << fields[c];
      out << '\n';
    }
  }
  const fs::path actuator = write(dir, "a.toml", "[all]\nmodel = \"parametric\"\nomega_n_hz = 35\nxi = 0.65\n"
                                  "ks_nm_per_rad = " + std::to_string(ks) + "\nrho_per_s = 5\n");
  const auto run = seareq::test::run_seareq("check '" + actuator.string() + "' '" + config.string() + "' -o '" +
                                            (dir / "out").string() + "' --study '" + (dir / "study").string() + "'");
  ASSERT_TRUE(run.status == 0 || run.status == 1) << run.out << run.err;
  const std::string text = seareq::test::read_file(dir / "out" / "check.json");
  EXPECT_EQ(text.find("null"), std::string::npos) << text;
  const auto lookup = nlohmann::json::parse(text).at("lookup_margins");
  ASSERT_FALSE(lookup.empty());
  ASSERT_EQ(lookup.at(0).at("round"), "IV") << lookup.dump();
  EXPECT_FALSE(lookup.at(0).at("bracketed").get<bool>()) << lookup.dump();
  EXPECT_FALSE(lookup.at(0).contains("bound")) << lookup.dump();
  EXPECT_FALSE(lookup.at(0).contains("margin")) << lookup.dump();
  EXPECT_FALSE(lookup.at(0).at("meets").get<bool>()) << lookup.dump();
  EXPECT_NE(run.out.find("\nmargin, round IV: ankle and knee: ωn 35 against ωn_min (no refined crossing there)"),
            std::string::npos) << run.out;
  EXPECT_EQ(seareq::test::read_file(dir / "out" / "check.html").find("data-margin=\"nan\""), std::string::npos);

  // Ks = 0 under round III's Ks_max: meets it, with no finite margin.
  const fs::path soft = write(dir, "soft.toml", "[all]\nmodel = \"parametric\"\nomega_n_hz = 60\nxi = 1.0\n"
                                                "ks_nm_per_rad = 0\nrho_per_s = 5\n");
  const auto zero = seareq::test::run_seareq("check '" + soft.string() + "' '" + config.string() + "' -o '" +
                                             (dir / "soft").string() + "' --study '" + (dir / "study").string() + "'");
  ASSERT_TRUE(zero.status == 0 || zero.status == 1) << zero.out << zero.err;
  const std::string soft_text = seareq::test::read_file(dir / "soft" / "check.json");
  EXPECT_EQ(soft_text.find("null"), std::string::npos) << soft_text;
  bool found = false;
  const nlohmann::json soft_json = nlohmann::json::parse(soft_text);
  for (const auto& m : soft_json.at("lookup_margins")) {
    if (m.at("bound_word").get<std::string>() != "Ks_max") continue;
    found = true;
    EXPECT_TRUE(m.at("meets").get<bool>()) << m.dump();
    EXPECT_FALSE(m.contains("margin")) << m.dump();
  }
  EXPECT_TRUE(found) << soft_text;
  EXPECT_NE(zero.out.find("no finite margin (meets it)"), std::string::npos) << zero.out;
  EXPECT_EQ(seareq::test::read_file(dir / "soft" / "check.html").find("data-margin=\"inf\""), std::string::npos);
}

// A study none of whose samples is an ok gait has nothing to check: refused (it printed "threshold nan mm" and a
// FAIL of 0 gaits, and wrote a null threshold).
TEST(CheckCli, AStudyWithoutAnOkGaitIsRefused) {
  const fs::path dir = scratch("no-gait");
  const fs::path config = write(dir, "study.toml", "[sampling]\nn = 2\n");
  const fs::path actuator = write(dir, "a.toml", "[all]\nmodel = \"parametric\"\nomega_n_hz = 60\nxi = 1.0\n"
                                                 "ks_nm_per_rad = 100\nrho_per_s = 5\n");
  const auto run = seareq::test::run_seareq("check '" + actuator.string() + "' '" + config.string() + "' -o '" +
                                            (dir / "out").string() + "' --no-cache");
  EXPECT_EQ(run.status, 2) << run.out << run.err;
  EXPECT_NE(run.err.find("ok gait"), std::string::npos) << run.err;
  EXPECT_EQ(run.out.find("nan"), std::string::npos) << run.out;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A physical SEA whose Eq. 10 approximation fails (Kp·Ka = 4, issue 18 item 1: "the approximation warnings of
// physical.hpp are printed and written"): the warning on stderr, per joint, and the same text in check.json.
TEST(CheckCli, APhysicalSeasApproximationWarningsArePrintedAndWritten) {
  const fs::path dir = scratch("warn");
  const fs::path config = write(dir, "study.toml", kSmallStudy);
  const fs::path actuator = write(dir, "weak.toml",
                                  "[knee]\nmodel = \"physical\"\nrotor_inertia_kg_m2 = 1.5e-6\ngear_ratio = 100\n"
                                  "rotor_damping_nms_per_rad = 2e-6\nks_nm_per_rad = 120\nkp = 4\nkd = 0.03\nka = 1\n"
                                  "[ankle]\nmodel = \"ideal\"\n");
  const auto run = seareq::test::run_seareq("check '" + actuator.string() + "' '" + config.string() + "' -o '" +
                                            (dir / "out").string() + "'");
  ASSERT_TRUE(run.status == 0 || run.status == 1) << run.out << run.err;
  const auto json = nlohmann::json::parse(seareq::test::read_file(dir / "out" / "check.json"));
  const auto& warnings = json.at("actuators").at("knee").at("warnings");
  ASSERT_EQ(warnings.size(), 1u) << warnings.dump();
  const std::string text = warnings.at(0).get<std::string>();
  EXPECT_NE(text.find("Kp*Ka = 4 "), std::string::npos) << text;
  EXPECT_NE(run.err.find("seareq: warning: knee: " + text + "\n"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("warning: ankle"), std::string::npos) << run.err;
  EXPECT_NE(run.out.find("knee: physical SEA, Eqs. 6-9 give omega_n "), std::string::npos) << run.out;
}

// A physical SEA with a sampled torque loop and its sensors, from the file's keys to the page; a sensor without
// a rate is bad input naming the key.
TEST(CheckCli, ASampledTorqueLoopIsReadAndRun) {
  const fs::path dir = scratch("loop");
  const std::string physical =
      "[all]\nmodel = \"physical\"\nrotor_inertia_kg_m2 = 1e-5\ngear_ratio = 100.0\nrotor_damping_nms_per_rad = 5e-5\n"
      "ks_nm_per_rad = 100.0\nkp = 48.36106156533785\nkd = 0.2858849314766712\nka = 1.0\n";
  const fs::path config = write(dir, "study.toml", kSmallStudy);
  const fs::path actuator = write(dir, "loop.toml", physical + "torque_loop_rate_hz = 4000\ndeflection_counts_per_rev = "
                                                                "131072\ntorque_noise_nm = 0.01\n");
  const auto run = seareq::test::run_seareq("check '" + actuator.string() + "' '" + config.string() + "' -o '" +
                                            (dir / "out").string() + "'");
  EXPECT_TRUE(run.status == 0 || run.status == 1) << run.out << run.err;
  // Its Eq. 6-9 equivalent as a person reads it (four digits; xi is 0.6500000000000001 in full).
  EXPECT_NE(run.out.find("knee: physical SEA, Eqs. 6-9 give omega_n 35 Hz, xi 0.65, Ks 100 N*m/rad, rho 5 1/s\n"),
            std::string::npos) << run.out;
  const auto json = nlohmann::json::parse(seareq::test::read_file(dir / "out" / "check.json"));
  const auto& parameters = json.at("actuators").at("knee").at("parameters");
  EXPECT_EQ(parameters.at("torque_loop_rate_hz").get<double>(), 4000.0);
  EXPECT_EQ(parameters.at("deflection_counts_per_rev").get<double>(), 131072.0);
  EXPECT_EQ(parameters.at("torque_noise_nm").get<double>(), 0.01);
  EXPECT_NE(seareq::test::read_file(dir / "out" / "check.html").find("torque loop 4000 Hz"), std::string::npos);
  // Numbers are numbers (issue 12): the unfiltered derivative (no derivative_filter_hz) was a null corner.
  EXPECT_EQ(parameters.at("derivative_filter"), "none");
  EXPECT_FALSE(parameters.contains("derivative_filter_hz"));
  EXPECT_EQ(seareq::test::read_file(dir / "out" / "check.json").find("null"), std::string::npos);
  const fs::path filtered = write(dir, "filtered.toml", physical + "derivative_filter_hz = 2000\n");
  const auto with_filter = seareq::test::run_seareq("check '" + filtered.string() + "' '" + config.string() +
                                                    "' -o '" + (dir / "filtered-out").string() + "'");
  EXPECT_TRUE(with_filter.status == 0 || with_filter.status == 1) << with_filter.err;
  const auto filtered_json = nlohmann::json::parse(seareq::test::read_file(dir / "filtered-out" / "check.json"));
  const auto& filter_parameters = filtered_json.at("actuators").at("knee").at("parameters");
  EXPECT_EQ(filter_parameters.at("derivative_filter"), "first_order");
  EXPECT_EQ(filter_parameters.at("derivative_filter_hz").get<double>(), 2000.0);
  const fs::path bad = write(dir, "bad.toml", physical + "torque_noise_nm = 0.01\n");
  const auto refused = seareq::test::run_seareq("check '" + bad.string() + "' -o '" + (dir / "bad-out").string() + "'");
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("torque_loop_rate_hz"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir / "bad-out"));
}

// An environment variable as this test found it, restored when it ends (ctest sets SEAREQ_CACHE_DIR for each test:
// cmake/SeareqLayer.cmake).
class SavedEnv {
 public:
  explicit SavedEnv(const char* name) : name_(name) {
    const char* value = std::getenv(name);
    had_ = value != nullptr;
    if (had_) value_ = value;
  }
  ~SavedEnv() {
    if (had_) setenv(name_, value_.c_str(), 1);
    else unsetenv(name_);
  }
  SavedEnv(const SavedEnv&) = delete;
  SavedEnv& operator=(const SavedEnv&) = delete;

 private:
  const char* name_;
  bool had_ = false;
  std::string value_;
};

// Checks of a small study with a stage cache of their own (SEAREQ_CACHE_DIR = DIR/cache).
class CachedChecks {
 public:
  explicit CachedChecks(const std::string& name)
      : dir_(scratch(name)),
        actuator_(write(dir_, "a.toml",
                        "[all]\nmodel = \"parametric\"\nomega_n_hz = 30\nxi = 0.7\nks_nm_per_rad = 100\n"
                        "rho_per_s = 5\npeak_torque_nm = 9\n")),
        config_(write(dir_, "study.toml", kSmallStudy)) {
    setenv("SEAREQ_CACHE_DIR", (dir_ / "cache").c_str(), 1);
  }
  CachedChecks(const CachedChecks&) = delete;
  CachedChecks& operator=(const CachedChecks&) = delete;

  seareq::test::RunResult check(const std::string& out, const std::string& flags) const {
    return seareq::test::run_seareq("check '" + actuator_.string() + "' '" + config_.string() + "' " + flags +
                                    " -o '" + (dir_ / out).string() + "'");
  }
  // The files of check `out` are those of check `reference`.
  void expect_same_files(const std::string& out, const std::string& reference) const {
    for (const char* file : {"check.json", "check.csv", "check.html"})
      EXPECT_EQ(seareq::test::read_file(dir_ / out / file), seareq::test::read_file(dir_ / reference / file))
          << out << " " << file;
  }
  const fs::path& dir() const { return dir_; }

 private:
  SavedEnv saved_{"SEAREQ_CACHE_DIR"};
  fs::path dir_, actuator_, config_;
};

// The stage cache (docs/check.md): the second check of a study takes stages 1–3 and the threshold from it and
// writes the first's files byte for byte; --no-cache neither reads nor writes it.
TEST(CheckCli, TheSecondCheckOfAStudyTakesItsStagesFromTheCache) {
  const CachedChecks checks("cache");
  const auto uncached = checks.check("plain", "--timings --no-cache");
  EXPECT_FALSE(fs::exists(checks.dir() / "cache")) << "--no-cache wrote a cache";
  EXPECT_EQ(uncached.out.find("stage cache:"), std::string::npos) << uncached.out;
  const auto first = checks.check("first", "--timings");
  const auto second = checks.check("second", "--timings");
  // 24 samples: one chunk each of the design, stages 2–3 and the threshold's trials.
  EXPECT_NE(first.out.find("stage cache: 0 chunks found, 3 stored"), std::string::npos) << first.out << first.err;
  EXPECT_NE(second.out.find("stage cache: 3 chunks found, 0 stored"), std::string::npos) << second.out << second.err;
  EXPECT_NE(second.out.find("slip+ideal_leg"), std::string::npos) << second.out;
  // Chunks read from the cache get no trials/s rate (it would measure the cache); computed ones do.
  EXPECT_EQ(first.out.find("(stored)"), std::string::npos) << first.out;
  for (const char* stage : {"sample", "slip+ideal_leg", "threshold"}) {
    const std::size_t at = second.out.find(std::string("  ") + stage + " ");
    ASSERT_NE(at, std::string::npos) << stage << "\n" << second.out;
    const std::string line = second.out.substr(at, second.out.find('\n', at) - at);
    EXPECT_NE(line.find("(stored)"), std::string::npos) << line;
  }
  EXPECT_EQ(second.status, uncached.status);
  EXPECT_TRUE(second.err.empty()) << second.err;
  checks.expect_same_files("first", "plain");
  checks.expect_same_files("second", "plain");
}

// Checks started together on an empty cache share it: none deletes the files another has open (which SQLite
// reported as "disk I/O error" warnings), none warns, and all write the uncached check's files byte for byte.
TEST(CheckCli, ChecksStartedTogetherShareAnEmptyCache) {
  const CachedChecks checks("cache_together");
  const auto uncached = checks.check("plain", "--no-cache");
  constexpr int kChecks = 8;
  std::vector<seareq::test::RunResult> results(kChecks);
  {
    std::vector<std::thread> threads;
    for (int k = 0; k < kChecks; ++k)
      threads.emplace_back([&, k] { results[k] = checks.check("run" + std::to_string(k), ""); });
    for (std::thread& t : threads) t.join();
  }
  for (int k = 0; k < kChecks; ++k) {
    EXPECT_EQ(results[k].status, uncached.status) << k;
    EXPECT_TRUE(results[k].err.empty()) << "check " << k << ": " << results[k].err;
    checks.expect_same_files("run" + std::to_string(k), "plain");
  }
}

// A cache that is off says so on stderr, also when no directory for it can be found, and --timings then prints
// no "stage cache:" line; the check still writes the uncached check's files.
TEST(CheckCli, ACacheThatIsOffWarnsAndPrintsNoCacheLine) {
  const CachedChecks checks("cache_off");
  const auto uncached = checks.check("plain", "--no-cache");
  std::ofstream(checks.dir() / "in_the_way") << "x";
  setenv("SEAREQ_CACHE_DIR", (checks.dir() / "in_the_way" / "cache").c_str(), 1);
  const auto blocked = checks.check("blocked", "--timings");
  EXPECT_NE(blocked.err.find("warning: the stage cache is off (cannot create"), std::string::npos) << blocked.err;
  EXPECT_EQ(blocked.out.find("stage cache:"), std::string::npos) << blocked.out;
  checks.expect_same_files("blocked", "plain");

  const SavedEnv home("HOME"), xdg("XDG_CACHE_HOME");
  unsetenv("SEAREQ_CACHE_DIR");
  unsetenv("XDG_CACHE_HOME");
  unsetenv("HOME");
  const auto nowhere = checks.check("nowhere", "--timings");
  EXPECT_EQ(nowhere.status, uncached.status);
  EXPECT_NE(nowhere.err.find("warning: the stage cache is off (no cache directory"), std::string::npos)
      << nowhere.err;
  EXPECT_EQ(nowhere.out.find("stage cache:"), std::string::npos) << nowhere.out;
  checks.expect_same_files("nowhere", "plain");
}

TEST(CheckCli, BadInputIsStatusTwoAndWritesNothing) {
  const fs::path dir = scratch("bad");
  const fs::path actuator = write(dir, "bad.toml", "[all]\nmodel = \"parametric\"\nomega_n_hz = 35\nxi = 0\n");
  const auto run = seareq::test::run_seareq("check '" + actuator.string() + "' -o '" + (dir / "out").string() + "'");
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_NE(run.err.find("bad.toml:4:6: key 'all.xi'"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  const auto missing = seareq::test::run_seareq("check '" + (dir / "none.toml").string() + "'");
  EXPECT_EQ(missing.status, 2);
}

}  // namespace
