#pragma once
// Private to the actuator layer: the parameter checks behind the validate() members.

#include <cmath>
#include <string>
#include <string_view>

#include "seareq/core/error.hpp"

namespace seareq::actuator::detail {

enum class Bound { positive, non_negative };

// Throws InputError "<context>.<field>: <value> is not allowed; expected a finite number > 0" (or ≥ 0).
inline void check_bound(std::string_view context, std::string_view field, double value, Bound bound) {
  const bool ok = std::isfinite(value) && (bound == Bound::positive ? value > 0.0 : value >= 0.0);
  if (!ok) {
    throw InputError(std::string(context) + "." + std::string(field), format_number(value),
                     bound == Bound::positive ? "a finite number > 0" : "a finite number >= 0");
  }
}

}  // namespace seareq::actuator::detail
