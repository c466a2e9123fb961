// The ode layer's own helpers: the kept step history and the refined maximum of sampled smooth functions.
#include "seareq/ode/dense.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace seareq::ode {
namespace {

// x' = −x from x(0) = 1 at a loose tolerance, every step kept.
DenseHistory<1> decay_history(double t_end) {
  DenseRun<1> run(Tolerances{1e-6, 1e-6, 1e-3, 0.1});
  run.start({1.0}, 0.0);
  auto system = [](const std::array<double, 1>& x, std::array<double, 1>& dxdt, double) { dxdt[0] = -x[0]; };
  DenseHistory<1> history;
  while (history.size() == 0 || history.end_time() < t_end) {
    EXPECT_EQ(run.step(system), StepStatus::ok);
    history.append(run);
  }
  return history;
}

TEST(DenseHistory, InterpolatesAnywhereAndClampsOutside) {
  const DenseHistory<1> history = decay_history(2.0);
  ASSERT_GT(history.size(), 5u);
  for (double t = 0.0; t <= 2.0; t += 0.01) EXPECT_NEAR(history.state_at(t)[0], std::exp(-t), 1e-5) << t;
  EXPECT_EQ(history.state_at(0.0)[0], 1.0);  // the first step's start, exactly
  EXPECT_EQ(history.state_at(-1.0)[0], history.state_at(history.start_time())[0]);
  EXPECT_EQ(history.state_at(history.end_time() + 5.0)[0], history.state_at(history.end_time())[0]);
}

std::vector<double> grid(double a, double b, int n) {
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) t[i] = a + (b - a) * i / (n - 1);
  return t;
}

TEST(RefinedMaximum, FindsTheTrueMaximumAmongNearlyEqualOnes) {
  // Two humps, the later one sampled right on its top, the earlier one 0.05 % higher but between samples.
  auto f = [](double t) { return std::exp(-200.0 * (t - 0.2037) * (t - 0.2037)) * 1.0005 +
                                 std::exp(-200.0 * (t - 0.6) * (t - 0.6)); };
  const std::vector<double> t = grid(0.0, 1.0, 21);  // 0.6 is a sample, 0.2037 is not
  std::vector<double> f_at;
  for (double ti : t) f_at.push_back(f(ti));
  ASSERT_GT(f(0.6), f(0.2));  // the samples favour the second hump
  const double peak = refined_maximum(t, f_at, f);
  EXPECT_NEAR(peak, f(0.2037), 1e-9);
  EXPECT_GT(peak, f(0.6));
}

TEST(RefinedMaximum, AFlatHistoryIsRefinedOnceNotAtEverySample) {
  int evaluations = 0;
  auto flat = [&evaluations](double) {
    ++evaluations;
    return 2.5;
  };
  const std::vector<double> t = grid(0.0, 1.0, 200);
  const std::vector<double> f_at(200, 2.5);
  EXPECT_EQ(refined_maximum(t, f_at, flat), 2.5);
  EXPECT_LT(evaluations, 100);
}

// The step budget (issue 12): a run that would never end (x' = 1, no event) stops at max_steps with a status,
// keeping its last good state; a restart gets a fresh budget.
TEST(DenseRun, StopsAtItsStepBudgetWithTheLastGoodState) {
  auto system = [](const std::array<double, 1>&, std::array<double, 1>& dxdt, double) { dxdt[0] = 1.0; };
  DenseRun<1> run({.abs = 1e-9, .rel = 1e-9, .initial_step_s = 1e-3, .max_step_s = 1e-3, .max_steps = 25});
  run.start({0.0}, 0.0);
  int ok = 0;
  StepStatus status = StepStatus::ok;
  while ((status = run.step(system)) == StepStatus::ok) ++ok;
  EXPECT_EQ(status, StepStatus::step_budget);
  EXPECT_EQ(ok, 25);
  EXPECT_NEAR(run.current_time(), 25e-3, 1e-12);  // every step at the largest size allowed
  EXPECT_NEAR(run.current_state()[0], run.current_time(), 1e-12);
  EXPECT_EQ(run.step(system), StepStatus::step_budget);  // and stays spent
  run.start({0.0}, 0.0);
  EXPECT_EQ(run.step(system), StepStatus::ok);
}

}  // namespace
}  // namespace seareq::ode
