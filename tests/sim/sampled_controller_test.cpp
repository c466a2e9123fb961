// The sampled impedance controller (actuated_trial.hpp ControllerSampling): convergence to the continuous
// controller as the rate grows (first order: the hold and the backward difference each lag by half a period),
// sensors that change nothing when perfect, and noise that is a pure function of its key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "seareq/actuator/sensors.hpp"
#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"
#include "seareq/sim/actuated_trial.hpp"
#include "support/worked_gait.hpp"

namespace seareq::sim {
namespace {

using test::kPaperPoint;
using test::kWorked4;
using test::max_height_difference;

ActuatedLegTrial run(const ControllerSampling& controller, const actuator::NoiseKey& key = {}) {
  ActuatorSet set = paper_actuators(kPaperPoint, kPaperPoint);
  set.controller = controller;
  set.validate();
  return run_actuated_leg(LegSetup{}, set, kWorked4, test::worked_gait().record, test::worked_gait().ideal, true, key);
}

TEST(SampledController, ConvergesToTheContinuousControllerAtFirstOrder) {
  const ActuatedLegTrial continuous = run({});
  ASSERT_EQ(continuous.status, SeaStatus::ok);
  double previous = 0.0;
  for (double rate : {1000.0, 2000.0, 4000.0, 8000.0}) {
    const ActuatedLegTrial sampled = run({.rate_hz = rate});
    ASSERT_EQ(sampled.status, SeaStatus::ok) << rate;
    const double error = max_height_difference(sampled, continuous);
    std::printf("rate %6.0f Hz: max |dy| %.3e m, RMSE %.6e m (continuous %.6e), steps %d\n", rate, error,
                sampled.rmse_m, continuous.rmse_m, sampled.steps);
    // The integration restarts at every sample instant (the held command jumps there): at least one step per
    // period, against the continuous run's few dozen over the whole stance.
    ASSERT_FALSE(sampled.trajectory.empty());
    EXPECT_GE(sampled.steps, static_cast<int>(std::floor(sampled.trajectory.back().t_s * rate))) << rate;
    if (previous > 0.0) {
      const double order = std::log2(previous / error);
      EXPECT_NEAR(order, 1.0, 0.15) << rate << " Hz";
    }
    previous = error;
  }
  EXPECT_LT(previous, 1e-4);
}

TEST(SampledController, PerfectSensorsChangeNothing) {
  const ActuatedLegTrial plain = run({.rate_hz = 1000.0});
  const ActuatedLegTrial perfect = run({.rate_hz = 1000.0, .sensors = {0.0, 0.0, 0.0}}, {7, 11, 3});
  EXPECT_EQ(plain.rmse_m, perfect.rmse_m);
  EXPECT_EQ(plain.steps, perfect.steps);
  // A 2^40-count encoder is as good as none; a 4096-count one is not.
  const ActuatedLegTrial fine = run({.rate_hz = 1000.0, .sensors = {1099511627776.0, 0.0, 0.0}});
  EXPECT_NEAR(fine.rmse_m, plain.rmse_m, 1e-9 * plain.rmse_m);
  const ActuatedLegTrial coarse = run({.rate_hz = 1000.0, .sensors = {4096.0, 0.0, 0.0}});
  EXPECT_GT(std::fabs(coarse.rmse_m - plain.rmse_m), 1e-3 * plain.rmse_m);
}

TEST(SampledController, NoiseIsAPureFunctionOfItsKey) {
  const ControllerSampling noisy{.rate_hz = 1000.0, .sensors = {0.0, 1e-4, 200.0}};
  const ActuatedLegTrial a = run(noisy, {1, 5, 0});
  const ActuatedLegTrial b = run(noisy, {1, 5, 0});
  const ActuatedLegTrial other_sample = run(noisy, {1, 6, 0});
  const ActuatedLegTrial other_seed = run(noisy, {2, 5, 0});
  ASSERT_EQ(a.status, SeaStatus::ok);
  EXPECT_EQ(a.rmse_m, b.rmse_m);
  EXPECT_NE(a.rmse_m, other_sample.rmse_m);
  EXPECT_NE(a.rmse_m, other_seed.rmse_m);
  EXPECT_GT(a.rmse_m, run({.rate_hz = 1000.0, .sensors = {0.0, 0.0, 200.0}}).rmse_m * 0.5);
}

TEST(SampledController, DelayCostsTracking) {
  const double plain = run({.rate_hz = 1000.0}).rmse_m;
  const double delayed = run({.rate_hz = 1000.0, .delay_samples = 5}).rmse_m;
  EXPECT_GT(delayed, plain);
}

TEST(CounterGaussian, HasUnitMomentsAndIsKeyed) {
  double sum = 0.0, sum_sq = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double g = actuator::counter_gaussian({3, 4, 5}, static_cast<std::uint64_t>(i), 1);
    sum += g;
    sum_sq += g * g;
  }
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n));         // 5 standard errors
  EXPECT_NEAR(sum_sq / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_EQ(actuator::counter_gaussian({3, 4, 5}, 17, 1), actuator::counter_gaussian({3, 4, 5}, 17, 1));
  EXPECT_NE(actuator::counter_gaussian({3, 4, 5}, 17, 1), actuator::counter_gaussian({3, 4, 5}, 17, 2));
}

TEST(SampledController, RejectsBadSettings) {
  auto rejects = [](const ControllerSampling& c) {
    try {
      c.validate();
    } catch (const InputError&) {
      return true;
    }
    return false;
  };
  EXPECT_TRUE(rejects({.rate_hz = -1.0}));
  EXPECT_TRUE(rejects({.rate_hz = 1000.0, .delay_samples = -1}));
  EXPECT_TRUE(rejects({.rate_hz = 0.0, .sensors = {0.0, 1e-3, 0.0}}));
  EXPECT_FALSE(rejects({.rate_hz = 1000.0, .delay_samples = 2, .sensors = {4096.0, 1e-3, 200.0}}));
}

}  // namespace
}  // namespace seareq::sim
