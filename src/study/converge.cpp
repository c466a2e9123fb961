#include "seareq/study/converge.hpp"

#include <algorithm>
#include <cmath>

#include "seareq/core/error.hpp"
#include "seareq/sampling/ihs.hpp"

namespace seareq::study {

void validate_convergence(const StudyConfig& config, const std::vector<int>& sample_counts, int replicates,
                          double tolerance) {
  if (config.rounds.empty()) throw InputError("rounds", "(none)", "at least one round for the convergence test");
  if (sample_counts.empty()) throw InputError("--n", "(empty)", "a list of sample counts, e.g. 25,50,100");
  if (sample_counts.size() > static_cast<std::size_t>(kMaxConvergenceCounts))
    throw InputError("--n", std::to_string(sample_counts.size()) + " counts",
                     "at most " + std::to_string(kMaxConvergenceCounts) + " sample counts");
  if (!(tolerance > 0.0) || !std::isfinite(tolerance))  // JSON has no infinity for converge.json's tolerance
    throw InputError("--tolerance", format_number(tolerance), "a finite relative spread > 0");
  if (replicates < 2 || replicates > kMaxConvergenceReplicates)
    throw InputError("--replicates", std::to_string(replicates),
                     "2 to " + std::to_string(kMaxConvergenceReplicates) + " designs per N");
  // Each N is a study's sampling.n: its range, and IHS's own limit, checked for all before the first runs.
  const int most = config.sampling.method == sampling::SamplingMethod::ihs
                       ? std::min(kMaxConvergenceN, sampling::ihs_max_n(config.box.dims()))
                       : kMaxConvergenceN;
  for (int n : sample_counts)
    if (n < 2 || n > most)
      throw InputError("--n", std::to_string(n), "sample counts in [2, " + std::to_string(most) + "] (sampling.n" +
                                                     (most < kMaxConvergenceN ? ", and IHS's limit in these dimensions)" : ")"));
}

ConvergenceResult run_convergence(const StudyConfig& config, const std::vector<int>& sample_counts, int replicates,
                                  double tolerance, const RunOptions& options) {
  validate_convergence(config, sample_counts, replicates, tolerance);

  ConvergenceResult result;
  result.tolerance = tolerance;
  result.replicates = replicates;
  // Per N and design: the refined bound (and its interval) on each parameter, NaN where none.
  struct Design {
    std::array<double, 4> bound, half_width;
    double feasible;
  };
  RunOptions replicate_options = options;
  replicate_options.requirement_envelope = false;  // the bounds alone are compared
  std::vector<std::vector<Design>> designs;
  std::array<bool, 4> tracked{true, false, false, false};
  for (int n : sample_counts) {
    std::vector<Design> row;
    for (int r = 0; r < replicates; ++r) {
      StudyConfig c = config;
      c.sampling.n = n;
      c.sampling.seed = 1 + (config.sampling.seed - 1 + r) % 2147483646;
      const StudyResult study = run_study(c, replicate_options);
      Design d{};
      d.bound.fill(NAN);
      d.half_width.fill(NAN);
      for (SeaParam p : kSeaParams) {
        const RoundResult* round = requirement_round(study, p);
        if (round == nullptr) continue;
        const FrontierLine& line = round->frontier[static_cast<std::size_t>(round->point.line)];
        if (line.param != p || !line.refined()) continue;
        d.bound[static_cast<int>(p)] = line.crossing;
        d.half_width[static_cast<int>(p)] = 0.5 * (line.ci95_hi - line.ci95_lo);
        tracked[static_cast<int>(p)] = true;
      }
      const int ok = study.leg_counts.contains("ok") ? study.leg_counts.at("ok") : 0;
      d.feasible = static_cast<double>(ok) / n;
      row.push_back(d);
    }
    designs.push_back(std::move(row));
  }
  for (SeaParam p : kSeaParams)
    if (tracked[static_cast<int>(p)]) result.params.push_back(p);

  for (std::size_t k = 0; k < sample_counts.size(); ++k) {
    ConvergenceRow row;
    row.n = sample_counts[k];
    row.settled = true;
    for (const Design& d : designs[k]) row.feasible_fraction += d.feasible / replicates;
    for (SeaParam p : result.params) {
      BoundSpread b;
      b.param = p;
      double sum = 0.0, half = 0.0;
      for (const Design& d : designs[k]) {
        const double v = d.bound[static_cast<int>(p)];
        b.values.push_back(v);
        if (std::isnan(v)) continue;
        ++b.found;
        sum += v;
        half += d.half_width[static_cast<int>(p)];
      }
      b.mean = b.found > 0 ? sum / b.found : NAN;
      b.mean_ci_half_width = b.found > 0 ? half / b.found : NAN;
      double ss = 0.0;
      for (double v : b.values)
        if (!std::isnan(v)) ss += (v - b.mean) * (v - b.mean);
      b.sd = b.found > 1 ? std::sqrt(ss / (b.found - 1)) : NAN;
      b.spread95_rel = 1.96 * b.sd / std::fabs(b.mean);
      row.settled = row.settled && b.found == replicates && b.spread95_rel < tolerance;
      row.bounds.push_back(std::move(b));
    }
    if (row.settled && !result.chosen_n) result.chosen_n = row.n;
    result.rows.push_back(std::move(row));
  }
  return result;
}

}  // namespace seareq::study
