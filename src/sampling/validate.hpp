#pragma once
// Argument checks shared by the samplers (internal to the layer).

#include <string>

#include "seareq/core/error.hpp"

namespace seareq::sampling::detail {

inline void require_at_least_one(const char* key, long long value) {
  if (value < 1) throw InputError(key, std::to_string(value), "an integer >= 1");
}

}  // namespace seareq::sampling::detail
