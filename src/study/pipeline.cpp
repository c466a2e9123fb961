#include "seareq/study/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <numeric>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"

namespace seareq::study {
namespace {

// Runs body(k) for k in [0, n) on oneTBB, reporting progress in fixed chunks from the calling thread.
template <class Body>
void parallel_indexed(const std::string& stage, long n, const RunOptions& options, Body&& body) {
  const long chunk = std::max<long>(1, std::min<long>(n, 2048));
  auto cancelled = [&options] { return options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed); };
  for (long start = 0; start < n; start += chunk) {
    const long end = std::min(n, start + chunk);
    tbb::parallel_for(start, end, [&](long k) {
      if (!cancelled()) body(k);
    });
    if (cancelled()) throw Cancelled();
    if (options.progress) options.progress(stage, end, n);
  }
}

double value_in_si(SeaParam p, double v) { return p == SeaParam::omega_n ? hz_to_rad_s(v) : v; }

actuator::SeaParams sea_params(const std::array<double, 4>& v) {
  return {value_in_si(SeaParam::omega_n, v[0]), v[1], v[2], v[3]};
}

std::vector<double> axis_values(const Axis& axis) {
  std::vector<double> values(axis.points);
  for (int k = 0; k < axis.points; ++k) {
    // Weighted form: exact at both ends and at exact midpoints (0.65, not 0.6499999999999999).
    values[k] = (axis.min.value * (axis.points - 1 - k) + axis.max.value * k) / (axis.points - 1);
  }
  values.back() = axis.max.value;
  return values;
}

// The requirement a finished round sets on `param`: its chosen corner's value, or its fixed value.
std::optional<double> round_value(const RoundResult& round, SeaParam param) {
  if (!round.ran || !round.requirement.chosen) return std::nullopt;
  if (round.spec.x.param == param) return round.requirement.chosen->x;
  if (round.spec.y.param == param) return round.requirement.chosen->y;
  for (const FixedValue& f : round.spec.fixed)
    if (f.param == param) return f.value.value;
  return std::nullopt;
}

const RoundResult* find_round(const std::vector<RoundResult>& done, const std::string& name) {
  for (const RoundResult& r : done)
    if (r.spec.name == name) return &r;
  return nullptr;
}

// Fills in the values a round takes from earlier rounds; returns the reason if one has no requirement.
std::string resolve(RoundSpec& spec, const std::vector<RoundResult>& done) {
  std::string missing;
  auto fill = [&](ValueSource& s, SeaParam p) {
    if (s.from_round.empty()) return;
    const RoundResult* r = find_round(done, s.from_round);
    const auto v = r ? round_value(*r, p) : std::nullopt;
    if (v) s.value = *v;
    else if (missing.empty()) missing = "round " + s.from_round + " set no requirement on " + std::string(key_of(p));
  };
  fill(spec.x.min, spec.x.param);
  fill(spec.x.max, spec.x.param);
  fill(spec.y.min, spec.y.param);
  fill(spec.y.max, spec.y.param);
  for (FixedValue& f : spec.fixed) fill(f.value, f.param);
  if (spec.criterion.kind == Criterion::Kind::rmse_of_round) {
    const RoundResult* r = find_round(done, spec.criterion.round);
    if (r && r->ran && r->requirement.chosen) {
      const Corner& c = *r->requirement.chosen;
      spec.criterion.value = r->grid[static_cast<std::size_t>(c.i) * r->y_values.size() + c.j].rmse_m;
    } else if (missing.empty()) {
      missing = "round " + spec.criterion.round + " has no chosen corner to compare with";
    }
  }
  return missing;
}

}  // namespace

StageClock::StageClock(std::string stage)
    : stage_(std::move(stage)), wall_start_(std::chrono::steady_clock::now()), cpu_start_(std::clock()) {}

StageTiming StageClock::stop(long trials) const {
  const auto wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  const double cpu = static_cast<double>(std::clock() - cpu_start_) / CLOCKS_PER_SEC;
  return {stage_, wall, cpu, trials};
}

slip::SlipParams slip_params_of(const sampling::SampleSet& s, int i, const sim::LegSetup& leg) {
  return {s.value(i, 0), s.value(i, 1), s.value(i, 2), deg_to_rad(s.value(i, 3)), leg.chain.body_mass_kg,
          leg.chain.gravity_m_s2};
}

void pool_rmse(const std::vector<double>& per_sample, const std::vector<int>& ids, GridPoint& point) {
  const std::size_t n = per_sample.size();
  if (n == 0) return;
  double sum_sq = 0.0;
  for (double r : per_sample) sum_sq += r * r;  // fixed order: deterministic whatever the threads
  point.rmse_m = std::sqrt(sum_sq / static_cast<double>(n));
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return per_sample[a] > per_sample[b]; });
  point.rmse_max_m = per_sample[order.front()];
  for (std::size_t k = 0; k < std::min<std::size_t>(3, n); ++k) point.worst_ids.push_back(ids[order[k]]);
  std::vector<double> sorted(per_sample);
  std::sort(sorted.begin(), sorted.end());
  const double pos = 0.95 * static_cast<double>(n - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, n - 1);
  point.rmse_p95_m = sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

StudyResult run_study(const StudyConfig& config, const RunOptions& options) {
  validate_rounds(config);
  std::optional<tbb::global_control> threads;
  if (options.threads > 0)
    threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(options.threads));

  StudyResult result;
  result.config = config;

  // Stage 1: the sampling design.
  StageClock sample_clock("sample");
  result.samples = sampling::draw_samples(config.sampling, config.box);
  result.timings.push_back(sample_clock.stop(result.samples.n));

  // Stages 2 and 3: Shooting K and the ideal leg, once per sample.
  StageClock leg_clock("slip+ideal_leg");
  const int n = result.samples.n;
  result.outcomes.resize(n);
  parallel_indexed("slip+ideal_leg", n, options, [&](long k) {
    SampleOutcome& o = result.outcomes[k];
    o.id = static_cast<int>(k) + 1;
    o.params = slip_params_of(result.samples, static_cast<int>(k), config.leg);
    o.slip = slip::shoot_k(o.params, config.shooting);
    o.leg = sim::run_ideal_leg(config.leg, o.params, o.slip);
  });
  result.timings.push_back(leg_clock.stop(n));

  std::vector<int> ok;  // indices of the samples that are ok at stage 3
  for (int k = 0; k < n; ++k) {
    const SampleOutcome& o = result.outcomes[k];
    ++result.slip_counts[std::string(slip::to_string(o.slip.status))];
    if (o.slip.status != slip::SlipStatus::ok) continue;
    if (o.slip.vaulting) ++result.vaulting;
    ++result.leg_counts[std::string(sim::to_string(o.leg.status))];
    if (o.leg.status != sim::LegStatus::ok) continue;
    ok.push_back(k);
    for (int j = 0; j < 3; ++j) {
      auto& m = result.envelopes.max;
      const auto& e = o.leg.envelope;
      if (e.peak_torque_nm[j] > m.peak_torque_nm[j]) {
        m.peak_torque_nm[j] = e.peak_torque_nm[j];
        result.envelopes.peak_torque_sample[j] = o.id;
      }
      m.rms_torque_nm[j] = std::max(m.rms_torque_nm[j], e.rms_torque_nm[j]);
      m.peak_speed_rad_s[j] = std::max(m.peak_speed_rad_s[j], e.peak_speed_rad_s[j]);
      m.peak_power_w[j] = std::max(m.peak_power_w[j], e.peak_power_w[j]);
    }
  }
  std::vector<int> ok_ids;
  for (int k : ok) ok_ids.push_back(result.outcomes[k].id);

  // Stage 4 and 5: the rounds, in order, each resolved against the ones before.
  for (const RoundSpec& spec : config.rounds) {
    RoundResult round;
    round.spec = spec;
    round.skipped_because = ok.empty() ? "no sample is ok at the ideal-leg stage" : resolve(round.spec, result.rounds);
    if (!round.skipped_because.empty()) {
      result.rounds.push_back(std::move(round));
      continue;
    }
    StageClock round_clock("round " + spec.name);
    round.ran = true;
    round.x_values = axis_values(round.spec.x);
    round.y_values = axis_values(round.spec.y);
    const std::size_t nx = round.x_values.size(), ny = round.y_values.size(), points = nx * ny;
    round.grid.resize(points);
    for (std::size_t p = 0; p < points; ++p) {
      auto& v = round.grid[p].values;
      v[static_cast<int>(round.spec.x.param)] = round.x_values[p / ny];
      v[static_cast<int>(round.spec.y.param)] = round.y_values[p % ny];
      for (const FixedValue& f : round.spec.fixed) v[static_cast<int>(f.param)] = f.value.value;
      sea_params(v).validate("rounds." + spec.name);
    }
    const std::size_t m = ok.size();
    std::vector<double> rmse(points * m, 0.0);
    std::vector<char> failed(points * m, 0);
    parallel_indexed("round " + spec.name, static_cast<long>(points * m), options, [&](long t) {
      const std::size_t p = static_cast<std::size_t>(t) / m, s = static_cast<std::size_t>(t) % m;
      const SampleOutcome& o = result.outcomes[ok[s]];
      const actuator::SeaParams sea = sea_params(round.grid[p].values);
      const sim::SeaLegTrial trial =
          sim::run_sea_leg(config.leg, {sea, sea, config.sea_initial, config.ideal_actuators_in_rounds}, o.params, o.slip, o.leg);
      rmse[t] = trial.rmse_m;
      failed[t] = trial.status != sim::SeaStatus::ok;
    });
    std::vector<double> pooled(points);
    for (std::size_t p = 0; p < points; ++p) {
      GridPoint& g = round.grid[p];
      const std::vector<double> per_sample(rmse.begin() + p * m, rmse.begin() + (p + 1) * m);
      g.n_failed = static_cast<int>(std::count(failed.begin() + p * m, failed.begin() + (p + 1) * m, 1));
      g.n_ok = static_cast<int>(m) - g.n_failed;
      pool_rmse(per_sample, ok_ids, g);
      g.per_sample_rmse_m = per_sample;
      pooled[p] = m == 0 ? NAN : g.rmse_m;
    }
    const Demanding dx = config.demanding[static_cast<int>(round.spec.x.param)];
    const Demanding dy = config.demanding[static_cast<int>(round.spec.y.param)];
    double threshold = round.spec.criterion.value;
    double reference = 0.0;
    if (round.spec.criterion.kind == Criterion::Kind::reduction_min) {
      reference = least_demanding_rmse(round.x_values, round.y_values, pooled, dx, dy);
      if (const RoundResult* base = find_round(result.rounds, round.spec.criterion.round)) {
        reference = base->requirement.reference_rmse_m;
      }
      threshold = (1.0 - round.spec.criterion.value) * reference;
    }
    round.requirement = find_requirement(round.x_values, round.y_values, pooled, dx, dy, threshold);
    round.requirement.reference_rmse_m = reference;
    result.timings.push_back(round_clock.stop(static_cast<long>(points * m)));
    result.rounds.push_back(std::move(round));
  }
  return result;
}

}  // namespace seareq::study
