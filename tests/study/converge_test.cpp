// The convergence test on the requirement (docs/method.md §7): bookkeeping over designs and N.
#include "seareq/study/converge.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seareq/core/error.hpp"
#include "support/small_study.hpp"

namespace seareq::study {
namespace {

StudyConfig tiny() {
  StudyConfig c = test::small_paper_study(16, 3);
  c.frontier.bootstrap_resamples = 50;
  return c;
}

TEST(Convergence, TracksTheRefinedOmegaNBoundOverDesigns) {
  const StudyConfig c = tiny();
  const ConvergenceResult r = run_convergence(c, {16, 24}, 2, 1e9);
  ASSERT_EQ(r.rows.size(), 2u);
  ASSERT_FALSE(r.params.empty());
  EXPECT_EQ(r.params.front(), SeaParam::omega_n);
  const BoundSpread& b = r.rows[0].bounds[0];
  ASSERT_EQ(b.values.size(), 2u);
  // Each design's value is the bound a study with that seed finds on its own.
  StudyConfig second = c;
  second.sampling.seed = c.sampling.seed + 1;
  const StudyResult study = run_study(second);
  const RoundResult* round = requirement_round(study, SeaParam::omega_n);
  ASSERT_NE(round, nullptr);
  const FrontierLine& line = round->frontier[static_cast<std::size_t>(round->point.line)];
  if (line.param == SeaParam::omega_n && line.refined()) {
    EXPECT_EQ(b.values[1], line.crossing);
  }
  if (b.found == 2) {
    EXPECT_NEAR(b.mean, 0.5 * (b.values[0] + b.values[1]), 1e-12);
    EXPECT_NEAR(b.sd, std::fabs(b.values[0] - b.values[1]) / std::sqrt(2.0), 1e-9);
    ASSERT_TRUE(r.chosen_n);  // a huge tolerance: the first N settles
    EXPECT_EQ(*r.chosen_n, 16);
  }
  EXPECT_GT(r.rows[0].feasible_fraction, 0.0);
}

TEST(Convergence, SaysSoWhenNothingSettled) {
  EXPECT_FALSE(run_convergence(tiny(), {16}, 2, 1e-12).chosen_n);
}

TEST(Convergence, RejectsBadArguments) {
  EXPECT_THROW(run_convergence(paper_study(), {}, 5, 0.01), InputError);
  EXPECT_THROW(run_convergence(paper_study(), {1, 10}, 5, 0.01), InputError);
  EXPECT_THROW(run_convergence(paper_study(), {10, 20}, 5, 0.0), InputError);
  EXPECT_THROW(run_convergence(paper_study(), {10, 20}, 1, 0.01), InputError);
  // Bounded work, all checked before the first study runs (issue 12: --replicates 1e9 ran on, an N above IHS's
  // limit failed after the N before it, an infinite tolerance was written as null).
  EXPECT_THROW(run_convergence(paper_study(), {10, 20}, kMaxConvergenceReplicates + 1, 0.01), InputError);
  EXPECT_THROW(run_convergence(paper_study(), std::vector<int>(kMaxConvergenceCounts + 1, 10), 2, 0.01), InputError);
  EXPECT_THROW(run_convergence(paper_study(), {10, 30000}, 2, 0.01), InputError);  // IHS in 4 dimensions: 22360
  EXPECT_THROW(run_convergence(paper_study(), {10}, 2, INFINITY), InputError);
  EXPECT_THROW(run_convergence(paper_study(), {10}, 2, NAN), InputError);
  EXPECT_NO_THROW(validate_convergence(paper_study(), {10, 2000}, kMaxConvergenceReplicates, 1e9));
}

}  // namespace
}  // namespace seareq::study
