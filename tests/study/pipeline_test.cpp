// The staged pipeline on small studies: status bookkeeping, round chaining, determinism, and the ideal
// actuator through the sweep machinery.
#include "seareq/study/pipeline.hpp"
#include "seareq/core/error.hpp"
#include "support/small_study.hpp"

#include <gtest/gtest.h>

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
    for (const GridPoint& g : round.grid) EXPECT_EQ(g.n_ok + g.n_failed, leg_ok);
  }
}

TEST(Pipeline, LaterRoundsTakeTheirRangesFromEarlierOnes) {
  const StudyResult r = run_study(small_study());
  const RoundResult &one = r.rounds[0], &two = r.rounds[1], &three = r.rounds[2];
  ASSERT_TRUE(one.requirement.chosen);
  EXPECT_EQ(two.x_values.front(), one.requirement.chosen->x);  // [ωn*, 60 Hz]
  EXPECT_EQ(two.y_values.front(), one.requirement.chosen->y);  // [ξ*, 1.0]
  EXPECT_EQ(two.x_values.back(), 60.0);
  ASSERT_TRUE(two.requirement.chosen);
  EXPECT_EQ(three.spec.fixed[0].value.value, two.requirement.chosen->x);
  EXPECT_EQ(three.spec.fixed[1].value.value, two.requirement.chosen->y);
  // Round III's criterion: no worse than the pooled RMSE at round II's chosen corner.
  const Corner& c = *two.requirement.chosen;
  EXPECT_EQ(three.requirement.threshold_m, two.grid[c.i * two.y_values.size() + c.j].rmse_m);
  // Round II keeps round I's 10 Hz reference for its relative criterion.
  EXPECT_EQ(two.requirement.threshold_m, one.requirement.threshold_m);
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
  c.rounds[0].criterion = {Criterion::Kind::rmse_max, 1e-12, ""};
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
    }
  }
}

TEST(Pipeline, ARoundAfterOneWithoutARequirementIsSkippedWithAReason) {
  StudyConfig c = small_study();
  c.rounds[0].criterion = {Criterion::Kind::rmse_max, 1e-9, ""};  // unreachable: nothing admissible
  const StudyResult r = run_study(c);
  EXPECT_FALSE(r.rounds[0].requirement.chosen);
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
