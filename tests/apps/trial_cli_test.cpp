// `seareq trial` as a user sees it: runs the built binary (SEAREQ_BINARY) on the worked examples of docs/method.md §3–5
// (issue 3 and 4 done-checks), reads the trajectory CSV it writes, and checks that every bad argument exits 2 with
// one line on stderr naming it and nothing on stdout.
#include "support/files.hpp"
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/run_binary.hpp"

namespace {

using nlohmann::json;
using seareq::test::lines_of;
using seareq::test::run_seareq;

const std::string kDesign3 = "--l0 0.375 --u 2.25 --v -0.6 --theta0-deg 40";     // docs/method.md §3: SLIP ok, unreachable
const std::string kDesign4 = "--l0 0.363 --u 1.95 --v 0.08 --theta0-deg 35.9";   // docs/method.md §4: leg ok
const std::string kNoSymmetricK = "--l0 0.375 --u 1.5 --v -1.75 --theta0-deg 45";
const std::string kSea35 = "--sea wn_hz=35,xi=0.65,ks=100,rho=5";                 // docs/method.md §5 worked example

constexpr double kPi = 3.14159265358979323846;
constexpr double kLinkLength = 0.25;  // the paper leg's equal links (Table 2)

// A number member that is there and finite.
void expect_number(const json& object, const std::string& key, const std::string& where) {
  ASSERT_TRUE(object.contains(key)) << where << " lacks " << key << ": " << object.dump();
  ASSERT_TRUE(object.at(key).is_number()) << where << "." << key << ": " << object.at(key).dump();
  EXPECT_TRUE(std::isfinite(object.at(key).get<double>())) << where << "." << key;
}

// An object {name: number, ...} with exactly these names.
void expect_per_joint(const json& object, const std::string& key, const std::vector<std::string>& joints) {
  ASSERT_TRUE(object.contains(key)) << "leg lacks " << key;
  const json& member = object.at(key);
  ASSERT_TRUE(member.is_object()) << key;
  EXPECT_EQ(member.size(), joints.size()) << key << ": " << member.dump();
  for (const std::string& joint : joints) expect_number(member, joint, "leg." + key);
}

// The contract of the output: a stage's numbers are present exactly when its status is ok. (sea is the exception
// docs/method.md §5 asks for: a failed SEA leg is still scored, with the RMSE of a leg that stopped where it failed.)
void check_members(const json& out) {
  ASSERT_TRUE(out.contains("slip"));
  const json& slip = out.at("slip");
  const bool slip_ok = slip.at("status") == "ok";
  for (const char* key : {"k_opt", "stance_time", "r_min", "t_r_min", "y_mid", "symmetry_error"}) {
    EXPECT_EQ(slip.contains(key), slip_ok) << "slip." << key << " with status " << slip.at("status");
    if (slip_ok) expect_number(slip, key, "slip");
  }
  if (!out.contains("leg")) {
    EXPECT_FALSE(slip_ok) << "the leg runs whenever the SLIP stance is ok";
    EXPECT_FALSE(out.contains("sea"));
    return;
  }
  const json& leg = out.at("leg");
  const bool leg_ok = leg.at("status") == "ok";
  expect_number(leg, "r_reach_min", "leg");  // a property of the posture rule, there whatever the status
  EXPECT_EQ(leg.contains("stance_time"), leg_ok);
  for (const char* key : {"peak_torque_nm", "rms_torque_nm", "peak_speed_rad_s", "peak_power_w"})
    EXPECT_EQ(leg.contains(key), leg_ok) << "leg." << key << " with status " << leg.at("status");
  if (leg_ok) {
    expect_number(leg, "stance_time", "leg");
    expect_per_joint(leg, "peak_torque_nm", {"hip", "ankle", "knee"});
    expect_per_joint(leg, "rms_torque_nm", {"hip", "ankle", "knee"});
    expect_per_joint(leg, "peak_speed_rad_s", {"ankle", "knee"});
    expect_per_joint(leg, "peak_power_w", {"hip", "ankle", "knee"});
  }
  if (!out.contains("sea")) return;
  const json& sea = out.at("sea");
  expect_number(sea, "bandwidth_hz", "sea");  // a property of the SEA parameters
  const std::string status = sea.at("status");
  EXPECT_EQ(status == "not_run", !leg_ok) << "the SEA leg runs exactly when the ideal leg is ok";
  EXPECT_EQ(sea.contains("rmse_m"), status != "not_run");
  EXPECT_EQ(sea.contains("peak_torque_nm"), status != "not_run");
  EXPECT_EQ(sea.contains("t_failed"), status != "not_run" && status != "ok");
  if (status != "not_run") {
    expect_number(sea, "rmse_m", "sea");
    expect_number(sea.at("peak_torque_nm"), "ankle", "sea.peak_torque_nm");
    expect_number(sea.at("peak_torque_nm"), "knee", "sea.peak_torque_nm");
  }
}

// Runs `seareq trial <args>`, expecting success, and parses its one JSON object.
json trial(const std::string& args) {
  const seareq::test::RunResult run = run_seareq("trial " + args);
  EXPECT_EQ(run.status, 0) << args << "\n" << run.err;
  EXPECT_EQ(run.err, "") << args;
  json out = json::parse(run.out);
  check_members(out);
  return out;
}

// A trajectory file in the test's own temporary directory (tests run in parallel).
struct TempCsv {
  std::filesystem::path path;
  explicit TempCsv(const std::string& name)
      : path(std::filesystem::temp_directory_path() /
             (name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
              std::to_string(::getpid()) + ".csv")) {}
  ~TempCsv() { std::filesystem::remove(path); }
  std::string arg() const { return "--trajectory '" + path.string() + "'"; }
};

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream stream(line);
  for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
  return fields;
}

Csv read_csv(const std::filesystem::path& path) {
  const auto lines = lines_of(seareq::test::read_file(path));
  Csv csv;
  if (lines.empty()) return csv;
  csv.header = split(lines[0]);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<double> row;
    for (const std::string& field : split(lines[i])) row.push_back(std::stod(field));
    EXPECT_EQ(row.size(), csv.header.size()) << "row " << i << ": " << lines[i];
    csv.rows.push_back(row);
  }
  return csv;
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() > suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Every column names its unit as the suffix of its name.
void expect_units_in_header(const Csv& csv) {
  for (const std::string& name : csv.header) {
    const bool has_unit = ends_with(name, "_s") || ends_with(name, "_m") || ends_with(name, "_rad") ||
                          ends_with(name, "_nm") || ends_with(name, "_w");
    EXPECT_TRUE(has_unit) << "column without a unit: " << name;
  }
}

TEST(TrialCli, Design3WorkedExampleIsASlipStanceTheLegCannotReach) {
  const json out = trial(kDesign3);
  const json& slip = out.at("slip");
  EXPECT_EQ(slip.at("status"), "ok");
  EXPECT_NEAR(slip.at("k_opt").get<double>(), 473.45, 0.01);
  EXPECT_NEAR(slip.at("stance_time").get<double>(), 0.2446, 1e-4);
  EXPECT_NEAR(slip.at("r_min").get<double>(), 0.21, 0.01);  // docs/method.md §4: compresses to r_min ≈ 0.21 m
  EXPECT_EQ(out.at("leg").at("status"), "unreachable");
  EXPECT_LT(slip.at("r_min").get<double>(), out.at("leg").at("r_reach_min").get<double>());
  EXPECT_FALSE(out.contains("sea"));
}

TEST(TrialCli, Design4WorkedExampleGivesThePeakTorques) {
  const json out = trial(kDesign4);
  EXPECT_EQ(out.at("slip").at("status"), "ok");
  EXPECT_NEAR(out.at("slip").at("k_opt").get<double>(), 544.72, 0.01);
  const json& leg = out.at("leg");
  ASSERT_EQ(leg.at("status"), "ok");
  const json& peak = leg.at("peak_torque_nm");
  EXPECT_NEAR(peak.at("hip").get<double>(), 2.617, 5e-4);
  EXPECT_NEAR(peak.at("ankle").get<double>(), 5.316, 5e-4);
  EXPECT_NEAR(peak.at("knee").get<double>(), 6.750, 5e-4);
  // The ideal leg performs the SLIP stance: same stance time (issue 3's chain-wide check, to 1e-8 s).
  EXPECT_NEAR(leg.at("stance_time").get<double>(), out.at("slip").at("stance_time").get<double>(), 1e-8);
  EXPECT_NEAR(leg.at("stance_time").get<double>(), 0.23466, 1e-5);
  // Reach of the pantograph: L·sqrt(5 − 4 cos α_min), α_min = 10° by default.
  EXPECT_NEAR(leg.at("r_reach_min").get<double>(), kLinkLength * std::sqrt(5.0 - 4.0 * std::cos(10.0 * kPi / 180.0)),
              1e-12);
  // RMS never exceeds the peak; the pantograph keeps φ1 = φ3, so |ankle rate| = |knee rate|.
  for (const char* joint : {"hip", "ankle", "knee"})
    EXPECT_LE(leg.at("rms_torque_nm").at(joint).get<double>(), peak.at(joint).get<double>()) << joint;
  EXPECT_NEAR(leg.at("peak_speed_rad_s").at("ankle").get<double>(),
              leg.at("peak_speed_rad_s").at("knee").get<double>(), 1e-9);
  EXPECT_FALSE(out.contains("sea"));
}

TEST(TrialCli, LegOptionsReachTheTrial) {
  const json base = trial(kDesign4);
  // --min-fold-deg 25 raises the reach to 0.25·sqrt(5 − 4 cos 25°) ≈ 0.2931 m, above this stance's r_min ≈ 0.280 m.
  const json folded = trial(kDesign4 + " --min-fold-deg 25");
  EXPECT_EQ(folded.at("leg").at("status"), "unreachable");
  EXPECT_NEAR(folded.at("leg").at("r_reach_min").get<double>(),
              kLinkLength * std::sqrt(5.0 - 4.0 * std::cos(25.0 * kPi / 180.0)), 1e-12);
  // The other knee branch performs the same stance with other joint torques.
  const json backward = trial(kDesign4 + " --knee backward --posture pantograph");
  ASSERT_EQ(backward.at("leg").at("status"), "ok");
  EXPECT_NE(backward.at("leg").at("peak_torque_nm").at("ankle"), base.at("leg").at("peak_torque_nm").at("ankle"));
  // The SLIP stance depends on k/m: twice the mass needs twice the stiffness, in the same time.
  const json heavy = trial(kDesign4 + " --mass 6");
  EXPECT_NEAR(heavy.at("slip").at("k_opt").get<double>(), 2.0 * base.at("slip").at("k_opt").get<double>(), 1e-6);
  EXPECT_NEAR(heavy.at("slip").at("stance_time").get<double>(), base.at("slip").at("stance_time").get<double>(),
              1e-9);
  EXPECT_GT(heavy.at("leg").at("peak_torque_nm").at("knee").get<double>(),
            base.at("leg").at("peak_torque_nm").at("knee").get<double>());
}

TEST(TrialCli, Design5WorkedExampleGivesTheRmseAndBandwidth) {
  const json out = trial(kDesign4 + " " + kSea35);
  const json& sea = out.at("sea");
  ASSERT_EQ(sea.at("status"), "ok");
  EXPECT_NEAR(sea.at("rmse_m").get<double>(), 0.891e-3, 0.891e-3 * 1e-3);
  EXPECT_NEAR(sea.at("bandwidth_hz").get<double>(), 1.986 * 35.0, 1.986 * 35.0 * 1e-3);  // issue 4: ratio 1.986 at ξ = 0.65
  // The leg member does not depend on the SEA.
  EXPECT_EQ(out.at("leg"), trial(kDesign4).at("leg"));
  // Starting the SEAs unloaded (τs(0) = 0) costs tracking.
  const json unloaded = trial(kDesign4 + " " + kSea35 + " --sea-initial unloaded");
  ASSERT_EQ(unloaded.at("sea").at("status"), "ok");
  EXPECT_GT(unloaded.at("sea").at("rmse_m").get<double>(), sea.at("rmse_m").get<double>());
}

TEST(TrialCli, AFailedSeaLegIsReportedWithItsScore) {
  // A 0.5 Hz SEA starting unloaded lets the body fall out of the workspace.
  const json out = trial(kDesign4 + " --sea wn_hz=0.5,xi=0.3,ks=100,rho=5 --sea-initial unloaded");
  const json& sea = out.at("sea");
  EXPECT_EQ(sea.at("status"), "left_workspace");
  EXPECT_GT(sea.at("t_failed").get<double>(), 0.0);
  EXPECT_LT(sea.at("t_failed").get<double>(), out.at("leg").at("stance_time").get<double>());
}

TEST(TrialCli, SeaOnAnUnreachableSampleDoesNotRun) {
  const json out = trial(kDesign3 + " " + kSea35);
  EXPECT_EQ(out.at("leg").at("status"), "unreachable");
  EXPECT_EQ(out.at("sea").at("status"), "not_run");
}

TEST(TrialCli, NoSymmetricKSampleHasNoKOpt) {
  const json out = trial(kNoSymmetricK + " " + kSea35);
  EXPECT_EQ(out.at("slip").at("status"), "no_symmetric_k");
  EXPECT_FALSE(out.at("slip").contains("k_opt"));
  EXPECT_EQ(out.at("slip").at("roots"), 0);
  EXPECT_EQ(out.at("leg").at("status"), "not_run");  // the later stages say they did not run
  EXPECT_FALSE(out.at("leg").contains("peak_torque_nm"));
  EXPECT_EQ(out.at("sea").at("status"), "not_run");
}

TEST(TrialCli, TrajectoryCsvHasUnitsAndTheRmsePoints) {
  const TempCsv file("trial_ideal");
  const json out = trial(kDesign4 + " " + file.arg());
  const Csv csv = read_csv(file.path);
  const std::vector<std::string> expected{"t_s",         "hip_x_m",         "hip_y_m",         "phi_foot_rad",
                                          "phi_shin_rad", "phi_thigh_rad",   "rate_ankle_rad_s", "rate_knee_rad_s",
                                          "rate_hip_rad_s", "tau_ankle_nm",  "tau_knee_nm",     "tau_hip_nm"};
  EXPECT_EQ(csv.header, expected);
  expect_units_in_header(csv);
  ASSERT_EQ(csv.rows.size(), 200u);  // N_pts of docs/method.md §5, both ends of [0, T] included
  const std::size_t t = csv.column("t_s"), x = csv.column("hip_x_m"), y = csv.column("hip_y_m");
  EXPECT_EQ(csv.rows.front()[t], 0.0);
  EXPECT_NEAR(csv.rows.back()[t], out.at("leg").at("stance_time").get<double>(), 1e-12);
  for (std::size_t i = 1; i < csv.rows.size(); ++i) EXPECT_GT(csv.rows[i][t], csv.rows[i - 1][t]) << "row " << i;
  // Touchdown and lift-off: the shoulder at l0 from the paw, at θ0 behind, then θ0 ahead (symmetric stance).
  const double l0 = 0.363, theta0 = 35.9 * kPi / 180.0;
  EXPECT_NEAR(csv.rows.front()[x], -l0 * std::sin(theta0), 1e-9);
  EXPECT_NEAR(csv.rows.front()[y], l0 * std::cos(theta0), 1e-9);
  EXPECT_NEAR(csv.rows.back()[x], l0 * std::sin(theta0), 1e-6);
  EXPECT_NEAR(csv.rows.back()[y], l0 * std::cos(theta0), 1e-6);
  // The peak torques of the JSON bound the sampled torques.
  for (const char* joint : {"ankle", "knee", "hip"}) {
    const std::size_t c = csv.column(std::string("tau_") + joint + "_nm");
    for (const auto& row : csv.rows)
      EXPECT_LE(std::fabs(row[c]), out.at("leg").at("peak_torque_nm").at(joint).get<double>() + 1e-12) << joint;
  }
}

TEST(TrialCli, TrajectoryCsvWithSeaCarriesTheSeaRunAndItsRmse) {
  const TempCsv file("trial_sea");
  const json out = trial(kDesign4 + " " + kSea35 + " " + file.arg());
  const Csv csv = read_csv(file.path);
  ASSERT_EQ(csv.header.size(), 16u);
  const std::vector<std::string> sea_columns(csv.header.begin() + 12, csv.header.end());
  EXPECT_EQ(sea_columns,
            (std::vector<std::string>{"sea_hip_x_m", "sea_hip_y_m", "sea_tau_ankle_nm", "sea_tau_knee_nm"}));
  expect_units_in_header(csv);
  ASSERT_EQ(csv.rows.size(), 200u);
  // Same touchdown, and τs(0) = τd(0) from the steady start.
  const auto& first = csv.rows.front();
  EXPECT_EQ(first[csv.column("sea_hip_y_m")], first[csv.column("hip_y_m")]);
  EXPECT_NEAR(first[csv.column("sea_tau_knee_nm")], first[csv.column("tau_knee_nm")], 1e-9);
  EXPECT_NEAR(first[csv.column("sea_tau_ankle_nm")], first[csv.column("tau_ankle_nm")], 1e-9);
  // Eq. 11 from the file reproduces the reported RMSE.
  double sum = 0.0;
  for (const auto& row : csv.rows) {
    const double dy = row[csv.column("sea_hip_y_m")] - row[csv.column("hip_y_m")];
    sum += dy * dy;
  }
  const double rmse = out.at("sea").at("rmse_m").get<double>();
  EXPECT_NEAR(std::sqrt(sum / static_cast<double>(csv.rows.size())), rmse, rmse * 1e-9);
}

TEST(TrialCli, TrajectoryOfAnUnreachableSampleIsTheHeaderAlone) {
  const TempCsv file("trial_unreachable");
  trial(kDesign3 + " " + file.arg());
  const Csv csv = read_csv(file.path);
  EXPECT_EQ(csv.header.size(), 12u);
  EXPECT_TRUE(csv.rows.empty());
}

TEST(TrialCli, HelpNamesTheOptionsAndUnits) {
  const seareq::test::RunResult run = run_seareq("trial --help");
  EXPECT_EQ(run.status, 0);
  for (const char* text : {"--l0", "--theta0-deg", "--min-fold-deg", "--posture", "--knee", "--trajectory", "--sea",
                           "--sea-initial", "omega_n_hz=W,xi=X,ks=K,rho=R", "wn_hz", "[m]", "[m/s]", "[deg]"}) {
    EXPECT_NE(run.out.find(text), std::string::npos) << text;
  }
}

TEST(TrialCli, BadArgumentsPrintOneLineNamingThemAndExitTwo) {
  struct Case {
    std::string args;
    std::vector<std::string> mentions;  // what the message must name: the argument, and the value where useful
  };
  const std::string b = kDesign4 + " ";
  const std::vector<Case> cases{
      {"--u 1.95 --v 0.08 --theta0-deg 35.9", {"--l0"}},
      {"--l0 abc --u 1.95 --v 0.08 --theta0-deg 35.9", {"--l0", "abc"}},
      {"--l0 0 --u 1.95 --v 0.08 --theta0-deg 35.9", {"--l0", "0"}},
      {"--l0 -1 --u 1.95 --v 0.08 --theta0-deg 35.9", {"--l0", "-1"}},
      {"--l0 0.363 --u 1.95 --v 0.08 --theta0-deg 90", {"--theta0-deg", "90"}},
      {"--l0 0.363 --u 1.95 --v 0.08", {"--theta0-deg"}},
      {b + "--mass 0", {"--mass", "0"}},
      {b + "--g -9.81", {"--g", "-9.81"}},
      {b + "--knee sideways", {"--knee", "sideways"}},
      {b + "--posture foo", {"--posture", "foo"}},
      {b + "--min-fold-deg 0", {"--min-fold-deg", "0"}},
      {b + "--min-fold-deg 180", {"--min-fold-deg", "180"}},
      {b + "--sea-initial maybe", {"--sea-initial", "maybe"}},
      {b + "--trajectory /nonexistent-dir/t.csv", {"--trajectory", "/nonexistent-dir/t.csv"}},
      // Malformed --sea values.
      {b + "--sea wn_hz=35,xi=0.65,ks=100", {"--sea", "rho", "missing"}},
      {b + "--sea ''", {"--sea", "an empty value is not allowed"}},
      {b + "--sea wn_hz=35,xi=0.65,ks,rho=5", {"--sea"}},
      {b + "--sea wn_hz=35,xi=0.65,ks=,rho=5", {"--sea", "ks"}},
      {b + "--sea wn_hz=fast,xi=0.65,ks=100,rho=5", {"--sea", "wn_hz", "fast"}},
      {b + "--sea wn_hz=35,xi=0.65,ks=100,rho=5x", {"--sea", "rho", "5x"}},
      {b + "--sea wn_hz=0,xi=0.65,ks=100,rho=5", {"--sea", "wn_hz", "0"}},
      {b + "--sea wn_hz=-35,xi=0.65,ks=100,rho=5", {"--sea", "wn_hz", "-35"}},
      {b + "--sea wn_hz=35,xi=0,ks=100,rho=5", {"--sea", "xi", "0"}},
      {b + "--sea wn_hz=35,xi=-0.65,ks=100,rho=5", {"--sea", "xi", "-0.65"}},
      {b + "--sea wn_hz=35,xi=0.65,ks=-1,rho=5", {"--sea", "ks", "-1"}},
      {b + "--sea wn_hz=35,xi=0.65,ks=100,rho=-0.5", {"--sea", "rho", "-0.5"}},
      {b + "--sea wn_hz=35,xi=0.65,ks=100,rho=5,kp=3", {"--sea", "kp"}},
      {b + "--sea wn_hz=35,xi=0.65,ks=100,rho=5,rho=6", {"--sea", "rho"}},
  };
  for (const Case& c : cases) {
    const seareq::test::RunResult run = run_seareq("trial " + c.args);
    EXPECT_EQ(run.status, 2) << c.args;
    EXPECT_EQ(run.out, "") << c.args;
    const auto lines = lines_of(run.err);
    ASSERT_EQ(lines.size(), 1u) << c.args << "\n" << run.err;
    for (const std::string& mention : c.mentions)
      EXPECT_NE(lines[0].find(mention), std::string::npos) << c.args << ": " << lines[0] << " lacks " << mention;
  }
}

}  // namespace
