#pragma once
// The percentile bootstrap of the frontier's crossings (docs/method.md §6): B resamples of the stage-3 ok
// samples (with replacement, as many as there are), each drawn by a counter-based generator from (seed,
// resample index), so they never depend on the thread count or the order of work; every round uses the same
// resamples. Each resample recomputes the statistic at every evaluated point of a line, the relative threshold
// at the reference point (rmse_of_round: the earlier round's threshold under that resample) and the crossing, interpolating the statistic linearly between evaluated points (interpolated_crossing).

#include <cstdint>
#include <vector>

#include "seareq/study/config.hpp"
#include "seareq/study/frontier.hpp"

namespace seareq::study {

// counts[b·m + s]: how often resample b draws sample s (Σ_s = m).
struct Resamples {
  int b = 0, m = 0;
  std::vector<int> counts;
  const int* of(int k) const { return counts.data() + static_cast<std::size_t>(k) * m; }
};
Resamples draw_resamples(int b, int m, std::uint64_t seed);
// The study's resampling seed: frontier.bootstrap_seed, or one derived from sampling.seed when that is 0.
std::uint64_t bootstrap_seed(const StudyConfig& config);

// The statistic of the resample whose counts are given (same conventions as statistic_of).
double resampled_statistic(Statistic s, const std::vector<double>& per_sample_rmse_m, const int* counts);

// The q-quantile (q in [0, 1]) with linear interpolation between order statistics (type 7); NaN when empty.
double quantile(std::vector<double> values, double q);

// Fills line.ci95_lo/hi (2.5 and 97.5 % percentiles of the resampled crossings) and bootstrap_undetermined.
// A resample without a bound transition counts as "beyond the demanding end" (the line's most demanding point
// value); thresholds_m[b] is resample b's threshold.
void bootstrap_line(FrontierLine& line, Statistic statistic, Demanding direction,
                    const std::vector<double>& thresholds_m, const Resamples& resamples);

}  // namespace seareq::study
