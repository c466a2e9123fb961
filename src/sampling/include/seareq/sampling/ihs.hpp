#pragma once
// Improved Distributed Hypercube Sampling (Beachkofski & Grandhi, AIAA 2002-1274) with the conventions of
// John Burkardt's reference implementation (docs/method.md §2), so that its published outputs are exact tests.

#include <atomic>
#include <cstdint>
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
//
// Cost: the choice of step 3 is the reference's, bit for bit, but a candidate is not scored against every chosen
// point. Only squared distances inside the window that could still beat the best candidate so far matter (an
// interval of integers around d_opt², narrowing as the step goes on), and the chosen points sit in a grid of
// cells d_opt wide over the first min(dims, 4) dimensions, each cell listing the chosen points within 1.1 d_opt
// of it, nearest its centre first: a candidate's query is then one short scan of its cell's list, ending at the
// first chosen point closer than the window. Time ≈ O(duplication · dims · n²) for the draws plus a few list
// entries per candidate (bench/README.md: 4 dimensions, duplication 5, n = 3000 in ~1.5 s, n = 10 000 in ~20 s
// of CPU on a loaded machine); beyond 4 dimensions the work grows towards the brute force's O(duplication · dims · n³).
// Threads (oneTBB, in the caller's arena): a step's dimensions are drawn at the same time (each from its own jump
// of the generator) and its candidates are scored in blocks, each block's best reduced in block order, so the
// design and the seed out are the same on any thread count; only the wall time changes.
// Memory O(duplication · dims · n) for one step's candidates plus the lists, ≈ 500 bytes per point in 4
// dimensions (≈ 60 list entries of 4 × 16 bits; 5 MB at n = 10 000).
//
// Throws seareq::InputError naming the key ("dims", "n", "duplication") unless dims ≥ 1, 1 ≤ n ≤ ihs_max_n(dims)
// and 1 ≤ duplication ≤ ihs_max_duplication(dims, n) (memory and time), before any draw.
//
// `stop` (may be null) is polled once per chosen point, so that a signal handler can end a long draw (n = 10 000
// takes seconds) promptly: once it reads true the function returns an empty vector, which is no design.
std::vector<int> ihs_levels(int dims, int n, int duplication, MinimalStandardRng& rng,
                            const std::atomic<bool>* stop = nullptr);

// The largest n whose squared level distances dims·(n−1)² fit the 32 bits IHS sums them in and whose draw at
// duplication 1 stays within kIhsMaxWork (22 360 for 4 dimensions, 20 000 for 5).
int ihs_max_n(int dims);

// At most this many candidate coordinates (duplication · n · dims, 400 MB of scratch) are held at once.
inline constexpr std::int64_t kIhsMaxCandidateCoordinates = 100000000;
// At most this much work, duplication · n² · dims candidate distances (the draw's time grows so: n = 2000 with
// duplication 100 in 4 dimensions, 1.6e9, took 12 s of CPU on the loaded build machine; n = 20 000 with
// duplication 1000, which the memory bound alone allowed, would take hours). 2e9 keeps a draw within about 15 s:
// n ≤ 10 000 at the default duplication 5 in 4 dimensions, 22 360 at duplication 1; LHS and Sobol' are O(n).
inline constexpr double kIhsMaxWork = 2e9;
// The largest duplication for n points in dims dimensions under both bounds: the smaller of
// kIhsMaxCandidateCoordinates / (n · dims) and kIhsMaxWork / (n² · dims); 0 when even 1 is too much.
int ihs_max_duplication(int dims, int n);

}  // namespace seareq::sampling
