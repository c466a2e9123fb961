#pragma once
// The sampling stage's entry point (docs/method.md §2, pipeline stage 1): one call from a spec and a box to the
// sample values, their levels, the generator's final seed and the design's quality metrics.

#include <atomic>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "seareq/sampling/box.hpp"
#include "seareq/sampling/metrics.hpp"

namespace seareq::sampling {

enum class SamplingMethod {
  ihs,     // improved distributed hypercube sampling (ihs.hpp), the default
  lhs,     // plain random Latin hypercube (lhs.hpp)
  random,  // independent uniform points (lhs.hpp, uniform_unit_points)
  sobol,   // scrambled Sobol' points (sobol.hpp), O(N) for very large N
};

// "ihs", "lhs", "random" or "sobol".
std::string_view to_string(SamplingMethod method);
// The inverse of to_string; throws seareq::InputError("method", text, "ihs, lhs, random or sobol") otherwise.
SamplingMethod parse_sampling_method(std::string_view text);

struct SamplingSpec {
  SamplingMethod method = SamplingMethod::ihs;
  int n = 300;                 // number of samples (docs/method.md §2 default)
  std::int64_t seed = 17;      // generator seed in [1, 2³¹ − 2]; 17 is the reference tests' seed
  int duplication = 5;         // IHS candidates per free slot and dimension (docs/method.md §2 default); ignored otherwise
  bool jitter = false;         // ihs/lhs: uniform point in each cell instead of its centre; ignored otherwise
};

struct SampleSet {
  int n = 0;
  int dims = 0;
  // Row-major n × dims, slot order 1 … n, in the box's units: values[i·dims + d] is sample i, parameter d.
  std::vector<double> values;
  // Integer levels 1 … n in the same layout (ihs and lhs); empty for random and sobol.
  std::vector<int> levels;
  // The generator's seed after the last draw (design and jitter), i.e. the reference's "seed out".
  std::int32_t seed_out = 0;
  // Nearest-neighbour metrics in level units, only when asked for (they cost O(n²) time in general): of
  // `levels` for ihs and lhs (the design, whatever the jitter), and of the unit-cube points scaled by n for random
  // and sobol (so all methods are comparable).
  std::optional<SpacingMetrics> metrics;

  double value(int sample, int dim) const { return values[static_cast<std::size_t>(sample) * dims + dim]; }
};

// Draws spec.n samples of the box with spec.method from one MinimalStandardRng seeded with spec.seed.
// Draw order: the design (ihs_levels / lhs_levels / uniform_unit_points / sobol_unit_points' scramble), then,
// with jitter (ihs, lhs), the map_levels_jittered draws continuing the same generator. With `with_metrics` the
// set's spacing metrics are computed too; the values never depend on it.
// Memory: O(n · dims) for the set; ihs also needs O(duplication · n · dims) scratch while drawing.
// Throws seareq::InputError naming the key: "n" (< 1, or above ihs_max_n for ihs), "duplication" (< 1, or
// duplication · n overflows an int), "seed" (outside [1, 2³¹ − 2]), "dims" or "box.<name>" (see validate_box).
// `stop` (may be null) ends an IHS draw early (see ihs_levels); the set returned then is empty (n = 0).
SampleSet draw_samples(const SamplingSpec& spec, const ParameterBox& box, bool with_metrics = false,
                       const std::atomic<bool>* stop = nullptr);

}  // namespace seareq::sampling
