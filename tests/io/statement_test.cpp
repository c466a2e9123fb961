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

}  // namespace
}  // namespace seareq::io
