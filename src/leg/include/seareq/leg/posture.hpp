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

// docs/method.md §4 `posture = "coupled"`: the ankle angle is a fixed multiple of the knee angle,
// θa = −λ θk with the relative angles θa = φ2 − φ1 (ankle) and θk = φ3 − φ2 (knee), λ = ankle_knee_ratio.
// λ = 1 is the pantograph (foot parallel to thigh), λ = 0 a locked ankle (foot in line with the shin), λ < 0
// folds the ankle the same way as the knee (the leg curls into a C), which reaches shorter legs: with the
// paper's links and a 10° fold margin r_min is 0.2575 m at λ = 1 or 0, 0.2195 m at λ = −0.25 and 0.1518 m at
// λ = −0.5 (both at a minimum of r before the fold limit). The model has no self-collision: a curled leg's
// links may cross.
//
// The constraint is linear and rotation invariant: c = φ1 − (1 − λ) φ2 − λ φ3 = −(θa + λ θk). The leg's
// shape is then one function of the knee angle θ: with the foot along +x, the hip is at
// q(θ) = L1 u(0) + L2 u(−λθ) + L3 u((1 − λ)θ), and the whole leg turns rigidly about the paw, so the reach is a
// range of r = |p_hip| alone.
//
// Reach: the interior angles π − |θa| and π − |θk| are at least min_fold_rad, so |θ| ≤ θ_fold =
// (π − min_fold) / max(1, |λ|). r(θ) = |q(θ)| falls from r_max = L1 + L2 + L3 (straight, singular) at θ = 0;
// the reach ends at θ_fold or at the first minimum of r before it (there dr/dθ = 0: the leg is singular and
// r_min itself is rejected by the trial as singular or unreachable), r_min = r(θ_end). Found once per call from
// 128 samples of r and a Brent refinement (Boost).
//
// Inverse kinematics: r(θ) = |hip| solved for θ ∈ [0, θ_end] by TOMS 748 to round-off, θ's sign from the knee
// branch (forward: θk > 0, as the pantograph's forward branch), then the leg turned so q points at the hip.
// Singularities: only where dr/dθ = 0 (the straight leg, an interior minimum of r), outside the open reach.
struct CoupledAnkle {
  KneeBranch knee = KneeBranch::forward;
  double min_fold_rad = deg_to_rad(10.0);  // the smallest interior angle allowed at ankle and knee, (0, π)
  double ankle_knee_ratio = 1.0;           // λ in [−2, 2]; 1 is the pantograph

  // c = φ1 − (1 − λ) φ2 − λ φ3, rad.
  double constraint(const Vec<3>& phi) const {
    return phi[0] - (1.0 - ankle_knee_ratio) * phi[1] - ankle_knee_ratio * phi[2];
  }
  // dc/dφ = (1, λ − 1, −λ), constant.
  Eigen::RowVector3d constraint_jacobian(const Vec<3>& /*phi*/) const {
    return {1.0, ankle_knee_ratio - 1.0, -ankle_knee_ratio};
  }
  // (d/dt dc/dφ) φ̇ = 0: c is linear in φ.
  double constraint_jdot_phidot(const Vec<3>& /*phi*/, const Vec<3>& /*phidot*/) const { return 0.0; }

  // The angles putting the hip at `hip` with c = 0 on the chosen branch, or std::nullopt outside reach().
  std::optional<Vec<3>> inverse_kinematics(const ChainModel<3>& model, const Eigen::Vector2d& hip) const;

  // r_min = r(θ_end), r_max = L1 + L2 + L3.
  Reach reach(const ChainModel<3>& model) const;
};

// A validated coupled rule. Throws seareq::InputError (key "min_fold_deg") unless 0 < min_fold_rad < π, (key
// "ankle_knee_ratio") unless λ is in [−2, 2] (beyond, the ankle's fold limit leaves the knee almost straight).
CoupledAnkle make_coupled_ankle(KneeBranch knee, double min_fold_rad, double ankle_knee_ratio);

// Every posture rule. The caller visits it once per trial (std::visit) and runs the trial with the concrete
// rule, so the inner loop has no dispatch.
using PostureRule = std::variant<Pantograph, CoupledAnkle>;

// The knee branch and fold margin every rule has.
inline KneeBranch knee_of(const PostureRule& rule) {
  return std::visit([](const auto& r) { return r.knee; }, rule);
}
inline double min_fold_rad_of(const PostureRule& rule) {
  return std::visit([](const auto& r) { return r.min_fold_rad; }, rule);
}

// Convenience dispatch for the few calls made once per trial.
inline Reach reach(const PostureRule& rule, const ChainModel<3>& model) {
  return std::visit([&](const auto& r) { return r.reach(model); }, rule);
}
inline std::optional<Vec<3>> inverse_kinematics(const PostureRule& rule, const ChainModel<3>& model,
                                                const Eigen::Vector2d& hip) {
  return std::visit([&](const auto& r) { return r.inverse_kinematics(model, hip); }, rule);
}

// The task-space terms: X = (x_hip, y_hip, c) for a three-link leg with a posture rule, X = (x_hip, y_hip) for
// a two-link leg (two_link.hpp), which has no redundancy to resolve.
template <int N = 3>
struct TaskTerms {
  Vec<N> position;                     // X: hip m, m (and c rad)
  Vec<N> velocity;                     // Ẋ = J φ̇
  Eigen::Matrix<double, N, N> jacobian;  // J = ∂X/∂φ, rows x_hip, y_hip (, c)
  Vec<N> jdot_phidot;                  // J̇ φ̇, so that Ẍ = J φ̈ + J̇ φ̇
};

// Stacks the hip terms already in `chain` (from compute_chain_terms at the same φ, φ̇) with the rule's
// constraint. Rule is any posture rule struct (not the variant). No allocation.
template <class Rule>
void compute_task_terms(const Rule& rule, const ChainTerms<3>& chain, const Vec<3>& phi, const Vec<3>& phidot,
                        TaskTerms<3>& out) {
  const Eigen::RowVector3d dc = rule.constraint_jacobian(phi);
  out.jacobian.template topRows<2>() = chain.hip_jacobian;
  out.jacobian.row(2) = dc;
  out.position << chain.hip_position, rule.constraint(phi);
  out.velocity << chain.hip_velocity, (dc * phidot).value();
  out.jdot_phidot << chain.hip_jdot_phidot, rule.constraint_jdot_phidot(phi, phidot);
}

}  // namespace seareq::leg
