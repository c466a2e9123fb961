// The minimal standard generator: the recurrence, its classic check value, the integer mapping's conventions.
#include "seareq/sampling/rng.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "seareq/core/error.hpp"

namespace seareq::sampling {
namespace {

TEST(MinimalStandardStep, AgreesWithExactModularArithmetic) {
  for (std::int64_t seed : {std::int64_t{1}, std::int64_t{17}, std::int64_t{127773}, std::int64_t{127774},
                            std::int64_t{1207526547}, std::int64_t{2147483646}}) {
    const std::int64_t exact = (16807 * seed) % 2147483647;
    EXPECT_EQ(minimal_standard_step(static_cast<std::int32_t>(seed)), exact) << "seed=" << seed;
  }
}

TEST(MinimalStandardStep, ReachesParkMillerCheckValue) {
  // Park & Miller (1988): starting from 1, the 10 000th state is 1043618065.
  std::int32_t seed = 1;
  for (int i = 0; i < 10000; ++i) seed = minimal_standard_step(seed);
  EXPECT_EQ(seed, 1043618065);
}

// A jump of k steps is k single steps (Park & Miller's check value from 1 after 10 000 steps, and small and
// long jumps from other seeds, chained or not).
TEST(MinimalStandardJump, EqualsThatManySingleSteps) {
  EXPECT_EQ(minimal_standard_jump(1, 10000), 1043618065);
  for (std::int32_t seed : {1, 17, 127773, 2147483646}) {
    std::int32_t stepped = seed;
    for (std::int64_t steps = 0; steps <= 3000; ++steps) {
      ASSERT_EQ(minimal_standard_jump(seed, steps), stepped) << "seed=" << seed << " steps=" << steps;
      stepped = minimal_standard_step(stepped);
    }
  }
  // The period is 2³¹ − 2: a jump of a whole period is no jump, and jumps add.
  EXPECT_EQ(minimal_standard_jump(17, 2147483646), 17);
  EXPECT_EQ(minimal_standard_jump(minimal_standard_jump(17, 123456789012), 987654321),
            minimal_standard_jump(17, 123456789012 + 987654321));
  MinimalStandardRng rng(17);
  rng.discard(10000);
  MinimalStandardRng stepped(17);
  for (int i = 0; i < 10000; ++i) stepped.next_unit();
  EXPECT_EQ(rng.seed(), stepped.seed());
}

TEST(MinimalStandardRng, EveryDrawAdvancesOneStep) {
  MinimalStandardRng rng(17);
  std::int32_t seed = 17;
  rng.next_unit();
  seed = minimal_standard_step(seed);
  EXPECT_EQ(rng.seed(), seed);
  rng.next_int(5, 5);  // a one-value range still consumes a draw
  seed = minimal_standard_step(seed);
  EXPECT_EQ(rng.seed(), seed);
  rng.next_int(0, 1000);
  EXPECT_EQ(rng.seed(), minimal_standard_step(seed));
}

TEST(MinimalStandardRng, UnitDrawIsTheScaledState) {
  MinimalStandardRng rng(17);
  const double r = rng.next_unit();
  EXPECT_EQ(r, static_cast<double>(rng.seed()) * 4.656612875e-10);
  EXPECT_GT(r, 0.0);
  EXPECT_LT(r, 1.0);
}

TEST(MinimalStandardRng, IntegerDrawFollowsTheRoundingFormula) {
  // Replays the state and checks round((1 − r)(a − 0.5) + r(b + 0.5)), halves away from zero, clamped.
  for (const auto& [a, b] : std::vector<std::pair<int, int>>{{1, 10}, {0, 0}, {0, 7}, {-3, 3}, {-10, -2}}) {
    MinimalStandardRng rng(123);
    std::int32_t seed = 123;
    for (int i = 0; i < 2000; ++i) {
      const int value = rng.next_int(a, b);
      seed = minimal_standard_step(seed);
      const double r = seed * 4.656612875e-10;
      const double x = (1.0 - r) * (a - 0.5) + r * (b + 0.5);
      int expected = static_cast<int>(x < 0 ? -std::floor(-x + 0.5) : std::floor(x + 0.5));
      expected = std::clamp(expected, a, b);
      ASSERT_EQ(value, expected) << "a=" << a << " b=" << b << " draw=" << i;
    }
  }
}

TEST(MinimalStandardRng, IntegerDrawCoversTheRangeRoughlyUniformly) {
  MinimalStandardRng rng(2024);
  std::vector<int> counts(10, 0);
  const int draws = 100000;
  for (int i = 0; i < draws; ++i) {
    const int value = rng.next_int(1, 10);
    ASSERT_GE(value, 1);
    ASSERT_LE(value, 10);
    ++counts[value - 1];
  }
  // Each count is binomial(1e5, 0.1): σ ≈ 95, so ±600 is a > 6σ band.
  for (int count : counts) EXPECT_NEAR(count, draws / 10, 600);
}

TEST(MinimalStandardRng, BatchedStatesAreTheStepByStepStates) {
  // The lanes jump 16807⁸ at a time in 64 bits; the states must be Schrage's, in order, for any batch length.
  for (std::int64_t seed : {std::int64_t{1}, std::int64_t{17}, kSeedMax}) {
    for (std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{8}, std::size_t{9},
                              std::size_t{1000}, std::size_t{100003}}) {
      MinimalStandardRng batched(seed);
      std::vector<std::int32_t> states(count);
      batched.next_states(states);
      std::int32_t s = static_cast<std::int32_t>(seed);
      for (std::size_t i = 0; i < count; ++i) {
        s = minimal_standard_step(s);
        ASSERT_EQ(states[i], s) << "seed=" << seed << " i=" << i;
      }
      EXPECT_EQ(batched.seed(), s) << "seed=" << seed << " count=" << count;
    }
  }
}

TEST(MinimalStandardRng, IntegerOfAStateIsNextInt) {
  MinimalStandardRng stepped(99), batched(99);
  std::vector<std::int32_t> states(20000);
  batched.next_states(states);
  for (std::size_t i = 0; i < states.size(); ++i) {
    const int b = static_cast<int>(i % 9001);
    ASSERT_EQ(MinimalStandardRng::int_of_state(states[i], 0, b), stepped.next_int(0, b)) << i;
  }
}

TEST(RoundHalfAway, IsStdRoundAtHalvesAndTheirNeighbours) {
  // The libm-free rounding must agree with std::round exactly, above all next to the halves.
  for (double base = -70.0; base <= 70.0; base += 0.5) {
    for (double x : {base, std::nextafter(base, -1e9), std::nextafter(base, 1e9), base + 0.25}) {
      ASSERT_EQ(round_half_away(x), static_cast<std::int64_t>(std::round(x))) << x;
    }
  }
  for (double x : {0.49999999999999994, -0.49999999999999994, 2147483646.5, 4503599627370495.5, -0.0}) {
    ASSERT_EQ(round_half_away(x), static_cast<std::int64_t>(std::round(x))) << x;
  }
}

TEST(MinimalStandardRng, RejectsSeedsOutsideTheStateSpace) {
  for (std::int64_t bad : {std::int64_t{0}, std::int64_t{-5}, std::int64_t{2147483647}, std::int64_t{1} << 40}) {
    try {
      MinimalStandardRng rng(bad);
      ADD_FAILURE() << "seed " << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "seed");
    }
  }
  EXPECT_NO_THROW(MinimalStandardRng{kSeedMin});
  EXPECT_NO_THROW(MinimalStandardRng{kSeedMax});
}

}  // namespace
}  // namespace seareq::sampling
