// Every leg shipped in examples/legs/ runs the whole study (`seareq run`), with a small sample count appended
// so the test stays quick; the two-segment leg also through `seareq trial` and `seareq check`, and its result
// files leave the ankle it does not have empty (CSV) or out (JSON). A study in which no gait is reachable is a
// result too: exit 4 with every file written, status no_feasible_sample.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/run_binary.hpp"

namespace {

namespace fs = std::filesystem;
using seareq::test::lines_of;
using seareq::test::read_file;
using seareq::test::run_seareq;

// A copy of examples/ (the configs name their URDFs relative to themselves), each legs/*.toml with `extra`
// appended.
fs::path examples_copy(const std::string& name, const std::string& extra) {
  const fs::path dir = fs::temp_directory_path() / ("seareq_example_legs_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(fs::path(SEAREQ_TEST_DATA_DIR) / ".." / ".." / "examples", dir / "examples", fs::copy_options::recursive);
  for (const auto& entry : fs::directory_iterator(dir / "examples" / "legs"))
    if (entry.path().extension() == ".toml") std::ofstream(entry.path(), std::ios::app) << extra;
  return dir;
}

const char* kSmall = "\n[sampling]\nn = 24\n";

nlohmann::json run_example(const fs::path& dir, const std::string& leg) {
  const fs::path out = dir / ("out-" + leg);
  const auto run = run_seareq("run --quiet '" + (dir / "examples" / "legs" / (leg + ".toml")).string() + "' -o '" +
                              out.string() + "'");
  EXPECT_EQ(run.status, 0) << leg << "\n" << run.out << run.err;
  return nlohmann::json::parse(read_file(out / "requirements.json"));
}

TEST(ExampleLegs, EachExampleRunsTheWholeStudy) {
  const fs::path dir = examples_copy("all", kSmall);
  int examples = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SEAREQ_TEST_DATA_DIR) / ".." / ".." / "examples" / "legs")) {
    if (entry.path().extension() != ".toml") continue;
    ++examples;
    const std::string leg = entry.path().stem().string();
    SCOPED_TRACE(leg);
    const nlohmann::json j = run_example(dir, leg);
    EXPECT_EQ(j.at("counts").at("samples").get<int>(), 24);
    EXPECT_GT(j.at("counts").at("leg_ok_fraction").get<double>(), 0.0) << j.at("counts").dump();
    EXPECT_TRUE(j.at("joint_envelopes").contains("knee"));
    EXPECT_TRUE(fs::exists(dir / ("out-" + leg) / "report.html"));
  }
  EXPECT_GE(examples, 3);  // the paper's leg, a two-segment and a three-segment leg
}

TEST(ExampleLegs, TwoSegmentLegHasNoAnkleInItsResults) {
  const fs::path dir = examples_copy("two", kSmall);
  const nlohmann::json j = run_example(dir, "mini-cheetah");
  EXPECT_FALSE(j.at("joint_envelopes").contains("ankle"));
  EXPECT_GT(j.at("joint_envelopes").at("knee").at("peak_torque_nm").get<double>(), 0.0);
  const auto lines = lines_of(read_file(dir / "out-mini-cheetah" / "samples.csv"));
  ASSERT_GE(lines.size(), 2u);
  EXPECT_NE(lines[0].find(",peak_torque_ankle_nm,peak_torque_knee_nm,peak_torque_hip_nm"), std::string::npos);
  int ok = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> fields(1);
    for (char ch : lines[i]) {
      if (ch == ',') fields.emplace_back();
      else fields.back().push_back(ch);
    }
    ASSERT_GE(fields.size(), 4u) << lines[i];
    // The last four: leg_status, then the ankle's (empty), knee's and hip's peak torques.
    if (fields[fields.size() - 4] != "ok") continue;
    ++ok;
    EXPECT_EQ(fields[fields.size() - 3], "") << lines[i];
    EXPECT_NE(fields[fields.size() - 2], "") << lines[i];
  }
  EXPECT_GT(ok, 0);

  const fs::path config = dir / "examples" / "legs" / "mini-cheetah.toml";
  const auto trial = run_seareq("trial '" + config.string() +
                                "' --l0 0.28 --u 1.5 --v -0.3 --theta0-deg 30 --sea omega_n_hz=40,xi=0.7,ks=10,rho=5");
  ASSERT_EQ(trial.status, 0) << trial.err;
  const auto t = nlohmann::json::parse(trial.out);
  EXPECT_EQ(t.at("leg").at("status"), "ok") << trial.out;
  EXPECT_FALSE(t.at("leg").at("peak_torque_nm").contains("ankle"));
  EXPECT_TRUE(t.at("sea").at("peak_torque_nm").contains("knee"));
  EXPECT_FALSE(t.at("sea").at("peak_torque_nm").contains("ankle"));

  const fs::path actuator = dir / "knee.toml";
  std::ofstream(actuator) << "[all]\nmodel = \"parametric\"\nomega_n_hz = 60\nxi = 1.0\nks_nm_per_rad = 10\n"
                             "rho_per_s = 5\n";
  const auto check = run_seareq("check '" + actuator.string() + "' '" + config.string() + "' -o '" +
                                (dir / "check").string() + "'");
  EXPECT_TRUE(check.status == 0 || check.status == 1) << check.out << check.err;  // a verdict, either way
  EXPECT_TRUE(fs::exists(dir / "check" / "check.json")) << check.err;
}

TEST(ExampleLegs, NoReachableGaitIsAClearResult) {
  // Mini Cheetah's knee allowed to fold only to 170°: the leg cannot shorten below 0.383 m, so every gait of
  // its box (l0 ≤ 0.30 m) is unreachable.
  const fs::path dir = examples_copy("none", kSmall);
  const fs::path config = dir / "examples" / "legs" / "mini-cheetah.toml";
  std::string text = read_file(config);
  text.replace(text.find("min_fold_deg = 10.0"), std::string("min_fold_deg = 10.0").size(), "min_fold_deg = 170.0");
  std::ofstream(config) << text;
  const auto run = run_seareq("run --quiet '" + config.string() + "' -o '" + (dir / "out").string() + "'");
  // Exit 4 (README): the run completed and wrote every file, but found no requirement.
  EXPECT_EQ(run.status, 4) << run.out << run.err;
  EXPECT_NE(run.out.find("no_feasible_sample"), std::string::npos) << run.out;
  const auto j = nlohmann::json::parse(read_file(dir / "out" / "requirements.json"));
  EXPECT_EQ(j.at("status"), "no_feasible_sample");
  EXPECT_EQ(j.at("counts").at("leg_ok_fraction").get<double>(), 0.0);
  EXPECT_FALSE(j.at("counts").at("leg").contains("ok"));
}

}  // namespace
