// The staged pipeline on small studies: status bookkeeping, round chaining, determinism, and the ideal
// actuator through the sweep machinery.
#include "seareq/study/pipeline.hpp"
#include "seareq/core/error.hpp"
#include "support/small_study.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace seareq::study {
namespace {

// N = 24 samples of the paper box and 3 × 3 grids: a few seconds of CPU at most.
StudyConfig small_study() { return test::small_paper_study(24); }

TEST(Pipeline, EverySampleKeepsAStatusThroughEveryStage) {
  const StudyResult r = run_study(small_study());
  ASSERT_EQ(r.outcomes.size(), 24u);
  int slip_total = 0, leg_total = 0;
  for (const auto& [status, count] : r.slip_counts) slip_total += count;
  for (const auto& [status, count] : r.leg_counts) leg_total += count;
  EXPECT_EQ(slip_total, 24);
  EXPECT_EQ(leg_total, r.slip_counts.at("ok"));
  const int leg_ok = r.leg_counts.contains("ok") ? r.leg_counts.at("ok") : 0;
  ASSERT_GT(leg_ok, 0);
  for (const RoundResult& round : r.rounds) {
    ASSERT_TRUE(round.ran) << round.spec.name << ": " << round.skipped_because;
    ASSERT_EQ(round.grid.size(), 9u);
    EXPECT_EQ(round.frontier.size(), 6u);  // 3 lines along each swept parameter
    for (const GridPoint& g : round.grid) EXPECT_EQ(g.n_ok + g.n_failed, leg_ok);
  }
}

TEST(Pipeline, LaterRoundsTakeTheirRangesFromEarlierOnes) {
  const StudyResult r = run_study(small_study());
  const RoundResult &one = r.rounds[0], &two = r.rounds[1], &three = r.rounds[2], &four = r.rounds[3];
  ASSERT_GE(one.point.line, 0);
  const FrontierLine& line = one.frontier[static_cast<std::size_t>(one.point.line)];
  // [ωn from round I, 60 Hz]: the crossing's failing grid neighbour, so round II's range contains it.
  if (line.param == SeaParam::omega_n && line.refined()) {
    EXPECT_EQ(two.x_values.front(), line.grid_failing);
    EXPECT_LT(two.x_values.front(), line.crossing);
  } else {
    EXPECT_EQ(two.x_values.front(), one.point.values[0]);
  }
  EXPECT_EQ(two.x_values.back(), 60.0);
  ASSERT_GE(two.point.line, 0);
  // Round III at round II's requirement point, held to round II's threshold.
  EXPECT_EQ(three.spec.fixed[0].value.value, two.point.values[0]);
  EXPECT_EQ(three.spec.fixed[1].value.value, two.point.values[1]);
  EXPECT_EQ(three.requirement.threshold_m, two.requirement.threshold_m);
  // Round II keeps round I's 10 Hz reference for its relative criterion.
  EXPECT_EQ(two.requirement.threshold_m, one.requirement.threshold_m);
  EXPECT_EQ(two.reference_values, one.reference_values);
  // Round IV, the lookup: at round II's ξ and round III's ρ.
  ASSERT_TRUE(four.ran) << four.skipped_because;
  EXPECT_TRUE(four.spec.lookup);
  EXPECT_EQ(four.spec.fixed[0].value.value, three.point.values[3]);  // ρ
  EXPECT_EQ(four.spec.fixed[1].value.value, two.point.values[1]);    // ξ
  EXPECT_EQ(requirement_round(r, SeaParam::omega_n), &two);  // a lookup sets no final requirement
  EXPECT_EQ(requirement_round(r, SeaParam::ks), &three);
}

// Round III's frontier Ks_max(ρ) passes through round II's (Ks, ρ): at round II's refined point the statistic
// equals the threshold it is held to. A ρ grid through 5 puts a line there.
TEST(Pipeline, RoundThreeFrontierPassesThroughRoundTwosPoint) {
  StudyConfig c = test::small_paper_study(40);
  c.rounds.resize(3);
  c.rounds[2].y.min.value = 1.0;
  c.rounds[2].y.max.value = 9.0;  // ρ 1, 5, 9
  c.frontier.bootstrap_resamples = 0;
  const StudyResult r = run_study(c);
  const RoundResult &two = r.rounds[1], &three = r.rounds[2];
  ASSERT_GE(two.point.line, 0);
  const FrontierLine& two_line = two.frontier[static_cast<std::size_t>(two.point.line)];
  ASSERT_EQ(two_line.param, SeaParam::omega_n);
  ASSERT_TRUE(two_line.refined());
  const FrontierLine* at_rho_5 = nullptr;
  for (const FrontierLine& l : three.frontier)
    if (l.param == SeaParam::ks && l.fixed_value == 5.0) at_rho_5 = &l;
  ASSERT_NE(at_rho_5, nullptr);
  ASSERT_TRUE(at_rho_5->refined()) << to_string(at_rho_5->status);
  EXPECT_NEAR(at_rho_5->crossing, 100.0, 1.0);  // within 1 %: ωn's 1e-4 tolerance moves Ks a little
}

TEST(Pipeline, AnExplicitReferenceIsEvaluatedOffTheGrid) {
  StudyConfig c = small_study();
  c.rounds.resize(1);
  c.frontier.bootstrap_resamples = 0;
  const StudyResult base = run_study(c);
  c.rounds[0].criterion.reference = {10.0, 0.3, std::nullopt, std::nullopt};  // the default corner, spelled out
  const StudyResult same = run_study(c);
  EXPECT_FALSE(same.rounds[0].reference_evaluated);
  EXPECT_EQ(same.rounds[0].requirement.threshold_m, base.rounds[0].requirement.threshold_m);
  c.rounds[0].criterion.reference = {12.0, std::nullopt, std::nullopt, std::nullopt};  // not a grid value
  const StudyResult off = run_study(c);
  EXPECT_TRUE(off.rounds[0].reference_evaluated);
  EXPECT_EQ(off.rounds[0].reference_values, (study::PointValues{12.0, 0.3, 100.0, 5.0}));
  // A faster reference actuator tracks better: a lower threshold.
  EXPECT_LT(off.rounds[0].requirement.threshold_m, base.rounds[0].requirement.threshold_m);
}

TEST(Pipeline, StatisticsChangeTheThreshold) {
  StudyConfig c = small_study();
  c.rounds.resize(1);
  c.frontier.bootstrap_resamples = 0;
  c.rounds[0].criterion.statistic = Statistic::max;
  const StudyResult r = run_study(c);
  const RoundResult& one = r.rounds[0];
  for (const GridPoint& g : one.grid) EXPECT_EQ(g.statistic_m, g.rmse_max_m);
  EXPECT_NEAR(one.requirement.threshold_m, (1.0 - 0.939) * one.grid[0].rmse_max_m, 1e-15);
}

TEST(Pipeline, PooledRmseIsEquation11) {
  GridPoint g;
  pool_rmse({3.0, 4.0, 0.0, 1.0}, {7, 8, 9, 10}, g);
  EXPECT_DOUBLE_EQ(g.rmse_m, std::sqrt((9.0 + 16.0 + 0.0 + 1.0) / 4.0));
  EXPECT_EQ(g.rmse_max_m, 4.0);
  EXPECT_DOUBLE_EQ(g.rmse_p95_m, 3.0 + 0.85 * 1.0);  // sorted 0 1 3 4, position 0.95·3 = 2.85
  EXPECT_EQ(g.worst_ids, (std::vector<int>{8, 7, 10}));
}

// The SEA machinery with ideal knee and ankle reproduces the ideal run. The two integrate different state
// vectors (10 and 6 components), so their steps differ and "zero" means integration accuracy: checked at the
// tight ode::Tolerances{}, where it is below 1e-12 m (at the production 1e-10 it is ~7e-12 m).
TEST(Pipeline, TheIdealActuatorThroughTheSweepGivesZeroError) {
  StudyConfig c = small_study();
  c.leg.tolerances = ode::Tolerances{};
  c.ideal_actuators_in_rounds = true;
  c.rounds.resize(1);
  c.rounds[0].criterion.kind = Criterion::Kind::rmse;
  c.rounds[0].criterion.value = 1e-12;
  const StudyResult r = run_study(c);
  for (const GridPoint& g : r.rounds[0].grid) {
    EXPECT_EQ(g.n_failed, 0);
    EXPECT_LT(g.rmse_m, 1e-12);
    EXPECT_LT(g.rmse_max_m, 1e-12);
  }
}

TEST(Pipeline, ResultsDoNotDependOnTheThreadCount) {
  const StudyConfig c = small_study();
  const StudyResult one = run_study(c, {1, {}});
  const StudyResult two = run_study(c, {2, {}});
  const StudyResult many = run_study(c, {7, {}});
  int intervals = 0;  // the intervals compared are real ones, not NaN == NaN
  for (const StudyResult* other : {&two, &many}) {
    ASSERT_EQ(one.rounds.size(), other->rounds.size());
    for (std::size_t k = 0; k < one.outcomes.size(); ++k) {
      EXPECT_EQ(one.outcomes[k].slip.k_opt_n_per_m, other->outcomes[k].slip.k_opt_n_per_m);
      EXPECT_EQ(one.outcomes[k].leg.envelope.peak_torque_nm, other->outcomes[k].leg.envelope.peak_torque_nm);
    }
    for (std::size_t r = 0; r < one.rounds.size(); ++r) {
      for (std::size_t p = 0; p < one.rounds[r].grid.size(); ++p) {
        EXPECT_EQ(one.rounds[r].grid[p].rmse_m, other->rounds[r].grid[p].rmse_m);
        EXPECT_EQ(one.rounds[r].grid[p].rmse_p95_m, other->rounds[r].grid[p].rmse_p95_m);
        EXPECT_EQ(one.rounds[r].grid[p].worst_ids, other->rounds[r].grid[p].worst_ids);
      }
      ASSERT_EQ(one.rounds[r].frontier.size(), other->rounds[r].frontier.size());
      for (std::size_t l = 0; l < one.rounds[r].frontier.size(); ++l) {
        const FrontierLine &a = one.rounds[r].frontier[l], &b = other->rounds[r].frontier[l];
        EXPECT_EQ(a.status, b.status);
        // Bit-identical crossings and intervals (NaN where absent in both).
        EXPECT_TRUE(a.crossing == b.crossing || (std::isnan(a.crossing) && std::isnan(b.crossing)));
        EXPECT_TRUE(a.ci95_lo == b.ci95_lo || (std::isnan(a.ci95_lo) && std::isnan(b.ci95_lo)));
        EXPECT_TRUE(a.ci95_hi == b.ci95_hi || (std::isnan(a.ci95_hi) && std::isnan(b.ci95_hi)));
        EXPECT_EQ(a.points.size(), b.points.size());
        intervals += !std::isnan(a.ci95_lo);
      }
    }
  }
  EXPECT_GT(intervals, 0);
}

// "No worse than round II" is a threshold computed from the samples too: under each resample round III takes
// round II's resampled threshold (which is relative, so it varies), not the one of the full sample.
TEST(Pipeline, RmseOfRoundThresholdsFollowTheEarlierRoundUnderEachResample) {
  const StudyResult r = run_study(small_study());
  ASSERT_GE(r.rounds.size(), 3u);
  const RoundResult &two = r.rounds[1], &three = r.rounds[2];
  ASSERT_EQ(three.spec.criterion.kind, Criterion::Kind::rmse_of_round);
  ASSERT_EQ(two.bootstrap_thresholds_m.size(), 1000u);
  EXPECT_EQ(three.bootstrap_thresholds_m, two.bootstrap_thresholds_m);
  const auto [lo, hi] = std::minmax_element(two.bootstrap_thresholds_m.begin(), two.bootstrap_thresholds_m.end());
  EXPECT_LT(*lo, two.requirement.threshold_m);
  EXPECT_GT(*hi, two.requirement.threshold_m);
}

TEST(Pipeline, ARoundAfterOneWithoutARequirementIsSkippedWithAReason) {
  StudyConfig c = small_study();
  c.rounds[0].criterion.kind = Criterion::Kind::rmse;
  c.rounds[0].criterion.value = 1e-9;  // unreachable: nothing admissible
  const StudyResult r = run_study(c);
  EXPECT_FALSE(r.rounds[0].requirement.chosen);
  EXPECT_EQ(r.rounds[0].point.line, -1);
  for (const FrontierLine& l : r.rounds[0].frontier) EXPECT_EQ(l.status, LineStatus::holds_nowhere);
  EXPECT_FALSE(r.rounds[1].ran);
  EXPECT_NE(r.rounds[1].skipped_because.find("round I"), std::string::npos);
  EXPECT_FALSE(r.rounds[2].ran);
}

TEST(Pipeline, RoundsThatReferToALaterRoundAreRejected) {
  StudyConfig c = small_study();
  std::swap(c.rounds[0], c.rounds[1]);
  EXPECT_THROW(run_study(c), InputError);
}

}  // namespace
}  // namespace seareq::study
