// The requirement statement's wording (issue 11 item 2) on results built by hand, so each case is exactly the
// one named: a refined bound that holds for any value of the other swept parameter, a bound conditioned on that
// parameter's value (with the bound for any value beside it), and edges, which are never printed as bounds.
#include <gtest/gtest.h>

#include <cmath>

#include "seareq/io/results.hpp"

namespace seareq::io {
namespace {

using study::FrontierLine;
using study::LineStatus;
using study::SeaParam;

study::Axis axis(SeaParam p, double lo, double hi) { return {p, {lo, ""}, {hi, ""}, 5}; }

FrontierLine line(SeaParam p, SeaParam q, double q_value, LineStatus status, double crossing, double lo = NAN,
                  double hi = NAN) {
  FrontierLine l;
  l.param = p;
  l.fixed_param = q;
  l.fixed_value = q_value;
  l.status = status;
  l.crossing = crossing;
  l.ci95_lo = lo;
  l.ci95_hi = hi;
  return l;
}

// One round I-like round (ωn × ξ at Ks = 100, ρ = 5) whose requirement point lies on `lines[chosen]`.
study::StudyResult one_round(std::vector<FrontierLine> lines, int chosen, std::optional<double> bound_for_any) {
  study::StudyResult result;
  result.config = study::paper_study();
  study::RoundResult r;
  r.spec = result.config.rounds[0];
  r.spec.x = axis(SeaParam::omega_n, 10.0, 60.0);
  r.spec.y = axis(SeaParam::xi, 0.3, 1.0);
  r.ran = true;
  r.frontier = std::move(lines);
  r.point.line = chosen;
  const FrontierLine& l = r.frontier[static_cast<std::size_t>(chosen)];
  r.point.values = {0.0, 0.0, 100.0, 5.0};
  r.point.values[static_cast<int>(l.param)] = l.crossing;
  r.point.values[static_cast<int>(l.fixed_param)] = l.fixed_value;
  r.point.bound_for_any = bound_for_any;
  result.rounds.push_back(std::move(r));
  return result;
}

TEST(Statement, ABoundThatHoldsForAnyValueOfTheOtherParameter) {
  const auto result = one_round({line(SeaParam::omega_n, SeaParam::xi, 0.3, LineStatus::crossed, 46.53, 45.97, 47.1)},
                                0, 46.53);
  // bandwidth: ωn × the ξ = 0.3 ratio of Eq. 10 (1.651…), printed to 4 digits.
  EXPECT_EQ(requirement_statement(result),
            "ωn ≥ 46.53 Hz [45.97, 47.1] (bandwidth ≥ 76.83 Hz) for any ξ in [0.3, 1] — at Ks = 100 N·m/rad, "
            "ρ = 5 1/s");
}

TEST(Statement, ABoundConditionedOnTheOtherParameterSaysAtWhichValueAndGivesTheBoundForAny) {
  // The least demanding point is at ξ = 0.65; over every ξ of the grid ωn ≥ 52 Hz is needed.
  const auto result = one_round({line(SeaParam::omega_n, SeaParam::xi, 0.65, LineStatus::crossed, 40.0, 39.0, 41.0)},
                                0, 52.0);
  const std::string s = requirement_statement(result);
  EXPECT_EQ(s.rfind("ωn ≥ 40 Hz [39, 41] (bandwidth ≥ ", 0), 0u) << s;
  EXPECT_NE(s.find(" at ξ = 0.65 (for any ξ in [0.3, 1]: ωn ≥ 52 Hz) — at Ks = 100 N·m/rad, ρ = 5 1/s"),
            std::string::npos) << s;
  // Without a bound for every ξ (some line holds nowhere), the statement says so instead.
  const auto some = one_round({line(SeaParam::omega_n, SeaParam::xi, 0.65, LineStatus::crossed, 40.0)}, 0, std::nullopt);
  EXPECT_NE(requirement_statement(some).find(" at ξ = 0.65 (at some ξ in [0.3, 1] no ωn in range suffices)"),
            std::string::npos) << requirement_statement(some);
}

TEST(Statement, AnEdgeIsNeverPrintedAsABound) {
  // Every point holds on the line at the least demanding ξ: neither ωn nor ξ is bounded within the grid.
  const auto edge = one_round({line(SeaParam::omega_n, SeaParam::xi, 0.3, LineStatus::holds_everywhere, 10.0)}, 0,
                              std::nullopt);
  const std::string s = requirement_statement(edge);
  EXPECT_EQ(s, "no bound on ωn within [10, 60] Hz and no bound on ξ within [0.3, 1] — at Ks = 100 N·m/rad, ρ = 5 1/s");
  EXPECT_EQ(s.find("≥"), std::string::npos) << s;
  // On a line at a more demanding ξ the edge is conditioned on that ξ, still without a bound on ωn.
  const auto at = one_round({line(SeaParam::omega_n, SeaParam::xi, 0.825, LineStatus::holds_everywhere, 10.0)}, 0,
                            std::nullopt);
  EXPECT_EQ(requirement_statement(at), "no bound on ωn within [10, 60] Hz at ξ = 0.825 — at Ks = 100 N·m/rad, ρ = 5 1/s");
  // requirements.json's edge flag agrees: ωn at its least demanding end is an edge, not refined.
  const auto reqs = final_requirements(edge);
  ASSERT_FALSE(reqs.empty());
  EXPECT_EQ(reqs[0].param, SeaParam::omega_n);
  EXPECT_TRUE(reqs[0].edge);
  EXPECT_FALSE(reqs[0].refined);
  EXPECT_FALSE(reqs[0].ci95.has_value());
}

// A grid point of a line: its value, statistic and failed runs.
study::LineEvaluation grid_point(double value, double statistic_m, std::vector<int> failed_ids = {}) {
  study::LineEvaluation e;
  e.value = value;
  e.statistic_m = statistic_m;
  e.failed_ids = std::move(failed_ids);
  e.on_grid = true;
  return e;
}

// Each line without a crossing says why (issue 18: a round reported "1 of 6 lines crossed" and no bound, and the
// other five said nothing): edges, lines on which nothing holds, and lines on which only the less demanding side
// holds (a sampled loop that a lower gear ratio destabilises), grouped by reason; crossed lines are not listed.
TEST(Statement, TheLinesThatDidNotCrossSayWhy) {
  auto edge = [](double omega_n) {
    FrontierLine l = line(SeaParam::xi, SeaParam::omega_n, omega_n, LineStatus::holds_everywhere, 0.3);
    l.points = {grid_point(0.3, 0.5e-3), grid_point(1.0, 0.4e-3)};
    return l;
  };
  auto nowhere = [](double omega_n) {
    FrontierLine l = line(SeaParam::xi, SeaParam::omega_n, omega_n, LineStatus::holds_nowhere, NAN);
    l.points = {grid_point(0.3, 5e-3), grid_point(1.0, 4e-3)};
    return l;
  };
  FrontierLine reversed = line(SeaParam::omega_n, SeaParam::xi, 0.3, LineStatus::holds_nowhere, NAN);
  reversed.points = {grid_point(10.0, 0.9e-3), grid_point(35.0, 0.8e-3), grid_point(60.0, 40e-3, {2, 5, 7})};
  FrontierLine crossed = line(SeaParam::omega_n, SeaParam::xi, 1.0, LineStatus::crossed, 40.0, 39.0, 41.0);
  auto result = one_round({crossed, nowhere(10.0), edge(47.5), nowhere(22.5), reversed, edge(60.0)}, 0, std::nullopt);
  study::RoundResult& r = result.rounds.front();
  r.requirement.threshold_m = 1e-3;
  r.grid.resize(4);
  for (study::GridPoint& g : r.grid) g.n_ok = 4;
  EXPECT_EQ(uncrossed_lines_text(r, result.config),
            "  ξ at ωn = 10, 22.5 Hz: no grid point holds (nothing within [0.3, 1] suffices)\n"
            "  ξ at ωn = 47.5, 60 Hz: every grid point holds (an edge: no bound within [0.3, 1])\n"
            "  ωn at ξ = 0.3: holds at ωn = 10, 35 Hz but fails at the more demanding ωn = 60 Hz (3 of 4 SEA runs "
            "failed there): more demand does worse along this line, so it gives no bound 'ωn ≥ …'\n");
  // A round whose every line crossed adds nothing.
  EXPECT_EQ(uncrossed_lines_text(one_round({crossed}, 0, std::nullopt).rounds.front(), result.config), "");
}

}  // namespace
}  // namespace seareq::io
