#pragma once
// `seareq check` (docs/method.md §5–6): does *this* actuator do the task? Every gait that is ok at stage 3 of
// the study (its sampling, Shooting K and ideal leg, exactly as run_study computes them) is run with the given
// actuators (sim::run_actuated_leg) and judged against the study's criterion.
//
// The threshold is the study's, computed by the study's own stage-5 code (pipeline.hpp: reference_point,
// criterion_threshold) for the study's first round — rmse_m: its value; reduction_min: (1 − value)·(the
// criterion's statistic — pooled, p95 or max — of the ok gaits' RMSEs at its reference point: the explicit
// criterion.reference, else the round's least demanding corner, run with the study's actuators ([actuator.*]) as
// the round runs it); a finished study's threshold (from its results) can be passed instead
// (CheckOptions::threshold_m, with its statistic).
//
// Per gait: pass = the run completed, its RMSE ≤ threshold and its spring stayed within its travel. The reason
// of a failing gait lists, separated by ';': the run's status when it failed, "tracking" (RMSE above the
// threshold), "deflection" (travel exceeded), and the limits that acted during the stance: "torque" (at the peak
// torque), "speed" (on the torque–speed line). Overall: pass = the criterion's statistic over the gaits meets the
// threshold — the study's own criterion: the same statistic over the gaits (pooled RMSE, Eq. 11, by default) —
// and no gait failed its run or exceeded its travel.

#include <array>
#include <atomic>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "seareq/sim/actuated_trial.hpp"
#include "seareq/study/config.hpp"
#include "seareq/study/stage_timing.hpp"

namespace seareq::study {

struct CheckOptions {
  int threads = 0;                      // 0: oneTBB's default
  std::optional<double> threshold_m;    // a finished study's threshold; else computed from the first round
  std::string threshold_source;         // how threshold_m was obtained (for the report)
  Statistic statistic = Statistic::pooled;  // the statistic threshold_m bounds (that round's criterion.statistic)
  // Polled before each trial (stages 1–3 and every gait, as RunOptions::cancel): once it reads true, run_check
  // throws study::Cancelled (pipeline.hpp) within one trial per thread. May be null.
  const std::atomic<bool>* cancel = nullptr;
  // The stage cache (io/stage_cache.hpp), or none: what depends only on the study config — stages 1–3 and the
  // first round's threshold trials — is taken from it when found there and stored in it otherwise; the gaits
  // run with the given actuators always run. Its key must identify the config and the build that computed it.
  // The result is the same bit for bit either way.
  class ChunkStore* store = nullptr;
};

struct GaitCheck {
  int id = 0;                           // the sample's 1-based id, as in samples.csv
  double stance_time_s = 0.0;
  sim::SeaStatus status = sim::SeaStatus::ok;
  double rmse_m = 0.0;
  bool pass = false;
  std::string reason;                   // "" when it passes
  std::array<sim::JointUsage, 3> usage{};
};

struct CheckResult {
  int links = 3;                        // the leg's links: a two-link leg has no ankle (sim::has_joint), and its
                                        // result files leave the ankle out (JSON) or empty (CSV)
  double threshold_m = 0.0;
  std::string threshold_source;         // e.g. "round I: reduction_min 0.939 of 8.24 mm at its least demanding corner"
  double pooled_rmse_m = 0.0;           // Eq. 11 over the checked gaits
  Statistic statistic = Statistic::pooled;  // the criterion's statistic (the first round's, or CheckOptions')
  double statistic_m = 0.0;             // that statistic of the gaits' RMSEs: what the threshold bounds
  int n_gaits = 0, n_pass = 0;
  bool pass = false;
  std::map<std::string, int> reason_counts;  // gaits per reason token
  std::vector<GaitCheck> gaits;         // ascending id
  // Wall and CPU time of each part: "sample" and "slip+ideal_leg" (stages 1–3, as run_study names them),
  // "threshold" (the first round's reference trials; absent with CheckOptions::threshold_m), "gaits".
  std::vector<StageTiming> timings;
};

// The envelope a motor is chosen by, per joint over the checked gaits whose run completed: the largest of each
// JointUsage field (peaks, RMS spring torque, times at the bounds) and the gait that set the peak motor torque.
// For the study's requirements as well (issue 18 item 4): it needs only the gaits' usage.
struct ActuatorEnvelope {
  std::array<sim::JointUsage, 3> max{};
  std::array<int, 3> peak_motor_torque_gait{};  // id; 0 when no gait completed
};
ActuatorEnvelope actuator_envelope(const std::vector<GaitCheck>& gaits);

// Throws InputError for invalid actuators (ActuatorSet::validate) or a study without rounds and no threshold;
// study::Cancelled when options.cancel is set during the run.
CheckResult run_check(const StudyConfig& config, const sim::ActuatorSet& actuators, const CheckOptions& options = {});

// The one-line verdict a person reads.
std::string check_verdict(const CheckResult& result);

}  // namespace seareq::study
