#pragma once
// The closed-loop leg with a per-joint actuator as an ODE (private to sim/; actuated_trial.hpp describes the
// state). Shares closed_loop.hpp's chain and controller evaluation and computes the leg's acceleration the same
// way, so that the paper's actuators reproduce LegSystem<N, Rule, true> bit for bit. Joint j here is the
// leg's own (0 = the lowest); its slot in ActuatorSet and the per-joint results is joint_slot(N, j).

#include <array>

#include "closed_loop.hpp"
#include "seareq/sim/actuated_trial.hpp"

namespace seareq::sim::detail {

// φ, φ̇ and 3 slots per joint (ankle, knee, hip; or knee, hip).
template <int N>
inline constexpr std::size_t kActuatedStateSize = 2 * N + 3 * N;

// The relative joint angles, from the lowest joint to the hip: φ_{j+1} − φ_j, and −φ_N at the hip (the body
// does not rotate).
template <int N, std::size_t S>
std::array<double, N> joint_angles(const std::array<double, S>& x) {
  std::array<double, N> theta;
  for (int j = 0; j + 1 < N; ++j) theta[j] = x[j + 1] - x[j];
  theta[N - 1] = -x[N - 1];
  return theta;
}

// One joint's coefficients, computed once per trial.
struct JointCoefficients {
  ActuatorModel model = ActuatorModel::ideal;
  actuator::SeaCoefficients sea{};
  actuator::ActuatorLimits limits{};
  actuator::PhysicalCoefficients physical{};
};

inline JointCoefficients joint_coefficients(const JointActuator& a) {
  JointCoefficients c;
  c.model = a.model;
  c.limits = a.limits();
  if (a.model == ActuatorModel::parametric) c.sea = actuator::sea_coefficients(a.parametric.sea);
  if (a.model == ActuatorModel::physical) c.physical = actuator::physical_coefficients(a.physical);
  return c;
}

// Where joint j's (0 = the lowest) actuator state starts.
template <int N>
constexpr std::size_t slot(int joint) { return 2 * N + 3 * static_cast<std::size_t>(joint); }

// The torque joint j delivers (N·m): ideal → the command; SEAs → their spring torque.
template <int N, std::size_t S>
double delivered_torque(const JointCoefficients& c, const std::array<double, S>& x, int j, double tau_d,
                        double theta_l) {
  const std::size_t k = slot<N>(j);
  switch (c.model) {
    case ActuatorModel::parametric: return actuator::sea_output_torque(c.sea, {x[k], x[k + 1]}, theta_l);
    case ActuatorModel::physical:
      return actuator::physical_spring_torque(c.physical, {x[k], x[k + 1], x[k + 2]}, theta_l);
    case ActuatorModel::ideal: break;
  }
  return tau_d;
}

template <int N, class Rule>
struct ActuatedSystem {
  static constexpr std::size_t kSize = kActuatedStateSize<N>;
  using State = std::array<double, kSize>;
  using Torques = leg::Vec<N>;

  const leg::ChainModel<N>& chain;
  const Rule& rule;
  control::SpringTask task;
  control::ImpedanceGains gains;
  std::array<JointCoefficients, N> joints;  // from the lowest joint to the hip
  bool* singular_flag = nullptr;
  LastHipPosition<kSize>* last_hip = nullptr;
  // A sampled controller's held command (zero-order hold): the actuators follow it instead of the controller's
  // continuous output, which then serves only the dynamics' identity below.
  const Torques* held = nullptr;
  // The physical SEAs' sampled torque loops' held motor-torque commands (torque_loop.hpp); null when none is.
  const std::array<double, N>* held_motor = nullptr;

  const Torques& command(const Evaluation<N>& e) const {
    return held != nullptr ? *held : e.control.joint_torque_nm;
  }

  Eigen::Vector2d hip_position_at(const State& x) const {
    if (last_hip != nullptr && last_hip->valid && last_hip->x == x) return last_hip->hip_m;
    return leg::hip_position(chain, angles<N>(x));
  }

  void evaluate(const State& x, Evaluation<N>& e) const {
    const leg::Vec<N> phi = angles<N>(x), phidot = rates<N>(x);
    leg::compute_chain_terms(chain, phi, phidot, e.chain);
    control::impedance_control(rule, task, gains, e.chain, phi, phidot, e.control);
    const auto theta = joint_angles<N>(x);
    const Torques& tau_d = command(e);
    for (int j = 0; j < N; ++j) e.delivered_nm[j] = delivered_torque<N>(joints[j], x, j, tau_d[j], theta[j]);
    // As LegSystem: φ̈ = φ̈_des + M⁻¹ Q(τ − τ_des), with the same operations in the same order. It is
    // M φ̈ = Q(τ) − h − G for any delivered τ, so it holds for a held command too.
    const leg::Vec<N> dq = leg::generalized_forces_from_joint_torques<N>(e.delivered_nm - e.control.joint_torque_nm);
    e.phi_ddot = e.control.phi_ddot_des + e.chain.mass.inverse() * dq;
  }

  // The actuator states' derivatives for the commands of evaluation e.
  void actuator_derivative(const State& x, const Evaluation<N>& e, State& dxdt) const {
    const auto theta = joint_angles<N>(x);
    for (int j = 0; j < N; ++j) {
      const std::size_t k = slot<N>(j);
      const JointCoefficients& c = joints[j];
      const double tau_d = command(e)[j];
      if (c.model == ActuatorModel::parametric) {
        const actuator::SeaState s{x[k], x[k + 1]};
        const double command = actuator::sea_limited_command(c.sea, c.limits, s, tau_d, theta[j]).tau_nm;
        const actuator::SeaState d = actuator::sea_derivative(c.sea, s, command, theta[j]);
        dxdt[k] = d.x1;
        dxdt[k + 1] = d.x2;
        dxdt[k + 2] = 0.0;
      } else if (c.model == ActuatorModel::physical) {
        const actuator::PhysicalState s{x[k], x[k + 1], x[k + 2]};
        const actuator::PhysicalState d =
            c.physical.loop_rate_hz > 0.0 ? actuator::physical_derivative_held(c.physical, s, (*held_motor)[j], theta[j])
                                          : actuator::physical_derivative(c.physical, s, tau_d, theta[j]);
        dxdt[k] = d.theta_m;
        dxdt[k + 1] = d.v;
        dxdt[k + 2] = d.z;
      } else {
        dxdt[k] = dxdt[k + 1] = dxdt[k + 2] = 0.0;
      }
    }
  }

  void operator()(const State& x, State& dxdt, double /*t*/) const {
    Evaluation<N> e;
    evaluate(x, e);
    if (last_hip != nullptr) *last_hip = {x, e.chain.hip_position, true};
    if (e.control.singular) {
      if (singular_flag != nullptr) *singular_flag = true;
      dxdt.fill(0.0);
      return;
    }
    for (int i = 0; i < N; ++i) {
      dxdt[i] = x[N + i];
      dxdt[N + i] = e.phi_ddot[i];
    }
    actuator_derivative(x, e, dxdt);
  }
};

}  // namespace seareq::sim::detail
