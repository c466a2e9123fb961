// The frontier's line analysis on synthetic curves with known crossings (docs/method.md §6): bracketing on a
// grid, TOMS 748 refinement, the interpolated crossing the bootstrap uses, and the requirement point.
#include "seareq/study/frontier.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seareq/study/bootstrap.hpp"

namespace seareq::study {
namespace {

const std::vector<double> kGrid{10, 22.5, 35, 47.5, 60};

std::vector<double> on_grid(double (*f)(double)) {
  std::vector<double> s;
  for (double v : kGrid) s.push_back(f(v));
  return s;
}

// RMSE ∝ 1/ωn²: crosses 1e-3 at ωn = sqrt(2000) ≈ 44.72.
double falling(double w) { return 2.0 / (w * w); }

TEST(Frontier, MonotoneCurveCrossesOnceAndRefinesToTheKnownRoot) {
  const Bracket b = find_bracket(on_grid(falling), 1e-3, Demanding::higher);
  EXPECT_EQ(b.status, LineStatus::crossed);
  EXPECT_EQ(b.sign_changes, 1);
  EXPECT_EQ(kGrid[b.holding], 47.5);
  EXPECT_EQ(kGrid[b.failing], 35);
  FrontierOptions options;
  const Crossing c = refine_crossing(falling, 47.5, falling(47.5), 35, falling(35), 1e-3, options);
  EXPECT_TRUE(c.converged);
  EXPECT_NEAR(c.value, std::sqrt(2000.0), 1e-4 * std::sqrt(2000.0));
  EXPECT_LE(c.hi - c.lo, 1e-4 * c.hi);
  EXPECT_LT(c.evaluations, 12);  // TOMS 748 on a smooth curve: a handful of SEA points, not a bisection's 17
  options.rel_tol = 1e-8;
  EXPECT_NEAR(refine_crossing(falling, 47.5, falling(47.5), 35, falling(35), 1e-3, options).value, std::sqrt(2000.0),
              1e-6);
}

TEST(Frontier, TwoCrossingsTakeTheOneNearestTheDemandingEnd) {
  // Holds at 22.5 only, fails at 35, holds again from 47.5: two sign changes beyond the first; the bound is
  // between 35 and 47.5 (the crossing nearest the demanding end, 60).
  const std::vector<double> s{2.0, 0.5, 2.0, 0.5, 0.4};
  const Bracket b = find_bracket(s, 1.0, Demanding::higher);
  EXPECT_EQ(b.status, LineStatus::crossed_more_than_once);
  EXPECT_EQ(b.sign_changes, 3);
  EXPECT_EQ(kGrid[b.holding], 47.5);
  EXPECT_EQ(kGrid[b.failing], 35);
  // The same curve through the interpolation: linear between 35 (2.0) and 47.5 (0.5): 1.0 at 35 + 12.5·2/3.
  const double c = interpolated_crossing(kGrid, [&](int k) { return s[k]; }, 1.0, Demanding::higher);
  EXPECT_NEAR(c, 35 + 12.5 * 2.0 / 3.0, 1e-12);
}

TEST(Frontier, ALineThatNeverCrossesSaysSo) {
  const std::vector<double> low(5, 0.1), high(5, 9.0);
  const Bracket every = find_bracket(low, 1.0, Demanding::higher);
  EXPECT_EQ(every.status, LineStatus::holds_everywhere);
  EXPECT_EQ(kGrid[every.holding], 10);  // the least demanding end: an edge, not a requirement
  EXPECT_EQ(find_bracket(high, 1.0, Demanding::higher).status, LineStatus::holds_nowhere);
  EXPECT_TRUE(std::isnan(interpolated_crossing(kGrid, [&](int k) { return high[k]; }, 1.0, Demanding::higher)));
  EXPECT_EQ(interpolated_crossing(kGrid, [&](int k) { return low[k]; }, 1.0, Demanding::higher), 10);
  // Holding only on the less demanding side of a failure is no bound of the form "at least this demanding".
  EXPECT_EQ(find_bracket({0.5, 0.5, 2, 2, 2}, 1.0, Demanding::higher).status, LineStatus::holds_nowhere);
}

TEST(Frontier, AnEdgeCrossingAndLowerIsHarder) {
  // Ks: lower is harder; RMSE grows with Ks and crosses between the last two grid values (the edge cell).
  const std::vector<double> ks{10, 132.5, 255, 377.5, 500};
  const auto rising = [](double k) { return k / 450.0; };  // 1 at Ks = 450
  std::vector<double> s;
  for (double k : ks) s.push_back(rising(k));
  const Bracket b = find_bracket(s, 1.0, Demanding::lower);
  EXPECT_EQ(b.status, LineStatus::crossed);
  EXPECT_EQ(ks[b.holding], 377.5);
  EXPECT_EQ(ks[b.failing], 500);
  const Crossing c = refine_crossing(rising, 377.5, rising(377.5), 500, rising(500), 1.0, FrontierOptions{});
  EXPECT_NEAR(c.value, 450.0, 450e-4);
  EXPECT_NEAR(interpolated_crossing(ks, [&](int k) { return s[k]; }, 1.0, Demanding::lower), 450.0, 1e-9);
  // The very first cell next to the demanding end: only the most demanding point holds.
  const Bracket first = find_bracket({2, 2, 2, 2, 0.5}, 1.0, Demanding::higher);
  EXPECT_EQ(first.status, LineStatus::crossed);
  EXPECT_EQ(first.holding, 4);
  EXPECT_EQ(first.failing, 3);
}

FrontierLine line(SeaParam p, SeaParam q, double q_value, LineStatus status, double crossing) {
  FrontierLine l;
  l.param = p;
  l.fixed_param = q;
  l.fixed_value = q_value;
  l.status = status;
  l.crossing = crossing;
  return l;
}

TEST(Frontier, TheRequirementPointIsTheLeastDemandingPointOfTheFrontier) {
  // ωn in [10, 60] × ξ in [0.3, 1]: crossings 46.5 at ξ 0.3 and 46 at ξ 1; the ξ lines hold everywhere
  // from ωn 47.5, nowhere below.
  std::vector<FrontierLine> lines{line(SeaParam::omega_n, SeaParam::xi, 0.3, LineStatus::crossed, 46.5),
                                  line(SeaParam::omega_n, SeaParam::xi, 1.0, LineStatus::crossed, 46.0),
                                  line(SeaParam::xi, SeaParam::omega_n, 35, LineStatus::holds_nowhere, NAN),
                                  line(SeaParam::xi, SeaParam::omega_n, 47.5, LineStatus::holds_everywhere, 0.3)};
  const std::array<Demanding, study::kMaxRoundParams> d{Demanding::higher, Demanding::higher, Demanding::lower,
                                                        Demanding::lower};
  const RequirementPoint p =
      choose_requirement_point(lines, SeaParam::omega_n, 10, 60, SeaParam::xi, 0.3, 1.0, {0, 0, 100, 5}, d);
  ASSERT_EQ(p.line, 0);  // (46.5, 0.3): demand 0.73, against (46, 1): 0.72 + 1 and (47.5, 0.3): 0.75
  EXPECT_EQ(p.values, (study::PointValues{46.5, 0.3, 100, 5}));
  EXPECT_NEAR(p.demand, 36.5 / 50, 1e-12);
  ASSERT_TRUE(p.bound_for_any);
  EXPECT_EQ(*p.bound_for_any, 46.5);  // the most demanding ωn crossing over every ξ line
  lines[1].crossing = 48.0;
  EXPECT_EQ(*choose_requirement_point(lines, SeaParam::omega_n, 10, 60, SeaParam::xi, 0.3, 1.0, {0, 0, 100, 5}, d)
                 .bound_for_any,
            48.0);
  lines[1].status = LineStatus::holds_nowhere;
  EXPECT_FALSE(choose_requirement_point(lines, SeaParam::omega_n, 10, 60, SeaParam::xi, 0.3, 1.0, {0, 0, 100, 5}, d)
                   .bound_for_any);
  for (FrontierLine& l : lines) l.status = LineStatus::holds_nowhere;
  EXPECT_EQ(choose_requirement_point(lines, SeaParam::omega_n, 10, 60, SeaParam::xi, 0.3, 1.0, {0, 0, 100, 5}, d).line, -1);
}

TEST(Frontier, StatisticsOfThePerSampleRmse) {
  const std::vector<double> r{3.0, 4.0, 0.0, 1.0};
  EXPECT_DOUBLE_EQ(statistic_of(Statistic::pooled, r), std::sqrt(26.0 / 4.0));
  EXPECT_EQ(statistic_of(Statistic::max, r), 4.0);
  EXPECT_DOUBLE_EQ(statistic_of(Statistic::p95, r), 3.85);
  const std::vector<int> all_once{1, 1, 1, 1}, twice_the_worst{0, 2, 1, 1};
  EXPECT_DOUBLE_EQ(resampled_statistic(Statistic::pooled, r, all_once.data()), statistic_of(Statistic::pooled, r));
  EXPECT_DOUBLE_EQ(resampled_statistic(Statistic::pooled, r, twice_the_worst.data()), std::sqrt(33.0 / 4.0));
  EXPECT_EQ(resampled_statistic(Statistic::max, r, std::vector<int>{2, 0, 1, 1}.data()), 3.0);
  EXPECT_DOUBLE_EQ(resampled_statistic(Statistic::p95, r, twice_the_worst.data()),
                   statistic_of(Statistic::p95, {4.0, 4.0, 0.0, 1.0}));
}

TEST(Bootstrap, ResamplesAreReproducibleAndUniform) {
  const Resamples a = draw_resamples(200, 50, 7), b = draw_resamples(200, 50, 7), c = draw_resamples(200, 50, 8);
  EXPECT_EQ(a.counts, b.counts);
  EXPECT_NE(a.counts, c.counts);
  std::vector<long> total(50, 0);
  for (int k = 0; k < a.b; ++k) {
    int sum = 0;
    for (int s = 0; s < 50; ++s) {
      sum += a.of(k)[s];
      total[s] += a.of(k)[s];
    }
    EXPECT_EQ(sum, 50);
  }
  for (long t : total) EXPECT_NEAR(static_cast<double>(t), 200.0, 5 * std::sqrt(200.0));  // each sample drawn 200 times on average
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_EQ(quantile({4, 1, 3, 2}, 0.0), 1.0);
}

}  // namespace
}  // namespace seareq::study
