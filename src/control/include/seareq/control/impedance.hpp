#pragma once
// The impedance controller of the leg (paper Eq. 3, Hogan's impedance control with full dynamic
// compensation; docs/method.md §4). It makes the body point mass at the hip feel the SLIP leg: a spring of
// stiffness k and rest length l0 along the paw→hip line, plus gravity, while a PD holds the posture rule's
// constraint c at zero. Task coordinates X = (x_hip, y_hip, c):
//
//     a_xy   = k (l0 − r) r̂ / m_body − g ŷ,      c̈_des = −kp c − kd ċ
//     φ̈_des = J⁻¹ (a − J̇ φ̇),   Q = M φ̈_des + h + G,   (τa, τk, τh) from Q = (−τa, τa − τk, τk − τh)
//
// A two-link leg has no posture coordinate: X = (x_hip, y_hip), and (τk, τh) from Q = (−τk, τk − τh).
//
// With ideal actuators the hip then follows the SLIP stance exactly, whatever the link masses.

#include <cmath>

#include <Eigen/Core>
#include <Eigen/LU>

#include "seareq/leg/chain.hpp"
#include "seareq/leg/posture.hpp"
#include "seareq/leg/two_link.hpp"

namespace seareq::control {

// Posture PD gains (docs/method.md §4): kp in 1/s², kd in 1/s.
struct ImpedanceGains {
  double kp_per_s2 = 400.0;
  double kd_per_s = 40.0;
};

// The SLIP leg the controller renders at the hip.
struct SpringTask {
  double k_n_per_m;
  double l0_m;
  double body_mass_kg;
  double gravity_m_s2;
};

// |det J| below this (m², J's first two rows are in m/rad) counts as a singular task Jacobian.
inline constexpr double kSingularJacobianDeterminant = 1e-10;

// Joint torques in the chain's order (ankle, knee, hip; knee, hip for a two-link leg), N·m; each acts on the
// link above it (positive counter-clockwise) and its reaction on the link below.
using JointTorques = Eigen::Vector3d;

template <int N = 3>
struct ControlOutput {
  bool singular = false;          // J could not be inverted; the other members are then zero
  leg::Vec<N> phi_ddot_des;       // rad/s²
  leg::Vec<N> generalized_force;  // Q, N·m, absolute-angle coordinates
  leg::Vec<N> joint_torque_nm;    // (τa, τk, τh), or (τk, τh)
};

// The controller at one state. chain must hold compute_chain_terms at (phi, phidot). No allocation. Rule is a
// three-link posture rule with N = 3, leg::TwoLinkKnee with N = 2 (no posture coordinate: X = (x_hip, y_hip)).
template <class Rule, int N>
void impedance_control(const Rule& rule, const SpringTask& task, const ImpedanceGains& gains,
                       const leg::ChainTerms<N>& chain, const leg::Vec<N>& phi, const leg::Vec<N>& phidot,
                       ControlOutput<N>& out) {
  leg::TaskTerms<N> tt;
  leg::compute_task_terms(rule, chain, phi, phidot, tt);
  Eigen::Matrix<double, N, N> j_inv;
  double det = 0.0;
  bool invertible = false;
  tt.jacobian.computeInverseAndDetWithCheck(j_inv, det, invertible, kSingularJacobianDeterminant);
  if (!invertible || !std::isfinite(det)) {
    out.singular = true;
    out.phi_ddot_des.setZero();
    out.generalized_force.setZero();
    out.joint_torque_nm.setZero();
    return;
  }
  const Eigen::Vector2d r = chain.hip_position;
  const double length = r.norm();
  leg::Vec<N> a;
  a.template head<2>() = (task.k_n_per_m * (task.l0_m - length) / (task.body_mass_kg * length)) * r;
  a[1] -= task.gravity_m_s2;
  if constexpr (N == 3) a[2] = -gains.kp_per_s2 * tt.position[2] - gains.kd_per_s * tt.velocity[2];
  out.singular = false;
  out.phi_ddot_des = j_inv * (a - tt.jdot_phidot);
  out.generalized_force = chain.mass * out.phi_ddot_des + chain.velocity + chain.gravity;
  out.joint_torque_nm = leg::joint_torques_from_generalized_forces<N>(out.generalized_force);
}

}  // namespace seareq::control
