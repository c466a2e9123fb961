// The default study (`seareq run` without a config: grids, frontier refinement, round IV and the bootstrap;
// issue 11 target: < 1 s wall on this 2-core machine) and
// its fine-round-I variant (examples/fine-round-I.toml: round I on 21 × 15 points, target < 5 s), run in
// process without writing files. The argument is the thread count (0: oneTBB's default, all cores); the time
// to read is the wall time (real time), since the study runs on several threads. Counters: SEA trials per
// second and the chosen ωn, so that a change of the result shows.
#include <benchmark/benchmark.h>

#include "seareq/study/config.hpp"
#include "seareq/study/pipeline.hpp"

namespace {

namespace study = seareq::study;

long sea_trials(const study::StudyResult& result) {
  long trials = 0;
  for (const study::StageTiming& t : result.timings)
    if (t.stage.rfind("round ", 0) == 0) trials += t.trials;
  return trials;
}

void run_study_bench(benchmark::State& state, const study::StudyConfig& config) {
  study::StudyResult result;
  for (auto _ : state) {
    result = study::run_study(config, {static_cast<int>(state.range(0)), {}});
    benchmark::DoNotOptimize(result);
  }
  const study::RoundResult* omega = study::requirement_round(result, study::SeaParam::omega_n);
  if (omega == nullptr) state.SkipWithError("no round set a requirement on omega_n");
  else state.counters["omega_n_hz"] = omega->point.values[0];  // the refined bound
  state.counters["sea_trials_per_s"] =
      benchmark::Counter(static_cast<double>(sea_trials(result) * state.iterations()), benchmark::Counter::kIsRate);
}

void BM_DefaultStudy(benchmark::State& state) { run_study_bench(state, study::paper_study()); }
// MeasureProcessCPUTime: the CPU column is every thread's (on a shared machine the figure to compare).
BENCHMARK(BM_DefaultStudy)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(5);

void BM_FineRoundIStudy(benchmark::State& state) {
  study::StudyConfig config = study::paper_study();
  config.rounds.front().x.points = 21;  // ωn 10…60 Hz in steps of 2.5 Hz
  config.rounds.front().y.points = 15;  // ξ 0.3…1.0 in steps of 0.05
  run_study_bench(state, config);
}
BENCHMARK(BM_FineRoundIStudy)->Arg(0)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(3);

// Issue 16: the default study at N = 3000 (IHS 3000 × 4, ~800 reachable samples, the four default rounds).
void BM_StudyN3000(benchmark::State& state) {
  study::StudyConfig config = study::paper_study();
  config.sampling.n = 3000;
  run_study_bench(state, config);
}
BENCHMARK(BM_StudyN3000)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(1);

}  // namespace
