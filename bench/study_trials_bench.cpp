// The SEA trials a study's rounds run, on one thread: the default study's stage-3 ok gaits (N = 300: 81 gaits,
// stages 1-3 run once, outside the loop) at one round point each, through study::PointTrials as the rounds call
// it. One iteration is every gait at the point. BM_SeaLegTrial_WorkedExample (sim_bench.cpp) is one gait at one
// point that takes 66 steps; the study's points take 33-300 steps per trial (bench/README.md, "Why a study's
// trials cost more than the trial benchmark"), so its per-trial time is not the study's. Counters: steps per
// trial, CPU per trial, and the summed RMSE (a change of the result shows).
#include <array>

#include <benchmark/benchmark.h>

#include "seareq/sim/leg_trial.hpp"
#include "seareq/study/actuators.hpp"
#include "seareq/study/config.hpp"
#include "seareq/study/pipeline.hpp"

namespace {

namespace study = seareq::study;
namespace sim = seareq::sim;

// (ωn [Hz], ξ, Ks [N·m/rad], ρ [1/s]): the trial benchmark's point; round I's bound (ωn* ≈ 47 Hz at ξ = 0.3);
// round IV's costliest corner.
constexpr std::array<std::array<double, 4>, 3> kPoints{{{35.0, 0.65, 100.0, 5.0},
                                                        {47.5, 0.3, 100.0, 5.0},
                                                        {150.0, 0.3, 10.0, 10.0}}};

const study::StudyResult& gaits() {
  static const study::StudyResult result = [] {
    study::StudyConfig config = study::paper_study();
    config.rounds.clear();  // stages 1-3 alone
    return study::run_study(config, {1, {}});
  }();
  return result;
}

void BM_StudyTrials(benchmark::State& state) {
  const study::StudyResult& r = gaits();
  const auto& p = kPoints[static_cast<std::size_t>(state.range(0))];
  study::PointValues values{};
  for (int k = 0; k < 4; ++k) values[static_cast<std::size_t>(k)] = p[static_cast<std::size_t>(k)];
  const study::PointTrials point(r.config, values);
  std::vector<const study::SampleOutcome*> ok;
  for (const study::SampleOutcome& o : r.outcomes)
    if (o.slip.status == seareq::slip::SlipStatus::ok && o.leg.status == sim::LegStatus::ok) ok.push_back(&o);
  double rmse_sum_m = 0.0;
  for (auto _ : state) {
    rmse_sum_m = 0.0;
    for (const study::SampleOutcome* o : ok) rmse_sum_m += point.run(o->id, o->params, o->slip, o->leg).rmse_m;
    benchmark::DoNotOptimize(rmse_sum_m);
  }
  // The steps, from the same trials outside the timed loop (PointTrials reports the RMSE alone).
  const sim::ActuatorSet set = study::actuators_at_point(r.config, values);
  const sim::SeaConfig sea{set.joints[0].parametric.sea, set.joints[1].parametric.sea, r.config.sea_initial};
  long steps = 0;
  for (const study::SampleOutcome* o : ok) steps += sim::run_sea_leg(r.config.leg, sea, o->params, o->slip, o->leg).steps;
  const double trials = static_cast<double>(ok.size());
  state.counters["steps_per_trial"] = static_cast<double>(steps) / trials;
  state.counters["us_per_trial"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * trials * 1e-6,  // CPU seconds per 1e6 trials
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["rmse_sum_mm"] = rmse_sum_m * 1e3;
}
BENCHMARK(BM_StudyTrials)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace
