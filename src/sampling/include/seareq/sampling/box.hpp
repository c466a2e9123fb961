#pragma once
// The parameter box that is sampled, and the mapping from integer levels or unit-cube points to values.

#include <span>
#include <string>
#include <vector>

#include "seareq/sampling/rng.hpp"

namespace seareq::sampling {

// One sampled parameter: values lie in [lo, hi], in `unit` (SI, or as the name says, e.g. theta0_deg).
struct ParameterRange {
  std::string name;  // identifier used in headers and configs, e.g. "l0", "theta0_deg"
  double lo = 0.0;
  double hi = 1.0;
  std::string unit;  // for display, e.g. "m", "m/s", "deg"; empty for dimensionless
};

// The box: one range per dimension, in dimension order (dimension 1 draws first in every sampler).
struct ParameterBox {
  std::vector<ParameterRange> ranges;
  int dims() const { return static_cast<int>(ranges.size()); }
};

// The paper's SLIP box (Table 1, docs/method.md §2), in the order
//   l0 ∈ [0.35, 0.40] m, u ∈ [1.5, 3.0] m/s (forward touch-down speed),
//   v ∈ [−1.75, 0.5] m/s (vertical touch-down speed, positive up), theta0_deg ∈ [35, 45] deg.
ParameterBox slip_box();

// The unit cube [0, 1]^dims with dimensionless ranges named x1 … x<dims>. Throws InputError("dims", …) if dims < 1.
ParameterBox unit_cube(int dims);

// Throws seareq::InputError naming the offending range unless the box has at least one range (key "dims") and
// every range has a non-empty name and finite lo < hi (key "box.<name>" or "box[<index>]").
void validate_box(const ParameterBox& box);

// The three mappings expect a validated box and input of box.dims() values per point (row-major); they return
// the values in the same layout, and nothing for an empty box.

// Cell-centre mapping [choice, docs/method.md §2]: level k of n in dimension d maps to lo + (k − 0.5)(hi − lo)/n.
std::vector<double> map_levels_to_centres(std::span<const int> levels, int n, const ParameterBox& box);

// Jittered mapping: level k maps to a uniform point of its cell, lo + (k − 1 + r)(hi − lo)/n, r = rng.next_unit().
// Draw order: slot 1 first, within a slot dimension 1 first (n · dims draws). Callers continue the generator
// that made the design, so the jitter is reproducible from the design's seed alone.
std::vector<double> map_levels_jittered(std::span<const int> levels, int n, const ParameterBox& box,
                                        MinimalStandardRng& rng);

// Maps unit-cube points u ∈ [0, 1] (row-major, box.dims() per point) to lo + u (hi − lo).
std::vector<double> map_unit_points(std::span<const double> unit_points, const ParameterBox& box);

}  // namespace seareq::sampling
