// The report built from a tiny synthetic results directory: every grid point, sample and instant is drawn,
// and a missing or malformed file is one InputError line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "support/files.hpp"

#include "seareq/core/error.hpp"
#include "seareq/io/config.hpp"
#include "seareq/report/figures.hpp"
#include "seareq/report/report.hpp"
#include "seareq/report/results_dir.hpp"
#include "support/files.hpp"

namespace seareq::report {
namespace {

namespace fs = std::filesystem;

using test::count_of;

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// Three samples (one failed at the SLIP stage), a 3 × 2 round, one ωn pair of trajectories, 4 joint instants.
fs::path synthetic_dir(const std::string& name) {
  // Per process: other checkouts on the same machine run these tests at the same time.
  const fs::path dir = fs::temp_directory_path() / ("seareq_report_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  write(dir / "requirements.json", R"({
  "requirements": {"omega_n_hz": {"min": 35, "direction": "higher_is_harder", "round": "I", "bandwidth_hz_min": 57.8},
                   "xi": {"min": 0.65, "direction": "higher_is_harder", "round": "I"}},
  "statement": "ωn ≥ 35 Hz, ξ ≥ 0.65",
  "rounds": [{"name": "I", "file": "round-I.csv", "swept": ["omega_n_hz", "xi"], "ran": true,
              "ranges": {"omega_n_hz": [10, 60, 3], "xi": [0.3, 1.0, 2]}, "fixed": {"ks": 100, "rho": 5},
              "criterion": {"kind": "reduction_min", "value": 0.939, "threshold_m": 0.0005},
              "chosen": {"omega_n_hz": 35, "xi": 1.0, "worst_rmse_m": 0.0004, "demand": 1.5},
              "pareto": [{"omega_n_hz": 35, "xi": 1.0, "worst_rmse_m": 0.0004, "demand": 1.5},
                         {"omega_n_hz": 60, "xi": 0.3, "worst_rmse_m": 0.0003, "demand": 1.0}]},
             {"name": "II", "file": "round-II.csv", "swept": ["ks", "rho"], "ran": false, "skipped_because": "test"}],
  "joint_envelopes": {"ankle": {"peak_torque_nm": 9, "peak_speed_rad_s": 8}, "knee": {"peak_torque_nm": 16,
                      "peak_speed_rad_s": 8}, "hip": {"peak_torque_nm": 11, "peak_speed_rad_s": 14}},
  "counts": {"samples": 3, "slip": {"ok": 2, "no_symmetric_k": 1}, "leg": {"ok": 1, "unreachable": 1}, "vaulting": 0}
})");
  write(dir / "samples.csv",
        "id,l0_m,u_m_s,v_m_s,theta0_deg,slip_status,k_opt_n_per_m,stance_time_s,r_min_m,vaulting,leg_status,peak_torque_ankle_nm,"
        "peak_torque_knee_nm,peak_torque_hip_nm\n"
        "1,0.35,2,0.1,40,ok,5000,0.2,0.3,false,ok,1,2,3\n"
        "2,0.38,2.5,-1,37,ok,4000,0.2,0.3,false,unreachable,,,\n"
        "3,0.39,1.7,0.5,44,no_symmetric_k,,,,,not_run,,,\n");
  std::string round = "omega_n_hz,xi,ks,rho,rmse_m,rmse_max_m,rmse_p95_m,n_ok,n_failed,worst_ids\n";
  for (double w : {10.0, 35.0, 60.0})
    for (double xi : {0.3, 1.0})
      round += std::to_string(w) + "," + std::to_string(xi) + ",100,5," + std::to_string(0.01 / w / (1 + xi)) +
               ",0.001,0.001,1,0,1\n";
  write(dir / "round-I.csv", round);
  std::string traj = "sample_id,role,omega_n_hz,xi,ks,rho,basis,sea_status,t_s,y_ideal_m,y_sea_m\n";
  for (const char* role : {"typical", "worst"})
    for (double w : {10.0, 60.0})
      for (int n = 0; n < 4; ++n)
        traj += std::string(role == std::string("typical") ? "1," : "1,") + role + "," + std::to_string(w) +
                ",1,100,5,chosen,ok," + std::to_string(0.05 * n) + ",0.3,0.29\n";
  write(dir / "trajectories.csv", traj);
  write(dir / "joints.csv",
        "sample_id,t_s,speed_ankle_rad_s,torque_ankle_nm,speed_knee_rad_s,torque_knee_nm,speed_hip_rad_s,torque_hip_nm\n"
        "1,0,-6,1,6,1.5,7,1.6\n1,0.05,-3,5,3,8,2,4\n1,0.1,0,9,0,16,0,11\n1,0.15,5,2,-5,3,-4,2\n");
  return dir;
}

// A leg-design round over the coupled rule's λ compares posture rules: under its heat map a table states each
// rule's reachable fraction at each value of the other axis, read from round-<name>.csv; a round over lengths
// compares no rules and has none.
TEST(Report, ALegDesignRoundOverPostureRulesTabulatesTheReachableFractionPerRule) {
  const std::string header = "omega_n_hz,xi,ks,rho,robot.ankle_knee_ratio,robot.min_fold_deg,n_slip_ok,n_ok,reachable_fraction\n";
  RoundTable round;
  round.name = "rules";
  round.x_key = "robot.ankle_knee_ratio";
  round.y_key = "robot.min_fold_deg";
  round.info = {{"design", true}, {"repeat", nullptr}};
  round.grid = parse_csv(header + "35,0.65,100,5,-0.5,10,12,9,0.75\n35,0.65,100,5,-0.5,20,12,6,0.5\n"
                                  "35,0.65,100,5,1,10,12,3,0.25\n35,0.65,100,5,1,20,12,1,0.0833\n",
                         "round-rules.csv", {});
  const std::string html = design_figure(round, 1);
  EXPECT_EQ(count_of(html, "<table id=\"posture-table-rules\""), 1u);
  EXPECT_EQ(count_of(html, "<tr class=\"posture-rule\""), 2u);
  const std::size_t curled = html.find("<tr class=\"posture-rule\" data-ratio=\"-0.5\">");
  const std::size_t panto = html.find("<tr class=\"posture-rule\" data-ratio=\"1\">");
  ASSERT_NE(curled, std::string::npos) << html;
  ASSERT_NE(panto, std::string::npos) << html;
  EXPECT_LT(curled, panto);  // rules in ascending λ
  const std::string panto_row = html.substr(panto, html.find("</tr>", panto) - panto);
  EXPECT_NE(panto_row.find("pantograph's shape"), std::string::npos) << panto_row;
  EXPECT_NE(panto_row.find("data-reachable-fraction=\"0.25\">25 %"), std::string::npos) << panto_row;
  EXPECT_NE(panto_row.find("data-reachable-fraction=\"0.0833\">8.33 %"), std::string::npos) << panto_row;
  EXPECT_LT(panto_row.find("0.25"), panto_row.find("0.0833"));  // columns in ascending fold margin
  EXPECT_NE(html.find("robot.min_fold_deg = 20"), std::string::npos);

  RoundTable lengths = round;
  lengths.x_key = "robot.links[2].length_m";
  lengths.grid = parse_csv("omega_n_hz,xi,ks,rho,robot.links[2].length_m,robot.min_fold_deg,n_slip_ok,n_ok,reachable_fraction\n"
                           "35,0.65,100,5,0.2,10,12,9,0.75\n",
                           "round-rules.csv", {});
  EXPECT_EQ(count_of(design_figure(lengths, 1), "posture-table"), 0u);
}

TEST(Report, DrawsEveryDataElementOfTheFiles) {
  const fs::path dir = synthetic_dir("counts");
  const std::string html = report_html(read_results_dir(dir));
  EXPECT_EQ(count_of(html, "<rect class=\"cell\" "), 6u);           // 3 × 2 grid of round I
  // RMSE = 0.01/(ωn (1 + ξ)) against the threshold 0.5 mm: all but (10 Hz, 0.3) meet it, hatched.
  EXPECT_EQ(count_of(html, "<rect class=\"meets\" "), 5u);
  EXPECT_EQ(count_of(html, "data-round=\"I\""), 6u + 1u + 5u);      // the cells, the round table's row, the hatches
  EXPECT_EQ(count_of(html, "<line class=\"threshold\" data-threshold-m=\"5e-04\""), 1u);  // attr(): shortest round-trip
  EXPECT_EQ(count_of(html, "<circle class=\"pareto\" "), 2u);
  EXPECT_EQ(count_of(html, "<rect class=\"chosen\" "), 1u);
  EXPECT_EQ(count_of(html, "class=\"colorbar-step\""), 64u);
  EXPECT_EQ(count_of(html, "class=\"sample\" "), 6u * 3u);  // six pairwise panels × three samples
  EXPECT_EQ(count_of(html, "<circle class=\"sample\" "), 6u);  // the ok sample; the failed ones have other shapes
  EXPECT_EQ(count_of(html, "data-status=\"slip no_symmetric_k\""), 6u + 1u);  // points and the legend swatch
  EXPECT_EQ(count_of(html, "<circle class=\"point\" "), 3u * 4u);   // three joints × four instants
  EXPECT_EQ(count_of(html, "<rect class=\"envelope\" "), 3u);
  EXPECT_EQ(count_of(html, "class=\"trajectory sea\""), 4u);
  EXPECT_EQ(count_of(html, "class=\"trajectory ideal\""), 2u);
  EXPECT_EQ(count_of(html, "class=\"error sea\""), 4u);  // the tracking error of each SEA line
  // Time axes end at the stance time (the last instant, 0.15 s).
  EXPECT_EQ(count_of(html, "data-t-end-ms=\"150"), 4u);
  // Without config.toml the studied table is a note, not an error.
  EXPECT_NE(html.find("config.toml is absent"), std::string::npos);
  EXPECT_EQ(count_of(html, "<tr class=\"requirement\""), 4u);
  EXPECT_NE(html.find("skipped: test"), std::string::npos);
  // Self-contained: nothing is fetched.
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http://", html.find("<body")), html.find("http://www.w3.org/2000/svg", html.find("<body")));
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
}

// A synthetic results directory whose round I names a frontier file with the given content.
fs::path with_frontier_file(const std::string& name, const std::string& frontier_csv) {
  const fs::path dir = synthetic_dir(name);
  std::string text = seareq::test::read_file(dir / "requirements.json");
  text.replace(text.find("\"file\": \"round-I.csv\","), 22, "\"file\": \"round-I.csv\", \"frontier_file\": \"round-I-frontier.csv\",");
  write(dir / "requirements.json", text);
  write(dir / "round-I-frontier.csv", frontier_csv);
  return dir;
}

// A verdict that failed SEA runs decide is named in the round's caption, with its line, value and sample ids.
TEST(Report, HeatmapCaptionNamesVerdictsDecidedByFailedRuns) {
  const fs::path dir = with_frontier_file("failed_decided",
        "fixed_param,fixed_value,param,crossing,ci95_lo,ci95_hi,status,failed_decided\n"
        "xi,0.3,omega_n_hz,30,28,32,crossed,35:4 17;60:17\n"
        "xi,1,omega_n_hz,20,,,crossed,\n");
  const std::string html = report_html(read_results_dir(dir));
  EXPECT_EQ(count_of(html, "class=\"failed-decided\""), 1u);
  EXPECT_NE(html.find("Verdicts decided by failed SEA runs (counted with their held last position): at ξ = 0.3: "
                      "ωn = 35 Hz (samples 4 17), ωn = 60 Hz (samples 17)."),
            std::string::npos)
      << html.substr(html.find("<figcaption><b>Fig. 1"), 1200);
}

// The frontier is drawn through the frontier file's refined crossings only, joined when they lie on one grid
// cell: on the 3 × 2 grid, the crossings along ωn at ξ = 0.3 and ξ = 1 share the cell [10, 35] × [0.3, 1] and form
// one segment; the crossing along ξ at 60 Hz lies on another cell alone (a dot); edges and lines without a bound
// add nothing. Without spectrum.csv the frequency figure says so instead of drawing spectra.
TEST(Report, FrontierJoinsTheCrossingsCellByCell) {
  const fs::path dir = with_frontier_file("frontier",
        "fixed_param,fixed_value,param,crossing,ci95_lo,ci95_hi,status\n"
        "xi,0.3,omega_n_hz,30,28,32,crossed\n"
        "xi,1,omega_n_hz,20,,,crossed_more_than_once\n"
        "omega_n_hz,10,xi,,,,holds_nowhere\n"
        "omega_n_hz,35,xi,0.3,,,holds_everywhere\n"
        "omega_n_hz,60,xi,0.5,0.4,0.6,crossed\n");
  const std::string html = report_html(read_results_dir(dir));
  const std::size_t p = html.find("<path class=\"frontier\" data-round=\"I\" d=\"");
  ASSERT_NE(p, std::string::npos);
  const std::string d = html.substr(p, html.find("\"/>", p) - p);
  EXPECT_EQ(count_of(d, "M"), 2u) << d;  // two chains
  EXPECT_EQ(count_of(d, "L"), 2u) << d;  // a segment, and the lone crossing as a dot
  EXPECT_EQ(count_of(html, "<path class=\"frontier\" "), 1u);
  // The lookup figure plots ωn_min against ξ from the frontier file? Only for a refined requirement: here none is.
  EXPECT_NE(html.find("No lookup figure"), std::string::npos);
  EXPECT_NE(html.find("has no spectrum.csv"), std::string::npos);
  // A frontier line along a parameter the round did not sweep is a malformed file.
  write(dir / "round-I-frontier.csv", "fixed_param,fixed_value,param,crossing,ci95_lo,ci95_hi,status\nks,1,rho,2,,,crossed\n");
  try {
    read_results_dir(dir);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("round-I-frontier.csv: line 2: a line along 'rho' at 'ks'"), std::string::npos) << e.what();
  }
}

// The lookup figure marks an actuator's point with its margin to the bound interpolated at its own value of the
// other parameter: given (`seareq report --actuator`), or from the config's [actuator.*] tables when they fix it.
TEST(Report, LookupMarksTheActuatorWithItsMargin) {
  const fs::path dir = with_frontier_file("actuator_mark",
        "fixed_param,fixed_value,param,crossing,ci95_lo,ci95_hi,status\n"
        "xi,0.3,omega_n_hz,30,28,32,crossed\n"
        "xi,1,omega_n_hz,20,18,22,crossed\n");
  std::string text = seareq::test::read_file(dir / "requirements.json");
  text.replace(text.find("\"ran\": true,"), 13, "\"ran\": true, \"lookup\": true,");
  write(dir / "requirements.json", text);
  const auto number_after = [](const std::string& html, std::size_t from, const std::string& name) {
    const std::size_t a = html.find(name + "=\"", from);
    return std::stod(html.substr(a + name.size() + 2));
  };
  ResultsData data = read_results_dir(dir);
  const actuator::SeaParams sea{2.0 * 3.14159265358979323846 * 40.0, 0.65, 100.0, 5.0};
  data.actuators = actuator_points(sim::paper_actuators(sea, sea), "x.toml", 3);
  ASSERT_EQ(data.actuators.size(), 1u);
  EXPECT_EQ(data.actuators[0].label, "ankle and knee (x.toml)");
  std::string html = report_html(data);
  std::size_t p = html.find("<circle class=\"actuator-point\"");
  ASSERT_NE(p, std::string::npos) << "no actuator point";
  EXPECT_EQ(count_of(html, "<circle class=\"actuator-point\""), 1u + 1u);  // the point and its legend mark
  // ξ = 0.65 lies halfway between the crossings 30 Hz (ξ 0.3) and 20 Hz (ξ 1): ωn_min = 25 Hz, margin 40/25.
  EXPECT_DOUBLE_EQ(number_after(html, p, "data-at"), 0.65);
  EXPECT_NEAR(number_after(html, p, "data-value"), 40.0, 1e-12);
  EXPECT_NEAR(number_after(html, p, "data-bound"), 25.0, 1e-12);
  EXPECT_NEAR(number_after(html, p, "data-margin"), 1.6, 1e-12);
  EXPECT_NE(html.find("ankle and knee (x.toml): ωn 40 against ωn_min 25 at its ξ = 0.65, margin 1.6 (meets it)"),
            std::string::npos);
  // Outside the panel's range (ξ = 2): not drawn.
  data.actuators[0].values[1] = 2.0;
  EXPECT_EQ(count_of(report_html(data), "<circle class=\"actuator-point\""), 0u);
  // The config's tables, when they set every value (here a parametric [actuator.all]).
  study::StudyConfig config = study::paper_study();
  for (int j = 0; j < 2; ++j) {
    config.actuators.joints[j].omega_n_hz = 40.0;
    config.actuators.joints[j].xi = 0.65;
    config.actuators.joints[j].ks_nm_per_rad = 100.0;
    config.actuators.joints[j].rho_per_s = 5.0;
  }
  write(dir / "config.toml", io::to_toml(config));
  write_report(dir);
  html = seareq::test::read_file(dir / "report.html");
  p = html.find("<circle class=\"actuator-point\"");
  ASSERT_NE(p, std::string::npos);
  EXPECT_NE(html.find("data-label=\"ankle and knee ([actuator.*] of the study config)\""), std::string::npos);
  EXPECT_NEAR(number_after(html, p, "data-margin"), 1.6, 1e-12);
  // The paper's config leaves the values to its rounds: no point.
  write(dir / "config.toml", io::to_toml(study::paper_study()));
  write_report(dir);
  EXPECT_EQ(count_of(seareq::test::read_file(dir / "report.html"), "<circle class=\"actuator-point\""), 0u);
}

// The torque–speed figure: the study's SEA envelope (requirements.json, actuator_envelopes) with its limits' line,
// and a given actuator's line (`seareq report --actuator`), its axes widened to the actuator's peak torque and
// no-load speed so that the line lies inside the panel (the stances here peak at 16 N·m and 14 rad/s).
TEST(Report, TheTorqueSpeedFigureDrawsTheSeaEnvelopeAndAGivenActuatorsLine) {
  const fs::path dir = synthetic_dir("torque_speed");
  std::string text = seareq::test::read_file(dir / "requirements.json");
  text.replace(text.find("\"counts\":"), 9,
               "\"actuator_envelopes\": {\"knee\": {\"peak_spring_torque_nm\": 12, \"peak_motor_speed_rad_s\": 9, "
               "\"limits\": {\"peak_torque_nm\": 14, \"no_load_speed_rad_s\": 11}}}, \"counts\":");
  write(dir / "requirements.json", text);
  const std::string plain = report_html(read_results_dir(dir));
  EXPECT_EQ(count_of(plain, "data-joint=\"knee\" data-peak-spring-torque-nm=\"12\" data-peak-motor-speed-rad-s=\"9\""), 1u);
  EXPECT_EQ(count_of(plain, "<rect class=\"sea-envelope\" "), 1u);  // the knee alone is a SEA here
  EXPECT_EQ(count_of(plain, "<polyline class=\"torque-speed-line\" data-joint=\"knee\""), 2u);  // driving, braking
  EXPECT_EQ(count_of(plain, "torque-speed-line given"), 0u);

  const actuator::SeaParams sea{2.0 * 3.14159265358979323846 * 40.0, 0.65, 100.0, 5.0};
  sim::ActuatorSet given = sim::paper_actuators(sea, sea);
  given.joints[1].parametric.limits = {40.0, 25.0, 0.0};  // the knee: 40 N·m, 25 rad/s; the ankle unlimited
  write_report(dir, {}, given, "my <drive>.toml");
  const std::string html = seareq::test::read_file(dir / "report.html");
  EXPECT_EQ(count_of(html, "<polyline class=\"torque-speed-line given\" data-joint=\"knee\""), 2u);
  EXPECT_EQ(count_of(html, "<polyline class=\"torque-speed-line given\" "), 2u);  // none at the ankle
  EXPECT_NE(html.find("The long-dashed green lines are the torque the given actuator (my &lt;drive&gt;.toml)"),
            std::string::npos);
  EXPECT_EQ(html.find("my <drive>"), std::string::npos);
  // Every point of the given line inside its panel's frame (x from 80 + 370 k, 265 wide; y from 40, 270 high):
  // the clamped ±40 N·m and the zero at ±25 rad/s lie far outside the stances' own range.
  std::size_t at = 0;
  int lines = 0;
  while ((at = html.find("<polyline class=\"torque-speed-line given\"", at)) != std::string::npos) {
    at = html.find("points=\"", at) + 8;
    std::istringstream points(html.substr(at, html.find('"', at) - at));
    double x = 0.0, y = 0.0, y_lo = 1e9, y_hi = -1e9;
    char comma = 0;
    while (points >> x >> comma >> y) {
      EXPECT_GE(x, 370.0 + 80.0 - 0.05);
      EXPECT_LE(x, 370.0 + 80.0 + 265.0 + 0.05);
      EXPECT_GE(y, 40.0 - 0.05);
      EXPECT_LE(y, 40.0 + 270.0 + 0.05);
      y_lo = std::min(y_lo, y);
      y_hi = std::max(y_hi, y);
    }
    EXPECT_GT(y_hi - y_lo, 100.0) << "the line spans the peak torque to zero";
    ++lines;
  }
  EXPECT_EQ(lines, 2);
}

TEST(Report, StudiedTableShowsTheRunsConfig) {
  const fs::path dir = synthetic_dir("studied");
  write(dir / "config.toml", io::to_toml(study::paper_study()));
  write_report(dir);
  const std::string html = test::read_file(dir / "report.html");
  ASSERT_NE(html.find("<table id=\"studied-table\""), std::string::npos);
  EXPECT_EQ(html.find("config.toml is absent"), std::string::npos);
  EXPECT_NE(html.find("foot, shin, thigh: L = 0.25, 0.25, 0.25 m; m = 0.5, 0.5, 0.5 kg"), std::string::npos);
  EXPECT_NE(html.find("pantograph (foot parallel to thigh), knee forward"), std::string::npos);
  EXPECT_NE(html.find("10°: reachable leg length 0.2575 m ≤ r &lt; 0.75 m"), std::string::npos);
  EXPECT_NE(html.find("kp = 400 1/s², kd = 40 1/s"), std::string::npos);
  EXPECT_NE(html.find("l0 ∈ [0.35, 0.4] m; u ∈ [1.5, 3] m/s; v ∈ [−1.75, 0.5] m/s; θ0 ∈ [35, 45] deg"),
            std::string::npos);
  EXPECT_NE(html.find("ihs, N = 300, seed 1, duplication D = 5, cell centres"), std::string::npos);
  EXPECT_NE(html.find("criterion: pooled RMSE ≤ (1 − 0.939) × its value at the least demanding corner of this "
                      "round&#39;s grid"),
            std::string::npos);
  EXPECT_NE(html.find("criterion: pooled RMSE ≤ (1 − 0.939) × its value at round I&#39;s reference point"),
            std::string::npos);
  EXPECT_NE(html.find("criterion: pooled RMSE ≤ the threshold round II held its requirement to"), std::string::npos);
  EXPECT_EQ(count_of(html, "a lookup (maps the trade-off, sets no requirement)"), 1u);  // round IV
  EXPECT_EQ(count_of(html, "<tr class=\"studied\" data-group=\"criteria\" data-key=\"rounds\""), 4u);  // rounds I–IV
}

// A statistic other than the pooled RMSE and an explicit reference are what the table states, not the defaults.
TEST(Report, StudiedTableStatesTheStatisticAndAnExplicitReference) {
  const fs::path dir = synthetic_dir("studied_statistic");
  study::StudyConfig config = study::paper_study();
  config.rounds[0].criterion.statistic = study::Statistic::p95;
  config.rounds[0].criterion.reference[static_cast<int>(study::SeaParam::omega_n)] = 12.5;
  config.rounds[1].criterion.statistic = study::Statistic::max;
  write(dir / "config.toml", io::to_toml(config));
  write_report(dir);
  const std::string html = test::read_file(dir / "report.html");
  EXPECT_NE(html.find("criterion: 95th percentile of the per-sample RMSE ≤ (1 − 0.939) × its value at the reference "
                      "point omega_n_hz = 12.5"),
            std::string::npos);
  EXPECT_NE(html.find("criterion: worst per-sample RMSE ≤ (1 − 0.939) × its value at round I&#39;s reference point"),
            std::string::npos);
}

TEST(Report, MalformedConfigIsOneInputErrorNamingIt) {
  const fs::path dir = synthetic_dir("bad_config");
  write(dir / "config.toml", "[robot]\nbody_mass_kg = -3\n");
  std::string e;
  try {
    write_report(dir);
  } catch (const InputError& error) {
    e = error.what();
  }
  EXPECT_NE(e.find("config.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("body_mass_kg"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir / "report.html"));
}

TEST(Report, WriteReportCreatesTheFile) {
  const fs::path dir = synthetic_dir("write");
  EXPECT_EQ(write_report(dir), dir / "report.html");
  EXPECT_GT(fs::file_size(dir / "report.html"), 1000u);
  EXPECT_FALSE(fs::exists(dir / "report.html.partial"));
}

std::string error_of(const fs::path& dir) {
  try {
    write_report(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Report, MissingFileIsOneInputErrorLine) {
  const fs::path dir = synthetic_dir("missing");
  fs::remove(dir / "joints.csv");
  const std::string e = error_of(dir);
  EXPECT_NE(e.find("joints.csv"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir / "report.html"));
}

TEST(Report, MalformedFilesNameFileAndLine) {
  const fs::path dir = synthetic_dir("malformed");
  // The complete grid with one bad number, so that the number check, not the grid-size check, speaks.
  std::string grid = seareq::test::read_file(dir / "round-I.csv");
  const std::size_t header_end = grid.find('\n'), row_end = grid.find('\n', header_end + 1);
  const std::string header = grid.substr(0, header_end);
  std::string row = grid.substr(header_end + 1, row_end - header_end - 1);
  std::size_t column = 0;
  for (std::size_t p = 0; p < header.find("rmse_m"); ++p) column += header[p] == ',';
  std::size_t start = 0;
  for (std::size_t k = 0; k < column; ++k) start = row.find(',', start) + 1;
  row.replace(start, row.find(',', start) == std::string::npos ? std::string::npos : row.find(',', start) - start, "abc");
  write(dir / "round-I.csv", header + "\n" + row + grid.substr(row_end));
  std::string e = error_of(dir);
  EXPECT_NE(e.find("round-I.csv: line 2, column 'rmse_m': 'abc' is not a finite number"), std::string::npos) << e;
  write(dir / "round-I.csv", "omega_n_hz,xi,ks,rho,rmse_m\n10,0.3,100\n");
  e = error_of(dir);
  EXPECT_NE(e.find("line 2 has 3 fields; expected 5"), std::string::npos) << e;
  write(dir / "requirements.json", "{\"requirements\": ");
  e = error_of(dir);
  EXPECT_NE(e.find("requirements.json: not valid JSON"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  write(dir / "requirements.json", "{\"requirements\": {}, \"rounds\": 3, \"joint_envelopes\": {}, \"counts\": {}}");
  e = error_of(dir);
  EXPECT_NE(e.find("requirements.json"), std::string::npos) << e;
  EXPECT_NE(error_of(dir / "nonexistent").find("not a directory"), std::string::npos);
}

// What `seareq report` reads is checked (issue 12): names confined to the directory, finite numbers, complete
// files and grids.
TEST(Report, ARoundFileOutsideTheDirectoryIsRefused) {
  const fs::path dir = synthetic_dir("confined");
  const std::string original = seareq::test::read_file(dir / "requirements.json");
  for (const std::string bad : {"../../../../etc/passwd", "/etc/passwd", "sub/round-I.csv", ".hidden.csv"}) {
    SCOPED_TRACE(bad);
    std::string text = original;
    text.replace(text.find("round-I.csv"), 11, bad);
    write(dir / "requirements.json", text);
    const std::string e = error_of(dir);
    EXPECT_NE(e.find("expected the name of a CSV file in the directory"), std::string::npos) << e;
    EXPECT_FALSE(fs::exists(dir / "report.html"));
  }
}

TEST(Report, NonFiniteNumbersAndTruncatedFilesAreRefused) {
  const fs::path dir = synthetic_dir("finite");
  const std::string traj = seareq::test::read_file(dir / "trajectories.csv");
  std::string inf = traj;
  inf.replace(inf.rfind("0.29"), 4, "inf");
  write(dir / "trajectories.csv", inf);
  std::string e = error_of(dir);
  EXPECT_NE(e.find("'inf' is not a finite number"), std::string::npos) << e;
  write(dir / "trajectories.csv", traj);

  const std::string round = seareq::test::read_file(dir / "round-I.csv");
  write(dir / "round-I.csv", round.substr(0, round.size() - 5));  // cut inside the last line
  e = error_of(dir);
  EXPECT_NE(e.find("round-I.csv: truncated"), std::string::npos) << e;
  write(dir / "round-I.csv", round.substr(0, round.rfind('\n', round.size() - 2) + 1));  // one grid point short
  e = error_of(dir);
  EXPECT_NE(e.find("has 5 grid points; requirements.json's ranges give 6"), std::string::npos) << e;
  write(dir / "round-I.csv", round);

  const std::string samples = seareq::test::read_file(dir / "samples.csv");
  write(dir / "samples.csv", samples.substr(0, samples.rfind('\n', samples.size() - 2) + 1));
  e = error_of(dir);
  EXPECT_NE(e.find("has 2 samples; requirements.json counts 3"), std::string::npos) << e;
  write(dir / "samples.csv", samples);
  EXPECT_EQ(error_of(dir), "");
}

TEST(Report, UserStringsAreEscaped) {
  const fs::path dir = synthetic_dir("escape");
  std::string text = seareq::test::read_file(dir / "requirements.json");
  const std::string evil = R"(<img src=x onerror=alert(1)>"&')";
  // Inserted as a JSON string (escaped for JSON), so only the HTML escaping stands between it and the page.
  for (std::size_t p = text.find("\"name\": \"I\""); p != std::string::npos; p = std::string::npos)
    text.replace(p, 11, "\"name\": " + nlohmann::json(evil).dump());
  text.replace(text.find("\"statement\": \""), 14, "\"statement\": \"<b>bold</b> ");
  write(dir / "requirements.json", text);
  const std::string html = report_html(read_results_dir(dir));
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_EQ(html.find("<b>bold"), std::string::npos);
  EXPECT_NE(html.find("&lt;img src=x onerror=alert(1)&gt;&quot;&amp;&#39;"), std::string::npos);
}

TEST(Report, AReportThatCannotBeWrittenIsAnEnvironmentError) {
  const fs::path dir = synthetic_dir("unwritable");
  fs::create_directory(dir / "report.html");
  EXPECT_THROW(write_report(dir), EnvironmentError);
  EXPECT_TRUE(fs::is_directory(dir / "report.html"));
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace seareq::report
