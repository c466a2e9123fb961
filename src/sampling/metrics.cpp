#include "seareq/sampling/metrics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace seareq::sampling {

namespace {

// The distance as the brute force computes it, dimension 1 first; (a − b)² = (b − a)², so it is symmetric to the bit.
double distance(const double* a, const double* b, std::size_t dims) {
  double sum_sq = 0.0;
  for (std::size_t d = 0; d < dims; ++d) {
    const double delta = a[d] - b[d];
    sum_sq += delta * delta;
  }
  return std::sqrt(sum_sq);
}

std::vector<double> nearest_by_all_pairs(std::span<const double> points, std::size_t dims) {
  const std::size_t n = points.size() / dims;
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  // Each pair once: the distance is symmetric, so update both ends.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double dist = distance(&points[i * dims], &points[j * dims], dims);
      if (dist < nearest[i]) nearest[i] = dist;
      if (dist < nearest[j]) nearest[j] = dist;
    }
  }
  return nearest;
}

// The same minima from a grid over the first min(dims, 3) dimensions with about one point per cell: each point
// looks at rings of cells around its own until the next ring is farther than its nearest so far. Every distance
// it takes is computed as the brute force computes it, and the minimum of exact values does not depend on the
// order, so the result is identical; the ring bound has a relative margin of 1e-9 for rounding.
std::vector<double> nearest_by_grid(std::span<const double> points, std::size_t dims) {
  const std::size_t n = points.size() / dims;
  const std::size_t grid_dims = std::min<std::size_t>(dims, 3);
  std::array<double, 3> lo{}, hi{};
  for (std::size_t d = 0; d < grid_dims; ++d) {
    lo[d] = std::numeric_limits<double>::infinity();
    hi[d] = -lo[d];
    for (std::size_t i = 0; i < n; ++i) {
      lo[d] = std::min(lo[d], points[i * dims + d]);
      hi[d] = std::max(hi[d], points[i * dims + d]);
    }
  }
  const double cells_per_dim = std::max(1.0, std::floor(std::pow(static_cast<double>(n), 1.0 / static_cast<double>(grid_dims))));
  const auto per_dim = static_cast<long>(cells_per_dim);
  std::array<double, 3> width{};
  for (std::size_t d = 0; d < grid_dims; ++d) width[d] = std::max((hi[d] - lo[d]) / cells_per_dim, 1e-300);
  const double ring_width = *std::min_element(width.begin(), width.begin() + grid_dims);
  const auto cell_of = [&](std::size_t i, std::size_t d) {
    const double t = std::floor((points[i * dims + d] - lo[d]) / width[d]);
    return std::clamp(static_cast<long>(t), 0L, per_dim - 1);
  };
  long n_cells = 1;
  for (std::size_t d = 0; d < grid_dims; ++d) n_cells *= per_dim;
  // Points by cell (counting sort).
  std::vector<std::size_t> start(static_cast<std::size_t>(n_cells) + 1, 0), order(n);
  std::vector<long> cell(n);
  for (std::size_t i = 0; i < n; ++i) {
    long index = 0;
    for (std::size_t d = grid_dims; d-- > 0;) index = index * per_dim + cell_of(i, d);
    cell[i] = index;
    ++start[static_cast<std::size_t>(index) + 1];
  }
  for (long c = 0; c < n_cells; ++c) start[static_cast<std::size_t>(c) + 1] += start[static_cast<std::size_t>(c)];
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order[fill[static_cast<std::size_t>(cell[i])]++] = i;

  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    std::array<long, 3> own{};
    for (std::size_t d = 0; d < grid_dims; ++d) own[d] = cell_of(i, d);
    double best = std::numeric_limits<double>::infinity();
    for (long ring = 0; ring < per_dim; ++ring) {
      // Cells at Chebyshev distance exactly `ring` from the own cell: a point there differs by ≥ (ring − 1) widths.
      if (ring >= 2 && static_cast<double>(ring - 1) * ring_width * (1.0 - 1e-9) > best) break;
      std::array<long, 3> offset{};
      for (std::size_t d = 0; d < grid_dims; ++d) offset[d] = -ring;
      while (true) {
        long chebyshev = 0, index = 0;
        bool inside = true;
        for (std::size_t d = grid_dims; d-- > 0;) {
          const long c = own[d] + offset[d];
          inside = inside && c >= 0 && c < per_dim;
          chebyshev = std::max(chebyshev, std::labs(offset[d]));
          index = index * per_dim + c;
        }
        if (inside && chebyshev == ring) {
          for (std::size_t k = start[static_cast<std::size_t>(index)]; k < start[static_cast<std::size_t>(index) + 1]; ++k) {
            if (order[k] != i) best = std::min(best, distance(&points[i * dims], &points[order[k] * dims], dims));
          }
        }
        std::size_t d = 0;
        while (d < grid_dims && offset[d] == ring) offset[d++] = -ring;
        if (d == grid_dims) break;
        ++offset[d];
      }
    }
    nearest[i] = best;
  }
  return nearest;
}

}  // namespace

std::vector<double> nearest_neighbour_distances(std::span<const double> points, int dims) {
  if (dims < 1) return {};
  const auto m = static_cast<std::size_t>(dims);
  const std::span<const double> whole_rows = points.first(points.size() / m * m);
  // Below a few hundred points all pairs are cheaper than building the grid.
  return whole_rows.size() / m < 512 ? nearest_by_all_pairs(whole_rows, m) : nearest_by_grid(whole_rows, m);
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
