// Shooting K against docs/method.md §3's worked example, the symmetry it promises and its root selection.
#include "seareq/slip/shooting.hpp"

#include <gtest/gtest.h>

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>

namespace seareq::slip {
namespace {

double dimensionless(const SlipParams& p, double k) { return k * p.l0_m / (p.mass_kg * p.gravity_m_s2); }

TEST(ShootingK, WorkedExampleOfDesign3) {
  const SlipRecord r = shoot_k({0.375, 2.25, -0.6, deg_to_rad(40.0)});
  ASSERT_EQ(r.status, SlipStatus::ok);
  EXPECT_NEAR(r.k_opt_n_per_m, 473.45, 0.005);
  EXPECT_NEAR(r.stance_time_s, 0.2446, 5e-5);
  EXPECT_NEAR(r.r_min_m, 0.2166, 1e-4);  // deep compression: the leg stage finds it unreachable
  EXPECT_EQ(r.roots, 1);
  EXPECT_FALSE(r.vaulting);
}

TEST(ShootingK, WorkedExampleOfDesign4) {
  const SlipRecord r = shoot_k({0.363, 1.95, 0.08, deg_to_rad(35.9)});
  ASSERT_EQ(r.status, SlipStatus::ok);
  EXPECT_NEAR(r.k_opt_n_per_m, 544.72, 0.005);
  EXPECT_NEAR(r.stance_time_s, 0.23466, 5e-6);
  EXPECT_NEAR(r.y_mid_m, 0.280, 5e-4);
  EXPECT_FALSE(r.vaulting);  // 0.280 m < l0 cos θ0 = 0.294 m
}

TEST(ShootingK, LiftOffMirrorsTouchdown) {
  const SlipParams cases[] = {
      {0.375, 2.25, -0.6, deg_to_rad(40.0)}, {0.35, 3.0, -1.0, deg_to_rad(35.0)},
      {0.40, 1.5, 0.5, deg_to_rad(45.0)},    {0.363, 1.95, 0.08, deg_to_rad(35.9)},
      {0.38, 2.7, 0.2, deg_to_rad(42.0)},
  };
  for (const SlipParams& p : cases) {
    SCOPED_TRACE(testing::Message() << "l0=" << p.l0_m << " u=" << p.u_m_s << " v=" << p.v_m_s);
    const SlipRecord r = shoot_k(p);
    ASSERT_EQ(r.status, SlipStatus::ok);
    EXPECT_NEAR(r.liftoff.theta_rad, -p.theta0_rad, 1e-8 * p.theta0_rad);
    EXPECT_NEAR(r.liftoff.u_m_s, p.u_m_s, 1e-8 * std::fabs(p.u_m_s));
    EXPECT_NEAR(r.liftoff.v_m_s, -p.v_m_s, 1e-8 * std::hypot(p.u_m_s, p.v_m_s));
    // Horizontal travel of the CoM over the stance: from −l0 sin θ0 to +l0 sin θ0.
    const StanceResult stance = simulate_stance(p, r.k_opt_n_per_m, {});
    const double travel = stance.state_end[0] - touchdown_state(p)[0];
    EXPECT_NEAR(travel, 2.0 * p.l0_m * std::sin(p.theta0_rad), 1e-8 * travel);
  }
}

TEST(ShootingK, SteepDownwardTouchdownAtLowSpeedHasNoSymmetricStiffness) {
  const SlipRecord r = shoot_k({0.375, 1.5, -1.75, deg_to_rad(45.0)});
  EXPECT_EQ(r.status, SlipStatus::no_symmetric_k);
  EXPECT_EQ(r.roots, 0);
}

TEST(ShootingK, UpwardTouchdownCanVault) {
  const SlipParams p{0.375, 2.0, 0.5, deg_to_rad(35.0)};
  const SlipRecord r = shoot_k(p);
  ASSERT_EQ(r.status, SlipStatus::ok);
  EXPECT_TRUE(r.vaulting);
  EXPECT_GT(r.y_mid_m, p.l0_m * std::cos(p.theta0_rad));
}

TEST(ShootingK, ScalingMassAndStiffnessTogetherScalesKOpt) {
  const SlipParams light{0.375, 2.25, -0.6, deg_to_rad(40.0)};
  SlipParams heavy = light;
  heavy.mass_kg = 7.0;
  const SlipRecord a = shoot_k(light), b = shoot_k(heavy);
  ASSERT_EQ(b.status, SlipStatus::ok);
  EXPECT_NEAR(b.k_opt_n_per_m, a.k_opt_n_per_m * 7.0 / 3.0, 1e-8 * b.k_opt_n_per_m);
  EXPECT_NEAR(b.stance_time_s, a.stance_time_s, 1e-10);
}

// At low speed and a flat touchdown angle R(k) has a second root, whose stance compresses twice. With the
// default 64-point scan the second root and the bounce-back region beyond it fall between two grid points,
// so the scan sees one root; a finer scan sees both and must still pick the single-compression one.
TEST(ShootingK, PicksTheSingleCompressionRootWhenTheScanSeesTwo) {
  const SlipParams p{0.40, 1.5, 0.0, deg_to_rad(45.0)};
  ShootingOptions fine;
  fine.scan_points = 256;
  const SlipRecord r = shoot_k(p, fine);
  ASSERT_EQ(r.status, SlipStatus::ok);
  EXPECT_EQ(r.roots, 2);
  EXPECT_NEAR(dimensionless(p, r.k_opt_n_per_m), 3.156, 5e-4);
  EXPECT_EQ(r.compressions, 1);
  EXPECT_NEAR(shoot_k(p).k_opt_n_per_m, r.k_opt_n_per_m, 1e-8 * r.k_opt_n_per_m);  // the default scan agrees

  // The other root: R falls through zero near k l0/(m g) = 4.512, and that stance compresses twice.
  const double k_unit = p.mass_kg * p.gravity_m_s2 / p.l0_m;
  auto residual = [&](double k) { return shooting_residual(p, k, {}); };
  std::uintmax_t iterations = 100;
  auto [lo, hi] = boost::math::tools::toms748_solve(residual, 4.3 * k_unit, 4.58 * k_unit,
                                                    boost::math::tools::eps_tolerance<double>(40), iterations);
  const double k_second = 0.5 * (lo + hi);
  EXPECT_NEAR(dimensionless(p, k_second), 4.512, 5e-4);
  EXPECT_EQ(simulate_stance(p, k_second, {}).compressions, 2);
}

TEST(ShootingK, RefinesToTheRequestedTolerance) {
  const SlipParams p{0.375, 2.25, -0.6, deg_to_rad(40.0)};
  const SlipRecord r = shoot_k(p);
  ShootingOptions tight;
  tight.k_rel_tol = 1e-13;
  tight.stance.tolerances.abs = tight.stance.tolerances.rel = 1e-14;
  EXPECT_NEAR(shoot_k(p, tight).k_opt_n_per_m, r.k_opt_n_per_m, 1e-8 * r.k_opt_n_per_m);
}

}  // namespace
}  // namespace seareq::slip
