#include "seareq/actuator/physical_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "check.hpp"
#include "seareq/core/error.hpp"

namespace seareq::actuator {

using detail::Bound;
using detail::check_bound;

void PhysicalActuator::validate(std::string_view context) const {
  sea.validate(context);
  limits.validate(context);
  if (!(derivative_filter_hz > 0.0)) {  // NaN fails too; +inf is allowed
    throw InputError(std::string(context) + ".derivative_filter_hz", format_number(derivative_filter_hz),
                     "a corner frequency > 0 Hz, or inf for an unfiltered derivative");
  }
  const auto non_negative = [&](const char* key, double value, const char* allowed) {
    if (!(std::isfinite(value) && value >= 0.0))
      throw InputError(std::string(context) + "." + key, format_number(value), allowed);
  };
  non_negative("torque_loop_rate_hz", torque_loop_rate_hz, "a rate >= 0 Hz (0: continuous)");
  non_negative("deflection_counts_per_rev", deflection_counts_per_rev, "a count >= 0 (0: infinite resolution)");
  non_negative("torque_noise_nm", torque_noise_nm, "a standard deviation >= 0 N*m");
  if (!sampled() && (deflection_counts_per_rev > 0.0 || torque_noise_nm > 0.0)) {
    throw InputError(std::string(context) + ".torque_loop_rate_hz", format_number(torque_loop_rate_hz),
                     "a rate > 0 when deflection_counts_per_rev or torque_noise_nm is given (the sensor is read at "
                     "the torque loop's sample instants)");
  }
  if (limits.limits_torque() && std::isinf(derivative_filter_hz) && !sampled()) {
    throw InputError(std::string(context) + ".derivative_filter_hz", "inf (absent: no filter)",
                     "a finite corner frequency when peak_torque_nm is given to a continuous loop (the unfiltered "
                     "loop's motor torque contains the derivative of the commanded torque, so it cannot be limited)");
  }
}

PhysicalSea reflect_rotor(double rotor_inertia_kg_m2, double gear_ratio, double rotor_damping_nms_per_rad,
                          double ks_nm_per_rad, double kp, double kd, double ka, std::string_view context) {
  check_bound(context, "rotor_inertia_kg_m2", rotor_inertia_kg_m2, Bound::positive);
  check_bound(context, "gear_ratio", gear_ratio, Bound::positive);
  check_bound(context, "rotor_damping_nms_per_rad", rotor_damping_nms_per_rad, Bound::non_negative);
  const double n2 = gear_ratio * gear_ratio;
  PhysicalSea sea{n2 * rotor_inertia_kg_m2, n2 * rotor_damping_nms_per_rad, ks_nm_per_rad, kp, kd, ka};
  sea.validate(context);
  return sea;
}

PhysicalCoefficients physical_coefficients(const PhysicalActuator& a) {
  const PhysicalSea& s = a.sea;
  const double omega_f = std::isinf(a.derivative_filter_hz) ? 0.0 : 2.0 * std::numbers::pi * a.derivative_filter_hz;
  return {1.0 / s.jm_kg_m2, s.jm_kg_m2, s.bm_nms_per_rad, s.ks_nm_per_rad, s.ka * s.kp, s.ka * s.kd, omega_f,
          a.limits, a.torque_loop_rate_hz, a.deflection_counts_per_rev, a.torque_noise_nm};
}

PhysicalState physical_initial_state(const PhysicalCoefficients& c, SeaInitial initial, double tau_d0_nm,
                                     double theta_l0_rad) {
  const double tau_d = initial == SeaInitial::steady ? tau_d0_nm : 0.0;
  double tau_s = c.kakp / (1.0 + c.kakp) * tau_d;
  if (c.limits.limits_torque()) tau_s = std::clamp(tau_s, -c.limits.peak_torque_nm, c.limits.peak_torque_nm);
  const double e = tau_d - tau_s;
  const double theta_m = theta_l0_rad + tau_s / c.ks;
  if (c.loop_rate_hz > 0.0) return {theta_m, 0.0, 0.0};  // the loop's memory is in the sampled loop (sim/)
  if (c.omega_f > 0.0) return {theta_m, 0.0, e};
  return {theta_m, -c.kakd * e, 0.0};  // q = Jm·0 − Ka Kd e
}

Equivalent equivalent_parametric(const PhysicalActuator& a) {
  Equivalent out{to_parametric(a.sea), approximation_warnings(a.sea)};
  const double filter_rad_s = 2.0 * std::numbers::pi * a.derivative_filter_hz;
  if (filter_rad_s < kDefaultApproximationRatio * out.params.omega_n_rad_s) {
    out.warnings.push_back("derivative_filter_hz = " + format_number(a.derivative_filter_hz) +
                           " is below 10*omega_n (" + format_number(out.params.omega_n_rad_s / (2.0 * std::numbers::pi)) +
                           " Hz): the filter changes the torque loop, which Eq. 10 does not model");
  }
  if (a.sampled() && a.torque_loop_rate_hz < kDefaultApproximationRatio * out.params.omega_n_rad_s / (2.0 * std::numbers::pi)) {
    out.warnings.push_back("torque_loop_rate_hz = " + format_number(a.torque_loop_rate_hz) +
                           " is below 10*omega_n (" + format_number(out.params.omega_n_rad_s / (2.0 * std::numbers::pi)) +
                           " Hz): the sampling changes the torque loop, which Eq. 10 does not model");
  }
  return out;
}

}  // namespace seareq::actuator
