#include "seareq/leg/posture.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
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

double uniform_in(std::mt19937_64& rng, double lo, double hi) {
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
        const double fold = uniform_in(rng, rule.min_fold_rad, kPi - 1e-3);  // interior angle at ankle and knee
        const double phi1 = uniform_in(rng, -kPi, kPi);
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
        const double r = uniform_in(rng, reach.r_min_m, reach.r_max_m);
        const double beta = uniform_in(rng, -kPi, kPi);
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


// ---- The coupled rule (issue 14): θa = −λ θk ----

double relative_tolerance(double a, double b) { return std::abs(a - b) / std::max(std::abs(a), std::abs(b)); }

TEST(CoupledAnkleTest, ConstraintAndItsDerivatives) {
  const CoupledAnkle rule = make_coupled_ankle(KneeBranch::forward, deg_to_rad(10.0), -0.5);
  const Vec<3> phi(2.0, 0.7, 1.6);
  // c = −(θa + λ θk) with θa = φ2 − φ1 = −1.3, θk = φ3 − φ2 = 0.9.
  EXPECT_NEAR(rule.constraint(phi), -(-1.3 - 0.5 * 0.9), 1e-15);
  EXPECT_EQ(rule.constraint_jacobian(phi), Eigen::RowVector3d(1.0, -1.5, 0.5));
  EXPECT_EQ(rule.constraint_jdot_phidot(phi, Vec<3>(1.0, 2.0, 3.0)), 0.0);
  // λ = 1 is the pantograph's constraint exactly.
  const CoupledAnkle one = make_coupled_ankle(KneeBranch::forward, deg_to_rad(10.0), 1.0);
  EXPECT_EQ(one.constraint(phi), Pantograph{}.constraint(phi));
  EXPECT_EQ(one.constraint_jacobian(phi), Pantograph{}.constraint_jacobian(phi));
}

TEST(CoupledAnkleTest, RatioOneIsThePantograph) {
  for (const ChainModel<3>& model : test_legs()) {
    for (KneeBranch knee : {KneeBranch::forward, KneeBranch::backward}) {
      SCOPED_TRACE(branch_name(knee));
      const Pantograph pantograph = make_pantograph(knee, deg_to_rad(10.0));
      const CoupledAnkle coupled = make_coupled_ankle(knee, deg_to_rad(10.0), 1.0);
      const Reach a = pantograph.reach(model), b = coupled.reach(model);
      EXPECT_LT(relative_tolerance(a.r_min_m, b.r_min_m), 1e-14);
      EXPECT_LT(relative_tolerance(a.r_max_m, b.r_max_m), 1e-15);
      std::mt19937_64 rng(7u + static_cast<unsigned>(knee));
      for (int c = 0; c < 100; ++c) {
        const double r = uniform_in(rng, a.r_min_m, a.r_max_m * (1.0 - 1e-6));
        const double beta = uniform_in(rng, -kPi, kPi);
        const Eigen::Vector2d hip = r * Eigen::Vector2d(std::cos(beta), std::sin(beta));
        const auto p = pantograph.inverse_kinematics(model, hip), q = coupled.inverse_kinematics(model, hip);
        ASSERT_TRUE(p && q);
        for (int i = 0; i < 3; ++i) EXPECT_LT(angle_error((*p)[i], (*q)[i]), 1e-9) << "r = " << r << " i = " << i;
      }
    }
  }
}

TEST(CoupledAnkleTest, ReachLimits) {
  const ChainModel<3> leg = paper_leg();
  const double fold = deg_to_rad(10.0);
  // λ = 0, a locked ankle: foot and shin one link of 2L; the knee's fold limit ends the reach.
  const Reach locked = make_coupled_ankle(KneeBranch::forward, fold, 0.0).reach(leg);
  EXPECT_NEAR(locked.r_min_m, std::sqrt(0.25 + 0.0625 - 2.0 * 0.5 * 0.25 * std::cos(fold)), 1e-15);
  EXPECT_DOUBLE_EQ(locked.r_max_m, 0.75);
  // λ = −1 with equal links: r = L |sin(3θ/2) / sin(θ/2)|, zero at θ = 120° before the 170° fold limit: the
  // reach ends at that interior minimum.
  EXPECT_LT(make_coupled_ankle(KneeBranch::forward, fold, -1.0).reach(leg).r_min_m, 1e-6);
  // λ = −0.5: r² = L² (3 + 2 cos a + 2 cos 2a + 2 cos 3a), a = θ/2, has its minimum where
  // sin a + 2 sin 2a + 3 sin 3a = 0 (a ≈ 74°), before the fold limit a = 85°.
  const Reach curled = make_coupled_ankle(KneeBranch::forward, fold, -0.5).reach(leg);
  const auto r2 = [](double a) { return 0.0625 * (3.0 + 2.0 * std::cos(a) + 2.0 * std::cos(2 * a) + 2.0 * std::cos(3 * a)); };
  double lo = deg_to_rad(60.0), hi = deg_to_rad(85.0);  // bisect the derivative's sign change
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (std::sin(mid) + 2.0 * std::sin(2 * mid) + 3.0 * std::sin(3 * mid) > 0.0 ? lo : hi) = mid;
  }
  EXPECT_NEAR(curled.r_min_m, std::sqrt(r2(lo)), 1e-12);
  EXPECT_LT(curled.r_min_m, Pantograph{}.reach(leg).r_min_m);

  for (const ChainModel<3>& model : test_legs()) {
    for (double ratio : {-1.5, -0.5, 0.0, 0.5, 1.5}) {
      for (KneeBranch knee : {KneeBranch::forward, KneeBranch::backward}) {
        SCOPED_TRACE(std::string(branch_name(knee)) + " ratio " + std::to_string(ratio));
        const CoupledAnkle rule = make_coupled_ankle(knee, fold, ratio);
        const Reach reach = rule.reach(model);
        const Eigen::Vector2d dir = Eigen::Vector2d(0.3, 0.95).normalized();
        const auto at_min = rule.inverse_kinematics(model, reach.r_min_m * dir);
        ASSERT_TRUE(at_min.has_value());
        // At r_min either a fold limit binds or r(θ) is at a minimum (the hip Jacobian loses rank along r).
        const double ankle = interior_angle_rad((*at_min)[0], (*at_min)[1]);
        const double knee_angle = interior_angle_rad((*at_min)[1], (*at_min)[2]);
        EXPECT_GE(std::min(ankle, knee_angle), fold - 1e-9);
        EXPECT_FALSE(rule.inverse_kinematics(model, (reach.r_min_m * (1.0 - 1e-9)) * dir).has_value());
        EXPECT_FALSE(rule.inverse_kinematics(model, reach.r_max_m * dir).has_value());
        EXPECT_TRUE(rule.inverse_kinematics(model, (reach.r_max_m * (1.0 - 1e-9)) * dir).has_value());
        const double nan = std::numeric_limits<double>::quiet_NaN();
        EXPECT_FALSE(rule.inverse_kinematics(model, Eigen::Vector2d(nan, 0.3)).has_value());
      }
    }
  }
}

TEST(CoupledAnkleTest, ForwardOfInverseKinematicsRoundTrip) {
  // FK∘IK: random hips inside the reach land where asked, with c = 0, the folds within limits, the knee on
  // its branch and a regular task Jacobian.
  for (const ChainModel<3>& model : test_legs()) {
    for (double ratio : {-1.5, -0.5, 0.0, 0.5, 1.5}) {
      for (KneeBranch knee : {KneeBranch::forward, KneeBranch::backward}) {
        const std::uint64_t seed = 555u + static_cast<unsigned>(knee) + static_cast<unsigned>(10 * (ratio + 2));
        SCOPED_TRACE("seed=" + std::to_string(seed) + " knee=" + branch_name(knee) + " ratio " + std::to_string(ratio));
        std::mt19937_64 rng(seed);
        const CoupledAnkle rule = make_coupled_ankle(knee, deg_to_rad(15.0), ratio);
        const Reach reach = rule.reach(model);
        for (int c = 0; c < 100; ++c) {
          // Inside the reach, away from its ends where the Jacobian loses rank.
          const double r = uniform_in(rng, reach.r_min_m + 1e-3, reach.r_max_m - 1e-3);
          const double beta = uniform_in(rng, -kPi, kPi);
          const Eigen::Vector2d hip = r * Eigen::Vector2d(std::cos(beta), std::sin(beta));
          const auto phi = inverse_kinematics(PostureRule{rule}, model, hip);
          ASSERT_TRUE(phi.has_value());
          EXPECT_LT((hip_position(model, *phi) - hip).norm(), 1e-13);
          EXPECT_LT(std::abs(rule.constraint(*phi)), 1e-14);
          EXPECT_GE(interior_angle_rad((*phi)[0], (*phi)[1]), rule.min_fold_rad - 1e-9);
          EXPECT_GE(interior_angle_rad((*phi)[1], (*phi)[2]), rule.min_fold_rad - 1e-9);
          const double knee_angle = std::remainder((*phi)[2] - (*phi)[1], 2.0 * kPi);
          EXPECT_GT(knee == KneeBranch::forward ? knee_angle : -knee_angle, 0.0);
          ChainTerms<3> terms;
          compute_chain_terms(model, *phi, Vec<3>::Zero(), terms);
          TaskTerms task;
          compute_task_terms(rule, terms, *phi, Vec<3>::Zero(), task);
          EXPECT_GT(std::abs(task.jacobian.determinant()), 1e-6);
        }
      }
    }
  }
}

TEST(CoupledAnkleTest, BadRuleInputThrows) {
  EXPECT_THROW(make_coupled_ankle(KneeBranch::forward, deg_to_rad(10.0), 2.5), InputError);
  EXPECT_THROW(make_coupled_ankle(KneeBranch::forward, deg_to_rad(10.0), std::numeric_limits<double>::quiet_NaN()),
               InputError);
  EXPECT_THROW(make_coupled_ankle(KneeBranch::forward, 0.0, 1.0), InputError);
  EXPECT_NO_THROW(make_coupled_ankle(KneeBranch::backward, deg_to_rad(10.0), -2.0));
}

}  // namespace
}  // namespace seareq::leg
