// The physical SEA's sampled torque loop (physical_dynamics.hpp, sim/torque_loop.hpp): convergence to the
// continuous loop (Eq. 4) as its rate grows, at first order (the hold and the backward difference each lag by
// half a period); a perfect deflection sensor and zero noise change nothing; limits far above the peaks change
// nothing bit for bit; its noise is a pure function of the key; bad settings are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"
#include "seareq/sim/actuated_trial.hpp"
#include "support/worked_gait.hpp"

namespace seareq::sim {
namespace {

using test::kPaperPoint;
using test::kWorked4;
using test::max_height_difference;

// examples/actuators/physical-paper-point.toml's SEA (Eqs. 6–9 give the paper's point) at ankle and knee.
struct Loop {
  double rate_hz = 0.0, counts = 0.0, noise_nm = 0.0, filter_hz = actuator::kNoFilter;
  actuator::ActuatorLimits limits{};
};
ActuatorSet physical(const Loop& loop) {
  ActuatorSet set;
  for (int j = 0; j < 2; ++j) {
    JointActuator& a = set.joints[j];
    a.model = ActuatorModel::physical;
    a.physical.sea = actuator::to_physical(kPaperPoint, 0.1, 1.0);
    a.physical.derivative_filter_hz = loop.filter_hz;
    a.physical.limits = loop.limits;
    a.physical.torque_loop_rate_hz = loop.rate_hz;
    a.physical.deflection_counts_per_rev = loop.counts;
    a.physical.torque_noise_nm = loop.noise_nm;
  }
  return set;
}

ActuatedLegTrial run(const ActuatorSet& set, const actuator::NoiseKey& key = {}) {
  set.validate();
  return run_actuated_leg(LegSetup{}, set, kWorked4, test::worked_gait().record, test::worked_gait().ideal, true, key);
}
ActuatedLegTrial run(const Loop& loop, const actuator::NoiseKey& key = {}) { return run(physical(loop), key); }

TEST(SampledTorqueLoop, ConvergesToTheContinuousLoopAtFirstOrder) {
  for (double filter_hz : {actuator::kNoFilter, 500.0}) {  // Eq. 4 exactly, and a filtered derivative
    const ActuatedLegTrial continuous = run(Loop{.filter_hz = filter_hz});
    ASSERT_EQ(continuous.status, SeaStatus::ok);
    double previous = 0.0;
    for (double rate : {2000.0, 4000.0, 8000.0, 16000.0}) {
      const ActuatedLegTrial sampled = run(Loop{.rate_hz = rate, .filter_hz = filter_hz});
      ASSERT_EQ(sampled.status, SeaStatus::ok) << rate;
      const double error = max_height_difference(sampled, continuous);
      std::printf("filter %g Hz, loop %6.0f Hz: max |dy| %.3e m, RMSE %.6e m (continuous %.6e), steps %d\n",
                  filter_hz, rate, error, sampled.rmse_m, continuous.rmse_m, sampled.steps);
      if (previous > 0.0) {
        EXPECT_NEAR(std::log2(previous / error), 1.0, 0.2) << filter_hz << " Hz, " << rate << " Hz";
      }
      previous = error;
    }
    EXPECT_LT(previous, 2.5e-6) << filter_hz;  // 16 kHz: 1.7 µm
  }
}

TEST(SampledTorqueLoop, PerfectSensorsAndZeroNoiseChangeNothing) {
  const ActuatedLegTrial plain = run(Loop{.rate_hz = 4000.0});
  ASSERT_EQ(plain.status, SeaStatus::ok);
  const ActuatedLegTrial keyed = run(Loop{.rate_hz = 4000.0, .counts = 0.0, .noise_nm = 0.0}, {7, 11, 3});
  EXPECT_EQ(plain.rmse_m, keyed.rmse_m);
  EXPECT_EQ(plain.steps, keyed.steps);
  EXPECT_EQ(plain.usage[1].peak_motor_torque_nm, keyed.usage[1].peak_motor_torque_nm);
  // A 2^40-count deflection sensor is as good as none; a 4096-count one is not (a count is 0.15 N·m of spring
  // torque at Ks = 100 N·m/rad).
  const ActuatedLegTrial fine = run(Loop{.rate_hz = 4000.0, .counts = 1099511627776.0});
  EXPECT_NEAR(fine.rmse_m, plain.rmse_m, 1e-8 * plain.rmse_m);
  const ActuatedLegTrial coarse = run(Loop{.rate_hz = 4000.0, .counts = 4096.0});
  EXPECT_GT(std::fabs(coarse.rmse_m - plain.rmse_m), 1e-3 * plain.rmse_m);
}

TEST(SampledTorqueLoop, LimitsFarAboveThePeaksChangeNothingBitForBit) {
  const ActuatedLegTrial plain = run(Loop{.rate_hz = 4000.0});
  // A sampled loop takes a torque limit without a filter: its motor torque is the held command.
  const ActuatedLegTrial limited = run(Loop{.rate_hz = 4000.0, .limits = {1e4, 1e4, 3.0}});
  EXPECT_EQ(plain.rmse_m, limited.rmse_m);
  EXPECT_EQ(plain.steps, limited.steps);
  EXPECT_EQ(limited.usage[1].peak_torque_s, 0.0);
  EXPECT_EQ(limited.usage[1].torque_speed_s, 0.0);
  // A limit that binds acts and is counted.
  const ActuatedLegTrial bound = run(Loop{.rate_hz = 4000.0, .limits = {4.0, 0.0, 0.0}});
  EXPECT_GT(bound.usage[1].peak_torque_s, 0.0);
  EXPECT_LE(bound.usage[1].peak_motor_torque_nm, 4.0);
}

TEST(SampledTorqueLoop, NoiseIsAPureFunctionOfItsKeyAndApartFromTheAngleNoise) {
  const Loop noisy{.rate_hz = 4000.0, .noise_nm = 0.05};
  const ActuatedLegTrial a = run(noisy, {1, 5, 0});
  ASSERT_EQ(a.status, SeaStatus::ok);
  EXPECT_EQ(a.rmse_m, run(noisy, {1, 5, 0}).rmse_m);
  EXPECT_NE(a.rmse_m, run(noisy, {1, 6, 0}).rmse_m);
  EXPECT_NE(a.rmse_m, run(noisy, {2, 5, 0}).rmse_m);
  EXPECT_NE(a.rmse_m, run(Loop{.rate_hz = 4000.0}).rmse_m);
  // With a sampled controller at the same instants, its angle noise and the loop's torque noise are separate
  // channels: the pair differs from either alone.
  ActuatorSet both = physical(noisy);
  both.controller = {.rate_hz = 1000.0, .sensors = {0.0, 1e-4, 0.0}};
  ActuatorSet angles_only = physical(Loop{.rate_hz = 4000.0});
  angles_only.controller = both.controller;
  const ActuatedLegTrial b = run(both, {1, 5, 0}), c = run(angles_only, {1, 5, 0});
  ASSERT_EQ(b.status, SeaStatus::ok);
  EXPECT_NE(b.rmse_m, c.rmse_m);
  EXPECT_EQ(b.rmse_m, run(both, {1, 5, 0}).rmse_m);
}

TEST(SampledTorqueLoop, RejectsBadSettings) {
  auto rejects = [](const Loop& loop, const char* key) {
    try {
      physical(loop).validate();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      return true;
    }
    return false;
  };
  EXPECT_TRUE(rejects({.rate_hz = -1.0}, "torque_loop_rate_hz"));
  EXPECT_TRUE(rejects({.rate_hz = 0.0, .counts = 4096.0}, "torque_loop_rate_hz"));
  EXPECT_TRUE(rejects({.rate_hz = 0.0, .noise_nm = 0.1}, "torque_loop_rate_hz"));
  EXPECT_TRUE(rejects({.rate_hz = 1000.0, .noise_nm = -0.1}, "torque_noise_nm"));
  EXPECT_TRUE(rejects({.rate_hz = 1000.0, .counts = NAN}, "deflection_counts_per_rev"));
  EXPECT_TRUE(rejects({.rate_hz = 0.0, .limits = {20.0, 0.0, 0.0}}, "derivative_filter_hz"));
  EXPECT_FALSE(rejects({.rate_hz = 1000.0, .counts = 4096.0, .noise_nm = 0.1, .limits = {20.0, 0.0, 0.0}}, ""));
}

}  // namespace
}  // namespace seareq::sim
