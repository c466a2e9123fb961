#include "seareq/sampling/metrics.hpp"

#include <cmath>
#include <limits>

namespace seareq::sampling {

std::vector<double> nearest_neighbour_distances(std::span<const double> points, int dims) {
  if (dims < 1) return {};
  const std::size_t m = static_cast<std::size_t>(dims);
  const std::size_t n = points.size() / m;
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  // Each pair once: the distance is symmetric, so update both ends.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      double sum_sq = 0.0;
      for (std::size_t d = 0; d < m; ++d) {
        const double delta = points[i * m + d] - points[j * m + d];
        sum_sq += delta * delta;
      }
      const double dist = std::sqrt(sum_sq);
      if (dist < nearest[i]) nearest[i] = dist;
      if (dist < nearest[j]) nearest[j] = dist;
    }
  }
  return nearest;
}

SpacingMetrics spacing_metrics(std::span<const double> points, int dims) {
  const std::vector<double> nearest = nearest_neighbour_distances(points, dims);
  const std::size_t n = nearest.size();
  if (n < 2) return {};
  double sum = 0.0;
  for (double dist : nearest) sum += dist;
  const double mean = sum / static_cast<double>(n);
  // Two passes (mean, then squared deviations): exact enough and free of cancellation.
  double sum_sq = 0.0;
  for (double dist : nearest) sum_sq += (dist - mean) * (dist - mean);
  const double std_dev = std::sqrt(sum_sq / static_cast<double>(n - 1));
  return {mean, std_dev, mean > 0.0 ? std_dev / mean : 0.0};
}

SpacingMetrics spacing_metrics(std::span<const int> levels, int dims) {
  const std::vector<double> points(levels.begin(), levels.end());
  return spacing_metrics(std::span<const double>(points), dims);
}

bool is_latin_hypercube(std::span<const int> levels, int dims) {
  if (dims < 1 || levels.size() % static_cast<std::size_t>(dims) != 0) return false;
  const std::size_t m = static_cast<std::size_t>(dims);
  const std::size_t n = levels.size() / m;
  std::vector<char> seen(n);
  for (std::size_t d = 0; d < m; ++d) {
    seen.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const int level = levels[i * m + d];
      if (level < 1 || static_cast<std::size_t>(level) > n || seen[level - 1]) return false;
      seen[level - 1] = 1;
    }
  }
  return true;
}

}  // namespace seareq::sampling
