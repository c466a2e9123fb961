#include "seareq/study/converge.hpp"

#include <algorithm>
#include <cmath>

#include "seareq/core/error.hpp"

namespace seareq::study {
namespace {

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

ConvergenceResult run_convergence(const StudyConfig& config, const std::vector<int>& sample_counts, double tolerance,
                                  const RunOptions& options) {
  if (config.rounds.empty()) throw InputError("rounds", "(none)", "at least one round for the convergence test");
  if (sample_counts.empty()) throw InputError("--n", "(empty)", "a list of sample counts, e.g. 25,50,100");
  if (!(tolerance > 0.0)) throw InputError("--tolerance", format_number(tolerance), "a relative change > 0");
  for (int n : sample_counts)
    if (n < 2) throw InputError("--n", std::to_string(n), "sample counts of at least 2");

  StudyConfig coarse = config;
  coarse.rounds.resize(1);
  RoundSpec& round = coarse.rounds[0];
  round.x.points = round.y.points = 2;

  ConvergenceResult result;
  result.tolerance = tolerance;
  const std::string x = std::string(key_of(round.x.param)), y = std::string(key_of(round.y.param));
  result.metric_names = {"k_opt_mean_n_per_m", "k_opt_std_n_per_m", "leg_ok_fraction"};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      result.metric_names.push_back("rmse_m@" + x + (i ? "=max" : "=min") + "," + y + (j ? "=max" : "=min"));

  for (int n : sample_counts) {
    coarse.sampling.n = n;
    const StudyResult study = run_study(coarse, options);
    std::vector<double> k;
    for (const SampleOutcome& o : study.outcomes)
      if (o.slip.status == slip::SlipStatus::ok) k.push_back(o.slip.k_opt_n_per_m);
    const int leg_ok = study.leg_counts.contains("ok") ? study.leg_counts.at("ok") : 0;
    // No sample to pool: the RMSE metrics do not exist (never report them as 0).
    if (leg_ok == 0)
      throw InputError("--n", std::to_string(n),
                       "sample counts at which some sample is ok at the ideal-leg stage (none of these is; "
                       "the RMSE metrics are undefined)");
    ConvergenceRow row{n, {mean(k), stddev(k), static_cast<double>(leg_ok) / n}, {}};
    for (const GridPoint& g : study.rounds[0].grid) row.metrics.push_back(g.rmse_m);
    if (!result.rows.empty()) {
      const auto& previous = result.rows.back().metrics;
      for (std::size_t m = 0; m < row.metrics.size(); ++m) {
        const double scale = std::max(std::fabs(previous[m]), 1e-300);
        row.relative_change.push_back(std::fabs(row.metrics[m] - previous[m]) / scale);
      }
    }
    result.rows.push_back(std::move(row));
  }
  // The first N after which every later change stays below the tolerance.
  for (std::size_t r = 0; r + 1 < result.rows.size(); ++r) {
    bool settled = true;
    for (std::size_t later = r + 1; later < result.rows.size() && settled; ++later)
      for (double c : result.rows[later].relative_change) settled = settled && c < tolerance;
    if (settled) {
      result.chosen_n = result.rows[r].n;
      break;
    }
  }
  return result;
}

}  // namespace seareq::study
