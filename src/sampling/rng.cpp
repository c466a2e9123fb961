#include "seareq/sampling/rng.hpp"

#include <cmath>
#include <string>

#include "seareq/core/error.hpp"

namespace seareq::sampling {

namespace {
constexpr std::int32_t kModulus = 2147483647;  // 2³¹ − 1
constexpr std::int32_t kMultiplier = 16807;    // 7⁵
constexpr std::int32_t kQuotient = 127773;     // kModulus / kMultiplier
constexpr std::int32_t kRemainder = 2836;      // kModulus % kMultiplier
constexpr double kScale = 4.656612875e-10;     // ≈ 1 / (2³¹ − 1), the reference implementation's constant
}  // namespace

std::int32_t minimal_standard_step(std::int32_t seed) {
  // Schrage: a·s mod m = a·(s mod q) − r·(s div q), plus m if negative; no intermediate exceeds 2³¹ − 1.
  const std::int32_t k = seed / kQuotient;
  std::int32_t next = kMultiplier * (seed - k * kQuotient) - k * kRemainder;
  if (next < 0) next += kModulus;
  return next;
}

MinimalStandardRng::MinimalStandardRng(std::int64_t seed) : seed_(1) {
  if (seed < kSeedMin || seed > kSeedMax) {
    throw InputError("seed", std::to_string(seed), "an integer in [1, 2147483646]");
  }
  seed_ = static_cast<std::int32_t>(seed);
}

double MinimalStandardRng::next_unit() {
  seed_ = minimal_standard_step(seed_);
  return static_cast<double>(seed_) * kScale;
}

int MinimalStandardRng::next_int(int a, int b) {
  const double r = next_unit();
  const double x = (1.0 - r) * (static_cast<double>(a) - 0.5) + r * (static_cast<double>(b) + 0.5);
  // std::round rounds halves away from zero, as the reference does.
  const int value = static_cast<int>(std::round(x));
  return value < a ? a : (value > b ? b : value);
}

}  // namespace seareq::sampling
