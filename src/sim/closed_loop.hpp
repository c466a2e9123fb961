#pragma once
// The closed-loop leg as an ODE (private to sim/): state φ (N), φ̇ (N) and, with SEAs, (x1, x2) of each SEA
// joint (every joint but the hip: ankle and knee, or the knee alone). One derivative evaluation computes the
// chain terms once and visits no virtual function; N is a template parameter (2 or 3), chosen once per trial.

#include <array>
#include <variant>

#include <Eigen/LU>

#include "seareq/leg/two_link.hpp"
#include "seareq/sim/leg_trial.hpp"

namespace seareq::sim::detail {

template <int N>
inline constexpr std::size_t kIdealStateSize = 2 * N;
template <int N>
inline constexpr std::size_t kSeaStateSize = 2 * N + 2 * (N - 1);

template <int N, std::size_t S>
leg::Vec<N> angles(const std::array<double, S>& x) {
  if constexpr (N == 3) return {x[0], x[1], x[2]};
  else return {x[0], x[1]};
}
template <int N, std::size_t S>
leg::Vec<N> rates(const std::array<double, S>& x) {
  if constexpr (N == 3) return {x[3], x[4], x[5]};
  else return {x[2], x[3]};
}

// Relative load angles of the SEA joints (every joint but the hip): ankle φ2 − φ1, knee φ3 − φ2; or knee φ2 − φ1.
template <int N, std::size_t S>
std::array<double, N - 1> load_angles(const std::array<double, S>& x) {
  std::array<double, N - 1> theta;
  for (int j = 0; j + 1 < N; ++j) theta[j] = x[j + 1] - x[j];
  return theta;
}

// Calls f(chain, rule) with the leg's concrete chain model and rule: once per trial, so that everything below
// it is fixed-size code for that leg. A two-link leg's rule is its knee branch (leg::TwoLinkKnee).
template <class F>
decltype(auto) visit_leg(const LegSetup& setup, F&& f) {
  if (const leg::ChainModel<2>* two = setup.chain.two()) return f(*two, leg::two_link_knee(setup.posture));
  const leg::ChainModel<3>& three = *setup.chain.three();
  return std::visit([&](const auto& rule) -> decltype(auto) { return f(three, rule); }, setup.posture);
}

// Everything one evaluation produces, for the derivative and for the recorded histories.
template <int N>
struct Evaluation {
  leg::ChainTerms<N> chain;
  control::ControlOutput<N> control;
  leg::Vec<N> delivered_nm;  // what the actuators deliver (ankle, knee, hip; or knee, hip)
  leg::Vec<N> phi_ddot;
};

// The hip position of the last derivative evaluation. Dormand–Prince is first-same-as-last: the last evaluation
// of an accepted step is at the step's end state, so the checks made there need no trigonometry of their own.
template <std::size_t S>
struct LastHipPosition {
  std::array<double, S> x{};
  Eigen::Vector2d hip_m = Eigen::Vector2d::Zero();
  bool valid = false;
};

template <int N, class Rule, bool kWithSea>
struct LegSystem {
  static constexpr std::size_t kSize = kWithSea ? kSeaStateSize<N> : kIdealStateSize<N>;
  using State = std::array<double, kSize>;

  const leg::ChainModel<N>& chain;
  const Rule& rule;
  control::SpringTask task;
  control::ImpedanceGains gains;
  std::array<actuator::SeaCoefficients, N - 1> sea{};  // the SEA joints from the ground up
  bool* singular_flag = nullptr;  // set when any evaluation meets a singular Jacobian
  bool ideal_knee_and_ankle = false;  // SeaConfig::ideal_actuators
  LastHipPosition<kSize>* last_hip = nullptr;  // filled by every derivative evaluation when set

  // p_hip at x: from the last evaluation when it was at x, else from the kinematics.
  Eigen::Vector2d hip_position_at(const State& x) const {
    if (last_hip != nullptr && last_hip->valid && last_hip->x == x) return last_hip->hip_m;
    return leg::hip_position(chain, angles<N>(x));
  }

  void evaluate(const State& x, Evaluation<N>& e) const {
    const leg::Vec<N> phi = angles<N>(x), phidot = rates<N>(x);
    leg::compute_chain_terms(chain, phi, phidot, e.chain);
    control::impedance_control(rule, task, gains, e.chain, phi, phidot, e.control);
    if constexpr (kWithSea) {
      const auto theta = load_angles<N>(x);
      if constexpr (N == 3) {
        e.delivered_nm = {actuator::sea_output_torque(sea[0], {x[6], x[7]}, theta[0]),
                          actuator::sea_output_torque(sea[1], {x[8], x[9]}, theta[1]), e.control.joint_torque_nm[2]};
      } else {
        e.delivered_nm = {actuator::sea_output_torque(sea[0], {x[4], x[5]}, theta[0]), e.control.joint_torque_nm[1]};
      }
      if (ideal_knee_and_ankle) e.delivered_nm = e.control.joint_torque_nm;
      // M φ̈ = Q(τ) − h − G and M φ̈_des = Q(τ_des) − h − G, so φ̈ = φ̈_des + M⁻¹ Q(τ − τ_des).
      const leg::Vec<N> dq =
          leg::generalized_forces_from_joint_torques<N>(e.delivered_nm - e.control.joint_torque_nm);
      // M is a small symmetric positive definite matrix: Eigen's closed-form (cofactor) inverse costs less
      // than a factorisation, at the same accuracy relative to M's condition number.
      e.phi_ddot = e.control.phi_ddot_des + e.chain.mass.inverse() * dq;
    } else {
      e.delivered_nm = e.control.joint_torque_nm;
      e.phi_ddot = e.control.phi_ddot_des;  // ideal actuators deliver Q exactly: the dynamics give φ̈_des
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
    if constexpr (kWithSea) {
      const auto theta = load_angles<N>(x);
      for (int j = 0; j + 1 < N; ++j) {
        const std::size_t k = 2 * N + 2 * j;
        const auto d = actuator::sea_derivative(sea[j], {x[k], x[k + 1]}, e.control.joint_torque_nm[j], theta[j]);
        dxdt[k] = d.x1;
        dxdt[k + 1] = d.x2;
      }
    }
  }
};

}  // namespace seareq::sim::detail
