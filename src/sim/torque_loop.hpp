#pragma once
// The physical SEAs' sampled torque loops (private to sim/; physical_dynamics.hpp states the discrete law): at
// each joint's own instants t_i = i/r it reads the spring-deflection sensor, forms the PD command and holds it.
// Inert for a joint whose loop is continuous (or that is not physical). Noise channels 3 + joint (the leg's own joint
// index), after the controller's angle channels 0–2 (actuated_trial.cpp), with the loop's sample index as the instant.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "actuated_loop.hpp"

namespace seareq::sim::detail {

inline constexpr std::uint64_t kTorqueNoiseChannel = 3;

// The held commands over time, for the usage of detailed runs: u[k] holds from t[k] until t[k + 1]; per joint of
// the leg (0 = the lowest).
template <int N>
struct HeldCommands {
  std::vector<double> t_s;
  std::vector<std::array<double, N>> u_nm;
  std::array<double, N> at(double time) const {
    const auto it = std::upper_bound(t_s.begin(), t_s.end(), time);
    if (it == t_s.begin()) return u_nm.empty() ? std::array<double, N>{} : u_nm.front();
    return u_nm[static_cast<std::size_t>(it - t_s.begin()) - 1];
  }
};

template <int N>
class SampledTorqueLoops {
 public:
  std::array<double, N> held_nm{};  // the commands the physical SEAs' derivatives read (ActuatedSystem::held_motor)

  SampledTorqueLoops(const std::array<JointCoefficients, N>& joints, const actuator::NoiseKey& key) : key_(key) {
    for (int j = 0; j < N; ++j) {
      const JointCoefficients& c = joints[j];
      if (c.model != ActuatorModel::physical || !(c.physical.loop_rate_hz > 0.0)) continue;
      Loop& l = loops_[j];
      l.active = true;
      l.rate_hz = c.physical.loop_rate_hz;
      l.period_s = 1.0 / l.rate_hz;
      // The derivative's filter discretised exactly on a held input (the same rule as the velocity filter's).
      l.gain = c.physical.omega_f > 0.0 ? 1.0 - std::exp(-c.physical.omega_f * l.period_s) : 1.0;
    }
  }

  bool any() const {
    return std::any_of(loops_.begin(), loops_.end(), [](const Loop& l) { return l.active; });
  }
  // The shortest period of the sampled loops (∞ when none).
  double shortest_period_s() const {
    double p = std::numeric_limits<double>::infinity();
    for (const Loop& l : loops_)
      if (l.active) p = std::min(p, l.period_s);
    return p;
  }
  // The next instant of any loop after the ones already run (∞ when none).
  double next_instant_s() const {
    double t = std::numeric_limits<double>::infinity();
    for (const Loop& l : loops_)
      if (l.active) t = std::min(t, l.next_time());
    return t;
  }

  // Runs every loop whose next instant is at t_s (within `tolerance_s`, so that coinciding instants of different
  // rates are one), at state x with the commands tau_d the joints are asked for there.
  void sample(double t_s, double tolerance_s, const std::array<JointCoefficients, N>& joints,
              const std::array<double, kActuatedStateSize<N>>& x, const leg::Vec<N>& tau_d, HeldCommands<N>* record) {
    const auto theta = joint_angles<N>(x);
    for (int j = 0; j < N; ++j) {
      Loop& l = loops_[j];
      if (!l.active || l.next_time() > t_s + tolerance_s) continue;
      const actuator::PhysicalCoefficients& c = joints[j].physical;
      const std::size_t k = slot<N>(j);
      const double deflection = actuator::quantize_angle(x[k] - theta[j], c.deflection_counts_per_rev);
      double measured = c.ks * deflection;
      if (c.torque_noise_nm > 0.0) {
        measured += c.torque_noise_nm * actuator::counter_gaussian(key_, static_cast<std::uint64_t>(l.index),
                                                                   kTorqueNoiseChannel + static_cast<std::uint64_t>(j));
      }
      const double e = tau_d[j] - measured;
      if (l.index > 0) l.derivative += l.gain * ((e - l.previous_error) / l.period_s - l.derivative);
      l.previous_error = e;
      held_nm[j] = c.kakp * e + c.kakd * l.derivative;
      ++l.index;
    }
    if (record != nullptr) {
      record->t_s.push_back(t_s);
      record->u_nm.push_back(held_nm);
    }
  }

 private:
  struct Loop {
    bool active = false;
    double rate_hz = 0.0, period_s = 0.0, gain = 1.0;
    long index = 0;  // the next sample's
    double previous_error = 0.0, derivative = 0.0;
    // As the controller's instants: the index over the rate, so instants of rates with a common multiple meet.
    double next_time() const { return static_cast<double>(index) / rate_hz; }
  };
  actuator::NoiseKey key_;
  std::array<Loop, N> loops_{};
};

}  // namespace seareq::sim::detail
