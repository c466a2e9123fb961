#pragma once
// Improved Distributed Hypercube Sampling (Beachkofski & Grandhi, AIAA 2002-1274) with the conventions of
// John Burkardt's reference implementation (docs/method.md §2), so that its published outputs are exact tests.

#include <vector>

#include "seareq/sampling/rng.hpp"

namespace seareq::sampling {

// An IHS design of n points in dims dimensions: integer levels 1 … n, each used exactly once per dimension
// (a Latin hypercube), chosen so that every point's nearest-neighbour distance (Euclidean, in level units)
// is as close as the candidates allow to d_opt = n / n^(1/dims).
//
// Returns the levels row-major, n × dims, in slot order 1 … n: element [(slot − 1)·dims + d] is the level of
// slot `slot` in dimension d (0-based). The construction (docs/method.md §2 steps 1–4):
//   1. slot n takes a uniform level in each dimension, dimension 1 first;
//   2. per dimension, avail = 1 … n with avail[first level − 1] = n, so its first n − 1 entries are unused;
//   3. for count = n − 1 down to 2: per dimension in turn, draw duplication·count candidate coordinates
//      without replacement, from the end, from a pool of `duplication` copies of avail[0 … count − 1]; keep
//      the first candidate (strict <) whose min distance to slots count + 1 … n is closest to d_opt, put it in
//      slot count, and replace the chosen level in avail by avail[count − 1];
//   4. slot 1 takes avail[0] in each dimension.
// Draws come from `rng`, which is left at the final seed (the reference's "seed out").
// Cost: O(duplication · dims · n³) operations, O(duplication · dims · n) memory.
//
// Throws seareq::InputError naming the key ("dims", "n", "duplication") unless dims ≥ 1, 1 ≤ n ≤ ihs_max_n(dims),
// duplication ≥ 1 and duplication · n fits in an int.
std::vector<int> ihs_levels(int dims, int n, int duplication, MinimalStandardRng& rng);

// The largest n whose squared level distances dims·(n−1)² fit the 32 bits IHS sums them in (23 171 for 4
// dimensions; IHS costs O(n³), so no design near it can be drawn in reasonable time anyway).
int ihs_max_n(int dims);

}  // namespace seareq::sampling
