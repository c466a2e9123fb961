// The parametric SEA (paper Eq. 10, docs/method.md §5) alone: closed forms of the transfer functions, the step
// response, the steady start, the bandwidth, and the two-state realisation against a direct simulation of the
// transfer function's differential equation and against its own state-space frequency response.

#include "seareq/actuator/sea.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <vector>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"

namespace seareq::actuator {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

namespace odeint = boost::numeric::odeint;
using Pair = std::array<double, 2>;
using std::numbers::pi;

// The docs/method.md §5 worked example at 35 Hz and at 10 Hz, plus an overdamped SEA with ρ > 2ξωn (c1 < 0).
const std::vector<SeaParams> kParamSets = {
    {hz_to_rad_s(35.0), 0.65, 100.0, 5.0},
    {hz_to_rad_s(10.0), 0.3, 100.0, 5.0},
    {hz_to_rad_s(60.0), 1.0, 500.0, 10.0},
    {hz_to_rad_s(2.0), 1.5, 10.0, 40.0},
};

constexpr double kTol = 1e-12;  // odeint abs and rel tolerance

auto dense_stepper() { return odeint::make_dense_output(kTol, kTol, odeint::runge_kutta_dopri5<Pair>()); }

// The realisation as an odeint system for inputs given as functions of time.
template <class TauD, class ThetaL>
auto realisation(const SeaCoefficients& c, TauD tau_d, ThetaL theta_l) {
  return [c, tau_d, theta_l](const Pair& x, Pair& dx, double t) {
    const SeaState d = sea_derivative(c, {x[0], x[1]}, tau_d(t), theta_l(t));
    dx = {d.x1, d.x2};
  };
}

// ---------------------------------------------------------------------------------------------------------
// Closed forms of the transfer functions

TEST(SeaTransferFunction, DcGainIsOneFromTorqueAndZeroFromLoad) {
  for (const SeaParams& p : kParamSets) {
    EXPECT_NEAR(std::abs(sea_torque_response(p, 0.0) - 1.0), 0.0, 1e-15);
    EXPECT_EQ(std::abs(sea_load_response(p, 0.0)), 0.0);
    // and near DC: the load path vanishes like −ρ Ks jω/ωn²
    const double omega = 1e-6 * p.omega_n_rad_s;
    EXPECT_NEAR(std::abs(sea_load_response(p, omega)),
                p.ks_nm_per_rad * p.rho_per_s * omega / (p.omega_n_rad_s * p.omega_n_rad_s), 1e-9);
  }
}

TEST(SeaTransferFunction, HighFrequencyLoadGainIsMinusKs) {
  for (const SeaParams& p : kParamSets) {
    const std::complex<double> h = sea_load_response(p, 1e7 * p.omega_n_rad_s);
    EXPECT_NEAR(h.real(), -p.ks_nm_per_rad, 1e-6 * p.ks_nm_per_rad);
    EXPECT_NEAR(h.imag(), 0.0, 1e-6 * p.ks_nm_per_rad);
    // the torque path rolls off at high frequency (relative degree 1)
    EXPECT_LT(std::abs(sea_torque_response(p, 1e7 * p.omega_n_rad_s)), 1e-6);
  }
}

TEST(SeaTransferFunction, TorqueGainAtNaturalFrequency) {
  for (double xi : {0.1, 0.3, 0.65, 1.0, 2.0}) {
    const SeaParams p{hz_to_rad_s(35.0), xi, 100.0, 5.0};
    EXPECT_NEAR(std::abs(sea_torque_response(p, p.omega_n_rad_s)), std::sqrt(1.0 + 4.0 * xi * xi) / (2.0 * xi),
                1e-13)
        << "xi = " << xi;
  }
}

TEST(SeaBandwidth, RatiosOfDesignNote) {
  // docs/method.md §5: 1.651, 1.986, 2.482 ωn at ξ = 0.3, 0.65, 1.0.
  EXPECT_NEAR(torque_bandwidth_ratio(0.3), 1.651, 1e-3);
  EXPECT_NEAR(torque_bandwidth_ratio(0.65), 1.986, 1e-3);
  EXPECT_NEAR(torque_bandwidth_ratio(1.0), 2.482, 1e-3);
}

TEST(SeaBandwidth, IsTheMinusThreeDecibelCrossing) {
  for (double xi : {0.05, 0.3, 0.65, 1.0, 3.0}) {
    const SeaParams p{hz_to_rad_s(20.0), xi, 100.0, 5.0};
    const double omega_b = torque_bandwidth_ratio(xi) * p.omega_n_rad_s;
    EXPECT_NEAR(std::norm(sea_torque_response(p, omega_b)), 0.5, 1e-13) << "xi = " << xi;
    // one crossing: above 1/√2 below it, under 1/√2 above it
    for (double f = 0.01; f < 0.999; f += 0.01) {
      EXPECT_GT(std::norm(sea_torque_response(p, f * omega_b)), 0.5) << "xi = " << xi << ", f = " << f;
    }
    for (double f = 1.001; f < 100.0; f *= 1.05) {
      EXPECT_LT(std::norm(sea_torque_response(p, f * omega_b)), 0.5) << "xi = " << xi << ", f = " << f;
    }
    EXPECT_NEAR(torque_bandwidth_hz(p), 20.0 * torque_bandwidth_ratio(xi), 1e-12);
  }
}

// ---------------------------------------------------------------------------------------------------------
// The realisation in time

TEST(SeaRealisation, StepResponseAtCriticalDampingPeaksAtOnePlusExpMinusTwo) {
  // ξ = 1: H = (2ωn s + ωn²)/(s + ωn)², unit step response 1 − e^{−ωn t} + ωn t e^{−ωn t}, whose slope
  // ωn e^{−ωn t}(2 − ωn t) vanishes at t = 2/ωn, where the response is 1 + e^{−2}.
  const SeaParams p{hz_to_rad_s(35.0), 1.0, 100.0, 5.0};
  const SeaCoefficients c = sea_coefficients(p);
  const double wn = p.omega_n_rad_s;
  const auto system = realisation(c, [](double) { return 1.0; }, [](double) { return 0.0; });
  const SeaState x0 = sea_initial_state(c, SeaInitial::unloaded, 1.0, 0.0);
  ASSERT_EQ(sea_output_torque(c, x0, 0.0), 0.0);

  auto state_at = [&](double t) {
    Pair x{x0.x1, x0.x2};
    odeint::integrate_adaptive(odeint::make_controlled(1e-14, 1e-14, odeint::runge_kutta_dopri5<Pair>()), system,
                               x, 0.0, t, 1e-3 / wn);
    return SeaState{x[0], x[1]};
  };
  // The whole response against the closed form.
  for (double t = 0.0; t <= 10.0 / wn; t += 0.25 / wn) {
    const double closed = 1.0 - std::exp(-wn * t) + wn * t * std::exp(-wn * t);
    EXPECT_NEAR(sea_output_torque(c, state_at(t), 0.0), closed, 1e-11) << "t = " << t;
  }
  // The peak: the root of τs' = x1' on [1/ωn, 3/ωn], located by TOMS 748.
  auto slope = [&](double t) { return sea_derivative(c, state_at(t), 1.0, 0.0).x1; };
  boost::uintmax_t iterations = 100;
  const auto [lo, hi] = boost::math::tools::toms748_solve(slope, 1.0 / wn, 3.0 / wn,
                                                          boost::math::tools::eps_tolerance<double>(40), iterations);
  const double t_peak = 0.5 * (lo + hi);
  EXPECT_NEAR(t_peak * wn, 2.0, 1e-8);
  EXPECT_NEAR(sea_output_torque(c, state_at(t_peak), 0.0), 1.0 + std::exp(-2.0), 1e-12);
}

TEST(SeaRealisation, SteadyStartHoldsCommandedTorqueForConstantInputs) {
  for (const SeaParams& p : kParamSets) {
    const SeaCoefficients c = sea_coefficients(p);
    for (double theta_l0 : {-0.7, 0.0, 0.05, 1.3}) {
      for (double tau_d0 : {-40.0, 0.0, 12.5}) {
        const SeaState x0 = sea_initial_state(c, SeaInitial::steady, tau_d0, theta_l0);
        EXPECT_EQ(sea_output_torque(c, x0, theta_l0), tau_d0) << "theta_l0 = " << theta_l0;
        Pair x{x0.x1, x0.x2};
        // the integrator's relative tolerance applies to x1 = τd0 + Ks θl0
        const double scale = std::abs(tau_d0) + p.ks_nm_per_rad * std::abs(theta_l0) + 1.0;
        std::vector<double> times;
        for (int i = 0; i <= 200; ++i) times.push_back(i * 0.1 / p.omega_n_rad_s);  // 20/ωn
        odeint::integrate_times(
            dense_stepper(), realisation(c, [=](double) { return tau_d0; }, [=](double) { return theta_l0; }), x,
            times.begin(), times.end(), 1e-3 / p.omega_n_rad_s, [&](const Pair& xt, double t) {
              EXPECT_NEAR(sea_output_torque(c, {xt[0], xt[1]}, theta_l0), tau_d0, 1e-10 * scale)
                  << "t = " << t << ", theta_l0 = " << theta_l0 << ", tau_d0 = " << tau_d0;
            });
      }
    }
  }
}

TEST(SeaRealisation, InitialStatesAreTheEquilibriaTheyClaim) {
  for (const SeaParams& p : kParamSets) {
    const SeaCoefficients c = sea_coefficients(p);
    const double theta_l0 = 0.4;
    const double tau_d0 = 7.0;
    const SeaState steady = sea_initial_state(c, SeaInitial::steady, tau_d0, theta_l0);
    EXPECT_DOUBLE_EQ(steady.x1, tau_d0 + p.ks_nm_per_rad * theta_l0);
    EXPECT_NEAR(steady.x2, p.rho_per_s * p.ks_nm_per_rad * theta_l0, 1e-12 * steady.x1);
    const double d_scale = c.a0 * std::abs(steady.x1);
    const SeaState d_steady = sea_derivative(c, steady, tau_d0, theta_l0);
    EXPECT_NEAR(d_steady.x1, 0.0, 1e-13 * d_scale);
    EXPECT_NEAR(d_steady.x2, 0.0, 1e-13 * d_scale);
    // unloaded: τs(0) = 0 and it is the equilibrium for τd = 0 at the same θl
    const SeaState unloaded = sea_initial_state(c, SeaInitial::unloaded, tau_d0, theta_l0);
    EXPECT_EQ(sea_output_torque(c, unloaded, theta_l0), 0.0);
    const SeaState d_unloaded = sea_derivative(c, unloaded, 0.0, theta_l0);
    EXPECT_NEAR(d_unloaded.x1, 0.0, 1e-13 * d_scale);
    EXPECT_NEAR(d_unloaded.x2, 0.0, 1e-13 * d_scale);
  }
}

// Smooth inputs with analytic derivatives: sums of sines.
struct Sines {
  double offset;
  std::vector<std::array<double, 3>> terms;  // amplitude, ω (rad/s), phase
  double value(double t) const {
    double v = offset;
    for (const auto& [a, w, phi] : terms) v += a * std::sin(w * t + phi);
    return v;
  }
  double d1(double t) const {
    double v = 0.0;
    for (const auto& [a, w, phi] : terms) v += a * w * std::cos(w * t + phi);
    return v;
  }
  double d2(double t) const {
    double v = 0.0;
    for (const auto& [a, w, phi] : terms) v -= a * w * w * std::sin(w * t + phi);
    return v;
  }
};

TEST(SeaRealisation, MatchesDirectSimulationOfTheTransferFunctionOde) {
  // τs'' + a1 τs' + a0 τs = b1 τd' + b0 τd − Ks θl'' − ρ Ks θl', with states (τs, τs'), needs the derivatives of
  // both inputs; the realisation needs neither. Inputs span the stance time scales (a few Hz to ~100 Hz).
  const Sines tau_d{15.0, {{30.0, 2.0 * pi * 3.0, 0.3}, {8.0, 2.0 * pi * 17.0, -1.1}, {2.0, 2.0 * pi * 90.0, 2.0}}};
  const Sines theta_l{0.4, {{0.5, 2.0 * pi * 2.5, 1.0}, {0.05, 2.0 * pi * 23.0, 0.2}, {0.004, 2.0 * pi * 110.0, -0.5}}};
  for (const SeaParams& p : kParamSets) {
    for (SeaInitial initial : {SeaInitial::steady, SeaInitial::unloaded}) {
      const SeaCoefficients c = sea_coefficients(p);
      const double ks = p.ks_nm_per_rad;
      const SeaState x0 = sea_initial_state(c, initial, tau_d.value(0.0), theta_l.value(0.0));
      // Consistent initial conditions: τs(0) = x1 − Ks θl, τs'(0) = x1' − Ks θl'.
      Pair z{sea_output_torque(c, x0, theta_l.value(0.0)),
             sea_derivative(c, x0, tau_d.value(0.0), theta_l.value(0.0)).x1 - ks * theta_l.d1(0.0)};
      auto direct = [&](const Pair& s, Pair& ds, double t) {
        ds = {s[1], -c.a1 * s[1] - c.a0 * s[0] + c.b1 * tau_d.d1(t) + c.b0 * tau_d.value(t) - ks * theta_l.d2(t) -
                        p.rho_per_s * ks * theta_l.d1(t)};
      };
      Pair x{x0.x1, x0.x2};
      std::vector<double> times;
      for (int i = 0; i <= 400; ++i) times.push_back(i * 0.0025);  // 1 s
      std::vector<double> tau_s_direct;
      std::vector<double> tau_s_realised;
      odeint::integrate_times(dense_stepper(), direct, z, times.begin(), times.end(), 1e-5,
                              [&](const Pair& s, double) { tau_s_direct.push_back(s[0]); });
      odeint::integrate_times(dense_stepper(), realisation(c, [&](double t) { return tau_d.value(t); },
                                                           [&](double t) { return theta_l.value(t); }),
                              x, times.begin(), times.end(), 1e-5, [&](const Pair& s, double t) {
                                tau_s_realised.push_back(sea_output_torque(c, {s[0], s[1]}, theta_l.value(t)));
                              });
      ASSERT_EQ(tau_s_direct.size(), times.size());
      ASSERT_EQ(tau_s_realised.size(), times.size());
      double max_abs = 0.0;
      for (double v : tau_s_direct) max_abs = std::max(max_abs, std::abs(v));
      ASSERT_GT(max_abs, 1.0);
      for (std::size_t i = 0; i < times.size(); ++i) {
        EXPECT_NEAR(tau_s_realised[i], tau_s_direct[i], 1e-8 * max_abs)
            << "t = " << times[i] << ", omega_n = " << p.omega_n_rad_s << ", xi = " << p.xi;
      }
    }
  }
}

TEST(SeaRealisation, StateSpaceFrequencyResponseEqualsTransferFunctions) {
  // The realisation is linear: probe sea_derivative and sea_output_torque with unit vectors for A, B, C, D,
  // then H(jω) = C (jωI − A)⁻¹ B + D must be [τd → τs, θl → τs].
  for (const SeaParams& p : kParamSets) {
    const SeaCoefficients c = sea_coefficients(p);
    Eigen::Matrix2d a;
    Eigen::Matrix2d b;
    Eigen::RowVector2d cc;
    Eigen::RowVector2d d;
    for (int j = 0; j < 2; ++j) {
      const SeaState e{j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 : 0.0};
      const SeaState col_a = sea_derivative(c, e, 0.0, 0.0);
      a.col(j) << col_a.x1, col_a.x2;
      const SeaState col_b = sea_derivative(c, {0.0, 0.0}, j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 : 0.0);
      b.col(j) << col_b.x1, col_b.x2;
      cc(j) = sea_output_torque(c, e, 0.0);
    }
    d << 0.0, sea_output_torque(c, {0.0, 0.0}, 1.0);
    for (double f : {0.0, 0.01, 0.3, 1.0, 1.7, 5.0, 40.0, 1e3}) {
      const double omega = f * p.omega_n_rad_s;
      const Eigen::Matrix2cd resolvent =
          (std::complex<double>(0.0, omega) * Eigen::Matrix2cd::Identity() - a.cast<std::complex<double>>()).inverse();
      const Eigen::RowVector2cd h = cc.cast<std::complex<double>>() * resolvent * b.cast<std::complex<double>>() +
                                    d.cast<std::complex<double>>();
      const std::complex<double> h_torque = sea_torque_response(p, omega);
      const std::complex<double> h_load = sea_load_response(p, omega);
      EXPECT_NEAR(std::abs(h(0) - h_torque), 0.0, 1e-12 * std::max(1.0, std::abs(h_torque))) << "f = " << f;
      EXPECT_NEAR(std::abs(h(1) - h_load), 0.0, 1e-12 * p.ks_nm_per_rad) << "f = " << f;
    }
  }
}

TEST(SeaRealisation, TendsToTheIdealActuatorAsOmegaNGrowsWithoutSpring) {
  // Ks = 0: τs = H τd with 1 − H = s²/(s² + 2ξωn s + ωn²), so the tracking error falls like 1/ωn².
  const Sines tau_d{10.0, {{20.0, 2.0 * pi * 3.0, 0.0}, {5.0, 2.0 * pi * 11.0, 1.0}}};
  double previous_error = kInf;
  for (double f_hz : {100.0, 1000.0, 10000.0}) {
    const SeaParams p{hz_to_rad_s(f_hz), 0.65, 0.0, 5.0};
    const SeaCoefficients c = sea_coefficients(p);
    const SeaState x0 = sea_initial_state(c, SeaInitial::steady, tau_d.value(0.0), 0.0);
    Pair x{x0.x1, x0.x2};
    double error = 0.0;
    std::vector<double> times;
    for (int i = 0; i <= 100; ++i) times.push_back(i * 0.005);
    odeint::integrate_times(
        dense_stepper(), realisation(c, [&](double t) { return tau_d.value(t); }, [](double) { return 0.0; }), x,
        times.begin(), times.end(), 1e-6,
        [&](const Pair& s, double t) { error = std::max(error, std::abs(s[0] - tau_d.value(t))); });
    EXPECT_LT(error, 0.02 * previous_error) << "f = " << f_hz;  // ×10 in ωn: ~×100 less error
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-4);
}

// ---------------------------------------------------------------------------------------------------------
// Parameters

TEST(SeaParams, CoefficientsOfTheRealisation) {
  const SeaParams p{hz_to_rad_s(35.0), 0.65, 100.0, 5.0};
  const SeaCoefficients c = sea_coefficients(p);
  const double wn = p.omega_n_rad_s;
  EXPECT_DOUBLE_EQ(c.a1, 2.0 * 0.65 * wn);
  EXPECT_DOUBLE_EQ(c.b1, c.a1);
  EXPECT_DOUBLE_EQ(c.a0, wn * wn);
  EXPECT_DOUBLE_EQ(c.b0, c.a0);
  EXPECT_DOUBLE_EQ(c.c1, (c.a1 - 5.0) * 100.0);
  EXPECT_DOUBLE_EQ(c.c0, c.a0 * 100.0);
  EXPECT_DOUBLE_EQ(c.ks, 100.0);
  static_assert(sea_coefficients({1.0, 0.5, 2.0, 3.0}).c1 == -4.0, "usable at compile time");
}

TEST(SeaParams, ValidateAcceptsTheAllowedRange) {
  EXPECT_NO_THROW((SeaParams{hz_to_rad_s(35.0), 0.65, 100.0, 5.0}.validate()));
  EXPECT_NO_THROW((SeaParams{1e-9, 1e-9, 0.0, 0.0}.validate()));  // Ks = 0 and ρ = 0 are allowed
}

TEST(SeaParams, ValidateRejectsBadValuesNamingTheKey) {
  struct Case {
    SeaParams params;
    const char* key;
  };
  const SeaParams good{hz_to_rad_s(35.0), 0.65, 100.0, 5.0};
  std::vector<Case> cases;
  for (double bad : {0.0, -1.0, kNan, kInf}) {
    cases.push_back({{bad, good.xi, good.ks_nm_per_rad, good.rho_per_s}, "sea.omega_n_rad_s"});
    cases.push_back({{good.omega_n_rad_s, bad, good.ks_nm_per_rad, good.rho_per_s}, "sea.xi"});
  }
  for (double bad : {-1e-12, -100.0, kNan, -kInf, kInf}) {
    cases.push_back({{good.omega_n_rad_s, good.xi, bad, good.rho_per_s}, "sea.ks_nm_per_rad"});
    cases.push_back({{good.omega_n_rad_s, good.xi, good.ks_nm_per_rad, bad}, "sea.rho_per_s"});
  }
  for (const Case& test_case : cases) {
    try {
      test_case.params.validate();
      ADD_FAILURE() << "accepted a bad " << test_case.key;
    } catch (const InputError& error) {
      EXPECT_EQ(error.key(), test_case.key);
      EXPECT_NE(std::string(error.what()).find(test_case.key), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find("expected"), std::string::npos) << error.what();
    }
  }
  // the context names where the parameters came from
  try {
    SeaParams{good.omega_n_rad_s, -0.5, 0.0, 0.0}.validate("knee_sea");
    ADD_FAILURE() << "accepted xi < 0";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "knee_sea.xi");
    EXPECT_EQ(std::string(error.what()), "knee_sea.xi: -0.5 is not allowed; expected a finite number > 0");
  }
}

}  // namespace
}  // namespace seareq::actuator
