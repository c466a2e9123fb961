// End to end: a small study's result files against golden files under tests/data/golden/small (numbers to
// 1e-6 relative, text exactly), and the embedded paper study's structure. Regenerate the golden files only on
// purpose: SEAREQ_UPDATE_GOLDEN=1 ./seareq_io_tests --gtest_filter='StudyGolden.*'
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "seareq/io/results.hpp"
#include "support/files.hpp"
#include "support/small_study.hpp"

namespace seareq::io {
namespace {

namespace fs = std::filesystem;

using test::lines_of;
using test::read_file;

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, sep)) out.push_back(item);
  if (!text.empty() && text.back() == sep) out.emplace_back();
  return out;
}

bool as_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

void expect_close(double a, double b, const std::string& where) {
  EXPECT_NEAR(a, b, 1e-6 * std::max(std::fabs(a), std::fabs(b)) + 1e-15) << where;
}

void compare_csv(const std::string& got, const std::string& want, const std::string& name) {
  const auto got_lines = split(got, '\n'), want_lines = split(want, '\n');
  ASSERT_EQ(got_lines.size(), want_lines.size()) << name;
  for (std::size_t l = 0; l < got_lines.size(); ++l) {
    const auto g = split(got_lines[l], ','), w = split(want_lines[l], ',');
    ASSERT_EQ(g.size(), w.size()) << name << " line " << l + 1;
    for (std::size_t c = 0; c < g.size(); ++c) {
      double a = 0.0, b = 0.0;
      const std::string where = name + ":" + std::to_string(l + 1) + " column " + std::to_string(c + 1);
      if (as_number(g[c], a) && as_number(w[c], b)) expect_close(a, b, where);
      else EXPECT_EQ(g[c], w[c]) << where;
    }
  }
}

void compare_json(const nlohmann::json& got, const nlohmann::json& want, const std::string& where) {
  if (got.is_number() && want.is_number()) return expect_close(got.get<double>(), want.get<double>(), where);
  ASSERT_EQ(got.type(), want.type()) << where;
  if (got.is_object()) {
    ASSERT_EQ(got.size(), want.size()) << where;
    for (auto it = want.begin(); it != want.end(); ++it) {
      ASSERT_TRUE(got.contains(it.key())) << where << "." << it.key();
      compare_json(got[it.key()], it.value(), where + "." + it.key());
    }
  } else if (got.is_array()) {
    ASSERT_EQ(got.size(), want.size()) << where;
    for (std::size_t k = 0; k < got.size(); ++k) compare_json(got[k], want[k], where + "[" + std::to_string(k) + "]");
  } else {
    EXPECT_EQ(got, want) << where;
  }
}

// Numbers are numbers (issue 12): no null anywhere in requirements.json; a frontier line or lookup row without a
// crossing says so (crossed false, and why, as the terminal does) and has no number in its place.
void expect_no_null(const nlohmann::json& j, const std::string& where) {
  EXPECT_FALSE(j.is_null()) << where << " is null";
  if (j.is_structured())
    for (auto it = j.begin(); it != j.end(); ++it) expect_no_null(*it, where + "." + (j.is_object() ? it.key() : "[]"));
}
void expect_crossing_stated(const nlohmann::json& line, const std::string& crossing_key, const std::string& where) {
  ASSERT_TRUE(line.contains("crossed") && line.at("crossed").is_boolean()) << where << ": " << line;
  const std::string status = line.at("status").get<std::string>();
  EXPECT_EQ(line.at("crossed").get<bool>(), status == "crossed" || status == "crossed_more_than_once") << where;
  if (line.at("crossed").get<bool>()) {
    EXPECT_TRUE(line.at(crossing_key).is_number()) << where;
    EXPECT_TRUE(line.at("ci95").is_array()) << where << ": the study bootstraps every crossing";
    EXPECT_FALSE(line.contains("why")) << where;
  } else {
    EXPECT_FALSE(line.contains(crossing_key)) << where;
    EXPECT_FALSE(line.contains("ci95")) << where;
    EXPECT_FALSE(line.at("why").get<std::string>().empty()) << where;
  }
}
void expect_numbers_are_numbers(const nlohmann::json& req) {
  expect_no_null(req, "requirements.json");
  int crossed = 0, uncrossed = 0;
  for (const nlohmann::json& round : req.at("rounds")) {
    if (!round.at("ran").get<bool>() || !round.contains("frontier")) continue;
    EXPECT_EQ(round.at("admissible").get<bool>(), round.contains("chosen"));
    for (const nlohmann::json& line : round.at("frontier")) {
      expect_crossing_stated(line, "crossing", "round " + round.at("name").get<std::string>());
      (line.at("crossed").get<bool>() ? crossed : uncrossed) += 1;
    }
  }
  EXPECT_GT(crossed, 0);
  EXPECT_GT(uncrossed, 0) << "no line without a crossing: the test would test nothing";
  for (const nlohmann::json& lookup : req.at("lookup")) {
    for (const nlohmann::json& row : lookup.at("table")) {
      expect_crossing_stated(row, row.contains("max") ? "max" : "min", "lookup " + lookup.at("round").get<std::string>());
      EXPECT_FALSE(row.contains("min") && row.contains("max"));
    }
  }
  for (const auto& [param, r] : req.at("requirements").items()) {
    EXPECT_EQ(r.contains("ci95"), r.at("refined").get<bool>()) << param;
    if (r.at("refined").get<bool>()) {
      EXPECT_EQ(r.at("for_any_other_found").get<bool>(), r.contains("for_any_other")) << param;
    }
  }
}

TEST(StudyGolden, SmallStudyMatchesTheGoldenFiles) {
  const fs::path out = fs::temp_directory_path() / "seareq-golden-small";
  fs::remove_all(out);
  write_results(study::run_study(test::small_paper_study(20)), out);
  expect_numbers_are_numbers(nlohmann::json::parse(read_file(out / "requirements.json")));
  const fs::path golden = fs::path(SEAREQ_TEST_DATA_DIR) / "golden" / "small";
  const std::vector<std::string> files{"samples.csv",          "round-I.csv",          "round-II.csv",
                                       "round-III.csv",        "round-IV.csv",         "round-I-frontier.csv",
                                       "round-II-frontier.csv", "round-III-frontier.csv", "round-IV-frontier.csv",
                                       "requirements.json"};
  if (std::getenv("SEAREQ_UPDATE_GOLDEN") != nullptr) {
    fs::create_directories(golden);
    for (const auto& f : files) fs::copy_file(out / f, golden / f, fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "golden files rewritten in " << golden;
  }
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    ASSERT_TRUE(fs::exists(out / f));
    ASSERT_TRUE(fs::exists(golden / f)) << "missing golden file";
    if (f.ends_with(".json")) compare_json(nlohmann::json::parse(read_file(out / f)), nlohmann::json::parse(read_file(golden / f)), f);
    else compare_csv(read_file(out / f), read_file(golden / f), f);
  }
}

// Without a bootstrap (frontier.bootstrap_resamples = 0) a crossed line has its crossing and no ci95, nor does a
// requirement; the round says why (bootstrap_resamples 0), and nothing is null.
TEST(StudyGolden, WithoutABootstrapNoCi95IsWrittenAndNothingIsNull) {
  study::StudyConfig config = test::small_paper_study(20, 3);
  config.frontier.bootstrap_resamples = 0;
  const nlohmann::json req = requirements_json(study::run_study(config));
  expect_no_null(req, "requirements.json");
  int crossed = 0;
  for (const nlohmann::json& round : req.at("rounds")) {
    if (!round.at("ran").get<bool>() || !round.contains("frontier")) continue;
    EXPECT_EQ(round.at("bootstrap_resamples"), 0);
    for (const nlohmann::json& line : round.at("frontier")) {
      EXPECT_FALSE(line.contains("ci95")) << line;
      if (line.at("crossed").get<bool>()) {
        EXPECT_TRUE(line.at("crossing").is_number()) << line;
        ++crossed;
      }
    }
  }
  EXPECT_GT(crossed, 0);
  for (const auto& [param, r] : req.at("requirements").items()) {
    EXPECT_FALSE(r.contains("ci95")) << param;
    EXPECT_FALSE(r.contains("bandwidth_ci95")) << param;
  }
}

// The embedded paper study: N = 300, three 5 × 5 rounds, and files whose columns are as documented.
TEST(PaperStudy, StructureOfTheEmbeddedStudy) {
  const fs::path out = fs::temp_directory_path() / "seareq-paper-structure";
  fs::remove_all(out);
  const study::StudyResult result = study::run_study(study::paper_study());
  write_results(result, out);

  const auto samples = lines_of(read_file(out / "samples.csv"));
  ASSERT_EQ(samples.size(), 301u);
  EXPECT_EQ(samples[0],
            "id,l0_m,u_m_s,v_m_s,theta0_deg,slip_status,k_opt_n_per_m,stance_time_s,r_min_m,vaulting,leg_status,"
            "peak_torque_ankle_nm,peak_torque_knee_nm,peak_torque_hip_nm");
  const nlohmann::json req = nlohmann::json::parse(read_file(out / "requirements.json"));
  EXPECT_EQ(req["counts"]["samples"], 300);
  int slip_total = 0;
  for (const auto& [status, count] : req["counts"]["slip"].items()) slip_total += count.get<int>();
  EXPECT_EQ(slip_total, 300);
  // docs/method.md §3–4: about 6 % without a symmetric k, a fifth to a third of the box reachable.
  const double no_k = req["counts"]["slip"]["no_symmetric_k"].get<double>() / 300.0;
  EXPECT_GT(no_k, 0.02);
  EXPECT_LT(no_k, 0.12);
  const double reachable = req["counts"]["leg_ok_fraction"].get<double>();
  EXPECT_GT(reachable, 0.2);
  EXPECT_LT(reachable, 0.34);
  for (const char* round : {"I", "II", "III", "IV"}) {
    const auto lines = lines_of(read_file(out / (std::string("round-") + round + ".csv")));
    ASSERT_EQ(lines.size(), 26u) << round;
    EXPECT_EQ(lines[0], "omega_n_hz,xi,ks,rho,rmse_m,rmse_max_m,rmse_p95_m,n_ok,n_failed,worst_ids");
    const auto frontier = lines_of(read_file(out / (std::string("round-") + round + "-frontier.csv")));
    ASSERT_EQ(frontier.size(), 11u) << round;  // 5 lines along each swept parameter
    EXPECT_EQ(frontier[0],
              "fixed_param,fixed_value,param,crossing,ci95_lo,ci95_hi,status,grid_holding,grid_failing,sign_changes,"
              "evaluations,converged,bootstrap_undetermined,failed_decided");
  }
  // Issue 11: the ωn bound is a refined crossing strictly inside the grid cell [35, 47.5] Hz, with a bootstrap
  // interval that contains it, and every number of the statement is conditioned.
  const auto& wn = req["requirements"]["omega_n_hz"];
  const double bound = wn["min"].get<double>();
  EXPECT_GT(bound, 35.0);
  EXPECT_LT(bound, 47.5);
  EXPECT_FALSE(wn["edge"].get<bool>());
  EXPECT_TRUE(wn["refined"].get<bool>());
  ASSERT_TRUE(wn["ci95"].is_array());
  EXPECT_LT(wn["ci95"][0].get<double>(), bound);
  EXPECT_GT(wn["ci95"][1].get<double>(), bound);
  EXPECT_EQ(wn["at"]["ks"], 100.0);
  EXPECT_EQ(wn["at"]["rho"], 5.0);
  ASSERT_TRUE(wn["bandwidth_ci95"].is_array());
  const std::string statement = req["statement"].get<std::string>();
  EXPECT_NE(statement.find("— at Ks = 100 N·m/rad, ρ = 5 1/s"), std::string::npos) << statement;
  EXPECT_EQ(statement.find("ξ ≥ 0.3"), std::string::npos) << statement;  // a grid edge is never a bound
  ASSERT_EQ(req["lookup"].size(), 1u);
  EXPECT_EQ(req["lookup"][0]["round"], "IV");
  for (const char* p : {"omega_n_hz", "xi", "ks", "rho"}) EXPECT_TRUE(req["requirements"].contains(p)) << p;
  EXPECT_TRUE(req["requirements"]["omega_n_hz"].contains("bandwidth_hz_min"));
  // docs/method.md §6's expected shape: RMSE(35 Hz)/RMSE(10 Hz) ≈ 0.10 and RMSE(47.5 Hz)/RMSE(10 Hz) ≈ 0.06 at ξ = 0.3.
  const auto& grid = result.rounds[0].grid;  // x-major: ωn 10, 22.5, 35, 47.5, 60 × ξ 0.3 … 1.0
  EXPECT_NEAR(grid[10].rmse_m / grid[0].rmse_m, 0.10, 0.02);
  EXPECT_NEAR(grid[15].rmse_m / grid[0].rmse_m, 0.06, 0.01);
}

}  // namespace
}  // namespace seareq::io
