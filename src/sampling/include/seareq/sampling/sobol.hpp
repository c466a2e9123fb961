#pragma once
// Scrambled Sobol' points (docs/method.md §2): a low-discrepancy design for very large N, O(N · dims) to draw.

#include <vector>

#include "seareq/sampling/rng.hpp"

namespace seareq::sampling {

// The largest dimension the Sobol' direction numbers cover (Boost.Random's table, Joe and Kuo).
inline constexpr int kSobolMaxDims = 3667;

// n points of the Sobol' sequence in the unit cube, scrambled, row-major n × dims, point 1 first.
//
// Points: the first n points of Sobol's sequence in Gray-code order, from point 0 (the origin) on, as 32-bit
// integers per coordinate (Boost.Random's sobol_engine with its Joe–Kuo direction numbers gives points 1, 2, …;
// point 0 is prepended, so that for n = 2^m the set is a full (t, m, dims)-net; Owen 2020, "On dropping the first
// Sobol' point").
// Scramble (Boost 1.74 has none): Matoušek's random linear matrix scramble followed by a random digital shift,
// per dimension: y = L·x ⊕ e over GF(2), where x is the point's 32-bit coordinate read as binary digits (most
// significant first), L a random lower-triangular 32 × 32 binary matrix with unit diagonal (each output digit is
// its input digit plus a random combination of the more significant ones) and e a random 32-bit shift. Both keep
// the net property, and the design is an unbiased randomised QMC design (every point is uniform in the cube).
// Coordinate = (y + 0.5) · 2⁻³², the centre of y's 2⁻³² interval, so it lies in (0, 1).
// Random bits: from rng, dimension 1 first; per dimension the 32 columns of L (most significant first) and then
// e, each 32-bit word made of two draws rng.next_int(0, 65535), high half first (33 · 2 draws per dimension).
// rng is left after the last draw.
//
// Throws seareq::InputError naming the key ("dims", "n") unless 1 ≤ dims ≤ kSobolMaxDims and n ≥ 1.
std::vector<double> sobol_unit_points(int dims, int n, MinimalStandardRng& rng);

}  // namespace seareq::sampling
