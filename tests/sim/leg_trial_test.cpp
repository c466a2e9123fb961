// The leg with ideal actuators (stage 3) and with SEAs (stage 4) against docs/method.md §4–5 and the SLIP stage.
#include "seareq/sim/leg_trial.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/slip_comparison.hpp"
#include "support/worked_gait.hpp"

namespace seareq::sim {
namespace {

using test::kWorked4;  // docs/method.md §4 worked example
const slip::SlipParams kWorked3{0.375, 2.25, -0.6, deg_to_rad(40.0)};  // docs/method.md §3 worked example

using test::sea_at;

SeaLegTrial sea_run(const slip::SlipParams& p, const actuator::SeaParams& sea, bool keep = false) {
  const LegSetup setup;
  const slip::SlipRecord record = slip::shoot_k(p);
  const IdealLegTrial ideal = run_ideal_leg(setup, p, record);
  EXPECT_EQ(ideal.status, LegStatus::ok);
  return run_sea_leg(setup, {sea, sea}, p, record, ideal, keep);
}

TEST(IdealLeg, WorkedExampleOfDesign4) {
  const slip::SlipRecord record = slip::shoot_k(kWorked4);
  ASSERT_EQ(record.status, slip::SlipStatus::ok);
  EXPECT_NEAR(record.k_opt_n_per_m, 544.72, 0.005);
  const IdealLegTrial trial = run_ideal_leg(LegSetup{}, kWorked4, record);
  ASSERT_EQ(trial.status, LegStatus::ok);
  EXPECT_NEAR(trial.stance_time_s, 0.23466, 5e-6);
  EXPECT_NEAR(trial.envelope.peak_torque_nm[2], 2.617, 5e-4);  // hip
  EXPECT_NEAR(trial.envelope.peak_torque_nm[0], 5.316, 5e-4);  // ankle
  EXPECT_NEAR(trial.envelope.peak_torque_nm[1], 6.750, 5e-4);  // knee
  EXPECT_EQ(trial.trajectory.size(), 200u);
}

TEST(IdealLeg, DeepCompressionOfDesign3IsUnreachable) {
  const slip::SlipRecord record = slip::shoot_k(kWorked3);
  ASSERT_EQ(record.status, slip::SlipStatus::ok);
  const IdealLegTrial trial = run_ideal_leg(LegSetup{}, kWorked3, record);
  EXPECT_EQ(trial.status, LegStatus::unreachable);
  EXPECT_LT(record.r_min_m, trial.r_reach_min_m);
}

TEST(IdealLeg, AStricterFoldLimitMakesDesign4Unreachable) {
  LegSetup setup;
  setup.posture = leg::make_pantograph(leg::KneeBranch::forward, deg_to_rad(30.0));  // reach 0.310 m > r_min 0.280 m
  const slip::SlipRecord record = slip::shoot_k(kWorked4);
  const IdealLegTrial trial = run_ideal_leg(setup, kWorked4, record);
  EXPECT_EQ(trial.status, LegStatus::unreachable);
  EXPECT_NEAR(trial.r_reach_min_m, 0.25 * std::sqrt(5.0 - 4.0 * std::cos(deg_to_rad(30.0))), 1e-12);
}

// The first test of the whole chain (docs/method.md §4): with ideal actuators the shoulder follows the SLIP stance.
TEST(IdealLeg, ShoulderFollowsTheSlipStanceOverThePaperBox) {
  const test::SlipComparison c = test::compare_with_slip(
      LegSetup{}, 20261214, 50,
      [](const slip::SlipRecord&, const IdealLegTrial& trial) { return trial.status == LegStatus::unreachable; });
  EXPECT_EQ(c.compared, 50) << "only " << c.compared << " reachable samples in " << c.drawn << " draws";
}

// The coupled posture rule (issue 14): λ = 1 is the pantograph's trial; a curling leg (λ = −0.5) reaches the
// §3 worked example the pantograph cannot, and its shoulder still follows the SLIP stance with c held at 0.
TEST(IdealLeg, CoupledRuleAtRatioOneIsThePantographTrial) {
  LegSetup coupled;
  coupled.posture = leg::make_coupled_ankle(leg::KneeBranch::forward, deg_to_rad(10.0), 1.0);
  const slip::SlipRecord record = slip::shoot_k(kWorked4);
  const IdealLegTrial a = run_ideal_leg(LegSetup{}, kWorked4, record), b = run_ideal_leg(coupled, kWorked4, record);
  ASSERT_EQ(a.status, LegStatus::ok);
  ASSERT_EQ(b.status, LegStatus::ok);
  EXPECT_NEAR(a.stance_time_s, b.stance_time_s, 1e-12);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(a.envelope.peak_torque_nm[j], b.envelope.peak_torque_nm[j], 1e-8) << j;
}

TEST(IdealLeg, CurledLegReachesTheDeepCompressionOfDesign3) {
  LegSetup setup;
  const double ratio = -0.5;
  setup.posture = leg::make_coupled_ankle(leg::KneeBranch::forward, deg_to_rad(10.0), ratio);
  const slip::SlipRecord record = slip::shoot_k(kWorked3);
  const IdealLegTrial trial = run_ideal_leg(setup, kWorked3, record);
  ASSERT_EQ(trial.status, LegStatus::ok);  // the pantograph's is unreachable (DeepCompressionOfDesign3IsUnreachable)
  EXPECT_LT(trial.r_reach_min_m, record.r_min_m);
  std::vector<double> times;
  for (const LegSample& s : trial.trajectory) times.push_back(s.t_s);
  std::vector<slip::SlipState> slip_states;
  slip::simulate_stance(kWorked3, record.k_opt_n_per_m, {}, false, times, &slip_states);
  double worst = 0.0, worst_c = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const LegSample& s = trial.trajectory[i];
    worst = std::max(worst, std::hypot(s.hip_x_m - slip_states[i][0], s.hip_y_m - slip_states[i][1]));
    worst_c = std::max(worst_c, std::abs(s.phi_rad[0] - (1.0 - ratio) * s.phi_rad[1] - ratio * s.phi_rad[2]));
  }
  EXPECT_LT(worst, 1e-8);
  EXPECT_LT(worst_c, 1e-8);
}

TEST(SeaLeg, WorkedExampleOfDesign5) {
  EXPECT_NEAR(sea_run(kWorked4, sea_at(35.0, 0.65)).rmse_m, 0.891e-3, 0.891e-6);
  EXPECT_NEAR(sea_run(kWorked4, sea_at(10.0, 0.3)).rmse_m, 8.24e-3, 8.24e-6);
}

TEST(SeaLeg, ErrorFallsMonotonicallyAsTheActuatorGetsFaster) {
  const slip::SlipParams samples[] = {kWorked4, {0.39, 2.8, 0.3, deg_to_rad(37.0)}, {0.37, 2.0, -0.1, deg_to_rad(36.0)}};
  for (const slip::SlipParams& p : samples) {
    SCOPED_TRACE(testing::Message() << "l0=" << p.l0_m << " u=" << p.u_m_s << " v=" << p.v_m_s);
    double previous = INFINITY;
    for (double hz : {10.0, 20.0, 40.0, 80.0, 160.0}) {
      const SeaLegTrial t = sea_run(p, sea_at(hz, 0.65));
      ASSERT_EQ(t.status, SeaStatus::ok) << hz << " Hz";
      EXPECT_LT(t.rmse_m, previous) << hz << " Hz";
      previous = t.rmse_m;
    }
    EXPECT_LT(previous, 2e-4);
  }
}

TEST(SeaLeg, AFastDecoupledSeaIsTheIdealActuator) {
  const SeaLegTrial t = sea_run(kWorked4, sea_at(3000.0, 1.0, 0.0, 0.0), true);
  ASSERT_EQ(t.status, SeaStatus::ok);
  EXPECT_LT(t.rmse_m, 1e-6);
  const slip::SlipRecord record = slip::shoot_k(kWorked4);
  const IdealLegTrial ideal = run_ideal_leg(LegSetup{}, kWorked4, record);
  ASSERT_EQ(t.trajectory.size(), ideal.trajectory.size());
  for (std::size_t i = 0; i < t.trajectory.size(); ++i) {
    EXPECT_NEAR(t.trajectory[i].hip_x_m, ideal.trajectory[i].hip_x_m, 1e-6);
    EXPECT_NEAR(t.trajectory[i].hip_y_m, ideal.trajectory[i].hip_y_m, 1e-6);
  }
}

// A leg that leaves its workspace is a recorded status, scored as if it had stopped where it was.
TEST(SeaLeg, LeavingTheWorkspaceIsAStatusWithAFiniteError) {
  const slip::SlipRecord record = slip::shoot_k(kWorked4);
  const IdealLegTrial ideal = run_ideal_leg(LegSetup{}, kWorked4, record);
  LegSetup strict;  // joint stops at 30°: the stance compresses past them
  strict.posture = leg::make_pantograph(leg::KneeBranch::forward, deg_to_rad(30.0));
  const auto sea = sea_at(35.0, 0.65);
  const SeaLegTrial t = run_sea_leg(strict, {sea, sea}, kWorked4, record, ideal, true);
  EXPECT_EQ(t.status, SeaStatus::left_workspace);
  EXPECT_GT(t.t_failed_s, 0.0);
  EXPECT_LT(t.t_failed_s, ideal.stance_time_s);
  EXPECT_TRUE(std::isfinite(t.rmse_m));
  EXPECT_GT(t.rmse_m, 1e-3);
  ASSERT_EQ(t.trajectory.size(), ideal.trajectory.size());
  EXPECT_EQ(t.trajectory.back().hip_y_m, t.trajectory[t.trajectory.size() - 2].hip_y_m);  // held
}

TEST(SeaLeg, UnloadedStartIsWorseThanSteady) {
  const SeaLegTrial steady = sea_run(kWorked4, sea_at(35.0, 0.65));
  const slip::SlipRecord record = slip::shoot_k(kWorked4);
  const LegSetup setup;
  const IdealLegTrial ideal = run_ideal_leg(setup, kWorked4, record);
  const auto sea = sea_at(35.0, 0.65);
  const SeaLegTrial unloaded =
      run_sea_leg(setup, {sea, sea, actuator::SeaInitial::unloaded}, kWorked4, record, ideal);
  ASSERT_EQ(unloaded.status, SeaStatus::ok);
  EXPECT_GT(unloaded.rmse_m, steady.rmse_m);
}

// Peaks are properties of the motion, not of where the steps fell: the ideal leg's envelope and the SEA
// trial's peak torques agree across tolerances whose step counts differ by 2–4× (sampled at step ends and
// instants they moved by ~4e-4 relative).
TEST(Peaks, DoNotDependOnTheStepSizes) {
  const slip::SlipRecord record = slip::shoot_k(kWorked4);
  LegSetup coarse, fine;
  fine.tolerances.abs = fine.tolerances.rel = 1e-12;
  fine.sea_tolerances.abs = fine.sea_tolerances.rel = 1e-9;
  const IdealLegTrial a = run_ideal_leg(coarse, kWorked4, record);
  const IdealLegTrial b = run_ideal_leg(fine, kWorked4, record);
  ASSERT_EQ(a.status, LegStatus::ok);
  ASSERT_GT(b.steps, 2 * a.steps);
  for (int j = 0; j < 3; ++j) {
    SCOPED_TRACE(std::string(kJointNames[j]));
    EXPECT_NEAR(a.envelope.peak_torque_nm[j], b.envelope.peak_torque_nm[j], 1e-8 * b.envelope.peak_torque_nm[j]);
    EXPECT_NEAR(a.envelope.peak_speed_rad_s[j], b.envelope.peak_speed_rad_s[j], 1e-8 * b.envelope.peak_speed_rad_s[j]);
    EXPECT_NEAR(a.envelope.peak_power_w[j], b.envelope.peak_power_w[j], 1e-8 * b.envelope.peak_power_w[j]);
  }
  const auto sea = sea_at(35.0, 0.65);
  const SeaLegTrial sa = run_sea_leg(coarse, {sea, sea}, kWorked4, record, a, /*detailed=*/true);
  const SeaLegTrial sb = run_sea_leg(fine, {sea, sea}, kWorked4, record, b, /*detailed=*/true);
  ASSERT_EQ(sa.status, SeaStatus::ok);
  ASSERT_GT(sb.steps, 2 * sa.steps);
  // τs = x1 − Ks θl cancels: θl ≈ −2.4 rad at the ankle, so |x1| ≈ 240 N·m against |τs| ≈ 5 N·m, and
  // at the SEA's 1e-6 tolerance τs is good to ~1e-6 relative (measured 6e-7 at the ankle).
  EXPECT_NEAR(sa.peak_torque_ankle_nm, sb.peak_torque_ankle_nm, 1e-5 * sb.peak_torque_ankle_nm);
  EXPECT_NEAR(sa.peak_torque_knee_nm, sb.peak_torque_knee_nm, 1e-5 * sb.peak_torque_knee_nm);
  EXPECT_EQ(run_sea_leg(coarse, {sea, sea}, kWorked4, record, a).peak_torque_knee_nm, 0.0);  // RMSE only
}

// The refined peak from 200 instants is the true one: the largest of 20 001 samples of the same run lies just
// below it. Sample id 206 of the paper study at ωn = 35 Hz, ξ = 0.3 has three nearly equal maxima of the ankle's
// |τs| (3.2111 N·m at 7 ms, 3.149 at 39 ms, 3.2100 at 65 ms); 200 instants favour the wrong one.
TEST(Peaks, TheRefinedPeakIsTheLargestOfADenseSampling) {
  const slip::SlipParams id206{0.3730833333333333, 2.8775, 0.4437500000000001, deg_to_rad(38.71666666666667)};
  for (const slip::SlipParams& p : {kWorked4, id206}) {
    SCOPED_TRACE("l0 = " + std::to_string(p.l0_m));
    const slip::SlipRecord record = slip::shoot_k(p);
    LegSetup sparse, dense;
    dense.rmse_points = 20001;
    const IdealLegTrial a = run_ideal_leg(sparse, p, record);
    const IdealLegTrial b = run_ideal_leg(dense, p, record);
    ASSERT_EQ(a.status, LegStatus::ok);
    ASSERT_EQ(a.steps, b.steps);  // the same run, sampled 200 and 20 001 times
    for (int j = 0; j < 3; ++j) {
      double densest = 0.0;
      for (const LegSample& s : b.trajectory) densest = std::max(densest, std::fabs(s.torque_nm[j]));
      EXPECT_GE(a.envelope.peak_torque_nm[j], densest * (1.0 - 1e-12)) << kJointNames[j];
      EXPECT_LT(a.envelope.peak_torque_nm[j], densest * (1.0 + 1e-6)) << kJointNames[j];
    }
    const auto sea = sea_at(35.0, 0.3);
    const SeaLegTrial sa = run_sea_leg(sparse, {sea, sea}, p, record, a, /*detailed=*/true);
    const SeaLegTrial sb = run_sea_leg(dense, {sea, sea}, p, record, b, /*detailed=*/true);
    ASSERT_EQ(sa.status, SeaStatus::ok);
    double ankle = 0.0, knee = 0.0;
    for (const SeaLegSample& s : sb.trajectory) {
      ankle = std::max(ankle, std::fabs(s.tau_ankle_nm));
      knee = std::max(knee, std::fabs(s.tau_knee_nm));
    }
    EXPECT_GE(sa.peak_torque_ankle_nm, ankle * (1.0 - 1e-12));
    EXPECT_LT(sa.peak_torque_ankle_nm, ankle * (1.0 + 1e-6));
    EXPECT_GE(sa.peak_torque_knee_nm, knee * (1.0 - 1e-12));
    EXPECT_LT(sa.peak_torque_knee_nm, knee * (1.0 + 1e-6));
  }
}

}  // namespace
}  // namespace seareq::sim
