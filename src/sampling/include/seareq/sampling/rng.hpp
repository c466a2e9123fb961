#pragma once
// The Park–Miller "minimal standard" generator (docs/method.md §2): s ← 16807·s mod (2³¹ − 1), evaluated with
// Schrage's method so that it never overflows 32-bit arithmetic and gives the same stream on every platform.
// It follows the conventions of John Burkardt's IHS reference implementation, so that its published outputs
// are exact tests. The state is the seed itself; every draw advances it by exactly one step.

#include <cstdint>

namespace seareq::sampling {

// Valid seeds (the generator's state space): 1 … 2³¹ − 2. Zero is a fixed point and 2³¹ − 1 is the modulus.
inline constexpr std::int64_t kSeedMin = 1;
inline constexpr std::int64_t kSeedMax = 2147483646;

// One generator stream. Not thread-safe: give each thread or sample stream its own instance (STYLE.md,
// Determinism). There is no global instance.
class MinimalStandardRng {
 public:
  // Throws seareq::InputError("seed", …) unless kSeedMin ≤ seed ≤ kSeedMax.
  explicit MinimalStandardRng(std::int64_t seed);

  // The current state: the seed a sampler returns after its last draw, and that a follow-up stream may start from.
  std::int32_t seed() const { return seed_; }

  // Advances one step and returns r = s · 4.656612875e−10 ∈ (0, 1) (never 0, never 1).
  double next_unit();

  // Advances one step and returns an integer in [a, b] (a ≤ b required; a == b still advances):
  // round((1 − r)(a − 0.5) + r(b + 0.5)) with halves rounded away from zero, clamped to [a, b].
  int next_int(int a, int b);

 private:
  std::int32_t seed_;
};

// One Schrage step of the recurrence, s ← 16807·s mod (2³¹ − 1), for a seed in [1, 2³¹ − 2].
std::int32_t minimal_standard_step(std::int32_t seed);

}  // namespace seareq::sampling
