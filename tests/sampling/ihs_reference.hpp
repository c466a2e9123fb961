#pragma once
// Test oracle: the original O(duplication · dims · n³) IHS, kept verbatim from before the grid-accelerated
// version (src/sampling/ihs.cpp), so that the fast construction can be checked to give the same design bit for
// bit on many (dims, n, duplication, seed). Arguments are assumed valid (the library checks them).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "seareq/sampling/rng.hpp"

namespace seareq::sampling::reference {


// The candidate whose distance to the nearest chosen point is closest to d_opt; the lowest index among ties
// (strict <), as the reference does. chosen_by_dim[d·n + j] is dimension d of the j-th chosen point (j < m).
// Levels are integers, so the squared distances are exact in 32-bit arithmetic (ihs_levels checks that
// dims·(n−1)² fits), and sqrt is monotone and correctly rounded: the square root of the smallest squared
// distance is exactly the reference's smallest distance. Dimension-major, so the inner loop vectorises.
inline int closest_to_optimal(const std::vector<int>& candidates, int n_candidates, int dims,
                       const std::vector<std::int32_t>& chosen_by_dim, int n, int m, double d_opt,
                       std::vector<std::int32_t>& sum_sq) {
  double best_gap = std::numeric_limits<double>::infinity();
  int best = 0;
  for (int k = 0; k < n_candidates; ++k) {
    std::fill(sum_sq.begin(), sum_sq.begin() + m, 0);
    for (int d = 0; d < dims; ++d) {
      const std::int32_t c = candidates[static_cast<std::size_t>(k) * dims + d];
      const std::int32_t* column = &chosen_by_dim[static_cast<std::size_t>(d) * n];
      for (int j = 0; j < m; ++j) {
        const std::int32_t delta = c - column[j];
        sum_sq[j] += delta * delta;
      }
    }
    const std::int32_t min_sum_sq = *std::min_element(sum_sq.begin(), sum_sq.begin() + m);
    const double gap = std::abs(std::sqrt(static_cast<double>(min_sum_sq)) - d_opt);
    if (gap < best_gap) {
      best_gap = gap;
      best = k;
    }
  }
  return best;
}

inline std::vector<int> ihs_levels_reference(int dims, int n, int duplication, MinimalStandardRng& rng) {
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
  // The chosen points dimension-major, in the order chosen (slot n first).
  std::vector<std::int32_t> chosen_by_dim(static_cast<std::size_t>(dims) * n), sum_sq(n);
  auto record_chosen = [&](int d, int j, int level) { chosen_by_dim[static_cast<std::size_t>(d) * n + j] = level; };
  for (int d = 0; d < dims; ++d) record_chosen(d, 0, x[cell(n, d)]);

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

    const int m = n - count;  // points chosen so far: slots count + 1 … n
    const int best = closest_to_optimal(candidates, n_candidates, dims, chosen_by_dim, n, m, d_opt, sum_sq);

    for (int d = 0; d < dims; ++d) {
      const int chosen = candidates[static_cast<std::size_t>(best) * dims + d];
      x[cell(count, d)] = chosen;
      record_chosen(d, n - count, chosen);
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

}  // namespace seareq::sampling::reference
