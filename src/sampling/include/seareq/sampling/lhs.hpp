#pragma once
// Plain Latin hypercube sampling and uniform random sampling, drawn from the same generator as IHS.

#include <vector>

#include "seareq/sampling/rng.hpp"

namespace seareq::sampling {

// A random Latin hypercube of n points in dims dimensions: integer levels 1 … n, each used once per dimension.
// Returns the levels row-major, n × dims, in slot order (as ihs_levels).
// Convention: dimension 1 first, each dimension is an independent random permutation of 1 … n made by a
// forward Fisher–Yates shuffle of the identity: for i = 0 … n − 1, j = rng.next_int(i, n − 1), swap(p[i], p[j])
// (n draws per dimension, the last one trivially j = n − 1); slot i + 1 takes p[i].
// Throws seareq::InputError naming the key ("dims", "n") unless dims ≥ 1 and n ≥ 1.
std::vector<int> lhs_levels(int dims, int n, MinimalStandardRng& rng);

// n points uniformly distributed in the open unit cube (0, 1)^dims, row-major n × dims.
// Convention: point 1 first, and within a point dimension 1 first; each coordinate is one rng.next_unit().
// Throws seareq::InputError naming the key ("dims", "n") unless dims ≥ 1 and n ≥ 1.
std::vector<double> uniform_unit_points(int dims, int n, MinimalStandardRng& rng);

}  // namespace seareq::sampling
