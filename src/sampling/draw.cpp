#include "seareq/sampling/draw.hpp"

#include <string>

#include "seareq/core/error.hpp"
#include "seareq/sampling/ihs.hpp"
#include "seareq/sampling/lhs.hpp"
#include "seareq/sampling/sobol.hpp"
#include "validate.hpp"

namespace seareq::sampling {

std::string_view to_string(SamplingMethod method) {
  switch (method) {
    case SamplingMethod::ihs: return "ihs";
    case SamplingMethod::lhs: return "lhs";
    case SamplingMethod::random: return "random";
    case SamplingMethod::sobol: return "sobol";
  }
  return "?";
}

SamplingMethod parse_sampling_method(std::string_view text) {
  for (SamplingMethod method :
       {SamplingMethod::ihs, SamplingMethod::lhs, SamplingMethod::random, SamplingMethod::sobol}) {
    if (text == to_string(method)) return method;
  }
  throw InputError("method", std::string(text), "ihs, lhs, random or sobol");
}

SampleSet draw_samples(const SamplingSpec& spec, const ParameterBox& box, bool with_metrics,
                       const std::atomic<bool>* stop) {
  // Validate everything before the first draw, so a bad spec never yields a partial result.
  validate_box(box);
  detail::require_at_least_one("n", spec.n);
  if (spec.method == SamplingMethod::ihs) detail::require_at_least_one("duplication", spec.duplication);
  MinimalStandardRng rng(spec.seed);

  SampleSet set;
  set.n = spec.n;
  set.dims = box.dims();
  if (spec.method == SamplingMethod::random || spec.method == SamplingMethod::sobol) {
    std::vector<double> unit = spec.method == SamplingMethod::random ? uniform_unit_points(set.dims, set.n, rng)
                                                                     : sobol_unit_points(set.dims, set.n, rng);
    set.values = map_unit_points(unit, box);
    if (with_metrics) {
      for (double& coordinate : unit) coordinate *= spec.n;
      set.metrics = spacing_metrics(std::span<const double>(unit), set.dims);
    }
  } else {
    set.levels = spec.method == SamplingMethod::ihs ? ihs_levels(set.dims, set.n, spec.duplication, rng, stop)
                                                    : lhs_levels(set.dims, set.n, rng);
    if (set.levels.empty()) return SampleSet{};  // stopped: no design
    set.values = spec.jitter ? map_levels_jittered(set.levels, set.n, box, rng)
                             : map_levels_to_centres(set.levels, set.n, box);
    if (with_metrics) set.metrics = spacing_metrics(std::span<const int>(set.levels), set.dims);
  }
  set.seed_out = rng.seed();
  return set;
}

}  // namespace seareq::sampling
