#include "seareq/actuator/limits.hpp"

#include "check.hpp"
#include "seareq/core/error.hpp"

namespace seareq::actuator {

using detail::Bound;
using detail::check_bound;

void ActuatorLimits::validate(std::string_view context) const {
  check_bound(context, "peak_torque_nm", peak_torque_nm, Bound::non_negative);
  check_bound(context, "no_load_speed_rad_s", no_load_speed_rad_s, Bound::non_negative);
  check_bound(context, "max_deflection_rad", max_deflection_rad, Bound::non_negative);
  if (no_load_speed_rad_s > 0.0 && !(peak_torque_nm > 0.0)) {
    throw InputError(std::string(context) + ".no_load_speed_rad_s", format_number(no_load_speed_rad_s),
                     "0 unless peak_torque_nm > 0 is given too (the torque-speed line starts at the peak)");
  }
}

void ParametricActuator::validate(std::string_view context) const {
  sea.validate(context);
  limits.validate(context);
  if (limits.no_load_speed_rad_s > 0.0 && !(sea.ks_nm_per_rad > 0.0)) {
    throw InputError(std::string(context) + ".no_load_speed_rad_s", format_number(limits.no_load_speed_rad_s),
                     "0 when ks_nm_per_rad = 0 (a decoupled load has no motor speed)");
  }
}

}  // namespace seareq::actuator
