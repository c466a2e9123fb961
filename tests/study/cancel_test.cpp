// RunOptions::cancel: a run asked to stop throws study::Cancelled instead of returning a partial result, and a
// run never asked runs to the end.
#include <gtest/gtest.h>

#include <atomic>

#include "seareq/study/pipeline.hpp"
#include "support/small_study.hpp"

namespace seareq::study {
namespace {

TEST(RunCancel, StopRequestedBeforeTheRunThrowsBeforeAnyTrialIsReported) {
  std::atomic<bool> stop{true};
  RunOptions options;
  options.cancel = &stop;
  long reported = 0;
  options.progress = [&](const std::string&, long, long) { ++reported; };
  EXPECT_THROW(run_study(test::small_paper_study(8, 2), options), Cancelled);
  EXPECT_EQ(reported, 0);
}

TEST(RunCancel, StopRequestedDuringARoundThrows) {
  std::atomic<bool> stop{false};
  RunOptions options;
  options.cancel = &stop;
  std::vector<std::string> stages;
  options.progress = [&](const std::string& stage, long, long) {
    stages.push_back(stage);
    if (stage == "round I") stop.store(true);  // rounds II and III must not run
  };
  EXPECT_THROW(run_study(test::small_paper_study(8, 2), options), Cancelled);
  ASSERT_FALSE(stages.empty());
  EXPECT_EQ(stages.back().rfind("round I", 0), 0u) << stages.back();  // round I or its frontier, never II or III
  for (const std::string& stage : stages) EXPECT_EQ(stage.find("round II"), std::string::npos) << stage;
}

TEST(RunCancel, AFlagNeverRaisedChangesNothing) {
  std::atomic<bool> stop{false};
  RunOptions options;
  options.cancel = &stop;
  const StudyResult with = run_study(test::small_paper_study(8, 2), options);
  const StudyResult without = run_study(test::small_paper_study(8, 2));
  ASSERT_EQ(with.rounds.size(), without.rounds.size());
  for (std::size_t r = 0; r < with.rounds.size(); ++r) {
    ASSERT_EQ(with.rounds[r].grid.size(), without.rounds[r].grid.size());
    for (std::size_t p = 0; p < with.rounds[r].grid.size(); ++p)
      EXPECT_EQ(with.rounds[r].grid[p].rmse_m, without.rounds[r].grid[p].rmse_m);
  }
}

}  // namespace
}  // namespace seareq::study
