// `seareq check`'s computation (study/check.hpp): the paper's Eq. 10 point reproduces the study's per-sample RMSE
// and threshold exactly, results do not depend on the thread count, and binding limits fail gaits with reasons.
#include "seareq/study/check.hpp"

#include <gtest/gtest.h>

#include "seareq/core/units.hpp"
#include "seareq/study/pipeline.hpp"
#include "support/small_study.hpp"

namespace seareq::study {
namespace {

actuator::SeaParams sea_of(const GridPoint& g) { return {hz_to_rad_s(g.values[0]), g.values[1], g.values[2], g.values[3]}; }

TEST(Check, ThePapersPointReproducesTheStudysPerSampleRmseAndThreshold) {
  const StudyConfig config = test::small_paper_study(24, 3);
  const StudyResult study = run_study(config);
  const RoundResult& round = study.rounds.front();
  ASSERT_TRUE(round.ran);
  std::vector<int> ok_ids;
  for (const SampleOutcome& o : study.outcomes)
    if (o.slip.status == slip::SlipStatus::ok && o.leg.status == sim::LegStatus::ok) ok_ids.push_back(o.id);
  ASSERT_GE(ok_ids.size(), 4u);
  for (std::size_t p : {std::size_t{0}, std::size_t{4}, round.grid.size() - 1}) {
    const GridPoint& g = round.grid[p];
    const actuator::SeaParams sea = sea_of(g);
    const CheckResult check = run_check(config, sim::paper_actuators(sea, sea, config.sea_initial));
    ASSERT_EQ(check.gaits.size(), ok_ids.size());
    EXPECT_EQ(check.threshold_m, round.requirement.threshold_m);
    for (std::size_t s = 0; s < ok_ids.size(); ++s) {
      EXPECT_EQ(check.gaits[s].id, ok_ids[s]);
      EXPECT_EQ(check.gaits[s].rmse_m, g.per_sample_rmse_m[s]) << "point " << p << ", sample " << ok_ids[s];
    }
    EXPECT_EQ(check.pooled_rmse_m, g.rmse_m);
    EXPECT_EQ(check.pass, g.rmse_m <= round.requirement.threshold_m);
  }
}

// The threshold is the study's own for any criterion: a p95 or max statistic, an explicit reference off the grid
// (its SEA runs evaluated apart), a reference on the grid, an absolute rmse_m. Each is compared exactly with
// what run_study's round holds, and the verdict judges the same statistic.
TEST(Check, TheThresholdIsTheStudysForAnyStatisticAndReference) {
  struct Case {
    Statistic statistic;
    std::array<std::optional<double>, 4> reference;
    Criterion::Kind kind;
  };
  const std::vector<Case> cases = {
      {Statistic::p95, {22.5, 0.45, std::nullopt, std::nullopt}, Criterion::Kind::reduction_min},  // off the grid
      {Statistic::max, {std::nullopt, std::nullopt, std::nullopt, std::nullopt}, Criterion::Kind::reduction_min},
      {Statistic::p95, {std::nullopt, 0.65, std::nullopt, std::nullopt}, Criterion::Kind::reduction_min},  // on it
      {Statistic::max, {}, Criterion::Kind::rmse},
  };
  const actuator::SeaParams sea{hz_to_rad_s(35.0), 0.65, 100.0, 5.0};
  for (const Case& c : cases) {
    StudyConfig config = test::small_paper_study(24, 3);
    config.rounds.resize(1);
    Criterion& criterion = config.rounds.front().criterion;
    criterion.statistic = c.statistic;
    criterion.reference = c.reference;
    criterion.kind = c.kind;
    if (c.kind == Criterion::Kind::rmse) criterion.value = 2e-3;
    const StudyResult study = run_study(config);
    const RoundResult& round = study.rounds.front();
    ASSERT_TRUE(round.ran);
    const CheckResult check = run_check(config, sim::paper_actuators(sea, sea, config.sea_initial));
    EXPECT_EQ(check.threshold_m, round.requirement.threshold_m) << check.threshold_source;
    EXPECT_EQ(check.statistic, c.statistic);
    std::vector<double> rmse;
    for (const GaitCheck& g : check.gaits) rmse.push_back(g.rmse_m);
    EXPECT_EQ(check.statistic_m, statistic_of(c.statistic, rmse));
    EXPECT_NE(check.statistic_m, check.pooled_rmse_m);  // the statistic is not the pooled one by accident
    EXPECT_EQ(check.pass, check.statistic_m <= check.threshold_m);
    if (c.kind == Criterion::Kind::reduction_min) {
      EXPECT_EQ(check.threshold_m, (1.0 - criterion.value) * round.requirement.reference_rmse_m);
    } else {  // the source in the verdict's unit as well as the key's
      EXPECT_NE(check.threshold_source.find(": rmse_m 0.002 (max RMSE at most 2 mm)"), std::string::npos)
          << check.threshold_source;
    }
  }
}

TEST(Check, ResultsDoNotDependOnTheThreadCount) {
  const StudyConfig config = test::small_paper_study(24, 3);
  sim::ActuatorSet set = sim::paper_actuators({hz_to_rad_s(35.0), 0.65, 100.0, 5.0}, {hz_to_rad_s(35.0), 0.65, 100.0, 5.0});
  set.joints[1].parametric.limits = {6.0, 15.0, 0.05};
  set.controller = {.rate_hz = 1000.0, .delay_samples = 1, .sensors = {8192.0, 2e-4, 300.0}};  // noise too
  CheckOptions options;
  options.threads = 1;
  const CheckResult one = run_check(config, set, options);
  options.threads = 2;
  const CheckResult two = run_check(config, set, options);
  ASSERT_EQ(one.gaits.size(), two.gaits.size());
  EXPECT_EQ(one.pooled_rmse_m, two.pooled_rmse_m);
  for (std::size_t s = 0; s < one.gaits.size(); ++s) {
    EXPECT_EQ(one.gaits[s].rmse_m, two.gaits[s].rmse_m);
    EXPECT_EQ(one.gaits[s].reason, two.gaits[s].reason);
    EXPECT_EQ(one.gaits[s].usage[1].peak_motor_speed_rad_s, two.gaits[s].usage[1].peak_motor_speed_rad_s);
  }
}

// The physical SEA's torque-loop noise (and its deflection sensor) through run_check: byte-identical results for
// one thread and two, and the noise does change the result (so the comparison is not between two noiseless runs).
TEST(Check, TorqueLoopNoiseDoesNotDependOnTheThreadCount) {
  const StudyConfig config = test::small_paper_study(24, 3);
  sim::ActuatorSet set;
  for (int j = 0; j < 2; ++j) {
    set.joints[j].model = sim::ActuatorModel::physical;
    set.joints[j].physical.sea = actuator::to_physical({hz_to_rad_s(35.0), 0.65, 100.0, 5.0}, 0.1, 1.0);
    set.joints[j].physical.torque_loop_rate_hz = 4000.0;
    set.joints[j].physical.deflection_counts_per_rev = 65536.0;
    set.joints[j].physical.torque_noise_nm = 0.05;
  }
  CheckOptions options;
  options.threshold_m = 1e-3;
  options.threads = 1;
  const CheckResult one = run_check(config, set, options);
  options.threads = 2;
  const CheckResult two = run_check(config, set, options);
  ASSERT_EQ(one.gaits.size(), two.gaits.size());
  ASSERT_GT(one.gaits.size(), 0u);
  for (std::size_t s = 0; s < one.gaits.size(); ++s) {
    EXPECT_EQ(one.gaits[s].rmse_m, two.gaits[s].rmse_m) << s;
    EXPECT_EQ(one.gaits[s].usage[1].peak_motor_torque_nm, two.gaits[s].usage[1].peak_motor_torque_nm) << s;
  }
  for (int j = 0; j < 2; ++j) set.joints[j].physical.torque_noise_nm = 0.0;
  const CheckResult quiet = run_check(config, set, options);
  EXPECT_NE(quiet.pooled_rmse_m, one.pooled_rmse_m);
}

TEST(Check, BindingLimitsFailGaitsAndSayWhy) {
  const StudyConfig config = test::small_paper_study(24, 3);
  const actuator::SeaParams fast{hz_to_rad_s(60.0), 1.0, 100.0, 5.0};
  const CheckResult free_run = run_check(config, sim::paper_actuators(fast, fast));
  EXPECT_TRUE(free_run.pass) << check_verdict(free_run);
  EXPECT_EQ(free_run.n_pass, free_run.n_gaits) << check_verdict(free_run);

  sim::ActuatorSet weak = sim::paper_actuators(fast, fast);
  weak.joints[1].parametric.limits = {2.0, 0.0, 0.0};  // far below the knee's need
  const CheckResult torque = run_check(config, weak);
  EXPECT_FALSE(torque.pass);
  EXPECT_LT(torque.n_pass, torque.n_gaits);
  EXPECT_GT(torque.reason_counts.at("tracking"), 0);
  EXPECT_GT(torque.reason_counts.at("torque"), 0);
  EXPECT_NE(check_verdict(torque).find("FAIL"), std::string::npos);

  sim::ActuatorSet short_travel = sim::paper_actuators(fast, fast);
  short_travel.joints[0].parametric.limits = {0.0, 0.0, 1e-3};  // 1 mrad of travel: ~0.1 N·m at Ks = 100
  const CheckResult deflection = run_check(config, short_travel);
  EXPECT_FALSE(deflection.pass);
  EXPECT_EQ(deflection.reason_counts.at("deflection"), deflection.n_gaits);
  EXPECT_EQ(deflection.pooled_rmse_m, free_run.pooled_rmse_m);  // travel is checked, not simulated
}

// The envelope a motor is chosen by: a fast SEA delivers nearly the ideal leg's torques, so its spring-torque
// envelope is the study's ideal joint envelope (computed independently, from the ideal runs).
TEST(Check, TheEnvelopeOfAFastSeaIsTheIdealLegs) {
  const StudyConfig config = test::small_paper_study(24, 3);
  const actuator::SeaParams fast{hz_to_rad_s(200.0), 1.0, 100.0, 5.0};
  const CheckResult check = run_check(config, sim::paper_actuators(fast, fast));
  StudyConfig stages = config;
  stages.rounds.clear();
  const StudyResult study = run_study(stages);
  const ActuatorEnvelope env = actuator_envelope(check.gaits);
  for (int j = 0; j < 2; ++j) {
    SCOPED_TRACE(sim::kJointNames[j]);
    EXPECT_NEAR(env.max[j].peak_spring_torque_nm, study.envelopes.max.peak_torque_nm[j],
                0.02 * study.envelopes.max.peak_torque_nm[j]);
    EXPECT_NEAR(env.max[j].rms_spring_torque_nm, study.envelopes.max.rms_torque_nm[j],
                0.02 * study.envelopes.max.rms_torque_nm[j]);
    EXPECT_LE(env.max[j].rms_spring_torque_nm, env.max[j].peak_spring_torque_nm);
    // Parametric: the motor torque column is the spring torque.
    EXPECT_EQ(env.max[j].peak_motor_torque_nm, env.max[j].peak_spring_torque_nm);
    EXPECT_GT(env.peak_motor_torque_gait[j], 0);
  }
  EXPECT_EQ(env.max[2].peak_motor_torque_nm, 0.0);  // the ideal hip is not an SEA
}

}  // namespace
}  // namespace seareq::study
