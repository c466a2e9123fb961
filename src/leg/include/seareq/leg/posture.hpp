#pragma once
// Posture rules for the three-link leg (docs/method.md §4): the leg has three joints for a 2-D shoulder position,
// so a rule fixes the remaining degree of freedom with a third task coordinate c(φ) held at 0 by the
// controller. Task coordinates X = (x_hip, y_hip, c), task Jacobian J = [hip_jacobian; dc/dφ] (3×3) and
// J̇φ̇ = [hip_jdot_phidot; (d/dt dc/dφ) φ̇] (compute_task_terms).
//
// The interface of a rule (a plain struct; PostureRule is the variant of all rules, visited once per trial):
//   double constraint(const Vec<3>& phi) const;                                  c(φ), rad
//   Eigen::RowVector3d constraint_jacobian(const Vec<3>& phi) const;             dc/dφ
//   double constraint_jdot_phidot(const Vec<3>& phi, const Vec<3>& phidot) const;  (d/dt dc/dφ) φ̇, rad/s²
//   std::optional<Vec<3>> inverse_kinematics(const ChainModel<3>&, const Eigen::Vector2d& hip) const;
//   Reach reach(const ChainModel<3>&) const;
// To add a rule, write such a struct and add it to PostureRule; the controller does not change.

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <optional>
#include <variant>

#include "seareq/core/units.hpp"
#include "seareq/leg/chain.hpp"

namespace seareq::leg {

// Which of the two mirror-image IK solutions a rule picks.
enum class KneeBranch {
  forward,   // ankle behind the paw→hip line, knee ahead of it (a cat's hind leg; for a leg pointing up and
             // moving to +x: ankle on the −x side). φ1 = β + α with β the paw→hip direction, α > 0.
  backward,  // the mirror image: φ1 = β − α.
};

// The paw→hip distances r = |p_hip| a rule can reach: r_min_m ≤ r < r_max_m.
struct Reach {
  double r_min_m;
  double r_max_m;
};

// The interior angle between two consecutive links at the joint joining them, rad in [0, π]: π for a
// straight joint, 0 for a fully folded one. phi_lower and phi_upper are the absolute angles of the link below
// and above the joint.
inline double interior_angle_rad(double phi_lower, double phi_upper) {
  return std::numbers::pi - std::abs(std::remainder(phi_upper - phi_lower, 2.0 * std::numbers::pi));
}

// docs/method.md §4 `posture = "pantograph"`: the foot stays parallel to the thigh, φ1 = φ3, so
// p_hip = (L1 + L3) u(φ1) + L2 u(φ2): a triangle with sides A = L1 + L3, B = L2 and r = |p_hip|, whose angle
// opposite r is the interior angle θ at the ankle (and, the foot being parallel to the thigh, at the knee).
//
// Inverse kinematics (closed form): cos α = (A² + r² − B²) / (2 A r) is the angle between the foot and the
// paw→hip line (equal links: (ρ² + 3) / (4ρ), ρ = r / L), φ1 = φ3 = β ± α (+ for forward), and φ2 is the
// direction of p_hip − A u(φ1), returned within π of β so that the angles are continuous in p_hip.
//
// Reach: θ ≥ min_fold_rad at ankle and knee gives r² ≥ A² + B² − 2 A B cos(min_fold) (equal links:
// r ≥ L sqrt(5 − 4 cos min_fold)); r = A + B is the straight, singular leg. At the limits: r = r_min is
// reachable (θ = min_fold exactly), r ≥ r_max is not (J is singular there).
//
// Singularities: det J = L2 (L1 + L3) sin(φ1 − φ2), zero only for a straight or fully folded leg, both
// outside the reach.
struct Pantograph {
  KneeBranch knee = KneeBranch::forward;
  double min_fold_rad = deg_to_rad(10.0);  // the smallest interior angle allowed at ankle and knee, (0, π)

  // c = φ1 − φ3, rad.
  double constraint(const Vec<3>& phi) const { return phi[0] - phi[2]; }
  // dc/dφ = (1, 0, −1), constant.
  Eigen::RowVector3d constraint_jacobian(const Vec<3>& /*phi*/) const { return {1.0, 0.0, -1.0}; }
  // (d/dt dc/dφ) φ̇ = 0: c is linear in φ.
  double constraint_jdot_phidot(const Vec<3>& /*phi*/, const Vec<3>& /*phidot*/) const { return 0.0; }

  // The angles putting the hip at `hip` (m, paw at the origin) with c = 0 on the chosen knee branch, or
  // std::nullopt if |hip| is outside reach() (or not finite).
  std::optional<Vec<3>> inverse_kinematics(const ChainModel<3>& model, const Eigen::Vector2d& hip) const;

  // r_min = sqrt(A² + B² − 2 A B cos min_fold), r_max = A + B.
  Reach reach(const ChainModel<3>& model) const;
};

// A validated pantograph rule. Throws seareq::InputError (key "min_fold_deg") unless 0 < min_fold_rad < π.
Pantograph make_pantograph(KneeBranch knee, double min_fold_rad);

// Every posture rule. The caller visits it once per trial (std::visit) and runs the trial with the concrete
// rule, so the inner loop has no dispatch.
using PostureRule = std::variant<Pantograph>;

// Convenience dispatch for the few calls made once per trial.
inline Reach reach(const PostureRule& rule, const ChainModel<3>& model) {
  return std::visit([&](const auto& r) { return r.reach(model); }, rule);
}
inline std::optional<Vec<3>> inverse_kinematics(const PostureRule& rule, const ChainModel<3>& model,
                                                const Eigen::Vector2d& hip) {
  return std::visit([&](const auto& r) { return r.inverse_kinematics(model, hip); }, rule);
}

// The task-space terms for X = (x_hip, y_hip, c).
struct TaskTerms {
  Eigen::Vector3d position;     // X: hip m, m and c rad
  Eigen::Vector3d velocity;     // Ẋ = J φ̇
  Eigen::Matrix3d jacobian;     // J = ∂X/∂φ, rows x_hip, y_hip, c
  Eigen::Vector3d jdot_phidot;  // J̇ φ̇, so that Ẍ = J φ̈ + J̇ φ̇
};

// Stacks the hip terms already in `chain` (from compute_chain_terms at the same φ, φ̇) with the rule's
// constraint. Rule is any posture rule struct (not the variant). No allocation.
template <class Rule>
void compute_task_terms(const Rule& rule, const ChainTerms<3>& chain, const Vec<3>& phi, const Vec<3>& phidot,
                        TaskTerms& out) {
  const Eigen::RowVector3d dc = rule.constraint_jacobian(phi);
  out.jacobian.template topRows<2>() = chain.hip_jacobian;
  out.jacobian.row(2) = dc;
  out.position << chain.hip_position, rule.constraint(phi);
  out.velocity << chain.hip_velocity, (dc * phidot).value();
  out.jdot_phidot << chain.hip_jdot_phidot, rule.constraint_jdot_phidot(phi, phidot);
}

}  // namespace seareq::leg
