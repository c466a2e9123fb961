// The two-link leg's rule (leg/two_link.hpp): the closed-form inverse kinematics against the forward kinematics
// and the law of cosines, the knee branches against each other, and the reach against the fold margin.
#include "seareq/leg/two_link.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>

namespace seareq::leg {
namespace {

// Mini Cheetah's shank and thigh (examples/legs/mini-cheetah.urdf): unequal links.
ChainModel<2> cheetah() {
  return make_chain<2>({make_link(0.175, 0.064, MassModel::uniform_rod), make_link(0.209, 0.634, MassModel::uniform_rod)},
                       3.3, 9.81);
}

TEST(TwoLinkKneeTest, ReachIsTheLawOfCosinesAtTheFoldMargin) {
  const ChainModel<2> leg = cheetah();
  const TwoLinkKnee rule{KneeBranch::forward, deg_to_rad(10.0)};
  const Reach reach = rule.reach(leg);
  // r² = L1² + L2² − 2 L1 L2 cos θ at θ = 10°: 0.175² + 0.209² − 2·0.175·0.209·cos 10°.
  EXPECT_NEAR(reach.r_min_m, 0.0476163088, 1e-10);
  EXPECT_DOUBLE_EQ(reach.r_max_m, 0.384);
  // r_min is reachable with the knee folded to the margin; r_max (straight, singular) is not.
  const auto folded = rule.inverse_kinematics(leg, {0.0, reach.r_min_m});
  ASSERT_TRUE(folded);
  EXPECT_NEAR(std::numbers::pi - std::abs(std::remainder((*folded)[1] - (*folded)[0], 2 * std::numbers::pi)),
              deg_to_rad(10.0), 1e-7);
  EXPECT_FALSE(rule.inverse_kinematics(leg, {0.0, reach.r_max_m}));
  EXPECT_FALSE(rule.inverse_kinematics(leg, {0.0, 0.9 * reach.r_min_m}));
  EXPECT_FALSE(rule.inverse_kinematics(leg, {std::nan(""), 0.2}));
}

TEST(TwoLinkKneeTest, InverseKinematicsPutsTheHipThereOnTheChosenSide) {
  const std::uint64_t seed = 20261221;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937_64 rng(seed);
  const ChainModel<2> leg = cheetah();
  const Reach reach = TwoLinkKnee{}.reach(leg);
  std::uniform_real_distribution<double> radius(reach.r_min_m, reach.r_max_m), angle(0.2, std::numbers::pi - 0.2);
  for (int s = 0; s < 500; ++s) {
    const double r = radius(rng), beta = angle(rng);
    const Eigen::Vector2d hip = r * Eigen::Vector2d(std::cos(beta), std::sin(beta));
    for (KneeBranch knee : {KneeBranch::forward, KneeBranch::backward}) {
      const auto phi = TwoLinkKnee{knee, deg_to_rad(10.0)}.inverse_kinematics(leg, hip);
      ASSERT_TRUE(phi);
      EXPECT_LT((hip_position(leg, *phi) - hip).norm(), 1e-14);
      // The knee's side of the paw→hip line: the cross product (hip × knee) < 0 puts it to the right (forward).
      const Eigen::Vector2d knee_at = joint_positions(leg, *phi)[1];
      const double side = hip.x() * knee_at.y() - hip.y() * knee_at.x();
      EXPECT_LT(knee == KneeBranch::forward ? side : -side, 0.0);
      // Law of cosines at the knee, independent of the IK's own formula.
      const double interior = std::numbers::pi - std::abs(std::remainder((*phi)[1] - (*phi)[0], 2 * std::numbers::pi));
      EXPECT_NEAR(r * r, 0.175 * 0.175 + 0.209 * 0.209 - 2 * 0.175 * 0.209 * std::cos(interior), 1e-14);
      // φ2 within π of β, so the angles are continuous in the hip.
      EXPECT_LE(std::abs((*phi)[1] - beta), std::numbers::pi);
    }
  }
}

TEST(TwoLinkKneeTest, UprightLegMovingForwardHasItsForwardKneeAhead) {
  const ChainModel<2> leg = make_chain<2>({make_link(0.25, 0.5, MassModel::distal_point),
                                           make_link(0.25, 0.5, MassModel::distal_point)}, 3.0, 9.81);
  // Equal links, hip straight above at r = L√2: the knee is at (±L/√2, L/√2).
  const auto forward = TwoLinkKnee{KneeBranch::forward}.inverse_kinematics(leg, {0.0, 0.25 * std::sqrt(2.0)});
  const auto backward = TwoLinkKnee{KneeBranch::backward}.inverse_kinematics(leg, {0.0, 0.25 * std::sqrt(2.0)});
  ASSERT_TRUE(forward && backward);
  EXPECT_NEAR(joint_positions(leg, *forward)[1].x(), 0.25 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(joint_positions(leg, *backward)[1].x(), -0.25 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR((*forward)[0], std::numbers::pi / 4, 1e-15);
  EXPECT_NEAR((*forward)[1], 3 * std::numbers::pi / 4, 1e-15);
}

TEST(TwoLinkKneeTest, TaskTermsAreTheHipTerms) {
  const ChainModel<2> leg = cheetah();
  const Vec<2> phi(1.2, 2.3), phidot(0.7, -1.1);
  ChainTerms<2> terms;
  compute_chain_terms(leg, phi, phidot, terms);
  TaskTerms<2> task;
  compute_task_terms(TwoLinkKnee{}, terms, phi, phidot, task);
  EXPECT_EQ(task.jacobian, terms.hip_jacobian);
  EXPECT_EQ(task.position, terms.hip_position);
  // det J = L1 L2 sin(φ2 − φ1) (two_link.hpp).
  EXPECT_NEAR(task.jacobian.determinant(), 0.175 * 0.209 * std::sin(phi[1] - phi[0]), 1e-15);
}

}  // namespace
}  // namespace seareq::leg
