#include "seareq/sampling/ihs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "validate.hpp"

namespace seareq::sampling {

std::vector<int> ihs_levels(int dims, int n, int duplication, MinimalStandardRng& rng) {
  detail::require_at_least_one("dims", dims);
  detail::require_at_least_one("n", n);
  detail::require_at_least_one("duplication", duplication);
  if (duplication > std::numeric_limits<int>::max() / n) {
    throw InputError("duplication", std::to_string(duplication),
                     "an integer in [1, " + std::to_string(std::numeric_limits<int>::max() / n) + "] for n = " +
                         std::to_string(n) + " (duplication * n must fit in an int)");
  }
  const auto cell = [dims](int slot, int d) { return static_cast<std::size_t>(slot - 1) * dims + d; };
  const double d_opt = static_cast<double>(n) / std::pow(static_cast<double>(n), 1.0 / dims);

  std::vector<int> x(static_cast<std::size_t>(n) * dims, 0);
  for (int d = 0; d < dims; ++d) x[cell(n, d)] = rng.next_int(1, n);

  // avail[d·n + j]: its first `count` entries are the levels still unused in dimension d.
  std::vector<int> avail(static_cast<std::size_t>(dims) * n);
  for (int d = 0; d < dims; ++d) {
    for (int j = 0; j < n; ++j) avail[static_cast<std::size_t>(d) * n + j] = j + 1;
    avail[static_cast<std::size_t>(d) * n + (x[cell(n, d)] - 1)] = n;
  }

  // Scratch sized for the largest pool (count = n − 1) once, so the loop does not allocate.
  const std::size_t max_candidates = static_cast<std::size_t>(duplication) * (n > 1 ? n - 1 : 1);
  std::vector<int> pool(max_candidates);
  std::vector<int> candidates(max_candidates * dims);

  for (int count = n - 1; count >= 2; --count) {
    const int n_candidates = duplication * count;
    // Dimension by dimension, a draw without replacement from the end of the pool (the reference's order).
    for (int d = 0; d < dims; ++d) {
      const int* unused = &avail[static_cast<std::size_t>(d) * n];
      for (int copy = 0; copy < duplication; ++copy) {
        for (int j = 0; j < count; ++j) pool[static_cast<std::size_t>(copy) * count + j] = unused[j];
      }
      for (int k = n_candidates - 1; k >= 0; --k) {
        const int p = rng.next_int(0, k);
        candidates[static_cast<std::size_t>(k) * dims + d] = pool[p];
        pool[p] = pool[k];
      }
    }

    // Strict < keeps the lowest-index candidate among ties, as the reference does.
    double best_gap = std::numeric_limits<double>::infinity();
    int best = 0;
    for (int k = 0; k < n_candidates; ++k) {
      double min_dist = std::numeric_limits<double>::infinity();
      for (int slot = count + 1; slot <= n; ++slot) {
        double sum_sq = 0.0;
        for (int d = 0; d < dims; ++d) {
          const double delta = candidates[static_cast<std::size_t>(k) * dims + d] - x[cell(slot, d)];
          sum_sq += delta * delta;
        }
        min_dist = std::min(min_dist, std::sqrt(sum_sq));
      }
      const double gap = std::abs(min_dist - d_opt);
      if (gap < best_gap) {
        best_gap = gap;
        best = k;
      }
    }

    for (int d = 0; d < dims; ++d) {
      const int chosen = candidates[static_cast<std::size_t>(best) * dims + d];
      x[cell(count, d)] = chosen;
      // Every copy of the chosen level is overwritten by the last unused one, shrinking the prefix by one.
      int* row = &avail[static_cast<std::size_t>(d) * n];
      const int last_unused = row[count - 1];
      for (int j = 0; j < n; ++j) {
        if (row[j] == chosen) row[j] = last_unused;
      }
    }
  }

  for (int d = 0; d < dims; ++d) x[cell(1, d)] = avail[static_cast<std::size_t>(d) * n];
  return x;
}

}  // namespace seareq::sampling
