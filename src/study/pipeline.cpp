#include "seareq/study/pipeline.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <numeric>

#include <atomic>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"
#include "seareq/study/bootstrap.hpp"
#include "seareq/study/envelope.hpp"
#include "seareq/study/executor.hpp"
#include "seareq/study/ranks.hpp"
#include "packing.hpp"

namespace seareq::study {
namespace {

double value_in_si(SeaParam p, double v) { return p == SeaParam::omega_n ? hz_to_rad_s(v) : v; }

actuator::SeaParams sea_params(const PointValues& v) {
  return {value_in_si(SeaParam::omega_n, v[0]), v[1], v[2], v[3]};
}

const RoundResult* find_round(const std::vector<RoundResult>& done, const std::string& name) {
  for (const RoundResult& r : done)
    if (r.spec.name == name) return &r;
  return nullptr;
}

// Fills in the values a round takes from earlier rounds; returns the reason if one has no requirement.
std::string resolve(RoundSpec& spec, const std::vector<RoundResult>& done, const StudyConfig& config) {
  const auto& demanding = config.demanding;
  std::string missing;
  auto fill = [&](ValueSource& s, RoundParam p, ValueUse use) {
    if (s.from_round.empty()) return;
    const RoundResult* r = find_round(done, s.from_round);
    const auto v = r ? round_value(*r, p, use) : std::nullopt;
    if (v) s.value = *v;
    else if (missing.empty()) missing = "round " + s.from_round + " set no requirement on " + key_of(config, p);
  };
  for (Axis* axis : {&spec.x, &spec.y}) {
    const bool higher = demanding[static_cast<int>(axis->param)] == Demanding::higher;
    fill(axis->min, axis->param, higher ? ValueUse::least_demanding_end : ValueUse::most_demanding_end);
    fill(axis->max, axis->param, higher ? ValueUse::most_demanding_end : ValueUse::least_demanding_end);
  }
  for (FixedValue& f : spec.fixed) fill(f.value, f.param, ValueUse::fixed);
  if (spec.criterion.kind == Criterion::Kind::rmse_of_round) {
    const RoundResult* r = find_round(done, spec.criterion.round);
    if (r && r->ran) spec.criterion.value = r->requirement.threshold_m;
    else if (missing.empty()) missing = "round " + spec.criterion.round + " did not run, so it has no threshold";
  }
  if (missing.empty() && !(spec.x.min.value < spec.x.max.value))
    missing = "its " + key_of(config, spec.x.param) + " range from earlier rounds is empty";
  if (missing.empty() && !(spec.y.min.value < spec.y.max.value))
    missing = "its " + key_of(config, spec.y.param) + " range from earlier rounds is empty";
  return missing;
}

// The SEA runs the study has made, by point (ωn [Hz], ξ, Ks, ρ), so that no point is run twice: round II's
// grid shares three of its five ωn columns with round I's, and a refining round's lines pass through the
// earlier round's refinement runs. Written only between parallel stages, so what a stage finds in it never
// depends on the schedule (and the runs are deterministic, so a stored point equals a new run bit for bit).
struct EvaluatedPoint {
  std::vector<double> per_sample_rmse_m;
  std::vector<int> failed_ids;
};
// Keyed by every round parameter's value (the swept keys' too): a point's actuators and noise depend on
// the config and these values alone, so a stored point is never reused for another actuator or controller.
using EvaluationCache = std::map<PointValues, EvaluatedPoint>;

// Runs every stage-3 ok sample's SEA trial at one point (in parallel, written by index), or takes the point
// from the cache.
class PointEvaluator {
 public:
  PointEvaluator(const StudyConfig& config, const std::vector<SampleOutcome>& outcomes, const std::vector<int>& ok,
                 const EvaluationCache& cache)
      : config_(config), outcomes_(outcomes), ok_(ok), cache_(cache) {}

  // On this rank's threads; trials grows by the SEA runs made (0 for a point from the cache).
  LineEvaluation operator()(const PointValues& values, long& trials_run) const {
    const std::size_t m = ok_.size();
    LineEvaluation e;
    if (const auto known = cache_.find(values); known != cache_.end()) {
      e.per_sample_rmse_m = known->second.per_sample_rmse_m;
      e.failed_ids = known->second.failed_ids;
      return e;
    }
    e.per_sample_rmse_m.assign(m, 0.0);
    std::vector<char> failed(m, 0);
    const PointTrials trials(config_, values);
    tbb::parallel_for(std::size_t{0}, m, [&](std::size_t s) {
      const SampleOutcome& o = outcomes_[ok_[s]];
      const PointTrials::Outcome trial = trials.run(o.id, o.params, o.slip, o.leg);
      e.per_sample_rmse_m[s] = trial.rmse_m;
      failed[s] = trial.status != sim::SeaStatus::ok;
    });
    for (std::size_t s = 0; s < m; ++s)
      if (failed[s]) e.failed_ids.push_back(outcomes_[ok_[s]].id);
    trials_run += static_cast<long>(m);
    return e;
  }

  // The same, its samples split across the ranks by the executor (every rank calls it, as one stage).
  LineEvaluation across_ranks(const PointValues& values, const TrialExecutor& executor,
                              const std::string& stage, long& trials_run) const {
    const std::size_t m = ok_.size();
    if (cache_.contains(values)) return (*this)(values, trials_run);
    LineEvaluation e;
    e.per_sample_rmse_m.assign(m, 0.0);
    std::vector<char> failed(m, 0);
    const PointTrials point(config_, values);
    executor.run(
        stage, static_cast<long>(m), kTrialChunk,
        [&](long s) {
          const SampleOutcome& o = outcomes_[ok_[s]];
          const PointTrials::Outcome trial = point.run(o.id, o.params, o.slip, o.leg);
          e.per_sample_rmse_m[s] = trial.rmse_m;
          failed[s] = trial.status != sim::SeaStatus::ok;
        },
        [&](long s, Packer& p) { p.put(e.per_sample_rmse_m[s]), p.put_int(failed[s]); },
        [&](long s, Unpacker& u) { e.per_sample_rmse_m[s] = u.get(), failed[s] = static_cast<char>(u.get_int()); });
    for (std::size_t s = 0; s < m; ++s)
      if (failed[s]) e.failed_ids.push_back(outcomes_[ok_[s]].id);
    trials_run += static_cast<long>(m);
    return e;
  }

 private:
  const StudyConfig& config_;
  const std::vector<SampleOutcome>& outcomes_;
  const std::vector<int>& ok_;
  const EvaluationCache& cache_;
};


// The statistic without the failed runs decides otherwise than with them (docs/method.md §5 scores a failed
// run holding its last position; the flag says whose runs decided the verdict).
void flag_failed(LineEvaluation& e, Statistic statistic, double threshold, const std::vector<int>& ok_ids) {
  e.decided_by_failed = false;
  if (e.failed_ids.empty()) return;
  std::vector<double> kept;
  for (std::size_t s = 0, f = 0; s < ok_ids.size(); ++s) {
    while (f < e.failed_ids.size() && e.failed_ids[f] < ok_ids[s]) ++f;
    if (f < e.failed_ids.size() && e.failed_ids[f] == ok_ids[s]) continue;
    kept.push_back(e.per_sample_rmse_m[s]);
  }
  const bool with = e.statistic_m <= threshold;
  const bool without = kept.empty() ? !with : statistic_of(statistic, kept) <= threshold;
  e.decided_by_failed = with != without;
}

// The round's lines: along x at every y value, then along y at every x value, each with its grid points.
std::vector<FrontierLine> grid_lines(const RoundResult& round) {
  std::vector<FrontierLine> lines;
  const std::size_t nx = round.x_values.size(), ny = round.y_values.size();
  const auto point = [&](std::size_t i, std::size_t j, double value) {
    const GridPoint& g = round.grid[i * ny + j];
    LineEvaluation e;
    e.value = value;
    e.statistic_m = g.statistic_m;
    e.per_sample_rmse_m = g.per_sample_rmse_m;
    e.failed_ids = g.failed_ids;
    e.on_grid = true;
    return e;
  };
  for (std::size_t j = 0; j < ny; ++j) {
    FrontierLine line;
    line.param = round.spec.x.param;
    line.fixed_param = round.spec.y.param;
    line.fixed_value = round.y_values[j];
    line.fixed_index = static_cast<int>(j);
    for (std::size_t i = 0; i < nx; ++i) line.points.push_back(point(i, j, round.x_values[i]));
    lines.push_back(std::move(line));
  }
  for (std::size_t i = 0; i < nx; ++i) {
    FrontierLine line;
    line.param = round.spec.y.param;
    line.fixed_param = round.spec.x.param;
    line.fixed_value = round.x_values[i];
    line.fixed_index = static_cast<int>(i);
    for (std::size_t j = 0; j < ny; ++j) line.points.push_back(point(i, j, round.y_values[j]));
    lines.push_back(std::move(line));
  }
  return lines;
}

// A point on a line: the round's grid point values (its fixed values, the keys it does not sweep) with the
// line's two swept values.
PointValues values_on(const RoundResult& round, const FrontierLine& line, double v) {
  PointValues values = round.grid.front().values;
  values[static_cast<int>(line.fixed_param)] = line.fixed_value;
  values[static_cast<int>(line.param)] = v;
  return values;
}

void sort_points(FrontierLine& line) {
  std::stable_sort(line.points.begin(), line.points.end(),
                   [](const LineEvaluation& a, const LineEvaluation& b) { return a.value < b.value; });
}

// Stores a round's new runs (its grid is stored as it is run).
void remember(EvaluationCache& cache, const RoundResult& round) {
  for (const FrontierLine& line : round.frontier) {
    for (const LineEvaluation& e : line.points) {
      if (e.on_grid) continue;
      cache.try_emplace(values_on(round, line, e.value), EvaluatedPoint{e.per_sample_rmse_m, e.failed_ids});
    }
  }
}

// The points already run on a line strictly between two of its values, with this round's statistic.
std::vector<LineEvaluation> known_on(const EvaluationCache& cache, const RoundResult& round, const FrontierLine& line,
                                     double lo, double hi, Statistic statistic) {
  std::vector<LineEvaluation> out;
  const PointValues on = values_on(round, line, 0.0);
  const int p = static_cast<int>(line.param);
  for (const auto& [values, point] : cache) {
    bool same_line = true;
    for (int k = 0; k < kMaxRoundParams; ++k) same_line = same_line && (k == p || values[k] == on[k]);
    if (!same_line || !(values[p] > std::min(lo, hi) && values[p] < std::max(lo, hi))) continue;
    LineEvaluation e;
    e.value = values[p];
    e.per_sample_rmse_m = point.per_sample_rmse_m;
    e.failed_ids = point.failed_ids;
    e.statistic_m = statistic_of(statistic, e.per_sample_rmse_m);
    out.push_back(std::move(e));
  }
  return out;
}

// Brackets every line on its grid points and refines its crossing by new SEA runs. The lines are refined one
// after the other, each point's samples split across the ranks and threads by the executor (a journal stage of
// its own: "round NAME frontier line L point K"): a line's points depend on each other, and lines cost unlike
// amounts (three to eight points in bench/mpi_speedup.toml), so splitting by line left a rank idle while
// another refined its last lines.
// Every rank follows every line, so the result does not depend on the schedule. Returns the SEA trials run.
long find_frontier(RoundResult& round, const StudyConfig& config, const PointEvaluator& evaluate,
                   const EvaluationCache& cache, const TrialExecutor& executor) {
  const Statistic statistic = round.spec.criterion.statistic;
  const double threshold = round.requirement.threshold_m;
  round.frontier = grid_lines(round);
  std::vector<long> line_trials(round.frontier.size(), 0);
  // Every rank brackets every line on its grid points (no SEA runs); only the lines that cross are refined.
  std::vector<Bracket> brackets;
  std::vector<std::size_t> crossed;
  for (std::size_t l = 0; l < round.frontier.size(); ++l) {
    FrontierLine& line = round.frontier[l];
    std::vector<double> stat;
    for (const LineEvaluation& p : line.points) stat.push_back(p.statistic_m);
    const Bracket b = find_bracket(stat, threshold, config.demanding[static_cast<int>(line.param)]);
    brackets.push_back(b);
    line.status = b.status;
    line.sign_changes = b.sign_changes;
    if (b.status == LineStatus::holds_everywhere)
      line.crossing = line.grid_holding = line.grid_failing = line.points[b.holding].value;
    if (line.refined()) crossed.push_back(l);
  }
  const TrialExecutor points = executor.without_progress();  // progress by line, below
  const auto refine = [&](long index) {
    const std::size_t l = crossed[static_cast<std::size_t>(index)];
    FrontierLine& line = round.frontier[l];
    const Demanding d = config.demanding[static_cast<int>(line.param)];
    const Bracket& b = brackets[l];
    std::vector<double> stat;
    for (const LineEvaluation& p : line.points) stat.push_back(p.statistic_m);
    line.grid_holding = line.points[b.holding].value;
    line.grid_failing = line.points[b.failing].value;
    // Earlier rounds' runs inside the bracket narrow it: the transition nearest the demanding end among them.
    std::vector<LineEvaluation> inside =
        known_on(cache, round, line, line.grid_holding, line.grid_failing, statistic);
    std::vector<double> values{line.grid_holding, line.grid_failing}, stat_in{stat[b.holding], stat[b.failing]};
    for (const LineEvaluation& e : inside) {
      values.push_back(e.value);
      stat_in.push_back(e.statistic_m);
    }
    std::vector<std::size_t> order(values.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](auto i, auto j) { return values[i] < values[j]; });
    std::vector<double> sorted_stat;
    for (std::size_t k : order) sorted_stat.push_back(stat_in[k]);
    const Bracket narrow = find_bracket(sorted_stat, threshold, d);
    const std::size_t h = order[static_cast<std::size_t>(narrow.holding)];
    const std::size_t f = order[static_cast<std::size_t>(narrow.failing)];
    for (LineEvaluation& e : inside) line.points.push_back(std::move(e));
    std::vector<LineEvaluation> runs;
    const auto statistic_at = [&](double v) {
      const std::string stage = "round " + round.spec.name + " frontier line " + std::to_string(l) + " point " +
                                std::to_string(runs.size());
      LineEvaluation e = evaluate.across_ranks(values_on(round, line, v), points, stage, line_trials[l]);
      e.value = v;
      e.statistic_m = statistic_of(statistic, e.per_sample_rmse_m);
      runs.push_back(std::move(e));
      return runs.back().statistic_m;
    };
    const Crossing c =
        refine_crossing(statistic_at, values[h], stat_in[h], values[f], stat_in[f], threshold, config.frontier);
    line.crossing = c.value;
    line.converged = c.converged;
    line.refine_evaluations = c.evaluations;
    for (LineEvaluation& e : runs) line.points.push_back(std::move(e));
    sort_points(line);
  };
  for (std::size_t c = 0; c < crossed.size(); ++c) {
    refine(static_cast<long>(c));
    executor.report("round " + round.spec.name + " frontier", static_cast<long>(c + 1), static_cast<long>(crossed.size()));
  }
  return std::accumulate(line_trials.begin(), line_trials.end(), 0L);
}

// Resample b's threshold: a relative criterion's recomputed at the reference; rmse_of_round's is the earlier
// round's threshold under the same resample (the resamples are shared by every round, so it is a function of
// the same drawn samples); an absolute one's is fixed.
void bootstrap_round(RoundResult& round, const std::vector<RoundResult>& done, const StudyConfig& config,
                     const Resamples& resamples) {
  const Criterion& c = round.spec.criterion;
  round.bootstrap_thresholds_m.assign(static_cast<std::size_t>(resamples.b), round.requirement.threshold_m);
  if (c.kind == Criterion::Kind::rmse_of_round) {
    const RoundResult* base = find_round(done, c.round);
    if (base != nullptr && base->bootstrap_thresholds_m.size() == round.bootstrap_thresholds_m.size())
      round.bootstrap_thresholds_m = base->bootstrap_thresholds_m;
  }
  if (c.kind == Criterion::Kind::reduction_min) {
    for (int b = 0; b < resamples.b; ++b)
      round.bootstrap_thresholds_m[b] =
          (1.0 - c.value) * resampled_statistic(c.statistic, round.reference_per_sample_rmse_m, resamples.of(b));
  }
  for (FrontierLine& line : round.frontier) {
    if (!line.refined()) continue;
    bootstrap_line(line, c.statistic, config.demanding[static_cast<int>(line.param)], round.bootstrap_thresholds_m,
                   resamples);
  }
}

// The relative criterion's reference: explicit or this round's least demanding corner (reference_point), or an
// earlier round's. Returns the SEA trials run.
long set_reference(RoundResult& round, const std::vector<RoundResult>& done, const StudyConfig& config,
                   const PointEvaluator& evaluate, const TrialExecutor& executor) {
  long trials = 0;
  const Criterion& c = round.spec.criterion;
  const RoundResult* base = c.round.empty() ? nullptr : find_round(done, c.round);
  if (base != nullptr && !explicit_reference(c)) {
    round.reference_values = base->reference_values;
    round.reference_per_sample_rmse_m = base->reference_per_sample_rmse_m;
    return trials;
  }
  const PointValues v = reference_point(config, round.spec, round.x_values, round.y_values);
  round.reference_values = v;
  for (const GridPoint& g : round.grid)
    if (g.values == v) round.reference_per_sample_rmse_m = g.per_sample_rmse_m;
  if (round.reference_per_sample_rmse_m.empty() && !round.grid.empty() && !round.grid.front().per_sample_rmse_m.empty()) {
    sea_params(v).validate("rounds." + round.spec.name + ".criterion.reference");
    round.reference_per_sample_rmse_m =
        evaluate.across_ranks(v, executor, "round " + round.spec.name + " reference", trials).per_sample_rmse_m;
    round.reference_evaluated = true;
  }
  return trials;
}

}  // namespace

// lo + k·(hi − lo)/(n − 1), snapped to 12 significant digits so that a grid the user wrote in decimals has
// decimal values (0.3, not 0.30000000000000004); the ends are exact.
std::vector<double> axis_values(const Axis& axis) {
  std::vector<double> values(axis.points);
  const double lo = axis.min.value, hi = axis.max.value;
  for (int k = 0; k < axis.points; ++k) {
    char text[32];
    std::snprintf(text, sizeof text, "%.12g", lo + k * (hi - lo) / (axis.points - 1));
    values[k] = std::strtod(text, nullptr);
  }
  values.front() = lo;
  values.back() = hi;
  return values;
}

bool explicit_reference(const Criterion& c) {
  return std::any_of(c.reference.begin(), c.reference.end(), [](auto v) { return v.has_value(); });
}

PointValues reference_point(const StudyConfig& config, const RoundSpec& spec, const std::vector<double>& x_values,
                            const std::vector<double>& y_values) {
  const auto least = [&](const Axis& a, const std::vector<double>& values) {
    return config.demanding[static_cast<int>(a.param)] == Demanding::higher ? values.front() : values.back();
  };
  PointValues v = point_values(config, {});  // the keys the round does not sweep at the config's values
  for (const FixedValue& f : spec.fixed) v[static_cast<int>(f.param)] = f.value.value;
  v[static_cast<int>(spec.x.param)] = least(spec.x, x_values);
  v[static_cast<int>(spec.y.param)] = least(spec.y, y_values);
  for (SeaParam p : kSeaParams)
    if (spec.criterion.reference[static_cast<int>(p)]) v[static_cast<int>(p)] = *spec.criterion.reference[static_cast<int>(p)];
  return v;
}

double criterion_threshold(const Criterion& criterion, const std::vector<double>& reference_per_sample_rmse_m) {
  if (criterion.kind != Criterion::Kind::reduction_min) return criterion.value;
  if (reference_per_sample_rmse_m.empty()) return NAN;
  return (1.0 - criterion.value) * statistic_of(criterion.statistic, reference_per_sample_rmse_m);
}

std::optional<double> round_value(const RoundResult& round, RoundParam param, ValueUse use) {
  if (!round.ran || round.point.line < 0) return std::nullopt;
  const FrontierLine& line = round.frontier[static_cast<std::size_t>(round.point.line)];
  if (line.param == param && use != ValueUse::fixed && line.refined())
    return use == ValueUse::least_demanding_end ? line.grid_failing : line.grid_holding;
  return round.point.values[static_cast<int>(param)];
}

const RoundResult* requirement_round(const StudyResult& result, RoundParam param) {
  for (auto r = result.rounds.rbegin(); r != result.rounds.rend(); ++r) {
    if (r->spec.lookup || !r->ran || r->point.line < 0) continue;
    if (r->spec.x.param == param || r->spec.y.param == param) return &*r;
  }
  return nullptr;
}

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

namespace {

// Whether two SLIP touchdowns are the same inputs to the bit (0.0 and −0.0, or two NaNs, are told apart).
bool same_bits(const slip::SlipParams& a, const slip::SlipParams& b) {
  static_assert(sizeof(slip::SlipParams) == 6 * sizeof(double), "compare every field of SlipParams");
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  return bits(a.l0_m) == bits(b.l0_m) && bits(a.u_m_s) == bits(b.u_m_s) && bits(a.v_m_s) == bits(b.v_m_s) &&
         bits(a.theta0_rad) == bits(b.theta0_rad) && bits(a.mass_kg) == bits(b.mass_kg) &&
         bits(a.gravity_m_s2) == bits(b.gravity_m_s2);
}

// Grid point p of a round (x-major, as round-<name>.csv lists them): base with the two swept values set.
PointValues swept_point(const RoundResult& round, PointValues base, std::size_t p) {
  const std::size_t ny = round.y_values.size();
  base[static_cast<int>(round.spec.x.param)] = round.x_values[p / ny];
  base[static_cast<int>(round.spec.y.param)] = round.y_values[p % ny];
  return base;
}

// The journal as one design point's inner run sees it: its stages ("slip+ideal_leg", "round I", …) under a name
// of their own, so that a resume takes each leg's chunks back for that leg and never the study's or another
// point's (the journal finds a chunk by stage name and index range alone).
class PrefixedStore final : public ChunkStore {
 public:
  PrefixedStore(ChunkStore& store, std::string prefix) : store_(store), prefix_(std::move(prefix)) {}
  std::optional<std::vector<double>> find(const std::string& stage, long begin, long end) override {
    return store_.find(prefix_ + stage, begin, end);
  }
  void put(const std::string& stage, long begin, long end, const std::vector<double>& data) override {
    store_.put(prefix_ + stage, begin, end, data);
  }

 private:
  ChunkStore& store_;
  std::string prefix_;
};

}  // namespace

// A leg-design round (docs/method.md §6): per point, the config with the point's robot keys (the io setters
// rebuild the chain, of two or three links: leg::rebuilt), stages 2–3 on the study's own samples and, when
// `repeat` names a round, that round with the non-design rounds before it, all through run_study on the same
// sampling design. Points run in order, each parallel inside, so the result does not depend on the threads.
// Every rank runs every point (the inner runs' trials split across the ranks as the study's own are); each
// point's inner stages are journalled under names of their own (PrefixedStore). Returns whether any inner stage
// read chunks back from that journal (a resume), so that the round's timing shows no rate.
bool run_design_round(RoundResult& round, const StudyConfig& config, const StudyResult& study,
                      const RunOptions& options) {
  bool from_store = false;  // returned: some inner stage read chunks back from a resume's journal
  round.ran = true;
  round.design = true;
  round.x_values = axis_values(round.spec.x);
  round.y_values = axis_values(round.spec.y);
  const std::size_t ny = round.y_values.size(), points = round.x_values.size() * ny;
  StudyConfig leg_config = config;
  leg_config.rounds.clear();
  if (!round.spec.repeat.empty()) {
    for (const RoundSpec& r : config.rounds) {
      if (is_design_round(config, r)) continue;
      leg_config.rounds.push_back(r);
      if (r.name == round.spec.repeat) break;
    }
  }
  RunOptions inner = options;
  inner.samples = &study.samples;
  inner.slip_from = &study;  // the SLIP does not see the segments: their points reuse the study's Shooting K
  inner.progress = nullptr;
  inner.requirement_envelope = false;
  const PointValues base = point_values(config, {});
  round.grid.resize(points);
  round.design_points.resize(points);
  for (std::size_t p = 0; p < points; ++p) {
    PointValues& v = round.grid[p].values;
    v = swept_point(round, base, p);
    std::optional<PrefixedStore> journal;
    if (options.journal != nullptr)
      journal.emplace(*options.journal, "round " + round.spec.name + " leg " + std::to_string(p) + ": ");
    inner.journal = journal ? &*journal : nullptr;
    const StudyResult on_leg = run_study(with_keys_at(leg_config, v), inner);
    for (const StageTiming& t : on_leg.timings) from_store = from_store || t.from_store;
    DesignPoint& d = round.design_points[p];
    d.n_slip_ok = on_leg.slip_counts.contains("ok") ? on_leg.slip_counts.at("ok") : 0;
    d.slip_reused = on_leg.slip_reused;
    d.n_ok = static_cast<int>(on_leg.ok_ids.size());
    d.reachable_fraction = on_leg.samples.n > 0 ? static_cast<double>(d.n_ok) / on_leg.samples.n : 0.0;
    d.envelopes = on_leg.envelopes;
    if (on_leg.rounds.empty()) continue;
    const RoundResult& r = on_leg.rounds.back();
    if (!r.ran) {
      d.repeat_status = "skipped: " + r.skipped_because;
    } else if (r.point.line < 0) {
      d.repeat_status = "no_point";
    } else {
      const FrontierLine& line = r.frontier[static_cast<std::size_t>(r.point.line)];
      d.repeat_param = key_of(config, line.param);
      d.repeat_status = std::string(to_string(line.status));
      if (line.refined()) d.repeat_bound = line.crossing;
    }
    if (options.progress && ranks::is_root())
      options.progress("round " + round.spec.name + " (leg design)", static_cast<long>(p + 1), static_cast<long>(points));
  }
  return from_store;
}

StudyResult run_study(const StudyConfig& config, const RunOptions& options) {
  validate_rounds(config);
  std::optional<tbb::global_control> threads;
  if (options.threads > 0)
    threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(options.threads));

  StudyResult result;
  result.config = config;

  const TrialExecutor executor({options.cancel, options.progress, options.journal});

  // Stage 1: the sampling design (one task: on rank 0, or from the journal; no progress line, as ever).
  StageClock sample_clock("sample");
  bool sample_from_store = false;
  if (options.samples != nullptr) {
    result.samples = *options.samples;  // a leg-design round's inner run: the study's own design, already drawn
  } else {
    const TrialExecutor design_executor({options.cancel, {}, options.journal});
    design_executor.run(
        "sample", 1, 1,
        [&](long) { result.samples = sampling::draw_samples(config.sampling, config.box, false, options.cancel); },
        [&](long, Packer& p) { pack_samples(p, result.samples); },
        [&](long, Unpacker& u) { unpack_samples(u, result.samples); });
    sample_from_store = design_executor.reused_chunks() > 0;
  }
  if (ranks::any(options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed))) throw Cancelled();
  result.timings.push_back(sample_clock.stop(result.samples.n));
  result.timings.back().from_store = sample_from_store;

  // Stages 2 and 3: Shooting K and the ideal leg, once per sample. A sample whose Shooting K inputs equal those of
  // RunOptions::slip_from's (bit for bit) takes its result from there.
  StageClock leg_clock("slip+ideal_leg");
  const long reused_before_leg = executor.reused_chunks();
  const int n = result.samples.n;
  result.outcomes.resize(n);
  const StudyResult* slip_from = options.slip_from;
  if (slip_from != nullptr && (slip_from->outcomes.size() != static_cast<std::size_t>(n) || !(slip_from->config.shooting == config.shooting)))
    slip_from = nullptr;
  const auto reusable = [&](long k, const slip::SlipParams& params) {
    return slip_from != nullptr && same_bits(slip_from->outcomes[static_cast<std::size_t>(k)].params, params);
  };
  executor.run(
      "slip+ideal_leg", n, kSampleChunk,
      [&](long k) {
        SampleOutcome& o = result.outcomes[k];
        o.id = static_cast<int>(k) + 1;
        o.params = slip_params_of(result.samples, static_cast<int>(k), config.leg);
        o.slip = reusable(k, o.params) ? slip_from->outcomes[static_cast<std::size_t>(k)].slip
                                       : slip::shoot_k(o.params, config.shooting);
        o.leg = sim::run_ideal_leg(config.leg, o.params, o.slip);
      },
      [&](long k, Packer& p) { pack_outcome(p, result.outcomes[k]); },
      [&](long k, Unpacker& u) { unpack_outcome(u, result.outcomes[k]); });
  for (int k = 0; k < n; ++k) result.slip_reused += reusable(k, result.outcomes[k].params);  // every rank alike
  result.timings.push_back(leg_clock.stop(n));
  result.timings.back().from_store = executor.reused_chunks() > reused_before_leg;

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
  std::vector<int>& ok_ids = result.ok_ids;
  for (int k : ok) ok_ids.push_back(result.outcomes[k].id);
  const std::size_t m = ok.size();
  EvaluationCache cache;
  const PointEvaluator evaluate(config, result.outcomes, ok, cache);
  const int resample_count = m > 0 ? config.frontier.bootstrap_resamples : 0;
  const Resamples resamples =
      draw_resamples(resample_count, static_cast<int>(m), bootstrap_seed(config));

  const PointValues base = point_values(config, {});  // the swept keys at the config's values

  // Stage 4 and 5: the rounds, in order, each resolved against the ones before.
  for (std::size_t index = 0; index < config.rounds.size(); ++index) {
    const RoundSpec& spec = config.rounds[index];
    RoundResult round;
    round.spec = spec;
    round.skipped_because =
        ok.empty() && !is_design_round(config, spec) ? "no sample is ok at the ideal-leg stage"
                                                     : resolve(round.spec, result.rounds, config);
    if (!round.skipped_because.empty()) {
      result.rounds.push_back(std::move(round));
      continue;
    }
    if (is_design_round(config, round.spec)) {
      StageClock design_clock("round " + spec.name + " (leg design)");
      const bool design_from_store = run_design_round(round, config, result, options);
      result.timings.push_back(design_clock.stop(static_cast<long>(round.grid.size()) * n));
      result.timings.back().from_store = design_from_store;
      result.rounds.push_back(std::move(round));
      continue;
    }
    StageClock round_clock("round " + spec.name);
    long reused_before = executor.reused_chunks();  // chunks a resume reads back: their stage prints no rate
    round.ran = true;
    round.x_values = axis_values(round.spec.x);
    round.y_values = axis_values(round.spec.y);
    const std::size_t nx = round.x_values.size(), ny = round.y_values.size(), points = nx * ny;
    round.grid.resize(points);
    for (std::size_t p = 0; p < points; ++p) {
      auto& v = round.grid[p].values;
      v = swept_point(round, base, p);
      for (const FixedValue& f : round.spec.fixed) v[static_cast<int>(f.param)] = f.value.value;
      sea_params(v).validate("rounds." + spec.name);
    }
    std::vector<PointTrials> point_trials;  // the actuators of each grid point, built once
    point_trials.reserve(points);
    for (std::size_t p = 0; p < points; ++p) point_trials.emplace_back(config, round.grid[p].values);
    std::vector<double> rmse(points * m, 0.0);
    std::vector<char> failed(points * m, 0);
    std::vector<std::size_t> to_run;  // the grid points no earlier round ran
    for (std::size_t p = 0; p < points; ++p) {
      const auto known = cache.find(round.grid[p].values);
      if (known == cache.end()) {
        to_run.push_back(p);
        continue;
      }
      std::copy(known->second.per_sample_rmse_m.begin(), known->second.per_sample_rmse_m.end(), rmse.begin() + p * m);
      for (std::size_t s = 0, f = 0; s < m && f < known->second.failed_ids.size(); ++s)
        if (ok_ids[s] == known->second.failed_ids[f]) failed[p * m + s] = 1, ++f;
    }
    const auto slot = [&](long t) { return to_run[static_cast<std::size_t>(t) / m] * m + static_cast<std::size_t>(t) % m; };
    executor.run(
        "round " + spec.name, static_cast<long>(to_run.size() * m), kTrialChunk,
        [&](long t) {
          const std::size_t p = to_run[static_cast<std::size_t>(t) / m], s = static_cast<std::size_t>(t) % m;
          const SampleOutcome& o = result.outcomes[ok[s]];
          const PointTrials::Outcome trial = point_trials[p].run(o.id, o.params, o.slip, o.leg);
          rmse[p * m + s] = trial.rmse_m;
          failed[p * m + s] = trial.status != sim::SeaStatus::ok;
        },
        [&](long t, Packer& p) { p.put(rmse[slot(t)]), p.put_int(failed[slot(t)]); },
        [&](long t, Unpacker& u) { rmse[slot(t)] = u.get(), failed[slot(t)] = static_cast<char>(u.get_int()); });
    const Criterion& criterion = round.spec.criterion;
    std::vector<double> statistic(points);
    for (std::size_t p = 0; p < points; ++p) {
      GridPoint& g = round.grid[p];
      const std::vector<double> per_sample(rmse.begin() + p * m, rmse.begin() + (p + 1) * m);
      for (std::size_t s = 0; s < m; ++s)
        if (failed[p * m + s]) g.failed_ids.push_back(ok_ids[s]);
      g.n_failed = static_cast<int>(g.failed_ids.size());
      g.n_ok = static_cast<int>(m) - g.n_failed;
      pool_rmse(per_sample, ok_ids, g);
      g.per_sample_rmse_m = per_sample;
      g.statistic_m = criterion.statistic == Statistic::pooled ? g.rmse_m
                      : criterion.statistic == Statistic::p95  ? g.rmse_p95_m
                                                               : g.rmse_max_m;
      statistic[p] = m == 0 ? NAN : g.statistic_m;
      cache.try_emplace(g.values, EvaluatedPoint{g.per_sample_rmse_m, g.failed_ids});
    }
    result.timings.push_back(round_clock.stop(static_cast<long>(to_run.size() * m)));
    result.timings.back().from_store = executor.reused_chunks() > reused_before;

    // Stage 5: the threshold, the grid corners, the frontier, its requirement point and its uncertainty.
    StageClock frontier_clock("round " + spec.name + " frontier");
    reused_before = executor.reused_chunks();
    long frontier_trials = 0;
    double reference = 0.0;
    if (criterion.kind == Criterion::Kind::reduction_min) {
      frontier_trials += set_reference(round, result.rounds, config, evaluate, executor);
      reference = m == 0 ? NAN : statistic_of(criterion.statistic, round.reference_per_sample_rmse_m);
    }
    const double threshold = criterion_threshold(criterion, round.reference_per_sample_rmse_m);
    const Demanding dx = config.demanding[static_cast<int>(round.spec.x.param)];
    const Demanding dy = config.demanding[static_cast<int>(round.spec.y.param)];
    round.requirement = find_requirement(round.x_values, round.y_values, statistic, dx, dy, threshold);
    round.requirement.reference_rmse_m = reference;
    if (m > 0) {
      frontier_trials += find_frontier(round, config, evaluate, cache, executor);
      // The interpolation between the evaluated points alone (no SEA runs at the interval ends): it agrees with
      // re-simulating every resample's crossing to well within 1 % of the bound (tests/study/bootstrap_test.cpp).
      if (resamples.b > 0) bootstrap_round(round, result.rounds, config, resamples);
      remember(cache, round);
      for (FrontierLine& line : round.frontier)
        for (LineEvaluation& e : line.points) flag_failed(e, criterion.statistic, threshold, ok_ids);
      const PointValues& fixed = round.grid.front().values;  // the fixed values and the keys not swept
      round.point = choose_requirement_point(round.frontier, round.spec.x.param, round.x_values.front(),
                                             round.x_values.back(), round.spec.y.param, round.y_values.front(),
                                             round.y_values.back(), fixed, config.demanding);
    }
    result.timings.push_back(frontier_clock.stop(frontier_trials));
    result.timings.back().from_store = executor.reused_chunks() > reused_before;
    if (options.progress && ranks::is_root()) options.progress("round " + spec.name + " frontier", 1, 1);
    result.rounds.push_back(std::move(round));
  }

  // The last stage: the actuators' envelope at the requirement point (detailed runs of the ok gaits).
  if (options.requirement_envelope) {
    StageClock envelope_clock("actuator envelope");
    const long reused_before = executor.reused_chunks();
    result.requirement_envelope = requirement_envelope(result, executor);
    result.timings.push_back(envelope_clock.stop(result.requirement_envelope ? result.requirement_envelope->completed : 0));
    result.timings.back().from_store = executor.reused_chunks() > reused_before;
  }
  return result;
}

}  // namespace seareq::study
