// The physical SEA of Eqs. 4–9 and its conversions to and from the parametric SEA of Eq. 10.

#include "seareq/actuator/physical.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"

namespace seareq::actuator {
namespace {

constexpr double kNotANumber = std::numeric_limits<double>::quiet_NaN();

// Robinson's transfer functions (paper Eq. 4), exact, at s = jω: [Td → Ts, Θl → Ts].
std::array<std::complex<double>, 2> eq4_response(const PhysicalSea& m, double omega) {
  const std::complex<double> s(0.0, omega);
  const std::complex<double> den = m.jm_kg_m2 / m.ks_nm_per_rad * s * s +
                                   (m.bm_nms_per_rad + m.ks_nm_per_rad * m.kd * m.ka) / m.ks_nm_per_rad * s +
                                   m.kp * m.ka + 1.0;
  return {(m.ka * m.kd * s + m.ka * m.kp) / den, -(m.jm_kg_m2 * s * s + m.bm_nms_per_rad * s) / den};
}

const std::vector<SeaParams> kEq10Points = {
    {hz_to_rad_s(35.0), 0.65, 100.0, 5.0},
    {hz_to_rad_s(10.0), 0.3, 100.0, 5.0},
    {hz_to_rad_s(60.0), 1.0, 500.0, 10.0},
    {hz_to_rad_s(47.5), 0.475, 10.0, 1.0},
};

void expect_params_near(const SeaParams& actual, const SeaParams& expected) {
  EXPECT_NEAR(actual.omega_n_rad_s, expected.omega_n_rad_s, 1e-13 * expected.omega_n_rad_s);
  EXPECT_NEAR(actual.xi, expected.xi, 1e-13 * expected.xi);
  EXPECT_NEAR(actual.ks_nm_per_rad, expected.ks_nm_per_rad, 1e-13 * expected.ks_nm_per_rad);
  EXPECT_NEAR(actual.rho_per_s, expected.rho_per_s, 1e-13 * expected.rho_per_s);
}

TEST(PhysicalSea, RoundTripParametricToPhysicalToParametric) {
  for (const SeaParams& p : kEq10Points) {
    for (double jm : {1e-4, 0.02, 3.0}) {
      for (double ka : {0.1, 1.0, 25.0}) {
        const PhysicalSea physical = to_physical(p, jm, ka);
        EXPECT_EQ(physical.jm_kg_m2, jm);
        EXPECT_EQ(physical.ka, ka);
        EXPECT_EQ(physical.ks_nm_per_rad, p.ks_nm_per_rad);
        expect_params_near(to_parametric(physical), p);
      }
    }
  }
}

TEST(PhysicalSea, RoundTripPhysicalToParametricToPhysical) {
  const PhysicalSea physical{0.015, 0.02, 120.0, 400.0, 3.0, 0.8};
  const PhysicalSea back = to_physical(to_parametric(physical), physical.jm_kg_m2, physical.ka);
  EXPECT_NEAR(back.bm_nms_per_rad, physical.bm_nms_per_rad, 1e-15);
  EXPECT_DOUBLE_EQ(back.ks_nm_per_rad, physical.ks_nm_per_rad);
  EXPECT_NEAR(back.kp, physical.kp, 1e-12 * physical.kp);
  EXPECT_NEAR(back.kd, physical.kd, 1e-12 * physical.kd);
}

TEST(PhysicalSea, EquationsSixEightNine) {
  const PhysicalSea m{0.015, 0.02, 120.0, 400.0, 3.0, 0.8};
  const SeaParams p = to_parametric(m);
  EXPECT_DOUBLE_EQ(p.omega_n_rad_s * p.omega_n_rad_s, m.ks_nm_per_rad * m.kp * m.ka / m.jm_kg_m2);
  EXPECT_DOUBLE_EQ(p.xi, m.ks_nm_per_rad * m.kd * m.ka / (2.0 * p.omega_n_rad_s * m.jm_kg_m2));
  EXPECT_DOUBLE_EQ(p.rho_per_s, m.bm_nms_per_rad / m.jm_kg_m2);
}

TEST(PhysicalSea, EquationTenIsEquationFourWhenTheApproximationsHold) {
  for (const SeaParams& p : kEq10Points) {
    // Kp·Ka = ωn² Jm/Ks ≫ 1 needs a large Jm; Ks·Kd·Ka/bm = 2ξωn/ρ ≫ 1 needs a small ρ.
    SeaParams tiny_rho = p;
    tiny_rho.rho_per_s = 1e-6;
    const double jm = 1e7 * p.ks_nm_per_rad / (p.omega_n_rad_s * p.omega_n_rad_s);
    const PhysicalSea m = to_physical(tiny_rho, jm, 0.3);
    ASSERT_GT(m.kp * m.ka, 1e6);
    EXPECT_TRUE(approximation_warnings(m).empty());
    for (double f : {0.0, 0.2, 1.0, 3.0, 100.0}) {
      const double omega = f * p.omega_n_rad_s;
      const auto exact = eq4_response(m, omega);
      EXPECT_NEAR(std::abs(exact[0] - sea_torque_response(tiny_rho, omega)), 0.0, 1e-5) << "f = " << f;
      EXPECT_NEAR(std::abs(exact[1] - sea_load_response(tiny_rho, omega)), 0.0, 1e-5 * p.ks_nm_per_rad)
          << "f = " << f;
    }
  }
}

TEST(PhysicalSea, ApproximationRatiosDependOnlyOnJmAndTheParametricSea) {
  // Kp·Ka = ωn² Jm/Ks and Ks·Kd·Ka/bm = 2ξωn/ρ, whatever Ka.
  const SeaParams p{hz_to_rad_s(10.0), 0.3, 500.0, 10.0};  // 2ξωn/ρ = 3.77: Eq. 8's approximation fails
  for (double ka : {0.01, 1.0, 100.0}) {
    const PhysicalSea light = to_physical(p, 0.1, ka);  // Kp·Ka = 0.79
    EXPECT_NEAR(light.kp * light.ka, p.omega_n_rad_s * p.omega_n_rad_s * 0.1 / 500.0, 1e-12);
    EXPECT_EQ(approximation_warnings(light).size(), 2u);
    const PhysicalSea heavy = to_physical(p, 100.0, ka);  // Kp·Ka = 790
    const std::vector<std::string> warnings = approximation_warnings(heavy);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].rfind("bm = ", 0), 0u) << warnings[0];
  }
}

TEST(PhysicalSea, NoWarningsForADesignThatMeetsTheApproximations) {
  const PhysicalSea m{0.015, 0.02, 120.0, 400.0, 3.0, 0.8};  // Kp·Ka = 320, Ks·Kd·Ka = 288 ≫ bm = 0.02
  EXPECT_TRUE(approximation_warnings(m).empty());
}

TEST(PhysicalSea, WarnsWhenLoopGainIsNotLarge) {
  const PhysicalSea m{0.015, 0.02, 120.0, 4.0, 3.0, 1.0};  // Kp·Ka = 4
  const std::vector<std::string> warnings = approximation_warnings(m);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("Kp*Ka = 4 "), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("below 10"), std::string::npos) << warnings[0];
  // sqrt(1 + 1/4) − 1 = 11.8 %
  EXPECT_NE(warnings[0].find("11.8%"), std::string::npos) << warnings[0];
}

TEST(PhysicalSea, WarnsWhenMotorDampingIsNotSmall) {
  const PhysicalSea m{0.015, 50.0, 120.0, 400.0, 3.0, 0.8};  // bm = 50 vs Ks·Kd·Ka = 288
  const std::vector<std::string> warnings = approximation_warnings(m);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("bm = 50 "), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("288"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("17.4%"), std::string::npos) << warnings[0];  // 50/288
}

TEST(PhysicalSea, WarningThresholdIsConfigurable) {
  const PhysicalSea m{0.015, 0.02, 120.0, 400.0, 3.0, 0.8};  // ratios 320 and 14400
  EXPECT_TRUE(approximation_warnings(m, 100.0).empty());
  EXPECT_EQ(approximation_warnings(m, 1000.0).size(), 1u);
  const std::vector<std::string> both = approximation_warnings(m, 1e5);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_NE(both[0].find("below " + format_number(1e5)), std::string::npos) << both[0];
}

TEST(PhysicalSea, RejectsInvalidInput) {
  const PhysicalSea good{0.015, 0.02, 120.0, 400.0, 3.0, 0.8};
  auto expect_key = [](auto&& call, const std::string& key) {
    try {
      call();
      ADD_FAILURE() << "accepted a bad " << key;
    } catch (const InputError& error) {
      EXPECT_EQ(error.key(), key) << error.what();
    }
  };
  PhysicalSea bad = good;
  bad.jm_kg_m2 = 0.0;
  expect_key([&] { to_parametric(bad); }, "physical_sea.jm_kg_m2");
  bad = good;
  bad.bm_nms_per_rad = -1.0;
  expect_key([&] { to_parametric(bad); }, "physical_sea.bm_nms_per_rad");
  bad = good;
  bad.kd = kNotANumber;
  expect_key([&] { to_parametric(bad); }, "physical_sea.kd");
  bad = good;
  bad.ks_nm_per_rad = 0.0;
  expect_key([&] { to_parametric(bad); }, "physical_sea.ks_nm_per_rad");

  const SeaParams p{hz_to_rad_s(35.0), 0.65, 100.0, 5.0};
  expect_key([&] { to_physical({p.omega_n_rad_s, p.xi, 0.0, p.rho_per_s}, 0.01, 1.0); }, "sea.ks_nm_per_rad");
  expect_key([&] { to_physical({p.omega_n_rad_s, -p.xi, 1.0, p.rho_per_s}, 0.01, 1.0); }, "sea.xi");
  expect_key([&] { to_physical(p, 0.0, 1.0); }, "to_physical.jm_kg_m2");
  expect_key([&] { to_physical(p, 0.01, -2.0); }, "to_physical.ka");
}

}  // namespace
}  // namespace seareq::actuator
