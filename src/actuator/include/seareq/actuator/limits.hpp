#pragma once
// Limits of an actuator as they act in hardware (docs/method.md §5), in the order of their causes: the motor's
// voltage limits the torque it can produce at a speed (the torque–speed line), then its current limits the
// torque at any speed (the peak). Both are given on the joint side (after the gearbox), in N·m and rad/s.
//
//     τ_max(ω) = τp (1 − ω/ω0),   τ_min(ω) = −τp (1 + ω/ω0)        (the line: back-EMF eats the voltage)
//     τ = clamp(clamp(τ_cmd, τ_min(ω), τ_max(ω)), −τp, τp)          (then the current limit)
//
// so the available torque falls linearly from τp at rest to 0 at the no-load speed ω0 while the motor drives
// (torque and speed of one sign), and stays τp while it brakes. Above ω0 a driving motor cannot hold any torque
// of that sign (it brakes, as a voltage-limited motor does). The spring's travel is checked, not simulated: a
// run whose deflection passes it is reported as failing on deflection (a hard stop is an impact, which the
// method does not model).
//
// 0 (the default) means "no limit" for every field. Hot path: header functions, no checks; validate() once.

#include <algorithm>
#include <string_view>

#include "seareq/actuator/sea.hpp"

namespace seareq::actuator {

struct ActuatorLimits {
  double peak_torque_nm = 0.0;       // τp, joint side (N·m); 0 = unlimited
  double no_load_speed_rad_s = 0.0;  // ω0, joint side (rad/s); 0 = no torque–speed line. Needs τp > 0.
  double max_deflection_rad = 0.0;   // spring travel |θm − θl| (rad); 0 = unlimited

  bool limits_torque() const { return peak_torque_nm > 0.0; }
  // Throws seareq::InputError naming "<context>.<field>" for a negative or non-finite value, or a no-load speed
  // without a peak torque (the line starts at the peak).
  void validate(std::string_view context) const;
};

// Which bound acted on a torque.
enum class LimitActive { none, peak_torque, torque_speed };

struct LimitedTorque {
  double tau_nm;
  LimitActive active;
};

// The bound the line sets is the peak's itself at rest (|bound| = τp): counted as the peak.
constexpr LimitActive line_or_peak(double bound_magnitude_nm, double peak_nm) {
  return bound_magnitude_nm < peak_nm ? LimitActive::torque_speed : LimitActive::peak_torque;
}

// The torque–speed line, then the peak, applied to the commanded torque at the motor speed (joint side), in
// that order as in hardware (voltage, then current). Returns τ_cmd itself, bit for bit, when no bound acts.
constexpr LimitedTorque limit_torque(const ActuatorLimits& limits, double tau_cmd_nm, double speed_rad_s) {
  const double peak = limits.peak_torque_nm;
  if (!(peak > 0.0)) return {tau_cmd_nm, LimitActive::none};
  LimitedTorque out{tau_cmd_nm, LimitActive::none};
  if (limits.no_load_speed_rad_s > 0.0) {
    const double back_emf_nm = peak / limits.no_load_speed_rad_s * speed_rad_s;  // torque the speed costs
    const double hi = peak - back_emf_nm, lo = -peak - back_emf_nm;
    if (out.tau_nm > hi) out = {hi, line_or_peak(hi, peak)};
    else if (out.tau_nm < lo) out = {lo, line_or_peak(-lo, peak)};
  }
  if (out.tau_nm > peak) out = {peak, LimitActive::peak_torque};
  else if (out.tau_nm < -peak) out = {-peak, LimitActive::peak_torque};
  return out;
}

// The parametric SEA (sea.hpp) has no motor torque: its limits act on the command its torque loop follows,
// at its motor speed θ̇m = ẋ1/Ks (x1 = τs + Ks θl = Ks θm). ẋ1 = A + b1 τ is itself affine in the limited
// command τ, so the line τ ≤ τp (1 − (A + b1 τ)/(Ks ω0)) is solved for τ in closed form. Needs Ks > 0 when
// a no-load speed is given (ParametricActuator::validate). Returns τd itself, bit for bit, when no bound acts.
constexpr LimitedTorque sea_limited_command(const SeaCoefficients& c, const ActuatorLimits& limits, const SeaState& x,
                                            double tau_d_nm, double theta_l_rad) {
  const double peak = limits.peak_torque_nm;
  if (!(peak > 0.0)) return {tau_d_nm, LimitActive::none};
  LimitedTorque out{tau_d_nm, LimitActive::none};
  if (limits.no_load_speed_rad_s > 0.0) {
    const double slope = peak / (limits.no_load_speed_rad_s * c.ks);  // N·m lost per N·m/s of ẋ1
    const double free_rate = -c.a1 * x.x1 + x.x2 + c.c1 * theta_l_rad;  // ẋ1 without the command
    const double scale = 1.0 / (1.0 + slope * c.b1);
    const double hi = (peak - slope * free_rate) * scale, lo = (-peak - slope * free_rate) * scale;
    if (out.tau_nm > hi) out = {hi, line_or_peak(hi, peak)};
    else if (out.tau_nm < lo) out = {lo, line_or_peak(-lo, peak)};
  }
  if (out.tau_nm > peak) out = {peak, LimitActive::peak_torque};
  else if (out.tau_nm < -peak) out = {-peak, LimitActive::peak_torque};
  return out;
}

// A parametric SEA (Eq. 10) with its limits.
struct ParametricActuator {
  SeaParams sea{};
  ActuatorLimits limits{};
  // Throws seareq::InputError naming "<context>.<field>" (SeaParams::validate, ActuatorLimits::validate; a
  // no-load speed with Ks = 0, where the motor speed is undefined).
  void validate(std::string_view context) const;
};

}  // namespace seareq::actuator
