// Issue 7's tolerance rule as a regression test: on a small paper study, the production tolerances change
// k_opt and every per-sample RMSE by less than 1e-6 relative against 100× tighter ones, with the same
// statuses and requirements (bench/README.md has the full study's figures).
#include "seareq/study/accuracy.hpp"

#include <gtest/gtest.h>

#include "support/sanitized.hpp"
#include "support/small_study.hpp"

namespace seareq::study {
namespace {

// The rule of issue 7 covers the paper's rounds I–III. Round IV (ωn × Ks, beyond the paper) reaches a corner
// the rule was not chosen for: at ωn = 10 Hz, Ks = 10 N·m/rad, ρ = 10 1/s one sample's RMSE (1.28 mm) changes by
// 2.1e-6 relative (2.7e-9 m) against 100× tighter tolerances; it is checked separately below.
// Under the sanitizers the rounds are 2 × 2 (their corners, that corner among them) on the same 40 gaits
// (asan, user CPU: 8.1 -> 6.1 s and 11.6 -> 8.9 s; most of it is the gaits' stages at 100× tighter tolerances).
constexpr int kAccuracyPoints = test::case_count(3, 2);

TEST(Accuracy, ProductionTolerancesMeetTheOnePpmRule) {
  StudyConfig config = test::small_paper_study(40, kAccuracyPoints);
  config.rounds.resize(3);
  const StudyResult production = run_study(config);
  const StudyResult tight = run_study(with_scaled_tolerances(config, 0.01));
  int ok = 0;
  for (const SampleOutcome& o : production.outcomes) ok += o.leg.status == sim::LegStatus::ok;
  ASSERT_GE(ok, 5);  // enough SEA runs for the rule to mean something
  const ResultChanges c = compare_results(production, tight);
  EXPECT_TRUE(c.same_statuses);
  EXPECT_TRUE(c.same_requirements);
  EXPECT_LT(c.k_opt, 1e-6);
  EXPECT_LT(c.rmse, 1e-6) << c.worst_rmse_where << ", RMSE " << c.worst_rmse_m << " m";
  EXPECT_GT(c.rmse, 0.0);  // the two runs did integrate differently
  EXPECT_LT(c.crossing, 1e-4);  // a refined crossing moves by less than its own tolerance
}

TEST(Accuracy, TheLookupRoundsCornerStaysWithinAFewPpm) {
  const StudyConfig config = test::small_paper_study(40, kAccuracyPoints);
  const ResultChanges c = compare_results(run_study(config), run_study(with_scaled_tolerances(config, 0.01)));
  EXPECT_LT(c.rmse, 5e-6) << c.worst_rmse_where << ", RMSE " << c.worst_rmse_m << " m";
  EXPECT_LT(c.rmse_abs_m, 1e-8);
}

TEST(Accuracy, CompareSeesAChangedResult) {
  const StudyConfig config = test::small_paper_study(20, 2);
  const StudyResult a = run_study(config);
  StudyResult b = a;
  EXPECT_EQ(compare_results(a, b).rmse, 0.0);
  for (SampleOutcome& o : b.outcomes)
    if (o.slip.status == slip::SlipStatus::ok) o.slip.k_opt_n_per_m *= 1.0 + 1e-3;
  b.rounds.front().grid.front().per_sample_rmse_m.front() *= 2.0;
  const ResultChanges c = compare_results(b, a);
  EXPECT_NEAR(c.k_opt, 1e-3, 1e-12);
  EXPECT_NEAR(c.rmse, 1.0, 1e-12);
  EXPECT_NE(c.worst_rmse_where.find("round I"), std::string::npos) << c.worst_rmse_where;
}

}  // namespace
}  // namespace seareq::study
