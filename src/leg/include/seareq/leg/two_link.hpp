#pragma once
// The two-link leg (docs/method.md §4 "Two-segment legs"): shank (link 1, paw to knee) and thigh (link 2, knee
// to hip), the knee an SEA and the hip ideal. Two joints for a 2-D hip position: the leg has no redundancy, so
// there is no posture rule and no posture PD; the task coordinates are the hip's alone, X = (x_hip, y_hip), with
// J = hip_jacobian (2×2) and J̇φ̇ = hip_jdot_phidot. What remains to choose is the knee's side of the paw→hip
// line, the branch of the inverse kinematics (robot.knee).
//
// Inverse kinematics (closed form): with β the paw→hip direction and r = |p_hip|, the law of cosines gives the
// angle α ∈ [0, π] at the paw between the shank and the paw→hip line, cos α = (L1² + r² − L2²) / (2 L1 r), and
//   forward:  φ1 = β − α  (the knee ahead of the paw→hip line: on its +x side for an upright leg moving to +x,
//                          as in the three-link leg's forward branch, whose knee is ahead too),
//   backward: φ1 = β + α,
// φ2 the direction of p_hip − L1 u(φ1), within π of β.
//
// Reach: the knee's interior angle θ = π − |φ2 − φ1| ≥ min_fold_rad, r² = L1² + L2² − 2 L1 L2 cos θ, so
// r_min = sqrt(L1² + L2² − 2 L1 L2 cos min_fold) (reachable) and r < r_max = L1 + L2 (straight: J singular).
// Singularities: det J = L1 L2 sin(φ2 − φ1), zero only for a straight or a fully folded knee, outside the reach.

#include <Eigen/Core>
#include <optional>

#include "seareq/core/units.hpp"
#include "seareq/leg/chain.hpp"
#include "seareq/leg/posture.hpp"

namespace seareq::leg {

struct TwoLinkKnee {
  KneeBranch knee = KneeBranch::forward;
  double min_fold_rad = deg_to_rad(10.0);  // the smallest interior angle allowed at the knee, (0, π)

  // The angles putting the hip at `hip` (m, paw at the origin) on the chosen knee branch, or std::nullopt if
  // |hip| is outside reach() (or not finite).
  std::optional<Vec<2>> inverse_kinematics(const ChainModel<2>& model, const Eigen::Vector2d& hip) const;
  Reach reach(const ChainModel<2>& model) const;
};

// The two-link leg's rule from a configured posture rule: its knee branch and fold margin (the rest of a
// three-link rule has no meaning with two links).
inline TwoLinkKnee two_link_knee(const PostureRule& rule) { return {knee_of(rule), min_fold_rad_of(rule)}; }

// The task terms X = (x_hip, y_hip) from the chain's own hip terms. No allocation.
inline void compute_task_terms(const TwoLinkKnee& /*rule*/, const ChainTerms<2>& chain, const Vec<2>& /*phi*/,
                               const Vec<2>& /*phidot*/, TaskTerms<2>& out) {
  out.jacobian = chain.hip_jacobian;
  out.position = chain.hip_position;
  out.velocity = chain.hip_velocity;
  out.jdot_phidot = chain.hip_jdot_phidot;
}

}  // namespace seareq::leg
