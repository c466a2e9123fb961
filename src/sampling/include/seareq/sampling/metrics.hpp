#pragma once
// Quality of a point set: the spread of nearest-neighbour distances (Beachkofski & Grandhi's measure of how
// evenly a design fills the box) and the Latin-hypercube check.

#include <span>
#include <vector>

namespace seareq::sampling {

// Nearest-neighbour distance statistics, in level units (one unit = one cell width, in every dimension).
struct SpacingMetrics {
  double mean_min_dist = 0.0;  // mean over points of the Euclidean distance to the nearest other point
  double std_min_dist = 0.0;   // its standard deviation, with the n − 1 denominator
  double cov_min_dist = 0.0;   // coefficient of variation std / mean (0 when mean is 0)
};

// For each of the n points (row-major n × dims), the Euclidean distance to the nearest other point.
// Returns n = points.size() / dims values (none when dims < 1); for n = 1 the single value is +infinity
// (there is no other point). Exactly the all-pairs minima, found from a grid of cells (about O(n · dims) for
// points spread over a box, as designs are; O(n² · dims) at worst).
std::vector<double> nearest_neighbour_distances(std::span<const double> points, int dims);

// Metrics of n points (row-major n × dims) in level units. For n < 2 all three are 0, as in the reference
// implementation (no neighbour, no spread), and also when dims < 1. A trailing partial row is ignored.
SpacingMetrics spacing_metrics(std::span<const double> points, int dims);
// The same for integer levels (row-major n × dims), e.g. the output of ihs_levels or lhs_levels.
SpacingMetrics spacing_metrics(std::span<const int> levels, int dims);

// True when the n × dims levels (row-major) use each of 1 … n exactly once in every dimension, where
// n = levels.size() / dims. False also when the size is not a multiple of dims or dims < 1.
bool is_latin_hypercube(std::span<const int> levels, int dims);

}  // namespace seareq::sampling
