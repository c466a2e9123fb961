// A study's actuator tables (study/actuators.hpp): actuators that never act as limits give the default study's
// per-sample RMSE bit for bit through the generic loop, and binding ones change it the way they should.
#include "seareq/study/actuators.hpp"

#include <gtest/gtest.h>

#include "seareq/core/error.hpp"

#include "seareq/study/pipeline.hpp"
#include "support/sanitized.hpp"
#include "support/small_study.hpp"

namespace seareq::study {
namespace {

// Every round's grid is compared (the chained rounds take their fixed values from round I's results); under the
// sanitizers round I alone, which the others only repeat with other values (asan user CPU 4.8 -> 1.4 s).
TEST(StudyActuators, LimitsFarAboveThePeaksChangeNothingBitForBit) {
  StudyConfig paper = test::small_paper_study(24, 3);
  paper.rounds.resize(static_cast<std::size_t>(test::case_count(static_cast<int>(paper.rounds.size()), 1)));
  StudyConfig limited = paper;
  for (int j = 0; j < 2; ++j) {
    limited.actuators.joints[j].limits.peak_torque_nm = 1e5;
    limited.actuators.joints[j].limits.no_load_speed_rad_s = 1e4;
  }
  ASSERT_TRUE(paper_like(paper.actuators, paper.controller_sampling));
  ASSERT_FALSE(paper_like(limited.actuators, limited.controller_sampling));  // runs run_actuated_leg
  const StudyResult a = run_study(paper), b = run_study(limited);
  ASSERT_EQ(a.rounds.size(), b.rounds.size());
  ASSERT_TRUE(a.rounds.front().ran);
  for (std::size_t r = 0; r < a.rounds.size(); ++r) {
    const RoundResult &ra = a.rounds[r], &rb = b.rounds[r];
    SCOPED_TRACE(ra.spec.name);
    ASSERT_EQ(ra.ran, rb.ran);
    ASSERT_EQ(ra.grid.size(), rb.grid.size());
    for (std::size_t p = 0; p < ra.grid.size(); ++p) EXPECT_EQ(ra.grid[p].per_sample_rmse_m, rb.grid[p].per_sample_rmse_m);
    EXPECT_EQ(ra.requirement.threshold_m, rb.requirement.threshold_m);
  }
}

TEST(StudyActuators, ATorqueLimitRaisesTheError) {
  StudyConfig config = test::small_paper_study(24, 3);
  config.rounds.resize(1);
  const StudyResult paper = run_study(config);
  StudyConfig limited = config;
  for (int j = 0; j < 2; ++j) limited.actuators.joints[j].limits.peak_torque_nm = 2.0;
  const StudyResult with_limit = run_study(limited);
  const auto& g = paper.rounds.front().grid;
  for (std::size_t p = 0; p < g.size(); ++p) EXPECT_GT(with_limit.rounds.front().grid[p].rmse_m, g[p].rmse_m) << p;
}

// The sensors' noise is keyed by (seed, sample, point): a sampled, noisy study is the same for any threads.
// Under the sanitizers a 2 × 2 round, the same 16 gaits on one and two threads (asan user CPU 4.2 -> 2.5 s).
TEST(StudyActuators, ANoisySampledStudyDoesNotDependOnTheThreads) {
  StudyConfig config = test::small_paper_study(16, test::case_count(3, 2));
  config.rounds.resize(1);
  config.controller_sampling.rate_hz = 1000.0;
  config.controller_sampling.sensors.angle_noise_rad = 1e-3;
  config.controller_sampling.sensors.velocity_filter_hz = 100.0;
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const StudyResult a = run_study(config, one), b = run_study(config, two);
  const auto &ga = a.rounds.front().grid, &gb = b.rounds.front().grid;
  ASSERT_EQ(ga.size(), gb.size());
  for (std::size_t p = 0; p < ga.size(); ++p) EXPECT_EQ(ga[p].per_sample_rmse_m, gb[p].per_sample_rmse_m) << p;
  StudyConfig quiet = config;
  quiet.controller_sampling.sensors.angle_noise_rad = 0.0;
  EXPECT_NE(run_study(quiet, one).rounds.front().grid.front().per_sample_rmse_m, ga.front().per_sample_rmse_m);
}

TEST(StudyActuators, UnsetValuesAreTheRoundsAndGivenOnesStay) {
  StudyConfig c = paper_study();
  c.actuators.per_joint = true;
  c.actuators.joints[0].xi = 0.4;
  const sim::ActuatorSet set = actuators_at(c, {35.0, 0.65, 100.0, 5.0});
  EXPECT_EQ(set.joints[0].parametric.sea.xi, 0.4);
  EXPECT_EQ(set.joints[1].parametric.sea.xi, 0.65);
  EXPECT_THROW(fixed_actuators(c.actuators, c.controller_sampling), InputError);  // the knee's values are unset
}

}  // namespace
}  // namespace seareq::study
