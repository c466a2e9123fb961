// Scrambled Sobol' points: the net property that Sobol's construction guarantees and that a linear matrix
// scramble with a digital shift must preserve (a wrong scramble, e.g. upper- instead of lower-triangular, or a
// sequence that skipped the origin, breaks it), plus determinism and the documented draw count.
#include "seareq/sampling/sobol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "seareq/core/error.hpp"

namespace seareq::sampling {
namespace {

// How many of the n points (row-major, `dims` per point) fall in each elementary box of dimensions (d1, d2) with
// 2^a intervals along d1 and 2^b along d2.
std::vector<int> box_counts(const std::vector<double>& x, int dims, int d1, int d2, int a, int b) {
  std::vector<int> counts(std::size_t{1} << (a + b), 0);
  const std::size_t n = x.size() / dims;
  for (std::size_t i = 0; i < n; ++i) {
    const auto i1 = static_cast<std::size_t>(std::floor(x[i * dims + d1] * (1 << a)));
    const auto i2 = static_cast<std::size_t>(std::floor(x[i * dims + d2] * (1 << b)));
    ++counts[(i1 << b) | i2];
  }
  return counts;
}

TEST(SobolUnitPoints, FirstPowerOfTwoPointsStratifyEveryDimension) {
  // Every one-dimensional projection of Sobol's first 2^m points is a (0, m, 1)-net: one point per 2^-m interval.
  for (std::int64_t seed : {std::int64_t{1}, std::int64_t{17}, std::int64_t{2147483646}}) {
    MinimalStandardRng rng(seed);
    const int dims = 6, m = 10;
    const std::vector<double> x = sobol_unit_points(dims, 1 << m, rng);
    for (int d = 0; d < dims; ++d) {
      const std::vector<int> counts = box_counts(x, dims, d, d, m, 0);
      for (int c : counts) ASSERT_EQ(c, 1) << "seed=" << seed << " dim=" << d;
    }
  }
}

TEST(SobolUnitPoints, FirstTwoDimensionsAreAZeroMTwoNet) {
  // Sobol's dimensions 1 and 2 form a (0, m, 2)-net: every elementary box of area 2^-m holds exactly one point,
  // for every split m = a + b. The scramble must keep it.
  for (std::int64_t seed : {std::int64_t{3}, std::int64_t{99}}) {
    MinimalStandardRng rng(seed);
    const int m = 8;
    const std::vector<double> x = sobol_unit_points(2, 1 << m, rng);
    for (int a = 0; a <= m; ++a) {
      for (int c : box_counts(x, 2, 0, 1, a, m - a)) ASSERT_EQ(c, 1) << "seed=" << seed << " a=" << a;
    }
  }
}

TEST(SobolUnitPoints, PointsAreInsideTheOpenCubeAndTheScrambleDependsOnTheSeed) {
  MinimalStandardRng a(5), b(5), c(6);
  const std::vector<double> xa = sobol_unit_points(4, 300, a);
  EXPECT_EQ(xa, sobol_unit_points(4, 300, b));
  EXPECT_EQ(a.seed(), b.seed());
  EXPECT_NE(xa, sobol_unit_points(4, 300, c));
  for (double u : xa) {
    EXPECT_GT(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
  // Unscrambled, point 0 is the origin; scrambled, it is the shift, i.e. not at the corner.
  EXPECT_NE(xa[0], 0.5 / 4294967296.0);
}

TEST(SobolUnitPoints, ScrambleCostsSixtySixDrawsPerDimensionAndNoneForThePoints) {
  for (int n : {1, 1000}) {
    MinimalStandardRng rng(42);
    sobol_unit_points(3, n, rng);
    std::int32_t seed = 42;
    for (int i = 0; i < 3 * 66; ++i) seed = minimal_standard_step(seed);
    EXPECT_EQ(rng.seed(), seed) << n;
  }
}

TEST(SobolUnitPoints, MeanOfManyScramblesIsTheCubesCentre) {
  // Each scrambled point is uniform in the cube: over 200 seeds, point 0 and point 5 average to ≈ 0.5 (the
  // standard error of a mean of 200 uniforms is 0.02; 0.1 is five of them).
  double sum0 = 0.0, sum5 = 0.0;
  for (std::int64_t seed = 1; seed <= 200; ++seed) {
    MinimalStandardRng rng(seed);
    const std::vector<double> x = sobol_unit_points(2, 8, rng);
    sum0 += x[0];
    sum5 += x[5 * 2 + 1];
  }
  EXPECT_NEAR(sum0 / 200, 0.5, 0.1);
  EXPECT_NEAR(sum5 / 200, 0.5, 0.1);
}

TEST(SobolUnitPoints, RejectsBadArgumentsNamingTheKey) {
  MinimalStandardRng rng(1);
  const auto key_of = [&](int dims, int n) {
    try {
      sobol_unit_points(dims, n, rng);
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("no error");
  };
  EXPECT_EQ(key_of(0, 10), "dims");
  EXPECT_EQ(key_of(kSobolMaxDims + 1, 10), "dims");
  EXPECT_EQ(key_of(2, 0), "n");
  EXPECT_EQ(key_of(kSobolMaxDims, 2), "no error");
}

}  // namespace
}  // namespace seareq::sampling
