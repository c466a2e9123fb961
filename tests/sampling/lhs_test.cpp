// Plain LHS and uniform random points: structure, draw counts (the documented conventions) and determinism.
#include "seareq/sampling/lhs.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "seareq/core/error.hpp"
#include "seareq/sampling/metrics.hpp"

namespace seareq::sampling {
namespace {

std::int32_t advance(std::int32_t seed, long steps) {
  for (long i = 0; i < steps; ++i) seed = minimal_standard_step(seed);
  return seed;
}

TEST(LhsLevels, IsALatinHypercubeForManyCases) {
  for (int dims : {1, 2, 4, 6}) {
    for (int n : {1, 2, 7, 50, 300}) {
      for (std::int64_t seed : {std::int64_t{1}, std::int64_t{17}, std::int64_t{2147483646}}) {
        MinimalStandardRng rng(seed);
        const auto levels = lhs_levels(dims, n, rng);
        EXPECT_TRUE(is_latin_hypercube(levels, dims)) << "dims=" << dims << " n=" << n << " seed=" << seed;
        EXPECT_EQ(rng.seed(), advance(static_cast<std::int32_t>(seed), static_cast<long>(dims) * n))
            << "n draws per dimension; dims=" << dims << " n=" << n << " seed=" << seed;
      }
    }
  }
}

TEST(LhsLevels, FollowsTheForwardFisherYatesConvention) {
  // Dimension 1 is shuffled first with j = next_int(i, n − 1); replay it by hand for one dimension.
  const int n = 9;
  MinimalStandardRng rng(17), replay(17);
  const auto levels = lhs_levels(2, n, rng);
  std::vector<int> perm(n);
  for (int i = 0; i < n; ++i) perm[i] = i + 1;
  for (int i = 0; i < n; ++i) std::swap(perm[i], perm[replay.next_int(i, n - 1)]);
  for (int i = 0; i < n; ++i) EXPECT_EQ(levels[static_cast<std::size_t>(i) * 2], perm[i]) << "slot " << i + 1;
}

TEST(UniformUnitPoints, LieInTheOpenUnitCubeInPointMajorOrder) {
  MinimalStandardRng rng(5), replay(5);
  const auto points = uniform_unit_points(3, 100, rng);
  ASSERT_EQ(points.size(), 300u);
  for (double coordinate : points) {
    EXPECT_EQ(coordinate, replay.next_unit());
    EXPECT_GT(coordinate, 0.0);
    EXPECT_LT(coordinate, 1.0);
  }
  EXPECT_EQ(rng.seed(), replay.seed());
}

TEST(LhsAndUniform, RejectBadSizesNamingTheKey) {
  MinimalStandardRng rng(1);
  EXPECT_THROW(lhs_levels(0, 5, rng), InputError);
  EXPECT_THROW(lhs_levels(2, 0, rng), InputError);
  EXPECT_THROW(uniform_unit_points(2, -1, rng), InputError);
  try {
    uniform_unit_points(0, 3, rng);
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "dims");
  }
}

}  // namespace
}  // namespace seareq::sampling
