#pragma once
// The staged pipeline of docs/method.md §1: sample → slip → ideal leg → SEA rounds → requirements.
// Stage 3 runs once per sample; every grid point of every round reuses its trajectories. Every sample keeps
// its status through every stage. Work runs on oneTBB and is written by index and reduced in a fixed
// order, so results do not depend on the thread count.

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <functional>
#include <map>
#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

#include "seareq/sampling/draw.hpp"
#include "seareq/study/config.hpp"
#include "seareq/study/envelope.hpp"
#include "seareq/study/frontier.hpp"
#include "seareq/study/requirements.hpp"
#include "seareq/study/stage_timing.hpp"

namespace seareq::study {

struct SampleOutcome {
  int id = 0;  // 1-based slot of the sampling design
  slip::SlipParams params{};
  slip::SlipRecord slip{};
  sim::IdealLegTrial leg{};
};

// One grid point of a round, pooled over the samples that are ok at stage 3 (Eq. 11).
struct GridPoint {
  PointValues values{};            // ωn [Hz], ξ, Ks [N·m/rad], ρ [1/s], then the swept keys
  double rmse_m = 0.0;             // sqrt(mean over samples of the per-sample mean squared error)
  double rmse_max_m = 0.0;         // largest per-sample RMSE
  double rmse_p95_m = 0.0;         // 95th percentile of the per-sample RMSE (linear interpolation)
  double statistic_m = 0.0;        // the round criterion's statistic (one of the three above)
  int n_ok = 0;                    // samples whose SEA run completed
  int n_failed = 0;                // samples whose SEA run failed (scored holding their last position)
  std::vector<int> worst_ids;      // up to 3 sample ids, worst first
  std::vector<double> per_sample_rmse_m;  // in the order of the stage-3 ok samples (ascending id)
  std::vector<int> failed_ids;     // samples whose SEA run failed here, ascending
};

struct JointEnvelopes {  // over all stage-3 ok samples, joints ankle, knee, hip
  sim::JointEnvelope max{};  // the largest per-sample peak (and RMS) per joint
  std::array<int, 3> peak_torque_sample{};  // which sample set each peak torque
};

// One point of a leg-design round (a round sweeping robot keys, docs/method.md §6): stages 2–3 run again on
// the study's samples with the point's leg, and the round named by RoundSpec::repeat (with the rounds before it
// it depends on) run on that leg.
struct DesignPoint {
  int n_slip_ok = 0;                 // gaits Shooting K found a periodic stance for
  int slip_reused = 0;               // of the samples, those whose Shooting K result was the study's own
                                     // (RunOptions::slip_from; not written, a measure of the work saved)
  int n_ok = 0;                      // gaits the ideal leg tracks (stage 3 ok)
  double reachable_fraction = 0.0;   // n_ok / samples
  JointEnvelopes envelopes{};        // over the point's ok gaits
  // The repeated round's requirement on this leg: the parameter its requirement point bounds, the refined
  // crossing (NaN without one) and why not ("" when found).
  std::string repeat_param;
  double repeat_bound = NAN;
  std::string repeat_status;         // "crossed", "holds_everywhere", "no_point", "skipped: …", "" when none
};

struct RoundResult {
  RoundSpec spec;                  // with every ValueSource resolved
  bool ran = false;
  std::string skipped_because;     // when !ran: an earlier round it depends on had no admissible corner
  std::vector<double> x_values, y_values;
  std::vector<GridPoint> grid;     // x-major: index i·ny + j
  // Grid corners (docs/method.md §6's corner rule, kept for the report's heat maps): threshold_m is the
  // criterion as a bound on the statistic, reference_rmse_m the reference point's statistic (relative only).
  RequirementResult requirement;
  // The relative criterion's reference point (also for criteria that copy it from an earlier round).
  PointValues reference_values{};
  std::vector<double> reference_per_sample_rmse_m;
  bool reference_evaluated = false;  // true: its own SEA runs (not a grid point of this round)
  std::vector<FrontierLine> frontier;  // lines along x (one per y value), then along y (one per x value)
  RequirementPoint point;              // the least demanding point of the frontier
  std::vector<double> bootstrap_thresholds_m;  // per resample (the relative threshold recomputed)
  bool design = false;                 // a leg-design round: design_points instead of SEA runs and frontier
  std::vector<DesignPoint> design_points;  // x-major, as grid (grid[p].values holds the point's keys)
};

// Measures one stage from construction to stop().
class StageClock {
 public:
  explicit StageClock(std::string stage);
  StageTiming stop(long trials) const;

 private:
  std::string stage_;
  std::chrono::steady_clock::time_point wall_start_;
  std::clock_t cpu_start_;
};

struct StudyResult {
  StudyConfig config;
  sampling::SampleSet samples;
  std::vector<SampleOutcome> outcomes;
  std::vector<RoundResult> rounds;
  JointEnvelopes envelopes;
  std::map<std::string, int> slip_counts, leg_counts;  // per status name
  int vaulting = 0;
  std::vector<int> ok_ids;  // the stage-3 ok samples, ascending: the order of every per-sample vector
  // The actuators' envelope at the requirement point (envelope.hpp), the study's last stage; nullopt when it
  // has none or RunOptions::requirement_envelope was off.
  std::optional<RequirementEnvelope> requirement_envelope;
  std::vector<StageTiming> timings;
  int slip_reused = 0;      // samples whose Shooting K result came from RunOptions::slip_from (not searched again)
};

struct RunOptions {
  int threads = 0;  // 0: oneTBB's default (all cores)
  // Called from the calling thread between chunks of work: stage name, done, total.
  std::function<void(const std::string&, long, long)> progress;
  // When set and raised (e.g. by a signal handler), the remaining trials are skipped and run_study throws
  // Cancelled: within one trial of the flag on every thread.
  const std::atomic<bool>* cancel = nullptr;
  // When set: the sampling design to run instead of drawing one (a leg-design round reuses the study's).
  const sampling::SampleSet* samples = nullptr;
  // When set (a leg-design round's inner run): a finished study on the same samples. A sample whose SLIP touchdown
  // (slip_params_of: the gait, the body mass and g) equals that study's bit for bit, under equal Shooting K
  // options, takes that study's Shooting K result instead of searching again. shoot_k is a pure function of the
  // two, so the result is the same to the bit; a leg-design point that changes only the segments (the SLIP does
  // not see them) reuses every sample, one that changes the body mass none.
  const StudyResult* slip_from = nullptr;
  // The resume journal (rank 0's; executor.hpp): finished chunks are stored in it, and chunks found in it are
  // taken from it instead of being run. Under mpirun the trials are split across the ranks (ranks.hpp) and
  // every rank returns the whole result.
  class ChunkStore* journal = nullptr;
  // Whether to run the last stage, the actuators' envelope at the requirement point (StudyResult::
  // requirement_envelope): off where nobody reads it (a leg-design point's inner run, converge's replicates).
  bool requirement_envelope = true;
};

// Thrown by run_study when RunOptions::cancel was raised.
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

StudyResult run_study(const StudyConfig& config, const RunOptions& options = {});

// The SLIP touchdown of a sample of the box (order l0, u, v, theta0_deg).
slip::SlipParams slip_params_of(const sampling::SampleSet& samples, int index, const sim::LegSetup& leg);

// The requirement a finished round sets on `param` (config units): its requirement point's value, or empty
// when it has none. As an axis end (least_demanding_end or !least_demanding_end), the parameter the point
// bounds gives its bracket's grid value on that side instead (ValueSource).
enum class ValueUse { fixed, least_demanding_end, most_demanding_end };
std::optional<double> round_value(const RoundResult& round, RoundParam param, ValueUse use = ValueUse::fixed);

// The round the final requirement on `param` comes from: the latest non-lookup round that ran, swept it and
// found a requirement point; nullptr when none did.
const RoundResult* requirement_round(const StudyResult& result, RoundParam param);

// The values run_study grids an axis with: lo + k·(hi − lo)/(n − 1), snapped to 12 significant digits, the ends
// exact.
std::vector<double> axis_values(const Axis& axis);

// Stage 5's threshold, one definition for run_study and `seareq check` (check.hpp):
// - whether a criterion gives any criterion.reference value (then it is not an earlier round's reference);
bool explicit_reference(const Criterion& criterion);
// - the point (ωn [Hz], ξ, Ks, ρ, then the swept keys: point_values) a reduction_min criterion takes its
//   reference at when it is not an earlier round's: the round's least demanding grid corner (x_values, y_values:
//   axis_values of its axes; the keys it does not sweep at the config's values) with each explicit
//   criterion.reference value over it;
PointValues reference_point(const StudyConfig& config, const RoundSpec& spec,
                                      const std::vector<double>& x_values, const std::vector<double>& y_values);
// - the threshold: rmse_m (and a resolved rmse_of_round) its value; reduction_min (1 − value)·(the criterion's
//   statistic of the reference's per-sample RMSEs), NaN without any.
double criterion_threshold(const Criterion& criterion, const std::vector<double>& reference_per_sample_rmse_m);

// Pooled statistics of per-sample RMSEs (Eq. 11): fills rmse, max, p95, worst ids of `point`.
void pool_rmse(const std::vector<double>& per_sample_rmse, const std::vector<int>& ids, GridPoint& point);

}  // namespace seareq::study
