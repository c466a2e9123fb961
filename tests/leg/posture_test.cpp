#include "seareq/leg/posture.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"

namespace seareq::leg {
namespace {

constexpr double kPi = std::numbers::pi;

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Angles equal modulo 2π.
double angle_error(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * kPi)); }

// The paper's leg and one with three different lengths (the general-length form of the IK).
std::array<ChainModel<3>, 2> test_legs() {
  const auto link = [](double length) { return make_link(length, 0.5, MassModel::distal_point); };
  return {paper_leg(), make_chain<3>({link(0.18), link(0.31), link(0.24)}, 3.0, 9.81)};
}

const char* branch_name(KneeBranch knee) { return knee == KneeBranch::forward ? "forward" : "backward"; }

TEST(PantographTest, ConstraintAndItsDerivatives) {
  const Pantograph rule;
  EXPECT_EQ(rule.knee, KneeBranch::forward);
  EXPECT_DOUBLE_EQ(rule.min_fold_rad, deg_to_rad(10.0));
  const Vec<3> phi(2.0, 0.7, 1.6);
  EXPECT_DOUBLE_EQ(rule.constraint(phi), 0.4);
  EXPECT_EQ(rule.constraint_jacobian(phi), Eigen::RowVector3d(1.0, 0.0, -1.0));
  EXPECT_EQ(rule.constraint_jdot_phidot(phi, Vec<3>(1.0, 2.0, 3.0)), 0.0);
}

TEST(PantographTest, ReachLimits) {
  const ChainModel<3> leg = paper_leg();
  for (double fold_deg : {5.0, 10.0, 30.0, 60.0}) {
    const Pantograph rule = make_pantograph(KneeBranch::forward, deg_to_rad(fold_deg));
    const Reach reach = rule.reach(leg);
    EXPECT_NEAR(reach.r_min_m, 0.25 * std::sqrt(5.0 - 4.0 * std::cos(deg_to_rad(fold_deg))), 1e-15);
    EXPECT_DOUBLE_EQ(reach.r_max_m, 0.75);
  }
  // Default 10°: r_min ≈ 0.2575 m, so the §3 worked example (r_min ≈ 0.21 m) is out of reach.
  EXPECT_NEAR(Pantograph{}.reach(leg).r_min_m, 0.257484, 1e-6);

  for (const ChainModel<3>& model : test_legs()) {
    for (KneeBranch knee : {KneeBranch::forward, KneeBranch::backward}) {
      SCOPED_TRACE(branch_name(knee));
      const Pantograph rule = make_pantograph(knee, deg_to_rad(10.0));
      const Reach reach = rule.reach(model);
      const Eigen::Vector2d up(0.3, 0.95);
      const Eigen::Vector2d dir = up.normalized();
      // r_min is reachable, with the interior angles exactly at min_fold; just below is not.
      const auto at_min = rule.inverse_kinematics(model, reach.r_min_m * dir);
      ASSERT_TRUE(at_min.has_value());
      EXPECT_NEAR(interior_angle_rad((*at_min)[0], (*at_min)[1]), rule.min_fold_rad, 1e-7);
      EXPECT_NEAR(interior_angle_rad((*at_min)[1], (*at_min)[2]), rule.min_fold_rad, 1e-7);
      EXPECT_FALSE(rule.inverse_kinematics(model, (reach.r_min_m * (1.0 - 1e-12)) * dir).has_value());
      // The straight leg (r = r_max) is singular and rejected; just inside is reachable and nearly straight.
      EXPECT_FALSE(rule.inverse_kinematics(model, reach.r_max_m * dir).has_value());
      EXPECT_FALSE(rule.inverse_kinematics(model, 2.0 * reach.r_max_m * dir).has_value());
      const auto near_max = rule.inverse_kinematics(model, (reach.r_max_m * (1.0 - 1e-9)) * dir);
      ASSERT_TRUE(near_max.has_value());
      EXPECT_GT(interior_angle_rad((*near_max)[0], (*near_max)[1]), kPi - 1e-3);
      EXPECT_FALSE(rule.inverse_kinematics(model, Eigen::Vector2d::Zero()).has_value());
      const double nan = std::numeric_limits<double>::quiet_NaN();
      EXPECT_FALSE(rule.inverse_kinematics(model, Eigen::Vector2d(nan, 0.3)).has_value());
    }
  }
}

TEST(PantographTest, EqualLinksFootAngleFollowsDesignFormula) {
  const ChainModel<3> leg = paper_leg();
  const Pantograph rule;
  for (double r : {0.27, 0.363, 0.5, 0.7}) {
    const double beta = deg_to_rad(100.0);
    const auto phi = rule.inverse_kinematics(leg, r * Eigen::Vector2d(std::cos(beta), std::sin(beta)));
    ASSERT_TRUE(phi.has_value());
    const double rho = r / 0.25;
    EXPECT_NEAR((*phi)[0] - beta, std::acos((rho * rho + 3.0) / (4.0 * rho)), 1e-14) << "r = " << r;
  }
}

TEST(PantographTest, ForwardKneeIsAheadOfTheLegLine) {
  const ChainModel<3> leg = paper_leg();
  // A leg pointing straight up, hip at (0, 0.36): forward puts the ankle at −x and the knee at +x.
  for (KneeBranch knee : {KneeBranch::forward, KneeBranch::backward}) {
    const auto phi = make_pantograph(knee, deg_to_rad(10.0)).inverse_kinematics(leg, Eigen::Vector2d(0.0, 0.36));
    ASSERT_TRUE(phi.has_value());
    const auto joints = joint_positions(leg, *phi);
    const double sign = knee == KneeBranch::forward ? 1.0 : -1.0;
    EXPECT_LT(sign * joints[1].x(), 0.0) << branch_name(knee);
    EXPECT_GT(sign * joints[2].x(), 0.0) << branch_name(knee);
    EXPECT_NEAR(joints[3].x(), 0.0, 1e-15);
    EXPECT_NEAR(joints[3].y(), 0.36, 1e-15);
  }
}

TEST(PantographTest, InverseOfForwardKinematicsRoundTrip) {
  // IK∘FK: pantograph postures over the whole reachable fold range, both branches.
  for (const ChainModel<3>& model : test_legs()) {
    for (KneeBranch knee : {KneeBranch::forward, KneeBranch::backward}) {
      const std::uint64_t seed =
          1234u + static_cast<unsigned>(knee) + 10u * static_cast<unsigned>(model.length_m[0] * 100);
      SCOPED_TRACE("seed=" + std::to_string(seed) + " knee=" + branch_name(knee));
      std::mt19937_64 rng(seed);
      const Pantograph rule = make_pantograph(knee, deg_to_rad(10.0));
      const double side = knee == KneeBranch::forward ? 1.0 : -1.0;
      for (int c = 0; c < 200; ++c) {
        const double fold = uniform(rng, rule.min_fold_rad, kPi - 1e-3);  // interior angle at ankle and knee
        const double phi1 = uniform(rng, -kPi, kPi);
        const Vec<3> phi(phi1, phi1 - side * (kPi - fold), phi1);
        const auto back = rule.inverse_kinematics(model, hip_position(model, phi));
        ASSERT_TRUE(back.has_value()) << "fold = " << fold;
        for (int i = 0; i < 3; ++i)
          EXPECT_LT(angle_error((*back)[i], phi[i]), 1e-9) << "i = " << i << " fold = " << fold;
      }
    }
  }
}

TEST(PantographTest, ForwardOfInverseKinematicsRoundTrip) {
  // FK∘IK: random hips inside the reach land where asked, with c = 0 and the folds within limits.
  for (const ChainModel<3>& model : test_legs()) {
    for (KneeBranch knee : {KneeBranch::forward, KneeBranch::backward}) {
      const std::uint64_t seed = 99u + static_cast<unsigned>(knee);
      SCOPED_TRACE("seed=" + std::to_string(seed) + " knee=" + branch_name(knee));
      std::mt19937_64 rng(seed);
      const Pantograph rule = make_pantograph(knee, deg_to_rad(15.0));
      const Reach reach = rule.reach(model);
      for (int c = 0; c < 200; ++c) {
        const double r = uniform(rng, reach.r_min_m, reach.r_max_m);
        const double beta = uniform(rng, -kPi, kPi);
        const Eigen::Vector2d hip = r * Eigen::Vector2d(std::cos(beta), std::sin(beta));
        const auto phi = inverse_kinematics(PostureRule{rule}, model, hip);
        ASSERT_TRUE(phi.has_value());
        EXPECT_LT((hip_position(model, *phi) - hip).norm(), 1e-14);
        EXPECT_EQ(rule.constraint(*phi), 0.0);
        EXPECT_GE(interior_angle_rad((*phi)[0], (*phi)[1]), rule.min_fold_rad - 1e-9);
        // The angles stay within π of the leg line: continuous in the hip position.
        for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs((*phi)[i] - beta), kPi);
        // The task Jacobian is regular inside the reach: det J = L2 (L1 + L3) sin(φ1 − φ2).
        ChainTerms<3> terms;
        compute_chain_terms(model, *phi, Vec<3>::Zero(), terms);
        TaskTerms task;
        compute_task_terms(rule, terms, *phi, Vec<3>::Zero(), task);
        const double det =
            model.length_m[1] * (model.length_m[0] + model.length_m[2]) * std::sin((*phi)[0] - (*phi)[1]);
        EXPECT_NEAR(task.jacobian.determinant(), det, 1e-14);
        EXPECT_GT(std::abs(det), 0.0);
      }
    }
  }
}

TEST(PantographTest, TaskTermsStackHipAndConstraint) {
  const ChainModel<3> leg = paper_leg();
  const Pantograph rule;
  const Vec<3> phi(2.1, 0.9, 1.8);
  const Vec<3> phidot(0.5, -1.5, 2.5);
  ChainTerms<3> terms;
  compute_chain_terms(leg, phi, phidot, terms);
  TaskTerms task;
  compute_task_terms(rule, terms, phi, phidot, task);
  EXPECT_EQ(task.jacobian.topRows<2>(), terms.hip_jacobian);
  EXPECT_EQ(task.jacobian.row(2), Eigen::RowVector3d(1.0, 0.0, -1.0));
  EXPECT_EQ(task.position, Eigen::Vector3d(terms.hip_position.x(), terms.hip_position.y(), phi[0] - phi[2]));
  EXPECT_LT((task.velocity - task.jacobian * phidot).norm(), 1e-15);
  EXPECT_EQ(task.jdot_phidot, Eigen::Vector3d(terms.hip_jdot_phidot.x(), terms.hip_jdot_phidot.y(), 0.0));
}

TEST(PantographTest, BadRuleInputThrows) {
  EXPECT_THROW(make_pantograph(KneeBranch::forward, 0.0), InputError);
  EXPECT_THROW(make_pantograph(KneeBranch::forward, -0.1), InputError);
  EXPECT_THROW(make_pantograph(KneeBranch::backward, kPi), InputError);
  EXPECT_THROW(make_pantograph(KneeBranch::forward, std::numeric_limits<double>::quiet_NaN()), InputError);
  EXPECT_NO_THROW(make_pantograph(KneeBranch::backward, deg_to_rad(10.0)));
}

TEST(InteriorAngleTest, StraightAndFolded) {
  EXPECT_DOUBLE_EQ(interior_angle_rad(1.0, 1.0), kPi);
  EXPECT_NEAR(interior_angle_rad(0.0, kPi - 0.2), 0.2, 1e-15);
  EXPECT_NEAR(interior_angle_rad(0.0, -(kPi - 0.2)), 0.2, 1e-15);
  EXPECT_NEAR(interior_angle_rad(3.0, 3.0 + 2.0 * kPi + 0.5), kPi - 0.5, 1e-14);
}

}  // namespace
}  // namespace seareq::leg
