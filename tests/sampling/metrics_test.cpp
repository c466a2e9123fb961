// Nearest-neighbour metrics and the Latin-hypercube check on hand-computable sets.
#include "seareq/sampling/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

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
