// One whole trial as `seareq trial` and the Python seareq.trial run it (io::run_trial then io::trial_json) on the
// worked example of docs/method.md §4 with the SEA of §5: Shooting K, the ideal leg and the detailed SEA leg.
// tests/python/bench_trial.py times seareq.trial on the same input: the difference is the binding's overhead.
#include <benchmark/benchmark.h>

#include "seareq/core/units.hpp"
#include "seareq/io/trial.hpp"
#include "seareq/study/config.hpp"

namespace {

void BM_Trial_WorkedExampleWithSea(benchmark::State& state) {
  const seareq::study::StudyConfig config = seareq::study::paper_study();
  const seareq::slip::SlipParams params{0.363, 1.95, 0.08, seareq::deg_to_rad(35.9), config.leg.chain.body_mass_kg,
                                        config.leg.chain.gravity_m_s2};
  const seareq::actuator::SeaParams sea{seareq::hz_to_rad_s(35.0), 0.65, 100.0, 5.0};
  const seareq::sim::SeaConfig sea_config{sea, sea, config.sea_initial};
  nlohmann::json report;
  for (auto _ : state) {
    const seareq::io::TrialRun run = seareq::io::run_trial(config.leg, config.shooting, params, sea_config);
    report = seareq::io::trial_json(run);
    benchmark::DoNotOptimize(report);
  }
  state.counters["rmse_mm"] = report["sea"]["rmse_m"].get<double>() * 1e3;
}
BENCHMARK(BM_Trial_WorkedExampleWithSea)->Unit(benchmark::kMicrosecond);

}  // namespace
