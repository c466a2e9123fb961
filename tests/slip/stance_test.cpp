// Invariants of the SLIP stance integration: energy, scaling, event location.
#include "seareq/slip/stance.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace seareq::slip {
namespace {

const SlipParams kWorked{0.375, 2.25, -0.6, deg_to_rad(40.0)};  // docs/method.md §3 worked example
constexpr double kWorkedK = 473.45;                               // close to its k_opt

std::vector<double> uniform_times(double t_end, int n) {
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) t[i] = t_end * i / (n - 1);
  return t;
}

// The energy error over one stance stays within a few times the integration tolerance: at the tight
// tolerance of ode::Tolerances{} and at the production one (StanceOptions{}), each with its own bound.
TEST(Stance, ConservesEnergy) {
  StanceOptions tight;
  tight.tolerances = ode::Tolerances{};
  const std::pair<StanceOptions, double> cases[] = {{tight, 1e-9}, {StanceOptions{}, 1e-8}};
  for (const auto& [options, bound] : cases) {
    for (double k : {200.0, kWorkedK, 1500.0}) {
      SCOPED_TRACE("k = " + std::to_string(k) + ", rel_tol = " + std::to_string(options.tolerances.rel));
      const StanceResult first = simulate_stance(kWorked, k, options);
      ASSERT_EQ(first.end, StanceEnd::lifted_off);
      std::vector<SlipState> states;
      simulate_stance(kWorked, k, options, false, uniform_times(first.t_end_s, 200), &states);
      ASSERT_EQ(states.size(), 200u);
      const double e0 = stance_energy(kWorked, k, touchdown_state(kWorked));
      for (const SlipState& x : states) EXPECT_NEAR(stance_energy(kWorked, k, x), e0, bound * e0);
    }
  }
}

TEST(Stance, ScalingMassAndStiffnessTogetherLeavesTheTrajectoryUnchanged) {
  SlipParams heavy = kWorked;
  heavy.mass_kg *= 2.5;
  const StanceResult light_run = simulate_stance(kWorked, kWorkedK, {});
  const StanceResult heavy_run = simulate_stance(heavy, 2.5 * kWorkedK, {});
  ASSERT_EQ(light_run.end, StanceEnd::lifted_off);
  EXPECT_NEAR(heavy_run.t_end_s, light_run.t_end_s, 1e-12);
  const auto times = uniform_times(light_run.t_end_s, 50);
  std::vector<SlipState> a, b;
  simulate_stance(kWorked, kWorkedK, {}, false, times, &a);
  simulate_stance(heavy, 2.5 * kWorkedK, {}, false, times, &b);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(a[i][c], b[i][c], 1e-12);
}

TEST(Stance, LiftOffIsLocatedOnTheInterpolantNotAtAStep) {
  const StanceResult run = simulate_stance(kWorked, kWorkedK, {});
  ASSERT_EQ(run.end, StanceEnd::lifted_off);
  EXPECT_NEAR(std::hypot(run.state_end[0], run.state_end[1]), kWorked.l0_m, 1e-13);
  EXPECT_GT(run.state_end[0] * run.state_end[2] + run.state_end[1] * run.state_end[3], 0.0);  // extending
}

TEST(Stance, MinimumLegLengthIsWhereTheLegStopsShortening) {
  const StanceResult run = simulate_stance(kWorked, kWorkedK, {});
  std::vector<SlipState> around;
  const std::vector<double> times{run.t_r_min_s - 1e-4, run.t_r_min_s + 1e-4};
  simulate_stance(kWorked, kWorkedK, {}, false, times, &around);
  for (const SlipState& x : around) EXPECT_GT(std::hypot(x[0], x[1]), run.r_min_m);
  EXPECT_EQ(run.compressions, 1);
}

TEST(Stance, TooSoftALegCollapses) {
  EXPECT_EQ(simulate_stance(kWorked, 5.0, {}).end, StanceEnd::collapsed);
}

TEST(Stance, ALegThatExtendsFromTouchdownHasNoStance) {
  const SlipParams rising{0.375, 0.1, 1.0, deg_to_rad(10.0)};
  EXPECT_EQ(simulate_stance(rising, 500.0, {}).end, StanceEnd::no_compression);
}

// The residual run steps as the full run does and ends the same way, bit for bit, over Shooting K's whole scan
// range for gaits of every kind (a stiff bounce-back, the worked gait, a vaulting and a collapsing one), every
// ending the scan meets included; a lift-off that shares its step with the vertical is still ordered.
TEST(Stance, TheResidualRunEndsAsTheFullRunDoes) {
  const std::vector<SlipParams> gaits = {kWorked,
                                         {0.35, 3.0, -1.2, deg_to_rad(45.0)},
                                         {0.40, 1.2, 0.3, deg_to_rad(35.0)},
                                         {0.36, 0.5, -1.5, deg_to_rad(44.0)}};
  std::array<int, 7> ends{};
  for (const SlipParams& p : gaits) {
    const double k_unit = p.mass_kg * p.gravity_m_s2 / p.l0_m;
    for (int i = 0; i < 200; ++i) {
      const double k = k_unit * std::pow(2000.0, i / 199.0);
      const StanceResult full = simulate_stance(p, k, {}, /*stop_at_vertical=*/true);
      const StanceResult fast = simulate_stance_to_vertical(p, k, {});
      ++ends[static_cast<int>(full.end)];
      EXPECT_EQ(fast.end, full.end) << "k = " << k;
      EXPECT_EQ(fast.steps, full.steps) << "k = " << k;
      EXPECT_EQ(fast.passed_vertical, full.passed_vertical) << "k = " << k;
      EXPECT_EQ(fast.t_vertical_s, full.t_vertical_s) << "k = " << k;
      EXPECT_EQ(fast.state_vertical, full.state_vertical) << "k = " << k;
      if (full.end != StanceEnd::lifted_off) {
        EXPECT_EQ(fast.t_end_s, full.t_end_s) << "k = " << k;
        EXPECT_EQ(fast.state_end, full.state_end) << "k = " << k;
      }
    }
  }
  // The scan's endings all occur: bounce-back, vertical, collapse.
  EXPECT_GT(ends[static_cast<int>(StanceEnd::lifted_off)], 0);
  EXPECT_GT(ends[static_cast<int>(StanceEnd::reached_vertical)], 0);
  EXPECT_GT(ends[static_cast<int>(StanceEnd::collapsed)], 0);
}

// leg_shorter_than decides as std::hypot(x, y) < length does, also one ulp either side of the boundary.
TEST(Stance, LegShorterThanDecidesAsHypotDoes) {
  for (const double length : {0.0175, 0.05 * 0.375, 1.0, 0.0, -1.0}) {
    for (const double angle : {0.0, 0.3, 1.1, 1.5707963267948966, 2.9}) {
      const double x0 = length * std::sin(angle), y0 = length * std::cos(angle);
      double x = x0, y = y0;
      for (int step = -40; step <= 40; ++step) {
        const double scale = 1.0 + step * 1e-16;
        x = x0 * scale;
        y = y0 * scale;
        EXPECT_EQ(leg_shorter_than(x, y, length), std::hypot(x, y) < length) << x << " " << y << " " << length;
        const double xn = std::nextafter(x, 1.0), yp = std::nextafter(y, -1.0);
        EXPECT_EQ(leg_shorter_than(xn, yp, length), std::hypot(xn, yp) < length);
      }
      EXPECT_TRUE(leg_shorter_than(0.5 * x0, 0.5 * y0, length) || !(length > 0.0));
      EXPECT_EQ(leg_shorter_than(2.0 * x0 + 1.0, 2.0 * y0, length), false);
    }
  }
}

}  // namespace
}  // namespace seareq::slip
