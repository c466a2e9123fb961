#include "seareq/actuator/physical.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "check.hpp"

namespace seareq::actuator {

namespace {
// Three significant digits: enough for a warning, unlike format_number's round-trip digits.
std::string three_digits(double value) {
  std::array<char, 32> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.3g", value);
  return buffer.data();
}
}  // namespace

using detail::Bound;
using detail::check_bound;

void PhysicalSea::validate(std::string_view context) const {
  check_bound(context, "jm_kg_m2", jm_kg_m2, Bound::positive);
  check_bound(context, "bm_nms_per_rad", bm_nms_per_rad, Bound::non_negative);
  check_bound(context, "ks_nm_per_rad", ks_nm_per_rad, Bound::positive);
  check_bound(context, "kp", kp, Bound::positive);
  check_bound(context, "kd", kd, Bound::positive);
  check_bound(context, "ka", ka, Bound::positive);
}

SeaParams to_parametric(const PhysicalSea& physical) {
  physical.validate();
  const double jm = physical.jm_kg_m2;
  const double ks = physical.ks_nm_per_rad;
  const double omega_n = std::sqrt(ks * physical.kp * physical.ka / jm);       // Eq. 6
  const double xi = ks * physical.kd * physical.ka / (2.0 * omega_n * jm);    // Eq. 8
  return {omega_n, xi, ks, physical.bm_nms_per_rad / jm};                    // Eq. 9
}

PhysicalSea to_physical(const SeaParams& params, double jm_kg_m2, double ka) {
  params.validate();
  // Ks = 0 passes SeaParams::validate (a decoupled load) but has no physical gains.
  check_bound("sea", "ks_nm_per_rad", params.ks_nm_per_rad, Bound::positive);
  check_bound("to_physical", "jm_kg_m2", jm_kg_m2, Bound::positive);
  check_bound("to_physical", "ka", ka, Bound::positive);
  const double omega_n = params.omega_n_rad_s;
  const double gain_scale = jm_kg_m2 / (params.ks_nm_per_rad * ka);
  return {jm_kg_m2,
          params.rho_per_s * jm_kg_m2,
          params.ks_nm_per_rad,
          omega_n * omega_n * gain_scale,
          2.0 * params.xi * omega_n * gain_scale,
          ka};
}

std::vector<std::string> approximation_warnings(const PhysicalSea& physical, double min_ratio) {
  std::vector<std::string> warnings;
  const double loop_gain = physical.kp * physical.ka;
  if (!(loop_gain >= min_ratio)) {
    // Exact ωn² = Ks (Kp Ka + 1)/Jm: Eq. 6 underestimates ωn by the factor sqrt(1 + 1/(Kp Ka)).
    const double error = std::sqrt(1.0 + 1.0 / loop_gain) - 1.0;
    warnings.push_back("Kp*Ka = " + three_digits(loop_gain) + " is not >> 1 (ratio below " +
                       format_number(min_ratio) + "): Eq. 6 underestimates omega_n by " +
                       three_digits(100.0 * error) + "%");
  }
  const double derivative_damping = physical.ks_nm_per_rad * physical.kd * physical.ka;
  if (!(derivative_damping >= min_ratio * physical.bm_nms_per_rad)) {
    // Exact damping term (bm + Ks Kd Ka)/Jm: Eq. 8 drops bm, i.e. ρ, from 2ξωn.
    const double error = physical.bm_nms_per_rad / derivative_damping;
    warnings.push_back("bm = " + three_digits(physical.bm_nms_per_rad) + " is not << Ks*Kd*Ka = " +
                       three_digits(derivative_damping) + " (ratio below " + format_number(min_ratio) +
                       "): Eq. 8 underestimates the damping 2*xi*omega_n by " + three_digits(100.0 * error) +
                       "%");
  }
  return warnings;
}

}  // namespace seareq::actuator
