#pragma once
// The convergence test of docs/method.md §7 (the paper's choice of N = 300): repeat stages 1–4 for increasing N
// with a coarse round I (its first round, reduced to the 2 × 2 corners of its ranges) and watch the metrics
// settle. The chosen N is the first after which every metric's relative change stays below the tolerance.

#include <optional>
#include <string>
#include <vector>

#include "seareq/study/pipeline.hpp"

namespace seareq::study {

struct ConvergenceRow {
  int n = 0;
  std::vector<double> metrics;        // in the order of ConvergenceResult::metric_names
  std::vector<double> relative_change;  // against the previous row (empty for the first)
};

struct ConvergenceResult {
  std::vector<std::string> metric_names;
  std::vector<ConvergenceRow> rows;
  std::optional<int> chosen_n;  // empty: no N after which every change stays below the tolerance
  double tolerance = 0.01;
};

ConvergenceResult run_convergence(const StudyConfig& config, const std::vector<int>& sample_counts,
                                  double tolerance, const RunOptions& options = {});

}  // namespace seareq::study
