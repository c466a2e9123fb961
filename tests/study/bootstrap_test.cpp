// The bootstrap's interpolation against brute force (docs/method.md §6): for each resample, the crossing found
// by interpolating the statistic between the points already evaluated agrees, to 1 % of the bound, with the
// crossing found by new SEA runs for that resample (TOMS 748 on the resampled statistic, tight tolerance).
#include "seareq/study/bootstrap.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seareq/core/units.hpp"
#include "seareq/study/pipeline.hpp"
#include "support/small_study.hpp"

namespace seareq::study {
namespace {

TEST(Bootstrap, InterpolatedCrossingsAgreeWithBruteForce) {
  StudyConfig c = test::small_paper_study(40, 5);
  c.rounds.resize(1);
  c.frontier.bootstrap_resamples = 200;
  const StudyResult r = run_study(c);
  const RoundResult& round = r.rounds[0];
  const Resamples resamples = draw_resamples(200, static_cast<int>(r.ok_ids.size()), bootstrap_seed(c));
  ASSERT_GE(r.ok_ids.size(), 5u);
  // The per-sample RMSE at a new ωn on a line, from new SEA runs.
  const auto per_sample_at = [&](double omega_n_hz, double xi) {
    std::vector<double> rmse;
    const actuator::SeaParams sea{hz_to_rad_s(omega_n_hz), xi, 100.0, 5.0};
    for (int id : r.ok_ids) {
      const SampleOutcome& o = r.outcomes[static_cast<std::size_t>(id - 1)];
      rmse.push_back(sim::run_sea_leg(c.leg, {sea, sea, c.sea_initial, false}, o.params, o.slip, o.leg).rmse_m);
    }
    return rmse;
  };
  int compared = 0;
  double worst = 0.0;
  for (const FrontierLine& line : round.frontier) {
    if (line.param != SeaParam::omega_n || !line.refined()) continue;
    std::vector<double> values;
    for (const LineEvaluation& p : line.points) values.push_back(p.value);
    for (int b = 0; b < 40; ++b) {
      const int* counts = resamples.of(b);
      const double threshold = round.bootstrap_thresholds_m[static_cast<std::size_t>(b)];
      const auto stat_at = [&](int k) { return resampled_statistic(Statistic::pooled, line.points[k].per_sample_rmse_m, counts); };
      const double interpolated = interpolated_crossing(values, stat_at, threshold, Demanding::higher);
      // Brute force: bracket on the grid points, refine on new runs.
      std::vector<double> grid_values, grid_stat;
      for (std::size_t k = 0; k < line.points.size(); ++k) {
        if (!line.points[k].on_grid) continue;
        grid_values.push_back(line.points[k].value);
        grid_stat.push_back(stat_at(static_cast<int>(k)));
      }
      const Bracket bracket = find_bracket(grid_stat, threshold, Demanding::higher);
      if (bracket.status != LineStatus::crossed && bracket.status != LineStatus::crossed_more_than_once) {
        EXPECT_TRUE(std::isnan(interpolated) || interpolated == grid_values.front()) << "resample " << b;
        continue;
      }
      FrontierOptions tight;
      tight.rel_tol = 1e-7;
      const Crossing brute = refine_crossing(
          [&](double v) { return resampled_statistic(Statistic::pooled, per_sample_at(v, line.fixed_value), counts); },
          grid_values[bracket.holding], grid_stat[bracket.holding], grid_values[bracket.failing],
          grid_stat[bracket.failing], threshold, tight);
      const double error = std::fabs(interpolated - brute.value) / brute.value;
      worst = std::max(worst, error);
      EXPECT_LT(error, 0.01) << "ξ " << line.fixed_value << " resample " << b << ": " << interpolated << " vs "
                             << brute.value;
      ++compared;
    }
  }
  EXPECT_GE(compared, 40);
  std::printf("bootstrap interpolation vs brute force: %d resampled crossings, worst relative error %.2e\n",
              compared, worst);
}

}  // namespace
}  // namespace seareq::study
