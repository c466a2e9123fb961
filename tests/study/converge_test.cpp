// The convergence test's bookkeeping (docs/method.md §7).
#include "seareq/study/converge.hpp"

#include <gtest/gtest.h>

#include "seareq/core/error.hpp"

namespace seareq::study {
namespace {

TEST(Convergence, ReportsMetricsAgainstNAndTheirRelativeChange) {
  const ConvergenceResult r = run_convergence(paper_study(), {12, 24}, 1e9);
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_EQ(r.metric_names.size(), 7u);  // k_opt mean and std, leg ok fraction, RMSE at 4 corners
  EXPECT_TRUE(r.rows[0].relative_change.empty());
  ASSERT_EQ(r.rows[1].relative_change.size(), 7u);
  ASSERT_TRUE(r.chosen_n);  // any change is below a huge tolerance
  EXPECT_EQ(*r.chosen_n, 12);
}

TEST(Convergence, SaysSoWhenNothingConverged) {
  const ConvergenceResult r = run_convergence(paper_study(), {12, 24}, 1e-12);
  EXPECT_FALSE(r.chosen_n);
}

TEST(Convergence, RejectsBadArguments) {
  EXPECT_THROW(run_convergence(paper_study(), {}, 0.01), InputError);
  EXPECT_THROW(run_convergence(paper_study(), {1, 10}, 0.01), InputError);
  EXPECT_THROW(run_convergence(paper_study(), {10, 20}, 0.0), InputError);
}

}  // namespace
}  // namespace seareq::study
