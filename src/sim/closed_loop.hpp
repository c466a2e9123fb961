#pragma once
// The closed-loop leg as an ODE (private to sim/): state φ (3), φ̇ (3) and, with SEAs, (x1, x2) of the ankle
// and of the knee. One derivative evaluation computes the chain terms once and visits no virtual function.

#include <array>

#include <Eigen/LU>

#include "seareq/sim/leg_trial.hpp"

namespace seareq::sim::detail {

inline constexpr std::size_t kIdealStateSize = 6;
inline constexpr std::size_t kSeaStateSize = 10;

template <std::size_t S>
leg::Vec<3> angles(const std::array<double, S>& x) { return {x[0], x[1], x[2]}; }
template <std::size_t S>
leg::Vec<3> rates(const std::array<double, S>& x) { return {x[3], x[4], x[5]}; }

// Relative load angles of the SEA joints: ankle φ2 − φ1, knee φ3 − φ2.
template <std::size_t S>
std::array<double, 2> load_angles(const std::array<double, S>& x) { return {x[1] - x[0], x[2] - x[1]}; }

// Everything one evaluation produces, for the derivative and for the recorded histories.
struct Evaluation {
  leg::ChainTerms<3> chain;
  control::ControlOutput control;
  control::JointTorques delivered_nm;  // what the actuators deliver (ankle, knee, hip)
  leg::Vec<3> phi_ddot;
};

// The hip position of the last derivative evaluation. Dormand–Prince is first-same-as-last: the last evaluation
// of an accepted step is at the step's end state, so the checks made there need no trigonometry of their own.
template <std::size_t S>
struct LastHipPosition {
  std::array<double, S> x{};
  Eigen::Vector2d hip_m = Eigen::Vector2d::Zero();
  bool valid = false;
};

template <class Rule, bool kWithSea>
struct LegSystem {
  static constexpr std::size_t kSize = kWithSea ? kSeaStateSize : kIdealStateSize;
  using State = std::array<double, kSize>;

  const leg::ChainModel<3>& chain;
  const Rule& rule;
  control::SpringTask task;
  control::ImpedanceGains gains;
  actuator::SeaCoefficients ankle{};
  actuator::SeaCoefficients knee{};
  bool* singular_flag = nullptr;  // set when any evaluation meets a singular Jacobian
  bool ideal_knee_and_ankle = false;  // SeaConfig::ideal_actuators
  LastHipPosition<kSize>* last_hip = nullptr;  // filled by every derivative evaluation when set

  // p_hip at x: from the last evaluation when it was at x, else from the kinematics.
  Eigen::Vector2d hip_position_at(const State& x) const {
    if (last_hip != nullptr && last_hip->valid && last_hip->x == x) return last_hip->hip_m;
    return leg::hip_position(chain, angles(x));
  }

  void evaluate(const State& x, Evaluation& e) const {
    const leg::Vec<3> phi = angles(x), phidot = rates(x);
    leg::compute_chain_terms(chain, phi, phidot, e.chain);
    control::impedance_control(rule, task, gains, e.chain, phi, phidot, e.control);
    if constexpr (kWithSea) {
      const auto theta = load_angles(x);
      e.delivered_nm = {actuator::sea_output_torque(ankle, {x[6], x[7]}, theta[0]),
                        actuator::sea_output_torque(knee, {x[8], x[9]}, theta[1]),
                        e.control.joint_torque_nm[2]};
      if (ideal_knee_and_ankle) e.delivered_nm = e.control.joint_torque_nm;
      // M φ̈ = Q(τ) − h − G and M φ̈_des = Q(τ_des) − h − G, so φ̈ = φ̈_des + M⁻¹ Q(τ − τ_des).
      const leg::Vec<3> dq =
          leg::generalized_forces_from_joint_torques<3>(e.delivered_nm - e.control.joint_torque_nm);
      // M is a symmetric positive definite 3×3: Eigen's closed-form (cofactor) inverse costs less than a
      // factorisation, at the same accuracy relative to M's condition number.
      e.phi_ddot = e.control.phi_ddot_des + e.chain.mass.inverse() * dq;
    } else {
      e.delivered_nm = e.control.joint_torque_nm;
      e.phi_ddot = e.control.phi_ddot_des;  // ideal actuators deliver Q exactly: the dynamics give φ̈_des
    }
  }

  void operator()(const State& x, State& dxdt, double /*t*/) const {
    Evaluation e;
    evaluate(x, e);
    if (last_hip != nullptr) *last_hip = {x, e.chain.hip_position, true};
    if (e.control.singular) {
      if (singular_flag != nullptr) *singular_flag = true;
      dxdt.fill(0.0);
      return;
    }
    for (int i = 0; i < 3; ++i) {
      dxdt[i] = x[3 + i];
      dxdt[3 + i] = e.phi_ddot[i];
    }
    if constexpr (kWithSea) {
      const auto theta = load_angles(x);
      const auto da = actuator::sea_derivative(ankle, {x[6], x[7]}, e.control.joint_torque_nm[0], theta[0]);
      const auto dk = actuator::sea_derivative(knee, {x[8], x[9]}, e.control.joint_torque_nm[1], theta[1]);
      dxdt[6] = da.x1;
      dxdt[7] = da.x2;
      dxdt[8] = dk.x1;
      dxdt[9] = dk.x2;
    }
  }
};

}  // namespace seareq::sim::detail
