// Step budgets through a whole study (issue 12): Shooting K and the SEA runs of the grid and of the frontier
// refinement all run under their stage's budget (the [*.integration] max_steps keys), and a run that exhausts
// it is a recorded status of its sample, not a hang or a crash of the study.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "seareq/core/units.hpp"
#include "seareq/study/pipeline.hpp"
#include "support/small_study.hpp"

namespace seareq::study {
namespace {

actuator::SeaParams sea_of(const PointValues& v) {  // (ωn [Hz], ξ, Ks, ρ) as in GridPoint::values
  return {hz_to_rad_s(v[0]), v[1], v[2], v[3]};
}

TEST(StudyStepBudget, ShootingKOutOfStepsIsEverySamplesStatus) {
  StudyConfig config = test::small_paper_study(6);
  config.shooting.stance.tolerances.max_steps = 10;  // the key's least value; a stance takes more
  const StudyResult r = run_study(config);
  EXPECT_EQ(r.slip_counts.size(), 1u);
  ASSERT_TRUE(r.slip_counts.contains("step_budget"));
  EXPECT_EQ(r.slip_counts.at("step_budget"), 6);
  EXPECT_TRUE(r.leg_counts.empty() || !r.leg_counts.contains("ok"));
}

// A budget that cuts one sample's SEA run at round I's most expensive grid point (one step short of it), so
// that the lines away from that point are still refined: every evaluation of round I's frontier lines (the
// grid's and the refinement's) lists that sample as failed exactly where a separate run of it under the same
// budget ends with step_budget.
TEST(StudyStepBudget, FrontierRefinementRunsUnderTheSeaBudget) {
  StudyConfig config = test::small_paper_study(12);
  config.rounds.resize(1);
  const StudyResult free_run = run_study(config);
  const auto sample = std::find_if(free_run.outcomes.begin(), free_run.outcomes.end(), [](const SampleOutcome& o) {
    return o.leg.status == sim::LegStatus::ok;
  });
  ASSERT_NE(sample, free_run.outcomes.end());
  const RoundResult& round = free_run.rounds.at(0);
  ASSERT_TRUE(round.ran) << round.skipped_because;
  const auto steps_at = [&](const PointValues& v, const sim::LegSetup& leg) {
    const actuator::SeaParams sea = sea_of(v);
    return sim::run_sea_leg(leg, {sea, sea, config.sea_initial}, sample->params, sample->slip, sample->leg);
  };
  long fewest = 1L << 40, most = 0;
  for (const GridPoint& g : round.grid) {
    const long steps = steps_at(g.values, config.leg).steps;
    fewest = std::min(fewest, steps);
    most = std::max(most, steps);
  }
  ASSERT_GT(most, fewest + 2) << "the grid's corners need different numbers of steps";
  config.leg.sea_tolerances.max_steps = most - 1;

  const StudyResult r = run_study(config);
  const RoundResult& cut = r.rounds.at(0);
  ASSERT_TRUE(cut.ran) << cut.skipped_because;
  int failed = 0, ok = 0, refinement_points = 0;
  for (const FrontierLine& line : cut.frontier) {
    for (const LineEvaluation& e : line.points) {
      PointValues v{};
      for (const FixedValue& f : cut.spec.fixed) v[static_cast<int>(f.param)] = f.value.value;
      v[static_cast<int>(line.param)] = e.value;
      v[static_cast<int>(line.fixed_param)] = line.fixed_value;
      const bool alone_failed = steps_at(v, config.leg).status == sim::SeaStatus::step_budget;
      const bool listed = std::count(e.failed_ids.begin(), e.failed_ids.end(), sample->id) == 1;
      EXPECT_EQ(listed, alone_failed) << "at " << v[0] << " Hz, ξ = " << v[1];
      (alone_failed ? failed : ok) += 1;
      refinement_points += e.on_grid ? 0 : 1;
      EXPECT_FALSE(std::isnan(e.statistic_m));
      for (double rmse : e.per_sample_rmse_m) EXPECT_TRUE(std::isfinite(rmse));
    }
    EXPECT_LE(line.refine_evaluations, config.frontier.max_evaluations + 2);  // + the two interval ends
  }
  EXPECT_GT(failed, 0);
  EXPECT_GT(ok, 0);
  EXPECT_GT(refinement_points, 0) << "the budget left no line to refine: the test shows nothing";
}

}  // namespace
}  // namespace seareq::study
