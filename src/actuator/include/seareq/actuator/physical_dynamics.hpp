#pragma once
// The physical SEA of paper Eq. 4 (physical.hpp) as it is built, realised with motor states so that its limits
// act on the motor (limits.hpp) — docs/method.md §5. Everything is on the joint side of the gearbox: a rotor of
// inertia Jr and viscous damping br behind a gear ratio N reflects to Jm = N² Jr and bm = N² br, its angle and
// speed to θm = θr/N, θ̇m; the motor torque τm is the gearbox output.
//
//     spring:        τs = Ks (θm − θl)                         (θl: the joint's relative angle, rad)
//     torque loop:   τm = Ka [Kp e + Kd ė],  e = τd − τs        (PD on the torque error; Ka amplifier gain)
//     motor:         Jm θ̈m = τm − bm θ̇m − τs
//
// Eliminating θm gives Eq. 4 exactly, the "+1" of its denominator being the spring's reaction on the motor.
//
// Two realisations, chosen by the derivative filter:
// - Unfiltered (derivative_filter_hz = ∞, Eq. 4 exactly): the derivative of τd is not available, so the state is
//   (θm, q) with q = Jm θ̇m − Ka Kd e. Then θ̇m = (q + Ka Kd e)/Jm and q̇ = Ka Kp e − bm θ̇m − τs: no derivative of
//   τd or τs appears. The motor torque itself contains ė, so it cannot be limited: limits need a filter.
// - Filtered (finite derivative_filter_hz = f): the derivative acts through a first-order filter of corner
//   ωf = 2π f, Kd s/(1 + s/ωf), as real torque loops do; state (θm, θ̇m, z) with ż = ωf (e − z) and
//   τm = Ka [Kp e + Kd ωf (e − z)]. τm is then algebraic, so the limits clamp it at the motor speed θ̇m.
//   As f → ∞ the filtered model converges to Eq. 4 (error O(1/ωf)); the fast mode −ωf sets the step size.
// - Sampled (torque_loop_rate_hz = r > 0), either filter: the torque loop runs at the instants t_i = i/r. At each
//   it measures the spring torque through a deflection sensor, τ̂s = Ks·q(θm − θl) + σ n_i (q: rounding to the
//   sensor's counts, n_i a counter-based Gaussian, sensors.hpp), computes e_i = τd(t_i) − τ̂s, the derivative as
//   a backward difference through the first-order filter's exact discretisation on a held input,
//   d_i = d_{i−1} + g ((e_i − e_{i−1})/T − d_{i−1}), g = 1 − e^(−ωf T) (g = 1 unfiltered), and holds
//   u_i = Ka [Kp e_i + Kd d_i] until t_{i+1} (zero-order hold; e_{−1} = e_0, d_{−1} = 0: the loop at rest at
//   touchdown). The motor state is (θm, θ̇m, unused 0) and the limits clamp the held command at the motor speed
//   continuously (the amplifier's voltage falls with the speed within a period too), so limits need no filter
//   here. The integration restarts at every t_i (sim/actuated_trial.hpp). As r → ∞ it converges to the continuous
//   loop of the same filter at first order in 1/r.
//
// Hot path: constexpr header functions on plain structs, no allocation, no checks; validate once.

#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "seareq/actuator/limits.hpp"
#include "seareq/actuator/physical.hpp"
#include "seareq/actuator/sea.hpp"

namespace seareq::actuator {

inline constexpr double kNoFilter = std::numeric_limits<double>::infinity();

// A physical SEA with its torque loop's derivative filter and its limits.
struct PhysicalActuator {
  PhysicalSea sea{};                          // Jm, bm reflected to the joint; Ks, Kp, Kd, Ka
  double derivative_filter_hz = kNoFilter;    // corner of the derivative's first-order filter (Hz), > 0; ∞ = none
  ActuatorLimits limits{};
  // The torque loop's sampling and its spring-deflection sensor (a sampled loop only).
  double torque_loop_rate_hz = 0.0;        // r (Hz), ≥ 0; 0 = continuous
  double deflection_counts_per_rev = 0.0;  // deflection sensor's resolution (counts per turn); 0 = infinite
  double torque_noise_nm = 0.0;            // σ of the Gaussian noise on the measured spring torque (N·m); 0 = none

  bool sampled() const { return torque_loop_rate_hz > 0.0; }
  // Throws seareq::InputError naming "<context>.<field>": invalid parameters (PhysicalSea::validate,
  // ActuatorLimits::validate), a filter that is not > 0, a torque limit on a continuous loop without a finite
  // filter, a negative or non-finite rate or sensor value, or sensors on a continuous loop.
  void validate(std::string_view context) const;
};

// Jm = N² Jr, bm = N² br: a rotor's inertia (kg·m²) and damping (N·m·s/rad) behind gear ratio N (rotor turns
// per joint turn, ≥ 1 not required but > 0), reflected to the joint. Throws InputError naming "<context>.<key>"
// (rotor_inertia_kg_m2, gear_ratio, rotor_damping_nms_per_rad) for a value out of range.
PhysicalSea reflect_rotor(double rotor_inertia_kg_m2, double gear_ratio, double rotor_damping_nms_per_rad,
                          double ks_nm_per_rad, double kp, double kd, double ka, std::string_view context);

struct PhysicalCoefficients {
  double inv_jm;  // 1/Jm (1/(kg·m²))
  double jm;      // Jm (kg·m²)
  double bm;      // bm (N·m·s/rad)
  double ks;      // Ks (N·m/rad)
  double kakp;    // Ka Kp (1)
  double kakd;    // Ka Kd (s)
  double omega_f;  // ωf (rad/s); 0 for the unfiltered realisation
  ActuatorLimits limits;
  double loop_rate_hz = 0.0;  // a sampled loop's rate (Hz); 0 = continuous (then the two below are 0)
  double deflection_counts_per_rev = 0.0;
  double torque_noise_nm = 0.0;
};

// No checks: pass a validated actuator.
PhysicalCoefficients physical_coefficients(const PhysicalActuator& a);

// Unfiltered: (θm [rad], q [N·m·s], unused 0). Filtered: (θm [rad], θ̇m [rad/s], z [N·m]).
struct PhysicalState {
  double theta_m;
  double v;
  double z;
};
inline constexpr int kPhysicalStateSize = 3;

constexpr double physical_spring_torque(const PhysicalCoefficients& c, const PhysicalState& x, double theta_l) {
  return c.ks * (x.theta_m - theta_l);
}

// The motor speed θ̇m (rad/s, joint side) for the commanded torque τd at this instant.
constexpr double physical_motor_speed(const PhysicalCoefficients& c, const PhysicalState& x, double tau_d_nm,
                                      double theta_l_rad) {
  if (c.omega_f > 0.0 || c.loop_rate_hz > 0.0) return x.v;
  return (x.v + c.kakd * (tau_d_nm - physical_spring_torque(c, x, theta_l_rad))) * c.inv_jm;
}

// Filtered only: the torque loop's output before and after the limits (N·m).
constexpr LimitedTorque physical_motor_torque(const PhysicalCoefficients& c, const PhysicalState& x, double tau_d_nm,
                                              double theta_l_rad) {
  const double e = tau_d_nm - physical_spring_torque(c, x, theta_l_rad);
  const double command = c.kakp * e + c.kakd * c.omega_f * (e - x.z);
  return limit_torque(c.limits, command, x.v);
}

// Unfiltered only: the motor torque τm = Ka Kp e + Ka Kd ė for the rates dτd/dt and θ̇l (reports, not dynamics).
constexpr double physical_motor_torque_unfiltered(const PhysicalCoefficients& c, const PhysicalState& x,
                                                  double tau_d_nm, double theta_l_rad, double tau_d_rate_nm_s,
                                                  double theta_l_rate_rad_s) {
  const double e = tau_d_nm - physical_spring_torque(c, x, theta_l_rad);
  const double speed = physical_motor_speed(c, x, tau_d_nm, theta_l_rad);
  const double e_rate = tau_d_rate_nm_s - c.ks * (speed - theta_l_rate_rad_s);
  return c.kakp * e + c.kakd * e_rate;
}

// d/dt of the state for τd (N·m) and θl (rad) at this instant.
constexpr PhysicalState physical_derivative(const PhysicalCoefficients& c, const PhysicalState& x, double tau_d_nm,
                                            double theta_l_rad) {
  const double tau_s = physical_spring_torque(c, x, theta_l_rad);
  const double e = tau_d_nm - tau_s;
  if (c.omega_f > 0.0) {
    const double tau_m = physical_motor_torque(c, x, tau_d_nm, theta_l_rad).tau_nm;
    return {x.v, (tau_m - c.bm * x.v - tau_s) * c.inv_jm, c.omega_f * (e - x.z)};
  }
  const double speed = (x.v + c.kakd * e) * c.inv_jm;
  return {speed, c.kakp * e - c.bm * speed - tau_s, 0.0};
}

// Sampled loop: d/dt of (θm, θ̇m, 0) for the held command u (N·m), clamped by the limits at the motor speed.
constexpr PhysicalState physical_derivative_held(const PhysicalCoefficients& c, const PhysicalState& x,
                                                 double held_nm, double theta_l_rad) {
  const double tau_s = physical_spring_torque(c, x, theta_l_rad);
  const double tau_m = limit_torque(c.limits, held_nm, x.v).tau_nm;
  return {x.v, (tau_m - c.bm * x.v - tau_s) * c.inv_jm, 0.0};
}

// The equilibrium for τd and θl held constant (θ̇m = 0, filter at rest): τs = τm, i.e. τs = Ka Kp (τd − τs)
// clamped to the peak torque — τs = τd Ka Kp/(1 + Ka Kp), the P loop's steady error — or, unloaded, τd = 0.
// A sampled loop's state is (θm, 0, 0).
PhysicalState physical_initial_state(const PhysicalCoefficients& c, SeaInitial initial, double tau_d0_nm,
                                     double theta_l0_rad);

// The equivalent parametric point of Eqs. 6, 8, 9 and the approximation warnings of physical.hpp, plus one
// line if the derivative filter is slower than 10·ωn (it then changes the loop, which Eq. 10 does not model).
struct Equivalent {
  SeaParams params;
  std::vector<std::string> warnings;
};
Equivalent equivalent_parametric(const PhysicalActuator& a);

}  // namespace seareq::actuator
