// The actuated leg (sim/actuated_trial.hpp) on the worked example of docs/method.md §4, against the parametric
// SEA trial of sim_bench.cpp (issue 18 target: the physical model, continuous, ≤ 1.5× the parametric trial), and
// `seareq check`'s computation over the paper's gaits (target: under 0.2 s wall), without and with the stage
// cache. Counters: steps and the result.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "seareq/core/units.hpp"
#include "seareq/io/stage_cache.hpp"
#include "seareq/sim/actuated_trial.hpp"
#include "seareq/slip/shooting.hpp"
#include "seareq/study/check.hpp"

namespace {

namespace sim = seareq::sim;
namespace actuator = seareq::actuator;

const seareq::slip::SlipParams kWorkedExample{0.363, 1.95, 0.08, seareq::deg_to_rad(35.9)};
const actuator::SeaParams kPaperPoint{seareq::hz_to_rad_s(35.0), 0.65, 100.0, 5.0};

// The physical SEA of examples/actuators/physical-paper-point.toml (Eqs. 6–9 give the paper's point).
sim::ActuatorSet physical_paper_point(double filter_hz, double peak_torque_nm) {
  sim::ActuatorSet set;
  for (int j = 0; j < 2; ++j) {
    set.joints[j].model = sim::ActuatorModel::physical;
    set.joints[j].physical = {actuator::to_physical(kPaperPoint, 0.1, 1.0), filter_hz, {peak_torque_nm, 0.0, 0.0}};
  }
  return set;
}

void run_trial(benchmark::State& state, const sim::ActuatorSet& set) {
  const sim::LegSetup setup;
  const seareq::slip::SlipRecord record = seareq::slip::shoot_k(kWorkedExample);
  const sim::IdealLegTrial ideal = sim::run_ideal_leg(setup, kWorkedExample, record);
  set.validate();
  sim::ActuatedLegTrial trial;
  for (auto _ : state) {
    trial = sim::run_actuated_leg(setup, set, kWorkedExample, record, ideal);
    benchmark::DoNotOptimize(trial);
  }
  if (trial.status != sim::SeaStatus::ok) state.SkipWithError("the worked example's actuated leg is not ok");
  state.counters["steps"] = trial.steps;
  state.counters["rmse_mm"] = trial.rmse_m * 1e3;
}

// The paper's actuators through the generic path (same steps and RMSE as BM_SeaLegTrial_WorkedExample).
void BM_ActuatedLeg_Parametric(benchmark::State& state) { run_trial(state, sim::paper_actuators(kPaperPoint, kPaperPoint)); }
BENCHMARK(BM_ActuatedLeg_Parametric)->Unit(benchmark::kMicrosecond);

// Eq. 4 exactly (no derivative filter, no limits): the "physical model, continuous".
void BM_ActuatedLeg_PhysicalContinuous(benchmark::State& state) {
  run_trial(state, physical_paper_point(actuator::kNoFilter, 0.0));
}
BENCHMARK(BM_ActuatedLeg_PhysicalContinuous)->Unit(benchmark::kMicrosecond);

// A 2 kHz derivative filter and a 20 N·m peak: the filter's fast mode sets the steps.
void BM_ActuatedLeg_PhysicalFiltered2kHzLimited(benchmark::State& state) {
  run_trial(state, physical_paper_point(2000.0, 20.0));
}
BENCHMARK(BM_ActuatedLeg_PhysicalFiltered2kHzLimited)->Unit(benchmark::kMicrosecond);

// The paper's actuators under an impedance controller sampled at 1 kHz (target: ≤ 8× the continuous trial), with
// perfect sensors and with a 4096-count encoder, 1e-4 rad noise and a 300 Hz velocity filter.
void BM_ActuatedLeg_Parametric1kHz(benchmark::State& state) {
  sim::ActuatorSet set = sim::paper_actuators(kPaperPoint, kPaperPoint);
  set.controller.rate_hz = 1000.0;
  if (state.range(0) == 1) set.controller.sensors = {4096.0, 1e-4, 300.0};
  run_trial(state, set);
}
BENCHMARK(BM_ActuatedLeg_Parametric1kHz)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The physical SEA of physical_paper_point with its torque loop sampled (zero-order hold, restarts at every
// loop instant) at state.range(0) Hz, perfect sensors (/…/0) or a 16384-count deflection sensor and 0.02 N·m
// torque noise (/…/1); the controller continuous.
void BM_ActuatedLeg_PhysicalSampledLoop(benchmark::State& state) {
  sim::ActuatorSet set = physical_paper_point(actuator::kNoFilter, 0.0);
  for (int j = 0; j < 2; ++j) {
    set.joints[j].physical.torque_loop_rate_hz = static_cast<double>(state.range(0));
    if (state.range(1) == 1) {
      set.joints[j].physical.deflection_counts_per_rev = 16384.0;
      set.joints[j].physical.torque_noise_nm = 0.02;
    }
  }
  run_trial(state, set);
}
BENCHMARK(BM_ActuatedLeg_PhysicalSampledLoop)->Args({1000, 0})->Args({4000, 0})->Args({4000, 1})->Unit(benchmark::kMicrosecond);

// `seareq check examples/actuators/paper-point.toml` without the file writing: stages 1–3 of the paper's
// study, the first round's reference (81 trials) and the 81 detailed checked trials. /0: all cores, /1: one.
void BM_CheckPaperPoint(benchmark::State& state) {
  const seareq::study::StudyConfig config = seareq::study::paper_study();
  const sim::ActuatorSet set = sim::paper_actuators(kPaperPoint, kPaperPoint);
  seareq::study::CheckOptions options;
  options.threads = static_cast<int>(state.range(0));
  seareq::study::CheckResult result;
  for (auto _ : state) {
    result = seareq::study::run_check(config, set, options);
    benchmark::DoNotOptimize(result);
  }
  state.counters["gaits"] = result.n_gaits;
  state.counters["rmse_mm"] = result.pooled_rmse_m * 1e3;
}
BENCHMARK(BM_CheckPaperPoint)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same with the stage cache warm (io/stage_cache.hpp: a check after the first): stages 1–3 and the
// threshold read from it, the 81 checked trials run.
void BM_CheckPaperPointCached(benchmark::State& state) {
  const seareq::study::StudyConfig config = seareq::study::paper_study();
  const sim::ActuatorSet set = sim::paper_actuators(kPaperPoint, kPaperPoint);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("seareq_bench_stage_cache_" + std::to_string(getpid()));
  seareq::study::CheckResult result;
  {
    seareq::io::StageCache cache(dir, seareq::io::stage_cache_key(config, "bench", "bench", seareq::io::running_executable()));
    seareq::study::CheckOptions options;
    options.threads = static_cast<int>(state.range(0));
    options.store = &cache;
    result = seareq::study::run_check(config, set, options);  // fills it
    for (auto _ : state) {
      result = seareq::study::run_check(config, set, options);
      benchmark::DoNotOptimize(result);
    }
    state.counters["chunks_found"] = static_cast<double>(cache.found());
  }
  std::filesystem::remove_all(dir);
  state.counters["gaits"] = result.n_gaits;
  state.counters["rmse_mm"] = result.pooled_rmse_m * 1e3;
}
BENCHMARK(BM_CheckPaperPointCached)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
