// The report built from a tiny synthetic results directory: every grid point, sample and instant is drawn,
// and a missing or malformed file is one InputError line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "seareq/core/error.hpp"
#include "seareq/report/report.hpp"

namespace seareq::report {
namespace {

namespace fs = std::filesystem;

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// Three samples (one failed at the SLIP stage), a 3 × 2 round, one ωn pair of trajectories, 4 joint instants.
fs::path synthetic_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("seareq_report_test_" + name);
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

TEST(Report, DrawsEveryDataElementOfTheFiles) {
  const fs::path dir = synthetic_dir("counts");
  const std::string html = report_html(read_results_dir(dir));
  EXPECT_EQ(count(html, "<rect class=\"cell\" "), 6u);           // 3 × 2 grid of round I
  EXPECT_EQ(count(html, "data-round=\"I\""), 6u + 1u);           // the cells and the round table's row
  EXPECT_EQ(count(html, "<circle class=\"pareto\" "), 2u);
  EXPECT_EQ(count(html, "<rect class=\"chosen\" "), 1u);
  EXPECT_EQ(count(html, "class=\"colorbar-step\""), 64u);
  EXPECT_EQ(count(html, "<circle class=\"sample\" "), 6u * 3u);  // six pairwise panels × three samples
  EXPECT_EQ(count(html, "data-status=\"slip no_symmetric_k\""), 6u + 1u);  // points and the legend swatch
  EXPECT_EQ(count(html, "<circle class=\"point\" "), 3u * 4u);   // three joints × four instants
  EXPECT_EQ(count(html, "<rect class=\"envelope\" "), 3u);
  EXPECT_EQ(count(html, "class=\"trajectory sea\""), 4u);
  EXPECT_EQ(count(html, "class=\"trajectory ideal\""), 2u);
  EXPECT_EQ(count(html, "<tr class=\"requirement\""), 4u);
  EXPECT_NE(html.find("skipped: test"), std::string::npos);
  // Self-contained: nothing is fetched.
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http://", html.find("<body")), html.find("http://www.w3.org/2000/svg", html.find("<body")));
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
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
  write(dir / "round-I.csv", "omega_n_hz,xi,ks,rho,rmse_m\n10,0.3,100,5,abc\n");
  std::string e = error_of(dir);
  EXPECT_NE(e.find("round-I.csv: line 2, column 'rmse_m': 'abc' is not a number"), std::string::npos) << e;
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

}  // namespace
}  // namespace seareq::report
