#pragma once
// The convergence test on the requirement (docs/method.md §7): the whole study repeated for increasing N, with
// R independent sampling designs per N (IHS seeds seed, seed + 1, ..., seed + R − 1). Per N and per refined
// bound of the final requirement (ωn always, every other parameter whose bound is a refined crossing in some
// design): the mean over the designs, their standard deviation, the relative 95 % spread 1.96·sd/|mean| (how
// far one design's bound strays), the mean bootstrap half-width, and the mean feasible (stage-3 ok) fraction.
// The chosen N is the first whose spread is below the tolerance for every tracked bound found in every design.

#include <optional>
#include <string>
#include <vector>

#include "seareq/study/pipeline.hpp"

namespace seareq::study {

struct BoundSpread {
  SeaParam param = SeaParam::omega_n;
  int found = 0;                 // designs in which it is a refined crossing
  double mean = 0.0, sd = 0.0;   // config units, over those designs
  double spread95_rel = 0.0;     // 1.96·sd/|mean|
  double mean_ci_half_width = 0.0;  // mean of (ci95_hi − ci95_lo)/2 over those designs (NaN without bootstrap)
  std::vector<double> values;    // per design (NaN where not found)
};

struct ConvergenceRow {
  int n = 0;
  std::vector<BoundSpread> bounds;  // in ConvergenceResult::params order
  double feasible_fraction = 0.0;   // mean over the designs
  bool settled = false;             // every bound found in every design with spread below the tolerance
};

struct ConvergenceResult {
  std::vector<SeaParam> params;  // the tracked bounds, ωn first
  std::vector<ConvergenceRow> rows;
  std::optional<int> chosen_n;   // empty: no N settled
  double tolerance = 0.02;
  int replicates = 5;
};

// Bounds that keep the test's work bounded: sampling.n's own range per N, and at most 20 N of 100 designs each.
inline constexpr int kMaxConvergenceN = 1000000;
inline constexpr int kMaxConvergenceCounts = 20;
inline constexpr int kMaxConvergenceReplicates = 100;

// Throws InputError (naming --n, --replicates or --tolerance) for an empty or bad list of N (each in sampling.n's
// range, and IHS's limit for the config's box), more than kMaxConvergenceCounts of them, replicates outside
// [2, kMaxConvergenceReplicates], or a tolerance that is not a finite number > 0; and for a config without rounds.
void validate_convergence(const StudyConfig& config, const std::vector<int>& sample_counts, int replicates,
                          double tolerance);

// Validates as validate_convergence, then runs the test.
ConvergenceResult run_convergence(const StudyConfig& config, const std::vector<int>& sample_counts, int replicates,
                                  double tolerance, const RunOptions& options = {});

}  // namespace seareq::study
