#include "seareq/sampling/box.hpp"

#include <cmath>
#include <utility>

#include "seareq/core/error.hpp"
#include "validate.hpp"

namespace seareq::sampling {

ParameterBox slip_box() {
  return {{{"l0", 0.35, 0.40, "m"},
           {"u", 1.5, 3.0, "m/s"},
           {"v", -1.75, 0.5, "m/s"},
           {"theta0_deg", 35.0, 45.0, "deg"}}};
}

ParameterBox unit_cube(int dims) {
  detail::require_at_least_one("dims", dims);
  ParameterBox box;
  for (int d = 0; d < dims; ++d) {
    // Appending (not "x" + to_string) sidesteps a GCC 12 -Wrestrict false positive at -O3.
    std::string name = "x";
    name += std::to_string(d + 1);
    box.ranges.push_back({std::move(name), 0.0, 1.0, ""});
  }
  return box;
}

void validate_box(const ParameterBox& box) {
  detail::require_at_least_one("dims", box.dims());
  for (std::size_t d = 0; d < box.ranges.size(); ++d) {
    const ParameterRange& range = box.ranges[d];
    if (range.name.empty()) throw InputError("box[" + std::to_string(d) + "].name", "\"\"", "a non-empty name");
    if (!(std::isfinite(range.lo) && std::isfinite(range.hi) && range.lo < range.hi)) {
      throw InputError("box." + range.name, "[" + format_number(range.lo) + ", " + format_number(range.hi) + "]",
                       "finite bounds with lo < hi");
    }
  }
}

namespace {
// Both level mappings differ only in where inside cell k the value falls (offset ∈ (0, 1) from the cell's low edge).
template <typename Offset>
std::vector<double> map_levels(std::span<const int> levels, int n, const ParameterBox& box, Offset offset) {
  const std::size_t m = box.ranges.size();
  if (m == 0) return {};
  std::vector<double> values(levels.size());
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const ParameterRange& range = box.ranges[i % m];
    // Evaluated as written in docs/method.md §2, lo + (k − 0.5)(hi − lo)/n, so centres match it to the last bit.
    values[i] = range.lo + (static_cast<double>(levels[i] - 1) + offset()) * (range.hi - range.lo) / n;
  }
  return values;
}
}  // namespace

std::vector<double> map_levels_to_centres(std::span<const int> levels, int n, const ParameterBox& box) {
  return map_levels(levels, n, box, [] { return 0.5; });
}

std::vector<double> map_levels_jittered(std::span<const int> levels, int n, const ParameterBox& box,
                                        MinimalStandardRng& rng) {
  return map_levels(levels, n, box, [&rng] { return rng.next_unit(); });
}

std::vector<double> map_unit_points(std::span<const double> unit_points, const ParameterBox& box) {
  const std::size_t m = box.ranges.size();
  if (m == 0) return {};
  std::vector<double> values(unit_points.size());
  for (std::size_t i = 0; i < unit_points.size(); ++i) {
    const ParameterRange& range = box.ranges[i % m];
    values[i] = range.lo + unit_points[i] * (range.hi - range.lo);
  }
  return values;
}

}  // namespace seareq::sampling
