#include "seareq/actuator/sea.hpp"

#include <cmath>
#include <numbers>

#include "check.hpp"

namespace seareq::actuator {

using detail::Bound;
using detail::check_bound;

void SeaParams::validate(std::string_view context) const {
  check_bound(context, "omega_n_rad_s", omega_n_rad_s, Bound::positive);
  check_bound(context, "xi", xi, Bound::positive);
  check_bound(context, "ks_nm_per_rad", ks_nm_per_rad, Bound::non_negative);
  check_bound(context, "rho_per_s", rho_per_s, Bound::non_negative);
}

namespace {
// The common denominator s² + 2ξωn s + ωn² at s = jω.
std::complex<double> denominator(const SeaParams& p, std::complex<double> s) {
  return s * s + 2.0 * p.xi * p.omega_n_rad_s * s + p.omega_n_rad_s * p.omega_n_rad_s;
}
}  // namespace

std::complex<double> sea_torque_response(const SeaParams& p, double omega_rad_s) {
  const std::complex<double> s(0.0, omega_rad_s);
  return (2.0 * p.xi * p.omega_n_rad_s * s + p.omega_n_rad_s * p.omega_n_rad_s) / denominator(p, s);
}

std::complex<double> sea_load_response(const SeaParams& p, double omega_rad_s) {
  const std::complex<double> s(0.0, omega_rad_s);
  return -p.ks_nm_per_rad * (s * s + p.rho_per_s * s) / denominator(p, s);
}

double torque_bandwidth_ratio(double xi) {
  const double half_b = 1.0 + 2.0 * xi * xi;
  return std::sqrt(half_b + std::hypot(half_b, 1.0));
}

double torque_bandwidth_hz(const SeaParams& p) {
  return torque_bandwidth_ratio(p.xi) * p.omega_n_rad_s / (2.0 * std::numbers::pi);
}

}  // namespace seareq::actuator
