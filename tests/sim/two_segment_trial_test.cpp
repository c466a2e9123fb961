// The two-segment leg (shank and thigh, joints knee and hip: leg/two_link.hpp) through stages 3 and 4, against
// facts that do not come from the leg code: the SLIP stance (the ideal leg's hip follows it whatever the link
// masses), the statics of a massless leg (a radial spring force needs no hip torque, and the knee carries the
// force's moment about it), the SEA leg tending to the ideal leg, and the per-joint actuator path reproducing
// run_sea_leg bit for bit as it does for three links.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "seareq/core/units.hpp"
#include "seareq/leg/two_link.hpp"
#include "seareq/sim/actuated_trial.hpp"
#include "seareq/sim/leg_trial.hpp"
#include "support/slip_comparison.hpp"
#include "support/worked_gait.hpp"

namespace seareq::sim {
namespace {

using test::kWorked4;  // docs/method.md §4 worked example

// Shank and thigh of the paper's link size, as uniform rods (so the links have inertia).
LegSetup two_segment(double link_mass_kg = 0.5) {
  LegSetup setup;
  const leg::Link link = leg::make_link(0.25, link_mass_kg, leg::MassModel::uniform_rod);
  setup.chain = leg::make_chain<2>({link, link}, 3.0, 9.81);
  return setup;
}

TEST(TwoSegmentLeg, ShoulderFollowsTheSlipStanceOverThePaperBox) {
  const LegSetup setup = two_segment();
  ASSERT_NE(setup.chain.two(), nullptr);
  const test::SlipComparison c = test::compare_with_slip(
      setup, 20261221, 30,
      [](const slip::SlipRecord& record, const IdealLegTrial& trial) {
        // Two 0.25 m links fold to r = 0.5 sin 5° = 0.0436 m: only the box's deepest stances are out of reach.
        if (trial.status != LegStatus::unreachable) return false;
        EXPECT_LT(record.r_min_m, 0.5 * std::sin(deg_to_rad(5.0)));
        return true;
      },
      [](const IdealLegTrial& trial) {
        for (const LegSample& s : trial.trajectory) {
          EXPECT_EQ(s.torque_nm[0], 0.0);  // no ankle
          EXPECT_EQ(s.phi_rad[0], 0.0);
        }
        EXPECT_EQ(trial.envelope.peak_torque_nm[0], 0.0);
        EXPECT_GT(trial.envelope.peak_torque_nm[1], 0.0);
      });
  EXPECT_EQ(c.compared, 30) << "only " << c.compared << " samples with a gait in " << c.drawn << " draws";
}

TEST(TwoSegmentLeg, MasslessLegCarriesTheSpringForceAsStatics) {
  // Links of 1 µg: the controller's torques are the statics of the spring force F = k (l0 − r) r̂ on the body.
  const LegSetup setup = two_segment(1e-9);
  const slip::SlipRecord record = slip::shoot_k(kWorked4);
  const IdealLegTrial trial = run_ideal_leg(setup, kWorked4, record);
  ASSERT_EQ(trial.status, LegStatus::ok);
  const leg::ChainModel<2>& chain = *setup.chain.two();
  double worst_hip = 0.0, worst_knee = 0.0, largest_knee = 0.0;
  for (const LegSample& s : trial.trajectory) {
    const Eigen::Vector2d hip(s.hip_x_m, s.hip_y_m);
    const double r = hip.norm();
    const Eigen::Vector2d force = record.k_opt_n_per_m * (kWorked4.l0_m - r) * hip / r;
    const Eigen::Vector2d knee = joint_positions(chain, leg::Vec<2>(s.phi_rad[1], s.phi_rad[2]))[1];
    // τ_hip = −p_hip × F = 0 for a radial force; τ_knee = −p_knee × F (Q = Jᵀ F, τ = −Σ Q).
    const double knee_moment = -(knee.x() * force.y() - knee.y() * force.x());
    worst_hip = std::max(worst_hip, std::abs(s.torque_nm[2]));
    worst_knee = std::max(worst_knee, std::abs(s.torque_nm[1] - knee_moment));
    largest_knee = std::max(largest_knee, std::abs(knee_moment));
  }
  EXPECT_GT(largest_knee, 1.0);
  EXPECT_LT(worst_hip, 1e-6);   // the links' 1e-9 kg and gravity on them
  EXPECT_LT(worst_knee, 1e-6);
}

TEST(TwoSegmentLeg, SeaLegTendsToTheIdealLegAndHasNoAnkle) {
  const LegSetup setup = two_segment();
  const slip::SlipRecord record = slip::shoot_k(kWorked4);
  const IdealLegTrial ideal = run_ideal_leg(setup, kWorked4, record);
  ASSERT_EQ(ideal.status, LegStatus::ok);
  double previous = 1.0;
  for (double omega_n_hz : {10.0, 40.0, 160.0}) {
    const actuator::SeaParams sea{hz_to_rad_s(omega_n_hz), 0.7, 100.0, 5.0};
    const SeaLegTrial t = run_sea_leg(setup, {sea, sea}, kWorked4, record, ideal, true);
    ASSERT_EQ(t.status, SeaStatus::ok) << omega_n_hz;
    EXPECT_LT(t.rmse_m, previous) << omega_n_hz;
    previous = t.rmse_m;
    EXPECT_EQ(t.peak_torque_ankle_nm, 0.0);
    EXPECT_GT(t.peak_torque_knee_nm, 0.5 * ideal.envelope.peak_torque_nm[1]);
  }
  EXPECT_LT(previous, 1e-4);
  // The ankle's SEA is not part of a two-segment leg: changing it changes nothing.
  const actuator::SeaParams knee{hz_to_rad_s(35.0), 0.65, 100.0, 5.0}, other{hz_to_rad_s(3.0), 0.1, 0.0, 0.0};
  EXPECT_EQ(run_sea_leg(setup, {knee, knee}, kWorked4, record, ideal).rmse_m,
            run_sea_leg(setup, {other, knee}, kWorked4, record, ideal).rmse_m);
  // Ideal actuators through the SEA machinery: the ideal trajectory to integration accuracy.
  SeaConfig diagnostic{knee, knee};
  diagnostic.ideal_actuators = true;
  EXPECT_LT(run_sea_leg(setup, diagnostic, kWorked4, record, ideal).rmse_m, 1e-8);
}

TEST(TwoSegmentLeg, PaperActuatorsReproduceTheSeaLegBitForBit) {
  const LegSetup setup = two_segment();
  for (const slip::SlipParams& p : {kWorked4, slip::SlipParams{0.39, 2.8, 0.3, deg_to_rad(37.0)}}) {
    const slip::SlipRecord record = slip::shoot_k(p);
    const IdealLegTrial ideal = run_ideal_leg(setup, p, record);
    ASSERT_EQ(ideal.status, LegStatus::ok);
    for (const actuator::SeaParams sea : {actuator::SeaParams{hz_to_rad_s(35.0), 0.65, 100.0, 5.0},
                                          actuator::SeaParams{hz_to_rad_s(10.0), 0.3, 100.0, 5.0}}) {
      const SeaLegTrial old = run_sea_leg(setup, {sea, sea}, p, record, ideal);
      const ActuatorSet set = paper_actuators(sea, sea);
      const ActuatedLegTrial now = run_actuated_leg(setup, set, p, record, ideal, true);
      EXPECT_EQ(now.status, old.status);
      EXPECT_EQ(now.steps, old.steps);
      EXPECT_EQ(now.rmse_m, old.rmse_m);
      EXPECT_EQ(now.usage[0].peak_spring_torque_nm, 0.0);  // the ankle slot stays empty
      EXPECT_GT(now.usage[1].peak_spring_torque_nm, 0.0);
    }
  }
}

TEST(TwoSegmentLeg, ReachIsTheKneeFoldMargin) {
  LegSetup setup = two_segment();
  setup.posture = leg::make_pantograph(leg::KneeBranch::forward, deg_to_rad(120.0));  // only the fold counts
  const leg::Reach reach = leg_reach(setup);
  EXPECT_NEAR(reach.r_min_m, 0.5 * std::sin(deg_to_rad(60.0)), 1e-12);  // equal links: 2 L sin(θ/2)
  EXPECT_DOUBLE_EQ(reach.r_max_m, 0.5);
  const slip::SlipRecord record = slip::shoot_k(kWorked4);  // r_min 0.280 m < 0.433 m
  EXPECT_EQ(run_ideal_leg(setup, kWorked4, record).status, LegStatus::unreachable);
}

}  // namespace
}  // namespace seareq::sim
