#include "seareq/sampling/lhs.hpp"

#include <numeric>
#include <utility>

#include "validate.hpp"

namespace seareq::sampling {

std::vector<int> lhs_levels(int dims, int n, MinimalStandardRng& rng) {
  detail::require_at_least_one("dims", dims);
  detail::require_at_least_one("n", n);
  std::vector<int> x(static_cast<std::size_t>(n) * dims);
  std::vector<int> perm(static_cast<std::size_t>(n));
  for (int d = 0; d < dims; ++d) {
    std::iota(perm.begin(), perm.end(), 1);
    // Forward Fisher–Yates including the trivial last draw, so each dimension costs exactly n draws.
    for (int i = 0; i < n; ++i) std::swap(perm[i], perm[rng.next_int(i, n - 1)]);
    for (int i = 0; i < n; ++i) x[static_cast<std::size_t>(i) * dims + d] = perm[i];
  }
  return x;
}

std::vector<double> uniform_unit_points(int dims, int n, MinimalStandardRng& rng) {
  detail::require_at_least_one("dims", dims);
  detail::require_at_least_one("n", n);
  std::vector<double> x(static_cast<std::size_t>(n) * dims);
  for (double& coordinate : x) coordinate = rng.next_unit();
  return x;
}

}  // namespace seareq::sampling
