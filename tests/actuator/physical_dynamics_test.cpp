// The physical SEA realised with motor states (physical_dynamics.hpp) against the closed form of paper Eq. 4,
// its approach to Eq. 10 under the approximations, and the limits (limits.hpp).

#include "seareq/actuator/physical_dynamics.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <numbers>

#include <Eigen/Dense>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"
#include "seareq/ode/dense.hpp"

namespace seareq::actuator {
namespace {

using cd = std::complex<double>;

// Eq. 4 exactly, at s; `derivative` is what multiplies Kd (s unfiltered, s ωf/(s + ωf) filtered).
std::array<cd, 2> eq4(const PhysicalSea& m, cd s, cd derivative) {
  const cd motor = m.jm_kg_m2 * s * s + m.bm_nms_per_rad * s;
  const cd loop = m.ka * (m.kp + m.kd * derivative);
  const cd den = motor / m.ks_nm_per_rad + 1.0 + loop;
  return {loop / den, -motor / den};
}
std::array<cd, 2> eq4(const PhysicalSea& m, double omega) { return eq4(m, cd(0.0, omega), cd(0.0, omega)); }

// A, B (inputs τd, θl), C, D of the realisation, read off the derivative (it is linear without limits).
struct StateSpace {
  Eigen::Matrix3d a;
  Eigen::Matrix<double, 3, 2> b;
  Eigen::RowVector3d c;
  Eigen::RowVector2d d;
};
StateSpace state_space(const PhysicalCoefficients& k) {
  auto deriv = [&](const Eigen::Vector3d& x, double tau_d, double theta_l) {
    const PhysicalState dx = physical_derivative(k, {x[0], x[1], x[2]}, tau_d, theta_l);
    return Eigen::Vector3d(dx.theta_m, dx.v, dx.z);
  };
  StateSpace ss;
  for (int i = 0; i < 3; ++i) ss.a.col(i) = deriv(Eigen::Vector3d::Unit(i), 0.0, 0.0);
  ss.b.col(0) = deriv(Eigen::Vector3d::Zero(), 1.0, 0.0);
  ss.b.col(1) = deriv(Eigen::Vector3d::Zero(), 0.0, 1.0);
  ss.c = Eigen::RowVector3d(k.ks, 0.0, 0.0);
  ss.d = Eigen::RowVector2d(0.0, -k.ks);
  return ss;
}
std::array<cd, 2> realised(const StateSpace& ss, double omega) {
  const Eigen::Matrix3cd resolvent = (cd(0.0, omega) * Eigen::Matrix3cd::Identity() - ss.a.cast<cd>()).inverse();
  const Eigen::RowVector2cd h = ss.c.cast<cd>() * resolvent * ss.b.cast<cd>() + ss.d.cast<cd>();
  return {h[0], h[1]};
}

// A design with Kp Ka = 40 and Ks Kd Ka / bm = 30, far enough from the approximations that Eq. 4 and Eq. 10
// differ visibly: Jm = 0.02, bm = 0.05, Ks = 100, Kp = 20, Kd = 0.0075, Ka = 2.
PhysicalActuator design(double filter_hz = kNoFilter) {
  return {PhysicalSea{0.02, 0.05, 100.0, 20.0, 0.0075, 2.0}, filter_hz, {}};
}

TEST(PhysicalDynamics, UnfilteredFrequencyResponseIsEquationFour) {
  const PhysicalActuator a = design();
  a.validate("test");
  const StateSpace ss = state_space(physical_coefficients(a));
  const double omega_n = to_parametric(a.sea).omega_n_rad_s;
  for (double f : {0.0, 0.05, 0.3, 1.0, 1.7, 5.0, 40.0}) {
    const double omega = f * omega_n;
    // ω = 0: the unused z state is a pole at 0 that no input reaches; use a tiny ω instead.
    const auto got = realised(ss, std::max(omega, 1e-9));
    const auto want = eq4(a.sea, omega);
    EXPECT_NEAR(std::abs(got[0] - want[0]), 0.0, 1e-12 * std::abs(want[0]) + 1e-12) << "f = " << f;
    EXPECT_NEAR(std::abs(got[1] - want[1]), 0.0, 1e-10 * a.sea.ks_nm_per_rad) << "f = " << f;
  }
}

TEST(PhysicalDynamics, FilteredFrequencyResponseIsEquationFourWithAFilteredDerivative) {
  const PhysicalActuator a = design(500.0);
  const StateSpace ss = state_space(physical_coefficients(a));
  const double omega_f = 2.0 * std::numbers::pi * 500.0;
  for (double omega : {1.0, 30.0, 100.0, 300.0, 3000.0}) {
    const cd s(0.0, omega);
    const auto want = eq4(a.sea, s, s * omega_f / (s + omega_f));
    const auto got = realised(ss, omega);
    EXPECT_NEAR(std::abs(got[0] - want[0]), 0.0, 1e-12) << omega;
    EXPECT_NEAR(std::abs(got[1] - want[1]), 0.0, 1e-10 * a.sea.ks_nm_per_rad) << omega;
  }
}

TEST(PhysicalDynamics, FilteredConvergesToEquationFourAtFirstOrderInOneOverTheCorner) {
  // The filter's error is s/ωf relative to the derivative term: ×10 on ωf divides the error by ~10.
  double previous = 0.0;
  for (double filter_hz : {1e3, 1e4, 1e5}) {
    const StateSpace ss = state_space(physical_coefficients(design(filter_hz)));
    double error = 0.0;
    for (double omega : {10.0, 100.0, 300.0}) error = std::max(error, std::abs(realised(ss, omega)[0] - eq4(design().sea, omega)[0]));
    if (previous > 0.0) { EXPECT_NEAR(previous / error, 10.0, 0.5) << filter_hz; }
    previous = error;
  }
}

// The step response of Td → Ts of Eq. 4 from rest, in closed form: H(0) + Σ N(p)/(a p (p − q)) e^{pt}
// over the two poles p (q the other one) of a s² + b s + c.
double eq4_torque_step(const PhysicalSea& m, double t) {
  const double a = m.jm_kg_m2 / m.ks_nm_per_rad, b = (m.bm_nms_per_rad + m.ks_nm_per_rad * m.kd * m.ka) / m.ks_nm_per_rad;
  const double c = m.kp * m.ka + 1.0;
  const cd root = std::sqrt(cd(b * b - 4.0 * a * c));
  const cd p1 = (-b + root) / (2.0 * a), p2 = (-b - root) / (2.0 * a);
  auto num = [&](cd s) { return m.ka * m.kd * s + m.ka * m.kp; };
  const cd y = m.ka * m.kp / c + num(p1) / (a * p1 * (p1 - p2)) * std::exp(p1 * t) +
               num(p2) / (a * p2 * (p2 - p1)) * std::exp(p2 * t);
  return y.real();
}
// The response of Ts to a unit step of θl from rest: −(Jm s + bm)/(a s² + b s + c) in the time domain.
double eq4_load_step(const PhysicalSea& m, double t) {
  const double a = m.jm_kg_m2 / m.ks_nm_per_rad, b = (m.bm_nms_per_rad + m.ks_nm_per_rad * m.kd * m.ka) / m.ks_nm_per_rad;
  const double c = m.kp * m.ka + 1.0;
  const cd root = std::sqrt(cd(b * b - 4.0 * a * c));
  const cd p1 = (-b + root) / (2.0 * a), p2 = (-b - root) / (2.0 * a);
  auto num = [&](cd s) { return -(m.jm_kg_m2 * s + m.bm_nms_per_rad); };
  return (num(p1) / (a * (p1 - p2)) * std::exp(p1 * t) + num(p2) / (a * (p2 - p1)) * std::exp(p2 * t)).real();
}

// Integrates the realisation from the unloaded state at θl = 0 for constant inputs, sampling τs.
template <class Expect>
void integrate_steps(const PhysicalCoefficients& k, double tau_d, double theta_l, Expect&& expect) {
  using State = std::array<double, 3>;
  const PhysicalState x0 = physical_initial_state(k, SeaInitial::unloaded, 0.0, 0.0);
  auto system = [&](const State& x, State& dx, double) {
    const PhysicalState d = physical_derivative(k, {x[0], x[1], x[2]}, tau_d, theta_l);
    dx = {d.theta_m, d.v, d.z};
  };
  ode::DenseRun<3> run(ode::Tolerances{.abs = 1e-13, .rel = 1e-13, .initial_step_s = 1e-6, .max_step_s = 1e-3});
  run.start({x0.theta_m, x0.v, x0.z}, 0.0);
  for (double t : {0.002, 0.01, 0.03, 0.08, 0.2}) {
    while (run.current_time() < t) ASSERT_EQ(run.step(system), ode::StepStatus::ok);
    const State x = run.state_at(t);
    expect(t, physical_spring_torque(k, {x[0], x[1], x[2]}, theta_l));
  }
}

TEST(PhysicalDynamics, UnfilteredStepResponsesAreEquationFoursInClosedForm) {
  const PhysicalActuator a = design();
  const PhysicalCoefficients k = physical_coefficients(a);
  integrate_steps(k, 1.0, 0.0, [&](double t, double tau_s) {
    EXPECT_NEAR(tau_s, eq4_torque_step(a.sea, t), 1e-10) << "torque step, t = " << t;
  });
  integrate_steps(k, 0.0, 1.0, [&](double t, double tau_s) {
    EXPECT_NEAR(tau_s, eq4_load_step(a.sea, t), 1e-9 * a.sea.ks_nm_per_rad) << "load step, t = " << t;
  });
  // The steady value is the P loop's: Ka Kp / (1 + Ka Kp) = 40/41, not Eq. 10's 1.
  EXPECT_NEAR(eq4_torque_step(a.sea, 10.0), 40.0 / 41.0, 1e-12);
}

// Eq. 4 − Eq. 10 over a frequency grid, torque path, from the closed forms.
double distance_to_eq10(const PhysicalSea& m) {
  const SeaParams p = to_parametric(m);
  double error = 0.0;
  for (double f : {0.3, 1.0, 2.0, 10.0}) {
    const double omega = f * p.omega_n_rad_s;
    error = std::max(error, std::abs(eq4(m, omega)[0] - sea_torque_response(p, omega)));
  }
  return error;
}

TEST(PhysicalDynamics, RealisationApproachesEquationTenAsTheApproximationsPredict) {
  // Hold Eq. 10's (ωn, ξ, Ks) and shrink both small terms, 1/(Kp Ka) and bm/(Ks Kd Ka), by 10 each time:
  // the distance to Eq. 10 falls by ~10 (first order), from the realisation itself (not the formula).
  const SeaParams target{hz_to_rad_s(35.0), 0.65, 100.0, 0.0};
  double previous = 0.0;
  for (double scale : {10.0, 100.0, 1000.0, 10000.0}) {
    const double jm = 0.002 * scale;                         // Kp Ka = ωn² Jm/Ks = 0.97·scale
    SeaParams p = target;
    p.rho_per_s = 20.0 / scale;                              // bm/(Ks Kd Ka) = ρ/(2ξωn) = 0.07/scale
    const PhysicalSea m = to_physical(p, jm, 1.0);
    const StateSpace ss = state_space(physical_coefficients({m, kNoFilter, {}}));
    double error = 0.0;
    for (double f : {0.3, 1.0, 2.0, 10.0}) {
      const double omega = f * p.omega_n_rad_s;
      error = std::max(error, std::abs(realised(ss, omega)[0] - sea_torque_response(p, omega)));
    }
    EXPECT_NEAR(error, distance_to_eq10(m), 1e-9);
    if (previous > 0.0) { EXPECT_NEAR(previous / error, 10.0, 1.5) << "scale " << scale; }
    previous = error;
    if (scale == 10000.0) { EXPECT_LT(error, 2e-4); }
  }
}

TEST(PhysicalDynamics, InitialStatesAreEquilibria) {
  for (double filter_hz : {kNoFilter, 800.0}) {
    for (double peak : {0.0, 3.0}) {
      PhysicalActuator a = design(filter_hz);
      if (!std::isinf(filter_hz)) a.limits.peak_torque_nm = peak;
      const PhysicalCoefficients k = physical_coefficients(a);
      for (SeaInitial initial : {SeaInitial::steady, SeaInitial::unloaded}) {
        const double tau_d = 5.0, theta_l = 0.2;
        const PhysicalState x = physical_initial_state(k, initial, tau_d, theta_l);
        const double held_tau_d = initial == SeaInitial::steady ? tau_d : 0.0;
        const PhysicalState dx = physical_derivative(k, x, held_tau_d, theta_l);
        EXPECT_NEAR(dx.theta_m, 0.0, 1e-12);
        EXPECT_NEAR(dx.v, 0.0, 1e-10);
        EXPECT_NEAR(dx.z, 0.0, 1e-9);
        EXPECT_NEAR(physical_motor_speed(k, x, held_tau_d, theta_l), 0.0, 1e-12);
        const double tau_s = physical_spring_torque(k, x, theta_l);
        if (initial == SeaInitial::unloaded) { EXPECT_NEAR(tau_s, 0.0, 1e-12); }
        else if (a.limits.limits_torque()) { EXPECT_DOUBLE_EQ(tau_s, 3.0); }
        else { EXPECT_NEAR(tau_s, 5.0 * 40.0 / 41.0, 1e-12); }
      }
    }
  }
}

TEST(PhysicalDynamics, ReflectsTheRotorThroughTheGearSquared) {
  const PhysicalSea m = reflect_rotor(2e-5, 50.0, 1e-5, 300.0, 10.0, 0.01, 1.0, "knee");
  EXPECT_DOUBLE_EQ(m.jm_kg_m2, 2e-5 * 2500.0);
  EXPECT_DOUBLE_EQ(m.bm_nms_per_rad, 1e-5 * 2500.0);
  EXPECT_THROW(reflect_rotor(2e-5, 0.0, 1e-5, 300.0, 10.0, 0.01, 1.0, "knee"), InputError);
  try {
    reflect_rotor(-1.0, 50.0, 1e-5, 300.0, 10.0, 0.01, 1.0, "knee");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "knee.rotor_inertia_kg_m2");
  }
}

TEST(PhysicalDynamics, TorqueLimitNeedsAFilter) {
  PhysicalActuator a = design();
  a.limits.peak_torque_nm = 10.0;
  try {
    a.validate("knee");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "knee.derivative_filter_hz");
  }
  a.derivative_filter_hz = 1000.0;
  EXPECT_NO_THROW(a.validate("knee"));
  a.derivative_filter_hz = 0.0;
  EXPECT_THROW(a.validate("knee"), InputError);
}

TEST(ActuatorLimits, TorqueSpeedLineThenPeak) {
  const ActuatorLimits l{10.0, 20.0, 0.0};  // 10 N·m at rest, 0 at 20 rad/s
  EXPECT_EQ(limit_torque(l, 4.0, 5.0).active, LimitActive::none);
  EXPECT_EQ(limit_torque(l, 4.0, 5.0).tau_nm, 4.0);
  EXPECT_EQ(limit_torque(l, 12.0, 0.0).tau_nm, 10.0);  // at rest: the peak
  EXPECT_EQ(limit_torque(l, 12.0, 0.0).active, LimitActive::peak_torque);
  EXPECT_DOUBLE_EQ(limit_torque(l, 12.0, 5.0).tau_nm, 7.5);  // driving: the line
  EXPECT_EQ(limit_torque(l, 12.0, 5.0).active, LimitActive::torque_speed);
  EXPECT_DOUBLE_EQ(limit_torque(l, -12.0, -5.0).tau_nm, -7.5);  // symmetric
  EXPECT_DOUBLE_EQ(limit_torque(l, -12.0, 5.0).tau_nm, -10.0);  // braking: the peak
  EXPECT_DOUBLE_EQ(limit_torque(l, 1.0, 25.0).tau_nm, -2.5);  // above no-load speed: it brakes
  EXPECT_DOUBLE_EQ(limit_torque(l, 1.0, 50.0).tau_nm, -10.0);  // and the current limit caps the braking
  EXPECT_EQ(limit_torque({}, 1e9, 1e9).tau_nm, 1e9);  // no limits
}

TEST(ActuatorLimits, ParametricCommandMeetsTheLineAtTheSpeedItCauses) {
  const SeaParams p{hz_to_rad_s(35.0), 0.65, 100.0, 5.0};
  const SeaCoefficients c = sea_coefficients(p);
  const ActuatorLimits l{8.0, 12.0, 0.0};
  const SeaState x{30.0, -400.0};
  const double theta_l = 0.1;
  for (double tau_d : {-20.0, -1.0, 0.0, 3.0, 20.0}) {
    const LimitedTorque t = sea_limited_command(c, l, x, tau_d, theta_l);
    const double speed = sea_derivative(c, x, t.tau_nm, theta_l).x1 / p.ks_nm_per_rad;  // θ̇m = ẋ1/Ks
    // The result is what limit_torque gives at the speed the result itself causes.
    const LimitedTorque at_speed = limit_torque(l, tau_d, speed);
    EXPECT_NEAR(t.tau_nm, at_speed.tau_nm, 1e-12) << tau_d;
    EXPECT_EQ(t.active, at_speed.active) << tau_d;
  }
  EXPECT_EQ(sea_limited_command(c, {}, x, 1e6, theta_l).tau_nm, 1e6);
  ParametricActuator decoupled{{p.omega_n_rad_s, p.xi, 0.0, p.rho_per_s}, l};
  EXPECT_THROW(decoupled.validate("ankle"), InputError);
}

}  // namespace
}  // namespace seareq::actuator
