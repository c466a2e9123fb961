// Nearest-neighbour metrics and the Latin-hypercube check on hand-computable sets.
#include "seareq/sampling/metrics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "seareq/sampling/lhs.hpp"

namespace seareq::sampling {
namespace {

TEST(NearestNeighbourDistances, OfAHandComputedSet) {
  // Points (0,0), (3,4), (3,0): nearest distances 3, 4, 3.
  const std::vector<double> points{0, 0, 3, 4, 3, 0};
  EXPECT_EQ(nearest_neighbour_distances(points, 2), (std::vector<double>{3.0, 4.0, 3.0}));
  EXPECT_EQ(nearest_neighbour_distances(std::vector<double>{1.0, 2.0}, 2),
            (std::vector<double>{std::numeric_limits<double>::infinity()}));
}

TEST(SpacingMetrics, UseTheSampleStandardDeviation) {
  const std::vector<double> points{0, 0, 3, 4, 3, 0};
  const SpacingMetrics metrics = spacing_metrics(std::span<const double>(points), 2);
  const double mean = 10.0 / 3.0;
  const double std_dev = std::sqrt((2 * (3 - mean) * (3 - mean) + (4 - mean) * (4 - mean)) / 2.0);
  EXPECT_DOUBLE_EQ(metrics.mean_min_dist, mean);
  EXPECT_DOUBLE_EQ(metrics.std_min_dist, std_dev);
  EXPECT_DOUBLE_EQ(metrics.cov_min_dist, std_dev / mean);
}

TEST(SpacingMetrics, IntegerAndRealInputsAgree) {
  const std::vector<int> levels{1, 3, 2, 1, 3, 2};
  const std::vector<double> points(levels.begin(), levels.end());
  const SpacingMetrics a = spacing_metrics(std::span<const int>(levels), 2);
  const SpacingMetrics b = spacing_metrics(std::span<const double>(points), 2);
  EXPECT_EQ(a.mean_min_dist, b.mean_min_dist);
  EXPECT_EQ(a.std_min_dist, b.std_min_dist);
}

TEST(SpacingMetrics, AreZeroWithoutANeighbour) {
  const SpacingMetrics metrics = spacing_metrics(std::span<const double>(std::vector<double>{0.5, 0.5}), 2);
  EXPECT_EQ(metrics.mean_min_dist, 0.0);
  EXPECT_EQ(metrics.std_min_dist, 0.0);
  EXPECT_EQ(metrics.cov_min_dist, 0.0);
}

// All pairs, written out here as an independent oracle for the grid that nearest_neighbour_distances uses above
// a few hundred points.
std::vector<double> all_pairs_nearest(const std::vector<double>& x, int dims) {
  const std::size_t n = x.size() / dims;
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      double sum_sq = 0.0;
      for (int d = 0; d < dims; ++d) sum_sq += (x[i * dims + d] - x[j * dims + d]) * (x[i * dims + d] - x[j * dims + d]);
      nearest[i] = std::min(nearest[i], std::sqrt(sum_sq));
    }
  }
  return nearest;
}

TEST(NearestNeighbourDistances, TheGridGivesTheAllPairsMinimaBitForBit) {
  // Designs (IHS levels: many equal distances), uniform points, a clustered set with duplicates, 1–6 dimensions.
  for (int dims : {1, 2, 3, 4, 6}) {
    for (int n : {512, 900}) {
      MinimalStandardRng rng(static_cast<std::int64_t>(dims * 1000 + n));
      std::vector<double> uniform(static_cast<std::size_t>(n) * dims), clustered(uniform.size());
      for (double& u : uniform) u = rng.next_unit() * n;
      for (std::size_t i = 0; i < clustered.size(); ++i) {
        // Half the points in a corner 1 % wide, every fifth one a copy of its predecessor.
        const std::size_t point = i / dims;
        clustered[i] = point % 5 == 4 && i >= static_cast<std::size_t>(dims) ? clustered[i - dims]
                       : point % 2 == 0                                     ? rng.next_unit() * 0.01
                                                                            : rng.next_unit();
      }
      const std::vector<int> levels = lhs_levels(dims, n, rng);
      const std::vector<double> lattice(levels.begin(), levels.end());
      for (const std::vector<double>* x : std::initializer_list<const std::vector<double>*>{&uniform, &clustered, &lattice}) {
        EXPECT_EQ(nearest_neighbour_distances(*x, dims), all_pairs_nearest(*x, dims)) << "dims=" << dims << " n=" << n;
      }
    }
  }
}

TEST(IsLatinHypercube, AcceptsPermutationsAndRejectsTheRest) {
  EXPECT_TRUE(is_latin_hypercube(std::vector<int>{1, 3, 2, 1, 3, 2}, 2));
  EXPECT_TRUE(is_latin_hypercube(std::vector<int>{1}, 1));
  EXPECT_FALSE(is_latin_hypercube(std::vector<int>{1, 3, 1, 1, 3, 2}, 2));  // level 1 twice in dimension 1
  EXPECT_FALSE(is_latin_hypercube(std::vector<int>{1, 3, 2, 0, 3, 2}, 2));  // out of range
  EXPECT_FALSE(is_latin_hypercube(std::vector<int>{1, 4, 2, 1, 3, 2}, 2));  // out of range
  EXPECT_FALSE(is_latin_hypercube(std::vector<int>{1, 2, 3}, 2));           // not n × dims
  EXPECT_FALSE(is_latin_hypercube(std::vector<int>{1, 2}, 0));
}

}  // namespace
}  // namespace seareq::sampling
