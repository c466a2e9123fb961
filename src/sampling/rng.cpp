#include "seareq/sampling/rng.hpp"

#include <string>

#include "seareq/core/error.hpp"

namespace seareq::sampling {

namespace {
constexpr std::int32_t kModulus = 2147483647;  // 2³¹ − 1
constexpr std::int32_t kMultiplier = 16807;    // 7⁵
constexpr std::int32_t kQuotient = 127773;     // kModulus / kMultiplier
constexpr std::int32_t kRemainder = 2836;      // kModulus % kMultiplier
}  // namespace

std::int32_t minimal_standard_step(std::int32_t seed) {
  // Schrage: a·s mod m = a·(s mod q) − r·(s div q), plus m if negative; no intermediate exceeds 2³¹ − 1.
  const std::int32_t k = seed / kQuotient;
  std::int32_t next = kMultiplier * (seed - k * kQuotient) - k * kRemainder;
  if (next < 0) next += kModulus;
  return next;
}

std::int32_t minimal_standard_jump(std::int32_t seed, std::int64_t steps) {
  // 16807^steps mod m by squaring; every factor is below 2³¹, so each product fits 64 bits.
  constexpr std::uint64_t kModulus64 = kModulus;
  std::uint64_t result = static_cast<std::uint64_t>(seed);
  std::uint64_t power = kMultiplier;
  for (std::int64_t rest = steps; rest > 0; rest >>= 1) {
    if ((rest & 1) != 0) result = result * power % kModulus64;
    power = power * power % kModulus64;
  }
  return static_cast<std::int32_t>(result);
}

MinimalStandardRng::MinimalStandardRng(std::int64_t seed) : seed_(1) {
  if (seed < kSeedMin || seed > kSeedMax) {
    throw InputError("seed", std::to_string(seed), "an integer in [1, 2147483646]");
  }
  seed_ = static_cast<std::int32_t>(seed);
}

double MinimalStandardRng::next_unit() {
  seed_ = minimal_standard_step(seed_);
  return static_cast<double>(seed_) * kUnitScale;
}

int MinimalStandardRng::next_int(int a, int b) {
  seed_ = minimal_standard_step(seed_);
  return int_of_state(seed_, a, b);
}

void MinimalStandardRng::discard(std::int64_t steps) { seed_ = minimal_standard_jump(seed_, steps); }

void MinimalStandardRng::next_states(std::span<std::int32_t> states) {
  constexpr int kLanes = 8;
  constexpr std::uint64_t kModulus64 = kModulus;
  // 16807⁸ mod (2³¹ − 1): each lane jumps eight steps at a time.
  constexpr std::uint64_t kJump = [] {
    std::uint64_t a = 1;
    for (int i = 0; i < kLanes; ++i) a = a * kMultiplier % kModulus64;
    return a;
  }();
  const std::size_t count = states.size();
  std::size_t i = 0;
  for (; i < count && i < kLanes; ++i) states[i] = seed_ = minimal_standard_step(seed_);
  for (; i < count; ++i) {
    // a·s < 2⁶²; with 2³¹ ≡ 1 the product folds to (low 31 bits) + (the rest) < 2·(2³¹ − 1), then one subtraction.
    const std::uint64_t product = kJump * static_cast<std::uint64_t>(states[i - kLanes]);
    std::uint64_t folded = (product & kModulus64) + (product >> 31);
    if (folded >= kModulus64) folded -= kModulus64;
    states[i] = static_cast<std::int32_t>(folded);
  }
  if (count > 0) seed_ = states[count - 1];
}

}  // namespace seareq::sampling
