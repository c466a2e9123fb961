// Stages 3 and 4 on the worked example of docs/method.md §4 (l0 = 0.363 m, u = 1.95 m/s, v = 0.08 m/s, θ0 = 35.9°):
// one ideal-leg stance (issue 3 target: < 100 µs) and one SEA-leg trial at ωn = 2π·35 rad/s, ξ = 0.65,
// Ks = 100 N·m/rad, ρ = 5 1/s (issue 4 target: < 150 µs). The stages before the one measured run once, outside
// the loop. Counters: integration steps of the measured run, and the result, so a change in it shows.
#include <benchmark/benchmark.h>

#include "seareq/core/units.hpp"
#include "seareq/sim/leg_trial.hpp"
#include "seareq/slip/shooting.hpp"

namespace {

namespace sim = seareq::sim;

const seareq::slip::SlipParams kWorkedGait{0.363, 1.95, 0.08, seareq::deg_to_rad(35.9)};

void BM_IdealLegStance_WorkedExample(benchmark::State& state) {
  const sim::LegSetup setup;
  const seareq::slip::SlipRecord record = seareq::slip::shoot_k(kWorkedGait);
  sim::IdealLegTrial trial;
  for (auto _ : state) {
    trial = sim::run_ideal_leg(setup, kWorkedGait, record);
    benchmark::DoNotOptimize(trial);
  }
  if (trial.status != sim::LegStatus::ok) state.SkipWithError("the worked example's ideal leg is not ok");
  state.counters["steps"] = trial.steps;
  state.counters["peak_knee_nm"] = trial.envelope.peak_torque_nm[1];
}
BENCHMARK(BM_IdealLegStance_WorkedExample)->Unit(benchmark::kMicrosecond);

void BM_SeaLegTrial_WorkedExample(benchmark::State& state) {
  const sim::LegSetup setup;
  const seareq::slip::SlipRecord record = seareq::slip::shoot_k(kWorkedGait);
  const sim::IdealLegTrial ideal = sim::run_ideal_leg(setup, kWorkedGait, record);
  const seareq::actuator::SeaParams sea{seareq::hz_to_rad_s(35.0), 0.65, 100.0, 5.0};
  const sim::SeaConfig config{sea, sea, seareq::actuator::SeaInitial::steady};
  sim::SeaLegTrial trial;
  for (auto _ : state) {
    trial = sim::run_sea_leg(setup, config, kWorkedGait, record, ideal);
    benchmark::DoNotOptimize(trial);
  }
  if (trial.status != sim::SeaStatus::ok) state.SkipWithError("the worked example's SEA leg is not ok");
  state.counters["steps"] = trial.steps;
  state.counters["rmse_mm"] = trial.rmse_m * 1e3;
}
BENCHMARK(BM_SeaLegTrial_WorkedExample)->Unit(benchmark::kMicrosecond);

}  // namespace
