// The step budget of every integration (issue 12): a run that exhausts ode::Tolerances::max_steps ends with the
// status step_budget — at stage 2 (Shooting K), 3 (ideal leg) and 4 (SEA leg) — with finite numbers, and the
// default budget never triggers on the worked examples.
#include <gtest/gtest.h>

#include <cmath>

#include "seareq/core/units.hpp"
#include "seareq/sim/leg_trial.hpp"
#include "support/worked_gait.hpp"

namespace seareq::sim {
namespace {

using test::kWorked4;  // docs/method.md §4 worked example
const actuator::SeaParams kSea35{hz_to_rad_s(35.0), 0.65, 100.0, 5.0};  // docs/method.md §5 worked example

TEST(StepBudget, ShootingKRunsOutWithAStatus) {
  slip::ShootingOptions options;
  options.stance.tolerances.max_steps = 3;  // a stance takes tens of steps
  EXPECT_EQ(slip::shoot_k(kWorked4, options).status, slip::SlipStatus::step_budget);
  EXPECT_EQ(slip::shoot_k(kWorked4).status, slip::SlipStatus::ok);
}

TEST(StepBudget, TheIdealLegRunsOutWithAStatus) {
  const slip::SlipRecord record = slip::shoot_k(kWorked4);
  ASSERT_EQ(record.status, slip::SlipStatus::ok);
  LegSetup setup;
  const IdealLegTrial full = run_ideal_leg(setup, kWorked4, record);
  ASSERT_EQ(full.status, LegStatus::ok);
  EXPECT_LT(full.steps * 20, setup.tolerances.max_steps) << "the default budget is not far above the need";
  setup.tolerances.max_steps = full.steps - 1;
  const IdealLegTrial cut = run_ideal_leg(setup, kWorked4, record);
  EXPECT_EQ(cut.status, LegStatus::step_budget);
  EXPECT_LE(cut.steps, full.steps);  // the budget's steps, and the call it refused
  EXPECT_TRUE(cut.trajectory.empty());
}

TEST(StepBudget, TheSeaLegRunsOutWithAStatusAndFiniteScore) {
  const slip::SlipRecord record = slip::shoot_k(kWorked4);
  LegSetup setup;
  const IdealLegTrial ideal = run_ideal_leg(setup, kWorked4, record);
  ASSERT_EQ(ideal.status, LegStatus::ok);
  const SeaConfig sea{kSea35, kSea35};
  const SeaLegTrial full = run_sea_leg(setup, sea, kWorked4, record, ideal, /*detailed=*/true);
  ASSERT_EQ(full.status, SeaStatus::ok);
  EXPECT_LT(full.steps * 20, setup.sea_tolerances.max_steps) << "the default budget is not far above the need";
  setup.sea_tolerances.max_steps = full.steps / 2;
  const SeaLegTrial cut = run_sea_leg(setup, sea, kWorked4, record, ideal, /*detailed=*/true);
  EXPECT_EQ(cut.status, SeaStatus::step_budget);
  EXPECT_EQ(cut.steps, full.steps / 2 + 1);  // the budget's steps, and the call it refused
  EXPECT_GT(cut.t_failed_s, 0.0);
  EXPECT_LT(cut.t_failed_s, ideal.stance_time_s);
  EXPECT_TRUE(std::isfinite(cut.rmse_m));
  EXPECT_EQ(cut.trajectory.size(), ideal.trajectory.size());  // held at the last good position
  EXPECT_TRUE(std::isfinite(cut.peak_torque_knee_nm));
}

}  // namespace
}  // namespace seareq::sim
