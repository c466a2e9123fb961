// Every leg shipped in examples/legs/ runs the whole study (`seareq run`), with a small sample count appended
// so the test stays quick; the two-segment leg also through `seareq trial` and `seareq check`, and none of what
// they write or print gives a value for the ankle it does not have: every result file of run and check is read
// (JSON: no key names the ankle; CSV: an ankle column has only empty cells; HTML and the rest: no word "ankle"
// outside the stylesheet) and so is the terminal. A study in which no gait is reachable is a result too: exit 4
// with every file written, status no_feasible_sample.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/run_binary.hpp"
#include "support/sanitized.hpp"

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

// 24 samples (12 under the sanitizers, which make a whole study ~20 times slower).
const int kSamples = seareq::test::case_count(24, 12);
const std::string kSmall = "\n[sampling]\nn = " + std::to_string(kSamples) + "\n";

bool names_ankle(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text.find("ankle") != std::string::npos;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  for (char ch : line) {
    if (ch == ',') fields.emplace_back();
    else fields.back().push_back(ch);
  }
  return fields;
}

// Every place a JSON document names the ankle (a key; a joint named in a value, as "joint": "ankle").
void expect_no_ankle_in_json(const nlohmann::json& j, const std::string& where) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      EXPECT_FALSE(names_ankle(key)) << where << "/" << key;
      expect_no_ankle_in_json(value, where + "/" + key);
    }
  } else if (j.is_array()) {
    for (std::size_t k = 0; k < j.size(); ++k) expect_no_ankle_in_json(j[k], where + "/" + std::to_string(k));
  } else if (j.is_string()) {
    EXPECT_FALSE(names_ankle(j.get<std::string>())) << where << ": " << j.get<std::string>();
  }
}

// A two-segment leg's result files give no ankle value: each file of dir by its kind (see the header comment).
// Returns how many ankle columns were seen empty (so a caller can tell the CSV convention was exercised).
int expect_no_ankle_value(const fs::path& dir) {
  int empty_columns = 0;
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    ++files;
    const fs::path& file = entry.path();
    const std::string text = read_file(file);
    const std::string ext = file.extension().string();
    SCOPED_TRACE(file.string());
    if (ext == ".json") {
      expect_no_ankle_in_json(nlohmann::json::parse(text), file.filename().string());
    } else if (ext == ".csv") {
      const auto lines = lines_of(text);
      if (lines.empty()) continue;
      const std::vector<std::string> header = split_csv_line(lines[0]);
      for (std::size_t c = 0; c < header.size(); ++c) {
        if (!names_ankle(header[c])) continue;
        ++empty_columns;
        for (std::size_t r = 1; r < lines.size(); ++r) {
          const std::vector<std::string> fields = split_csv_line(lines[r]);
          EXPECT_EQ(fields.size(), header.size()) << lines[r];
          if (fields.size() == header.size()) {
            EXPECT_EQ(fields[c], "") << header[c] << " in line " << r + 1 << ": " << lines[r];
          }
        }
      }
    } else {
      // HTML (the stylesheet may name a class for a three-link leg's ankle curve) and any other text.
      std::string body = text;
      for (std::size_t at = body.find("<style>"); at != std::string::npos; at = body.find("<style>"))
        body.erase(at, body.find("</style>", at) + 8 - at);
      EXPECT_FALSE(names_ankle(body)) << "names the ankle";
    }
  }
  EXPECT_GT(files, 0) << dir;
  return empty_columns;
}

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
    EXPECT_EQ(j.at("counts").at("samples").get<int>(), kSamples);
    EXPECT_GT(j.at("counts").at("leg_ok_fraction").get<double>(), 0.0) << j.at("counts").dump();
    EXPECT_TRUE(j.at("joint_envelopes").contains("knee"));
    EXPECT_TRUE(fs::exists(dir / ("out-" + leg) / "report.html"));
  }
  EXPECT_GE(examples, 3);  // the paper's leg, a two-segment and a three-segment leg
}

TEST(ExampleLegs, TwoSegmentLegHasNoAnkleInItsResults) {
  const fs::path dir = examples_copy("two", kSmall);
  const fs::path out = dir / "out-mini-cheetah";
  const auto run = run_seareq("run '" + (dir / "examples" / "legs" / "mini-cheetah.toml").string() + "' -o '" +
                              out.string() + "'");
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  EXPECT_FALSE(names_ankle(run.out)) << run.out;
  // samples.csv (1), joints.csv (2) and spectrum.csv (2) keep their ankle columns, empty.
  EXPECT_EQ(expect_no_ankle_value(out), 5);
  const nlohmann::json j = nlohmann::json::parse(read_file(out / "requirements.json"));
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

  // [all] stands for every SEA joint the leg has: here the knee alone. A parametric SEA, then a physical one
  // (whose Eqs. 6–9 equivalent the terminal prints per joint) with the study's margins (--study).
  const fs::path actuator = dir / "knee.toml";
  std::ofstream(actuator) << "[all]\nmodel = \"parametric\"\nomega_n_hz = 60\nxi = 1.0\nks_nm_per_rad = 10\n"
                             "rho_per_s = 5\n";
  const fs::path physical = dir / "examples" / "actuators" / "physical-paper-point.toml";
  for (const auto& [file, study] : {std::pair{actuator, std::string()}, std::pair{physical, " --study '" + out.string() + "'"}}) {
    SCOPED_TRACE(file.string());
    const fs::path check_dir = dir / ("check-" + file.stem().string());
    const auto check = run_seareq("check '" + file.string() + "' '" + config.string() + "' -o '" + check_dir.string() +
                                  "'" + study);
    EXPECT_TRUE(check.status == 0 || check.status == 1) << check.out << check.err;  // a verdict, either way
    EXPECT_FALSE(names_ankle(check.out)) << check.out;
    EXPECT_FALSE(names_ankle(check.err)) << check.err;
    EXPECT_EQ(expect_no_ankle_value(check_dir), 7);  // check.csv's seven ankle columns, empty
    const auto c = nlohmann::json::parse(read_file(check_dir / "check.json"));
    EXPECT_TRUE(c.at("actuators").contains("knee"));
    EXPECT_TRUE(c.at("envelope").contains("knee"));
    EXPECT_GT(c.at("per_gait").at(0).at("knee").at("peak_spring_torque_nm").get<double>(), 0.0);
    if (!study.empty()) {
      EXPECT_TRUE(c.at("margins").contains("knee")) << c.at("margins").dump();
    }
  }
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
