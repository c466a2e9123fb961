// The leg-design round of examples/leg-design.toml (issue 14: "a leg-design round of 5 × 5 robot points over the
// paper's 300 gaits: under 5 s wall on this machine"): the paper study's rounds I and II, then 25 legs (thigh ×
// foot length), each stages 2–3 on the 300 gaits (Shooting K reused from the study where the SLIP is the same,
// RunOptions::slip_from) and, in the Repeat variant, rounds I and II again on that leg. Run in process, no files.
// The argument is the thread count (0: all cores). The CPU column is every thread's (MeasureProcessCPUTime): on
// this shared machine the figure to compare. Counters: the design round's own CPU and wall seconds (its
// StageTiming), the gaits reused, and the reachable fraction of the first leg, so that a change of the result shows.
#include <benchmark/benchmark.h>

#include "seareq/io/config.hpp"
#include "seareq/study/pipeline.hpp"

namespace {

namespace study = seareq::study;

study::StudyConfig leg_design(bool repeat) {
  study::StudyConfig config = seareq::io::load_config_file(SEAREQ_EXAMPLES_DIR "/leg-design.toml");
  if (!repeat) config.rounds.back().repeat.clear();  // stages 2–3 per leg only
  return config;
}

void run(benchmark::State& state, const study::StudyConfig& config) {
  study::StudyResult result;
  for (auto _ : state) {
    study::RunOptions options;
    options.threads = static_cast<int>(state.range(0));
    result = study::run_study(config, options);
    benchmark::DoNotOptimize(result);
  }
  const study::RoundResult& legs = result.rounds.back();
  if (!legs.design || legs.design_points.size() != 25) return state.SkipWithError("no 5 x 5 leg-design round");
  for (const study::StageTiming& t : result.timings) {
    if (t.stage.find("(leg design)") == std::string::npos) continue;
    state.counters["design_cpu_s"] = t.cpu_s;
    state.counters["design_wall_s"] = t.wall_s;
  }
  int reused = 0;
  for (const study::DesignPoint& d : legs.design_points) reused += d.slip_reused;
  state.counters["slip_reused"] = reused;
  state.counters["reach_first_leg"] = legs.design_points.front().reachable_fraction;
}

void BM_LegDesign5x5(benchmark::State& state) { run(state, leg_design(false)); }
BENCHMARK(BM_LegDesign5x5)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(3);

void BM_LegDesign5x5Repeat(benchmark::State& state) { run(state, leg_design(true)); }
BENCHMARK(BM_LegDesign5x5Repeat)->Arg(0)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(1);

}  // namespace
