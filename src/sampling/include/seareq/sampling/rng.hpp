#pragma once
// The Park–Miller "minimal standard" generator (docs/method.md §2): s ← 16807·s mod (2³¹ − 1), evaluated with
// Schrage's method so that it never overflows 32-bit arithmetic and gives the same stream on every platform.
// It follows the conventions of John Burkardt's IHS reference implementation, so that its published outputs
// are exact tests. The state is the seed itself; every draw advances it by exactly one step.

#include <cstdint>
#include <span>

namespace seareq::sampling {

// Valid seeds (the generator's state space): 1 … 2³¹ − 2. Zero is a fixed point and 2³¹ − 1 is the modulus.
inline constexpr std::int64_t kSeedMin = 1;
inline constexpr std::int64_t kSeedMax = 2147483646;
// r = s · kUnitScale ≈ s / (2³¹ − 1): the reference implementation's constant.
inline constexpr double kUnitScale = 4.656612875e-10;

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

  // Advances states.size() steps and writes the state after each, in order: the same values as that many
  // minimal_standard_step calls, computed in interleaved lanes (s ← 16807⁸·s mod (2³¹ − 1) per lane, in 64 bits)
  // so that a long run of draws does not wait on one step's latency after another.
  void next_states(std::span<std::int32_t> states);

  // Advances `steps` steps (≥ 0) at once, in O(log steps): the state is then what `steps` draws would have left.
  // A pass whose draws are split between threads starts each share at its own offset with this.
  void discard(std::int64_t steps);

  // What next_int(a, b) returns when its step lands on `state` (so next_int(a, b) == int_of_state(s, a, b) for
  // the s that next_states would have written).
  static int int_of_state(std::int32_t state, int a, int b);

 private:
  std::int32_t seed_;
};

// One Schrage step of the recurrence, s ← 16807·s mod (2³¹ − 1), for a seed in [1, 2³¹ − 2].
std::int32_t minimal_standard_step(std::int32_t seed);

// `steps` steps (≥ 0) of the recurrence at once: 16807^steps · s mod (2³¹ − 1), by squaring in 64 bits.
std::int32_t minimal_standard_jump(std::int32_t seed, std::int64_t steps);

// std::round of x (halves away from zero, as the reference rounds) for |x| < 2⁶², without the libm call: the
// fraction x − trunc(x) is exact in floating point, so comparing it with ±0.5 decides exactly as std::round does.
inline std::int64_t round_half_away(double x) {
  const auto whole = static_cast<std::int64_t>(x);  // truncates towards zero
  const double fraction = x - static_cast<double>(whole);
  return whole + (fraction >= 0.5 ? 1 : 0) - (fraction <= -0.5 ? 1 : 0);
}

// Inline: IHS converts about 10⁹ states at N = 10 000.
inline int MinimalStandardRng::int_of_state(std::int32_t state, int a, int b) {
  const double r = static_cast<double>(state) * kUnitScale;
  const double x = (1.0 - r) * (static_cast<double>(a) - 0.5) + r * (static_cast<double>(b) + 0.5);
  const std::int64_t value = round_half_away(x);
  return value < a ? a : (value > b ? b : static_cast<int>(value));
}

}  // namespace seareq::sampling
