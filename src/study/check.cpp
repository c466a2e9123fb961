#include "seareq/study/check.hpp"

#include <cmath>
#include <cstdio>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"
#include "seareq/study/actuators.hpp"
#include "seareq/study/executor.hpp"
#include "seareq/study/pipeline.hpp"
#include "packing.hpp"

namespace seareq::study {
namespace {

std::string values_text(const StudyConfig& config, const PointValues& v) {
  std::string text = "omega_n " + format_number(v[0]) + " Hz, xi " + format_number(v[1]) + ", Ks " +
                     format_number(v[2]) + ", rho " + format_number(v[3]);
  for (std::size_t k = 0; k < config.key_params.size(); ++k)  // the keys the rounds sweep, at this point
    text += ", " + config.key_params[k].path + " " + format_number(v[4 + k]);
  return text;
}

// The first round's threshold over the ok gaits, by the study's own stage-5 code (pipeline.hpp: reference_point,
// criterion_threshold): any statistic, an explicit reference or the least demanding corner, the reference point
// run with the study's actuators ([actuator.*]) as the round runs it, across the ranks. Throws Cancelled once
// *cancel reads true (on any rank).
double first_round_threshold(const StudyConfig& config, const StudyResult& stages, const std::vector<int>& ok,
                             const std::atomic<bool>* cancel, ChunkStore* store, std::string& source,
                             bool& from_store) {
  if (config.rounds.empty()) {
    throw InputError("CONFIG", "a study without rounds", "a study with a round (its criterion is the threshold)");
  }
  const RoundSpec& round = config.rounds.front();
  const Criterion& criterion = round.criterion;
  if (criterion.kind != Criterion::Kind::reduction_min) {
    char mm[32];  // in the verdict's unit too: "rmse_m 8e-04" alone beside "threshold 0.8 mm" reads as another number
    std::snprintf(mm, sizeof mm, "%.4g mm", criterion.value * 1e3);
    source = "round " + round.name + ": rmse_m " + format_number(criterion.value) + " (" +
             std::string(to_string(criterion.statistic)) + " RMSE at most " + mm + ")";
    return criterion_threshold(criterion, {});
  }
  // The first round cannot refer to an earlier one: its reference is explicit or its least demanding corner
  // (with every swept key: an actuator or controller key the round sweeps takes its corner's value).
  const PointValues v = reference_point(config, round, axis_values(round.x), axis_values(round.y));
  const std::string context = "rounds." + round.name + (explicit_reference(criterion) ? ".criterion.reference" : "");
  actuator::SeaParams{hz_to_rad_s(v[0]), v[1], v[2], v[3]}.validate(context);
  const PointTrials trials(config, v, context);  // the study's actuators at that point, as the round runs them
  std::vector<double> per_sample(ok.size());
  const TrialExecutor executor({cancel, {}, store});  // across the ranks; throws Cancelled
  executor.run(
      "threshold", static_cast<long>(ok.size()), kTrialChunk,
      [&](long s) {
        const SampleOutcome& o = stages.outcomes[ok[s]];
        per_sample[s] = trials.run(o.id, o.params, o.slip, o.leg).rmse_m;
      },
      [&](long s, Packer& p) { p.put(per_sample[s]); }, [&](long s, Unpacker& u) { per_sample[s] = u.get(); });
  from_store = executor.reused_chunks() > 0;
  const double threshold = criterion_threshold(criterion, per_sample);
  char text[96];
  std::snprintf(text, sizeof text, "%.4g mm", statistic_of(criterion.statistic, per_sample) * 1e3);
  source = "round " + round.name + ": reduction_min " + format_number(criterion.value) + " of the " +
           std::string(to_string(criterion.statistic)) + " RMSE " + text + " at " + values_text(config, v) +
           (explicit_reference(criterion) ? " (criterion.reference)" : " (least demanding corner)");
  return threshold;
}

void judge(const sim::ActuatorSet& actuators, double threshold_m, GaitCheck& g) {
  std::vector<std::string> reasons;
  if (g.status != sim::SeaStatus::ok) reasons.emplace_back(sim::to_string(g.status));
  if (!(g.rmse_m <= threshold_m)) reasons.emplace_back("tracking");
  bool torque = false, speed = false, deflection = false;
  for (int j = 0; j < 3; ++j) {
    const actuator::ActuatorLimits& l = actuators.joints[j].limits();
    torque = torque || g.usage[j].peak_torque_s > 0.0;
    speed = speed || g.usage[j].torque_speed_s > 0.0;
    deflection = deflection || (l.max_deflection_rad > 0.0 && g.usage[j].peak_deflection_rad > l.max_deflection_rad);
  }
  if (deflection) reasons.emplace_back("deflection");
  g.pass = reasons.empty();
  if (g.pass) return;
  if (torque) reasons.emplace_back("torque");
  if (speed) reasons.emplace_back("speed");
  for (const std::string& r : reasons) g.reason.append(g.reason.empty() ? "" : ";").append(r);
}

}  // namespace

CheckResult run_check(const StudyConfig& config, const sim::ActuatorSet& actuators, const CheckOptions& options) {
  actuators.validate();
  std::optional<tbb::global_control> threads;
  if (options.threads > 0)
    threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(options.threads));

  // Stages 1–3 exactly as the study runs them.
  StudyConfig stages_only = config;
  stages_only.rounds.clear();
  RunOptions run_options;
  run_options.threads = options.threads;
  run_options.cancel = options.cancel;
  run_options.journal = options.store;  // stages 1–3 depend on the config only: cached
  const StudyResult stages = run_study(stages_only, run_options);
  std::vector<int> ok;
  for (int k = 0; k < static_cast<int>(stages.outcomes.size()); ++k)
    if (stages.outcomes[k].slip.status == slip::SlipStatus::ok && stages.outcomes[k].leg.status == sim::LegStatus::ok)
      ok.push_back(k);
  // No gait to check: a verdict over none would be a PASS or FAIL of nothing, against a threshold of nothing
  // (a reduction_min criterion's reference RMSE over no gait is not a number).
  if (ok.empty())
    throw InputError("CONFIG", "a study none of whose " + std::to_string(stages.outcomes.size()) +
                                   " samples is an ok gait (SLIP and ideal-leg stages)",
                     "a study with at least one ok gait to check the actuator on (e.g. a larger sampling.n)");

  CheckResult result;
  result.links = config.leg.chain.link_count();
  result.timings = stages.timings;
  if (options.threshold_m) {
    result.threshold_m = *options.threshold_m;
    result.threshold_source = options.threshold_source;
    result.statistic = options.statistic;
  } else {
    const StageClock clock("threshold");
    bool from_store = false;
    result.threshold_m = first_round_threshold(config, stages, ok, options.cancel, options.store,
                                               result.threshold_source, from_store);
    result.statistic = config.rounds.front().criterion.statistic;
    result.timings.push_back(clock.stop(static_cast<long>(ok.size())));
    result.timings.back().from_store = from_store;
  }

  const StageClock gaits_clock("gaits");
  result.gaits.resize(ok.size());
  const TrialExecutor executor({options.cancel, {}, nullptr});  // across the ranks; throws Cancelled
  executor.run(
      "gaits", static_cast<long>(ok.size()), kTrialChunk,
      [&](long s) {
        const SampleOutcome& o = stages.outcomes[ok[s]];
        // The sensors' noise is keyed by (study seed, sample id, grid point 0): the same whatever the threads.
        const actuator::NoiseKey noise{static_cast<std::uint64_t>(config.sampling.seed),
                                       static_cast<std::uint64_t>(o.id), 0};
        const sim::ActuatedLegTrial trial =
            sim::run_actuated_leg(config.leg, actuators, o.params, o.slip, o.leg, true, noise);
        GaitCheck& g = result.gaits[s];
        g.status = trial.status;
        g.rmse_m = trial.rmse_m;
        g.usage = trial.usage;
      },
      [&](long s, Packer& p) {
        const GaitCheck& g = result.gaits[s];
        p.put_int(static_cast<long>(g.status));
        p.put(g.rmse_m);
        pack_usage(p, g.usage);
      },
      [&](long s, Unpacker& u) {
        GaitCheck& g = result.gaits[s];
        g.status = static_cast<sim::SeaStatus>(u.get_int());
        g.rmse_m = u.get();
        unpack_usage(u, g.usage);
      });
  for (std::size_t s = 0; s < ok.size(); ++s) {
    GaitCheck& g = result.gaits[s];
    const SampleOutcome& o = stages.outcomes[ok[s]];
    g.id = o.id;
    g.stance_time_s = o.leg.stance_time_s;
    judge(actuators, result.threshold_m, g);
  }
  result.timings.push_back(gaits_clock.stop(static_cast<long>(ok.size())));

  // Pooled in id order, as the study pools (fixed order, whatever the threads).
  std::vector<double> per_sample;
  std::vector<int> ids;
  bool hard_failure = false;
  for (const GaitCheck& g : result.gaits) {
    per_sample.push_back(g.rmse_m);
    ids.push_back(g.id);
    if (g.pass) ++result.n_pass;
    hard_failure = hard_failure || g.status != sim::SeaStatus::ok || g.reason.find("deflection") != std::string::npos;
    std::size_t start = 0;
    while (!g.reason.empty() && start <= g.reason.size()) {
      const std::size_t end = std::min(g.reason.find(';', start), g.reason.size());
      ++result.reason_counts[g.reason.substr(start, end - start)];
      start = end + 1;
    }
  }
  result.n_gaits = static_cast<int>(result.gaits.size());
  GridPoint pooled;
  pool_rmse(per_sample, ids, pooled);
  result.pooled_rmse_m = pooled.rmse_m;
  result.statistic_m = statistic_of(result.statistic, per_sample);  // the criterion's own statistic
  result.pass = result.n_gaits > 0 && result.statistic_m <= result.threshold_m && !hard_failure;
  return result;
}

ActuatorEnvelope actuator_envelope(const std::vector<GaitCheck>& gaits) {
  ActuatorEnvelope env;
  for (const GaitCheck& g : gaits) {
    if (g.status != sim::SeaStatus::ok) continue;
    for (int j = 0; j < 3; ++j) {
      sim::JointUsage& m = env.max[j];
      const sim::JointUsage& u = g.usage[j];
      if (u.peak_motor_torque_nm > m.peak_motor_torque_nm || env.peak_motor_torque_gait[j] == 0) {
        m.peak_motor_torque_nm = u.peak_motor_torque_nm;
        env.peak_motor_torque_gait[j] = g.id;
      }
      m.peak_motor_speed_rad_s = std::max(m.peak_motor_speed_rad_s, u.peak_motor_speed_rad_s);
      m.peak_deflection_rad = std::max(m.peak_deflection_rad, u.peak_deflection_rad);
      m.peak_spring_torque_nm = std::max(m.peak_spring_torque_nm, u.peak_spring_torque_nm);
      m.rms_spring_torque_nm = std::max(m.rms_spring_torque_nm, u.rms_spring_torque_nm);
      m.peak_torque_s = std::max(m.peak_torque_s, u.peak_torque_s);
      m.torque_speed_s = std::max(m.torque_speed_s, u.torque_speed_s);
    }
  }
  return env;
}

std::string check_verdict(const CheckResult& r) {
  char head[200];
  std::snprintf(head, sizeof head, "%s: %s RMSE %.4g mm %s threshold %.4g mm; %d of %d gaits within it",
                r.pass ? "PASS" : "FAIL", std::string(to_string(r.statistic)).c_str(), r.statistic_m * 1e3,
                r.statistic_m <= r.threshold_m ? "<=" : ">", r.threshold_m * 1e3, r.n_pass, r.n_gaits);
  std::string out = head;
  if (!r.reason_counts.empty()) {
    out += " (failing: ";
    bool first = true;
    for (const auto& [reason, count] : r.reason_counts) {
      out.append(first ? "" : ", ").append(reason).append(" ").append(std::to_string(count));
      first = false;
    }
    out += ")";
  }
  return out;
}

}  // namespace seareq::study
